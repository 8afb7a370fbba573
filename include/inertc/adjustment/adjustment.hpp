#pragma once
/// \file adjustment.hpp
/// The least squares adjustment by the method of observation equations (thesis §3.2): the
/// Gauss-Newton iteration X = -(A'PA)^-1 A'PL (eq. 3.7) until the largest coordinate
/// correction is below CONVERGE metres, then the residuals (eq. 3.8), the variance of unit
/// weight (eq. 3.9), the standard deviations (eq. 3.10), redundancy numbers and pivot ratios.
/// On a large network the iterations after the first solve eq. 3.7 by conjugate gradients with
/// the first iteration's factor (AdjustmentOptions::refined_iterations, refined_solve.hpp).
///
/// Two ratios measure how well the observations separate an unknown k from the others:
/// - its pivot ratio, L_kk^2 / N_kk: 1 - R^2 of k on the unknowns eliminated before it. It
///   depends on the elimination order (the first unknown always has 1), so it serves only the
///   singularity test of the factorisation in hand (below kSingularPivotRatio: AdjustmentError).
/// - its determinacy, 1 / (N_kk Q_kk) with Q = N^-1: the pivot ratio k would have if it were
///   eliminated last, 1 - R^2 of k on all other unknowns. No order gives k a smaller pivot
///   ratio, and no order changes it, so the list of poorly determined unknowns is made from
///   it: results must not depend on the ordering. On the unit-diagonal scaled matrix D N D
///   it is 1 / (D N D)^-1_kk, from the selected inverse's diagonal.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/solve/cofactors.hpp"
#include "inertc/solve/observation_equations.hpp"
#include "inertc/solve/ordering.hpp"
#include "inertc/solve/ordering_report.hpp"
#include "inertc/solve/progress.hpp"

namespace inertc {

/// The adjustment cannot be made: the normal equations are singular. The message names in
/// words the stations and parameters that the observations do not determine. Exit status 1.
class AdjustmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Determinacies below this flag an unknown as poorly determined (listed, not fatal).
inline constexpr double kPoorDeterminacy = 1e-3;
/// Pivot ratios below this make the normal equations numerically singular (AdjustmentError).
inline constexpr double kSingularPivotRatio = 1e-10;

/// One Gauss-Newton iteration.
struct IterationRecord {
  int number = 0;                   ///< 1-based
  double largest_correction = 0.0;  ///< metres: latitude, longitude via M, N cos(phi)
  int largest_unknown = -1;         ///< the station coordinate it belongs to
  double vtpv = 0.0;                ///< V'PV after applying the corrections
  int degrees_of_freedom = 0;
  std::optional<double> variance_of_unit_weight;  ///< V'PV / DF, none when DF <= 0
  /// How the correction was solved for: by factorising N at this iteration (factor_of_iteration
  /// == number, no steps), or by conjugate gradients preconditioned with the factor of the
  /// earlier iteration factor_of_iteration (refined_solve.hpp; 0 steps only when the right-hand
  /// side is exactly zero), the same correction to the rounding of either.
  int conjugate_gradient_steps = 0;
  int factor_of_iteration = 0;  ///< the iteration whose factorisation solved this one
};

/// An unknown whose determinacy is below kPoorDeterminacy.
struct PoorlyDetermined {
  int unknown = -1;
  double determinacy = 0.0;  ///< 1 / (N_kk Q_kk), the pivot ratio if eliminated last
  double pivot_ratio = 0.0;  ///< L_kk^2 / N_kk in the order used (>= determinacy)
  std::string description;   ///< e.g. "S1 parameter 7 (leg 13)"
};

/// The adjusted observation and its residual, in the observation's own units (radians for
/// latitude and longitude; Observation::metres_per_unit converts to metres).
struct ObservationResult {
  double computed = 0.0;     ///< L_a = F(X_a)
  double residual = 0.0;     ///< V = L_a - L_b (eq. 3.8)
  double residual_sd = 0.0;  ///< sqrt(sigma0^2 (1/p - a Q a'))
  double redundancy = 0.0;   ///< r = 1 - p a Q a'; they sum to DF
};

struct AdjustmentResult {
  UnknownIndex unknowns;
  std::vector<Observation> observations;
  Eigen::VectorXd initial;                   ///< X0
  Eigen::VectorXd values;                    ///< X_a, adjusted coordinates and parameters
  Eigen::VectorXd standard_deviations;       ///< sqrt(sigma0^2 Q_ii), eq. 3.10 (a-priori sigma0^2)
  std::vector<ObservationResult> residuals;  ///< one per observation, same order
  /// p = sigma0^2 / (f sd^2) of each observation (eq. 3.6), f its variance factor (1 unless
  /// the adjustment was given factors, as variance component estimation does).
  std::vector<double> weights;
  double vtpv = 0.0;
  int degrees_of_freedom = 0;                     ///< n - u
  double a_priori_variance = 1.0;                 ///< sigma0^2
  std::optional<double> variance_of_unit_weight;  ///< eq. 3.9, none when DF <= 0
  std::optional<ChiSquareTest> chi_square;        ///< §3.3.4 at Options::alpha, none when DF <= 0
  Eigen::VectorXd pivot_ratios;                   ///< per unknown, at the final solution
  Eigen::VectorXd determinacies;                  ///< per unknown, 1 / (N_kk Q_kk), ditto
  std::vector<PoorlyDetermined> poorly_determined;  ///< in the order of the unknowns
  std::vector<IterationRecord> iterations;
  bool converged = false;
  /// The ordering used (its method) and its figures (listing section 3), the factor's
  /// non-zeros among them.
  OrderingReport ordering_report;

