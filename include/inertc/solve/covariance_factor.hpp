#pragma once
/// \file covariance_factor.hpp
/// The factor for the covariances at a solution (thesis §3.2, eq. 3.10: sigma0^2 Q with
/// Q = N^-1): N = A'PA there, analysed once more with groups of unknowns (cliques) added to its
/// pattern as explicit zeros (with_cliques()) and ordered by AMD or METIS of that pattern,
/// whichever factor takes fewer operations, factored, and
/// its selected inverse taken. Every pair of a clique then lies on the factor's pattern, so
/// Cofactors::entry() gives its cofactor without a solve. The iterations factor N alone: the
/// pairs would double their work on a grid, and added to the iterations' ordering instead they
/// grew a grid's factor fourfold.
///
/// On a grid the pairs on the pattern double its factor (100 x 100: 1.76e7 non-zeros -> 3.27e7 by
/// AMD, 3.20e7 by METIS). The other way, N's own pattern factored and the pairs off it computed
/// from its selected inverse (PairMethod::Recurrence, Cofactors::with_pairs()), gives the same Q
/// but was 3-4 times slower on every grid measured, so PairMethod::Automatic keeps them on the
/// pattern (covariance_factor.cpp has the figures).
///
/// Where the cliques add no pair to N's pattern (a run without the reading tests, each scheme of
/// a study, which names no cliques), the analysis made here would be the iterations' own when
/// ORDER=AUTO compared AMD and METIS and took one of them: the same pattern, the same two
/// orderings and the same rule for the cheaper. That analysis is then factored again instead
/// (IterationsAnalysis): one analysis fewer, and the factor's storage used again instead of a
/// new one faulted in.
///
/// The one recipe for Q: the adjustment makes it with the cliques its caller names
/// (AdjustmentOptions::covariance_cliques), the reading tests with the readings' couplings when
/// the adjustment's pattern lacks them (reading_cofactors()).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "inertc/solve/cofactors.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/solver.hpp"

namespace inertc {

/// What covariance_factor() made.
struct CovarianceFactor {
  Cofactors cofactors;                ///< Q; empty when failed_unknown
  std::optional<int> failed_unknown;  ///< the unknown at which N proved not positive definite
  Eigen::VectorXd pivot_ratios;       ///< L_kk^2 / N_kk in this factor's order (none if failed)
  /// diag((D N D)^-1), Q's diagonal before the scaling: the determinacies 1 / (N_kk Q_kk) take
  /// it as it is, the scaling cancelling.
  Eigen::VectorXd scaled_diagonal;
  long factor_nonzeros = 0;                         ///< of L, explicit zeros included
  CholmodOrdering ordering = CholmodOrdering::Amd;  ///< the ordering taken (AMD or METIS)
  double analysis_seconds = 0.0;                    ///< the cliques added and the symbolic analysis
  PairMethod method = PairMethod::OnPattern;        ///< how the pairs were held (never Automatic)
  long recurrence_segments = 0;                     ///< Cofactors::with_pairs()' work, if taken
  bool iterations_analysis = false;  ///< factored on IterationsAnalysis, no analysis of its own
};

/// The iterations' solver, handed to covariance_factor(), which leaves it empty either way: its
/// analysis of N's own pattern is factored again when the cliques add nothing to the pattern and
/// `ordering` is set (ORDER=AUTO compared AMD and METIS, CHOLMOD's own, among its candidates and
/// took that one); otherwise its factor is freed before the analysis, so that two factors are
/// never held at once.
struct IterationsAnalysis {
  CholeskySolver* solver = nullptr;
  std::optional<CholmodOrdering> ordering;
};

/// The cofactors of `normal`, assembled at the solution, holding every pair of each of `cliques`
/// (indices of unknowns) as `method` says; on the pattern, they are freed once analysed, before
/// the numeric factorisation, which is the peak of the memory. `counters`, when given, counts the
/// factorisation and is kept by the cofactors, which count what they are asked for into it
/// (cofactors.hpp): it must outlive them.
/// `iterations`, when given, is taken as that analysis where the pattern allows (on the pattern
/// only; the recurrence analyses N alone afresh), and is left empty in every case.
[[nodiscard]] CovarianceFactor covariance_factor(
    const NormalEquations& normal, std::vector<std::vector<int>> cliques,
    CofactorCounters* counters = nullptr, PairMethod method = PairMethod::Automatic,
    std::optional<IterationsAnalysis> iterations = std::nullopt);

}  // namespace inertc
