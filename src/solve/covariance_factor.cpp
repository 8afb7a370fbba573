#include "inertc/solve/covariance_factor.hpp"

#include <chrono>
#include <optional>
#include <utility>

#include "inertc/solve/solver.hpp"
#include "selected_inverse.hpp"

namespace inertc {

namespace {

// From this order of N up the pairs would be taken by the recurrence (PairMethod::Automatic):
// never, as measured. bench_blocks (OMP_NUM_THREADS=1, grid course, scheme AAA, the cliques of
// listing_cliques(true); seconds of the analysis, factor, selected inverse and pairs, on a
// machine at load 9-10 on 2 cores, so the seconds are inflated alike):
//   grid     unknowns  cliques          recurrence (of it the pairs)   pairs off   segments
//   24 x 24     2,592   1.01 s  56 MiB   3.22 s ( 2.51 s)   48 MiB        4,377     52,548
//   40 x 40     6,240   2.86 s 140 MiB  12.13 s (10.29 s)  129 MiB       12,045    189,972
//   70 x 70    17,220  14.7 s  506 MiB  38.8 s  (33.1 s)   447 MiB       36,582    754,524
//   100 x 100  33,600  33.1 s 1159 MiB 123.8 s (107.0 s)   916 MiB       75,243  2,079,903
// The recurrence's factor has 0.6-0.7 of the cliques' non-zeros and 0.5-0.6 of their flops,
// but its row segments grow as the pairs times the depth of the tree (28 per pair at 100 x 100),
// each gathered over its supernode's rows: more than the whole saving on every grid.
// None: no size measured, so the cliques always.
constexpr std::optional<int> kRecurrenceFromUnknowns = std::nullopt;

}  // namespace

CovarianceFactor covariance_factor(const NormalEquations& normal,
                                   std::vector<std::vector<int>> cliques,
                                   CofactorCounters* counters, PairMethod method,
                                   std::optional<IterationsAnalysis> iterations) {
  CovarianceFactor out;
  CholeskySolver solver;
  if (method == PairMethod::Automatic)
    method = kRecurrenceFromUnknowns && normal.size() >= *kRecurrenceFromUnknowns
                 ? PairMethod::Recurrence
                 : PairMethod::OnPattern;
  out.method = method;
  const auto start = std::chrono::steady_clock::now();
  // The pairs widen the separators, where nested dissection can gain on AMD (100 x 100 grid:
  // 7.36e10 -> 6.94e10 operations, the run's peak 1,219,640 -> 1,150,872 KiB; data/arizona.dat:
  // 14,385 -> 12,769 non-zeros); AMD stays where it is the cheaper (data/tutorial.dat).
  const std::vector<CholeskySolver::Candidate> orderings{{std::nullopt, CholmodOrdering::Amd},
                                                         {std::nullopt, CholmodOrdering::Metis}};
  const auto analyse = [&](const Eigen::SparseMatrix<double>& pattern) {
    if (iterations && iterations->solver) *iterations->solver = CholeskySolver();
    if (counters) ++counters->analyses;
    out.ordering = orderings[solver.analyse_cheapest(pattern, orderings)].fallback;
  };
  if (method == PairMethod::OnPattern) {
    const Eigen::SparseMatrix<double> pattern = with_cliques(normal.scaled_matrix(), cliques);
    std::vector<std::vector<int>>().swap(cliques);
    // No pair added: the analysis of `orderings` would be the iterations' own, value for value.
    if (iterations && iterations->solver && iterations->ordering &&
        pattern.nonZeros() == normal.scaled_matrix().nonZeros()) {
      solver = std::move(*iterations->solver);
      *iterations->solver = CholeskySolver();  // empty, as the header says, not moved from
      out.ordering = *iterations->ordering;
      out.iterations_analysis = true;
    } else {
      analyse(pattern);
    }
  } else {
    analyse(normal.scaled_matrix());
  }
  out.factor_nonzeros = solver.factor_nonzeros();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  out.analysis_seconds = elapsed.count();
  if (counters) ++counters->factorisations;
  // The pattern holds the pairs as explicit zeros: the matrix factored is N itself.
  if (!solver.factorise(normal.scaled_matrix())) {
    out.failed_unknown = solver.failed_unknown();
    return out;
  }
  out.pivot_ratios = solver.pivot_ratios();
  // On the pattern, Z takes L's own storage: nothing after it reads L but the solves, which
  // most runs ask none of (the factor is then made again, once). The recurrence reads L.
  SelectedInverse scaled = method == PairMethod::Recurrence
                               ? solver.selected_inverse()
                               : solver.take_selected_inverse(normal.scaled_matrix());
  out.scaled_diagonal = scaled.diagonal();
  out.cofactors = Cofactors(std::move(scaled), normal.scale(), counters);
  if (method == PairMethod::Recurrence && !cliques.empty())
    out.cofactors = out.cofactors.with_pairs(cliques, &out.recurrence_segments);
  return out;
}

}  // namespace inertc