  /// n, the observations.
  [[nodiscard]] int observation_count() const { return static_cast<int>(observations.size()); }
  /// u, the unknowns.
  [[nodiscard]] int unknown_count() const { return unknowns.size(); }

  /// Adjusted coordinate of station `station` (index into Network::stations).
  [[nodiscard]] double station_value(std::size_t station, Component c) const {
    return values[unknowns.station(station, c)];
  }
  /// Adjusted value of parameter `number` (1-based) of `category` (0..8).
  [[nodiscard]] double parameter_value(int category, int number) const {
    return values[unknowns.parameter(category, number)];
  }
  /// Q = (A'PA)^-1 at the final solution (covariance sigma0^2 Q), on the pattern of the factor
  /// made with AdjustmentOptions::covariance_cliques.
  Cofactors cofactors;
};

/// Groups of unknowns (cliques) every pair of which the factor at the solution is to hold, so
/// that AdjustmentResult::cofactors gives their cofactors without a solve (covariance_factor()):
/// what the sections that will read the cofactors ask for (covariance_cliques.hpp), from the
/// adjustment's deck, unknowns and observations.
using CovarianceCliques = std::function<std::vector<std::vector<int>>(
    const Deck& deck, const UnknownIndex& index, const std::vector<Observation>& observations)>;

/// How an adjustment is made, and how much it computes after the solution.
struct AdjustmentOptions {
  /// The ordering of the unknowns; none: the one the deck's ORDER= asks for.
  std::optional<Ordering> ordering = std::nullopt;
  /// The per-observation statistics (AdjustmentResult::residuals: residual sd, redundancy).
  /// Without them, the solution, V'PV, DF, the variance of unit weight, the chi-square test,
  /// pivot ratios, determinacies, standard deviations and cofactors: what each scheme of the
  /// allocation study needs. A residual's a Q a' is the most expensive part of a small
  /// adjustment.
  bool observation_statistics = true;
  /// The covariances: the selected inverse (AdjustmentResult::cofactors), standard deviations,
  /// determinacies and the observation statistics. Without them, the solution, V'PV, DF, the
  /// variance of unit weight, the chi-square test and the ordering's report alone, and no
  /// factorisation at the solution reached: what data snooping's adjustment of the cleaned deck
  /// needs for its summary.
  bool covariances = true;
  /// With the covariances: the cliques the factor at the solution is to hold for the sections
  /// that will read the cofactors (listing_cliques(), covariance_cliques.hpp); empty: N's own
  /// pattern, every other entry by a solve.
  CovarianceCliques covariance_cliques = {};
  /// The profile figures of the ordering (OrderingReport's profiles and bandwidths, listing
  /// section 3). Without them the report holds only the method, the order of N, the factor's
  /// non-zeros and the seconds; the schemes of a study print no section 3, so they skip them
  /// (what that saves: tests/bench/bench_adjustment.cpp).
  bool ordering_figures = true;
  /// The variance of each observation (in the order of observations()) multiplied by its
  /// factor (> 0; empty: all 1): what variance component estimation adjusts with.
  std::vector<double> variance_factors = {};
  /// The values the Gauss-Newton iteration starts from, in the order of the unknowns (none:
  /// the deck's preliminary values). The preliminary values themselves (AdjustmentResult::
  /// initial, and so every shift printed) stay the deck's: a start near the solution only
  /// saves iterations, as in the rounds of data snooping, where the adjustment without one
  /// reading starts from the adjustment with it.
  std::optional<Eigen::VectorXd> start = std::nullopt;
  /// Where the phases are reported (the ordering, each iteration, the covariances); empty:
  /// nowhere. Only the main adjustment of a run is given one: the study's schemes and the
  /// snooping's rounds report their own phases, not each adjustment's.
  ProgressSink progress = {};
  /// Where the cofactors count their factorisation and what they are asked for (cofactors.hpp);
  /// none: nowhere. It must outlive AdjustmentResult::cofactors and their copies.
  CofactorCounters* cofactor_counters = nullptr;
  /// Whether the iterations after the first solve by conjugate gradients with the last
  /// factorisation's factor (refined_solve.hpp) instead of factorising N again; none: where
  /// factorising costs much more than a solve (adjustment.cpp, kRefineFromFlopsPerNonzero),
  /// which is on large networks. Either gives the same solution to the rounding.
  std::optional<bool> refined_iterations = std::nullopt;
};

/// Adjusts a deck. Throws AdjustmentError when the observations do not determine every
/// unknown.
[[nodiscard]] AdjustmentResult adjust(const Deck& deck, const AdjustmentOptions& options = {});

/// The normal system of `result` at its solution: every observation's row there (F(X_a) and
/// A), its weight and its misclosure L = F(X_a) - L_b = V. What the analyses after the
/// adjustment that need A (the reading tests, the removal update, the simulated critical values)
/// take, rather than linearising each for itself.
[[nodiscard]] LinearisedSystem system_at_solution(const AdjustmentResult& result);

/// An unknown in words: "latitude of station 12 (LANG 1960)", "S1 parameter 7 (leg 13)".
[[nodiscard]] std::string describe_unknown(const Deck& deck, const UnknownIndex& index,
                                           int unknown);

/// A system parameter's short label, as the correlations print it: "S1-7" (category 1,
/// parameter 7).
[[nodiscard]] std::string parameter_label(const UnknownIndex& index, int unknown);

/// Why the iteration stopped without converging, with the corrections of its last iterations;
/// empty when it converged.
[[nodiscard]] std::string convergence_failure(const Deck& deck, const AdjustmentResult& result);

}  // namespace inertc
