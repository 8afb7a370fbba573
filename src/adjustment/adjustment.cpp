#include "inertc/adjustment/adjustment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>

#include "inertc/solve/covariance_factor.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/ordering_report.hpp"
#include "inertc/solve/refined_solve.hpp"
#include "inertc/solve/solver.hpp"

namespace inertc {

namespace {

std::string station_words(const Station& station) {
  std::string words = "station " + std::to_string(station.ssn);
  if (!station.name.empty()) words += " (" + station.name + ")";
  if (!station.known) words += " (new)";
  return words;
}

// The station coordinates are observed only through differences and held coordinates, so
// every group of stations the legs connect needs a held station (§4.3.2).
void check_datum(const Network& network) {
  const std::size_t count = network.stations.size();
  if (network.held.empty())
    throw AdjustmentError("no held station: latitude, longitude and elevation of all " +
                          std::to_string(count) + " stations are undetermined (datum defect)");
  const std::vector<std::size_t> component = connected_parts(network);
  std::set<std::size_t> held_components;
  for (const HeldStation& held : network.held)
    if (const auto s = network.find_station(held.ssn)) held_components.insert(component[*s]);
  std::map<std::size_t, std::vector<std::string>> free_groups;
  for (std::size_t s = 0; s < count; ++s)
    if (!held_components.count(component[s]))
      free_groups[component[s]].push_back(station_words(network.stations[s]));
  if (free_groups.empty()) return;
  std::vector<std::string> messages;
  for (const auto& [root, names] : free_groups)
    messages.push_back(fmt::format("no held station among {}", fmt::join(names, ", ")) +
                       ": their latitude, longitude and elevation are undetermined "
                       "(datum defect)");
  throw AdjustmentError(fmt::format("{}", fmt::join(messages, "; ")));
}

[[noreturn]] void throw_undetermined(const Deck& deck, const UnknownIndex& index,
                                     const std::vector<int>& unknowns, const std::string& why) {
  std::vector<std::string> messages;
  for (int k : unknowns)
    messages.push_back(describe_unknown(deck, index, k) + " is not determined by the observations" +
                       why);
  throw AdjustmentError(fmt::format("{}", fmt::join(messages, "; ")));
}

// Metres per unit of a station unknown at its current latitude (1 for elevations).
double metres_per_unit(const Deck& deck, const UnknownIndex& index, const Eigen::VectorXd& x,
                       int unknown) {
  const Unknown& u = index[unknown];
  const double phi = x[index.station(u.station, Component::Latitude)];
  switch (u.component) {
    case Component::Latitude:
      return deck.ellipsoid.metres_per_radian(phi).latitude;
    case Component::Longitude:
      return deck.ellipsoid.metres_per_radian(phi).longitude;
    case Component::Elevation:
      return 1.0;
  }
  return 1.0;
}

// From this many operations of the factorisation per non-zero of the factor up, the iterations
// after the first solve by conjugate gradients with the last factor (refined_solve.hpp) instead
// of factorising N again. A step is one solve, about 4 operations per non-zero but at memory
// speed, several times slower per operation than the factorisation's BLAS-3; a correction
// takes 2-6 steps. Measured by bench_factor (OMP_NUM_THREADS=1, 2 cores; the grid course,
// scheme AAA, seed 1): operations per non-zero, and the factorisation's time in solves:
//   data/tutorial.dat, data/arizona.dat      12, 32     (not timed: well below a millisecond)
//   12 x 12, 24 x 24, 40 x 40 grids          208, 512, 814     22, 23, 31
//   70 x 70, 100 x 100 grids                 1,311, 1,844      75, 65
// The gain is real from about 40 x 40 up (100 x 100: iteration 2 1.9 s -> 0.2 s); below, both
// take milliseconds, and the shipped decks keep the path of every earlier release.
constexpr double kRefineFromFlopsPerNonzero = 400.0;

std::optional<double> variance_of_unit_weight(double vtpv, int df) {
  if (df <= 0) return std::nullopt;
  return vtpv / df;
}

// Whether CHOLMOD's AMD and METIS are both among ORDER=AUTO's candidates, as covariance_factor()
// compares them.
bool compares_amd_and_metis(const std::vector<CholeskySolver::Candidate>& candidates) {
  const auto has = [&](CholmodOrdering o) {
    return std::any_of(candidates.begin(), candidates.end(),
                       [o](const auto& c) { return !c.permutation && c.fallback == o; });
  };
  return has(CholmodOrdering::Amd) && has(CholmodOrdering::Metis);
}

// A Gauss-Newton correction and how it was solved for (IterationRecord's two fields).
struct Correction {
  Eigen::VectorXd dx;
  int conjugate_gradient_steps = 0;
  int factor_of_iteration = 0;
};

// Assembles and factors the scaled normal equations at x; throws AdjustmentError with the
// undetermined unknowns in words when they are singular.
class NormalSystem {
 public:
  NormalSystem(const Deck& deck, const UnknownIndex& index,
               const std::vector<Observation>& observations, const std::vector<double>& weights,
               const Ordering& ordering, bool ordering_figures, std::optional<bool> refine,
               const ProgressSink& progress)
      : deck_(deck),
        index_(index),
        observations_(observations),
        weights_(weights),
        ordering_(ordering),
        ordering_figures_(ordering_figures),
        refine_(refine),
        progress_(progress),
        normal_(observations, index.size()) {}

  /// The factor at the solution for the covariances (covariance_factor()), with `cliques` on
  /// its pattern: on the iterations' own analysis when they add nothing to it and ORDER=AUTO took
  /// AMD or METIS (IterationsAnalysis), else analysed afresh, the iterations' factor freed first,
  /// so that the two are never held at once.
  [[nodiscard]] CovarianceFactor factor_for_covariances(const Eigen::VectorXd& x,
                                                        std::vector<std::vector<int>> cliques,
                                                        double cliques_seconds,
                                                        CofactorCounters* counters) {
    if (solver_.analyses() == 0) analyse();
    linearise_at(x);
    // A pivot ratio depends on the order of elimination: the ones reported are those of the
    // ordering of section 3, from the iterations' last factorisation (the last iteration's, or
    // the first's when the later ones were refined with its factor).
    const bool iterated = solver_.factorisations() > 0;
    // Taken, or freed before the analysis: solver_ is empty after it either way.
    CovarianceFactor factor =
        covariance_factor(normal_, std::move(cliques), counters, PairMethod::Automatic,
                          IterationsAnalysis{&solver_, cholmod_chosen_});
    report_.covariance_factor_nonzeros = factor.factor_nonzeros;
    report_.covariance_ordering = factor.ordering == CholmodOrdering::Metis ? "METIS" : "AMD";
    report_.seconds += cliques_seconds + factor.analysis_seconds;
    if (factor.failed_unknown)
      throw_undetermined(deck_, index_, {*factor.failed_unknown},
                         " (it depends linearly on the other unknowns)");
    check_pivot_ratios(factor.pivot_ratios);
    if (!iterated) ratios_ = factor.pivot_ratios;
    return factor;
  }

  /// Linearises at x and finds the Gauss-Newton correction there: by a factorisation of N, or,
  /// after the first iteration where factorising costs far more than a solve (refined_), by
  /// conjugate gradients preconditioned with the last factorisation's factor
  /// (refined_solve.hpp), which give the same correction to the rounding of either. `phase` (an
  /// iteration's words) is reported once the ordering, which the first call makes, is done, so
  /// that each line times what it names.
  [[nodiscard]] Correction correction_at(const Eigen::VectorXd& x, const std::string& phase = {}) {
    ++iterations_;
    linearise_at(x);
    if (solver_.analyses() == 0) analyse();
    if (!phase.empty()) report_phase(progress_, phase);
    if (refined_ && factored_scale_.size() == normal_.size()) {
      if (const auto refined = refined_solve(normal_.scaled_matrix(), normal_.scaled_rhs(), solver_,
                                             normal_.scale(), factored_scale_)) {
        return {normal_.scale().cwiseProduct(refined->solution), refined->steps,
                factored_iteration_};
      }
    }
    if (!solver_.factorise(normal_.scaled_matrix()))
      throw_undetermined(deck_, index_, {*solver_.failed_unknown()},
                         " (it depends linearly on the other unknowns)");
    factored_scale_ = normal_.scale();
    factored_iteration_ = iterations_;
    ratios_ = solver_.pivot_ratios();
    check_pivot_ratios(ratios_);
    return {normal_.scale().cwiseProduct(solver_.solve(normal_.scaled_rhs())), 0,
            factored_iteration_};
  }

  /// The reordering's figures (listing section 3), complete after the first correction_at().
  [[nodiscard]] OrderingReport ordering_report() const { return report_; }

  [[nodiscard]] const std::vector<LinearisedRow>& rows() const { return rows_; }
  /// V'PV at the x of the last correction_at().
  [[nodiscard]] double vtpv() const { return vtpv_; }
  [[nodiscard]] const Eigen::VectorXd& pivot_ratios() const { return ratios_; }
  [[nodiscard]] const Eigen::VectorXd& scale() const { return normal_.scale(); }
  /// diag(D N D): 1 up to rounding.
  [[nodiscard]] Eigen::VectorXd scaled_diagonal() const {
    return normal_.scaled_matrix().diagonal();
  }

 private:
  const Deck& deck_;
  const UnknownIndex& index_;
  const std::vector<Observation>& observations_;
  const std::vector<double>& weights_;
  const Ordering& ordering_;
  bool ordering_figures_;
  std::optional<bool> refine_;  // AdjustmentOptions::refined_iterations
  const ProgressSink& progress_;
  NormalEquations normal_;
  CholeskySolver solver_;
  // Whether iterations after the first may solve by conjugate gradients (refine_, else
  // kRefineFromFlopsPerNonzero), with the factor of the N whose scale is factored_scale_.
  bool refined_ = false;
  Eigen::VectorXd factored_scale_;
  // The ordering ORDER=AUTO took when it was CHOLMOD's AMD or METIS, compared with each other
  // among its candidates: the analysis covariance_factor() would make of N's own pattern.
  std::optional<CholmodOrdering> cholmod_chosen_;
  int iterations_ = 0;          // correction_at() calls
  int factored_iteration_ = 0;  // the one that factorised last
  std::vector<LinearisedRow> rows_;
  double vtpv_ = 0.0;
  Eigen::VectorXd ratios_;
  OrderingReport report_;

  // N and -A'PL at x, and V'PV there from the misclosures the linearisation has just made: the
  // iterations need it at every x they reach, and every x is linearised next.
  void linearise_at(const Eigen::VectorXd& x) {
    LinearisedSystem lin = linearised_system(observations_, weights_, x);
    normal_.assemble(lin.rows, lin.weights, lin.misclosures);
    vtpv_ = lin.weighted_square_sum();
    rows_ = std::move(lin.rows);
    if (const auto zeros = normal_.zero_diagonal(); !zeros.empty())
      throw_undetermined(deck_, index_, zeros, "");
  }

  void check_pivot_ratios(const Eigen::VectorXd& ratios) const {
    std::vector<int> singular;
    for (int k = 0; k < ratios.size(); ++k)
      if (ratios[k] < kSingularPivotRatio) singular.push_back(k);
    if (!singular.empty())
      throw_undetermined(deck_, index_, singular, " (pivot ratio below 1e-10)");
  }

  // The ordering and the symbolic analysis, timed together: they are the reordering's cost.
  // ORDER=AUTO analyses each candidate and factors with the cheapest (ordering.hpp).
  void analyse() {
    report_phase(progress_, "ordering " + std::to_string(index_.size()) +
                                " unknowns (ORDER=" + ordering_.name + ")");
    const auto start = std::chrono::steady_clock::now();
    const UnknownGraph graph = graph_of(normal_.pattern());
    const bool automatic = !ordering_.candidates.empty();
    std::vector<CholeskySolver::Candidate> candidates;
    std::optional<Permutation> banker;
    for (const Ordering& o : automatic ? ordering_.candidates : std::vector<Ordering>{ordering_}) {
      candidates.push_back({o.permute(graph), o.cholmod});
      if (o.name == "BANKER") banker = candidates.back().permutation;
    }
    const std::size_t chosen = solver_.analyse_cheapest(normal_.scaled_matrix(), candidates);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    const std::string name = automatic ? ordering_.candidates[chosen].name : ordering_.name;
    if (automatic && !candidates[chosen].permutation && compares_amd_and_metis(candidates))
      cholmod_chosen_ = candidates[chosen].fallback;
    if (ordering_figures_) {
      report_ = inertc::ordering_report(graph, solver_.permutation(), name);
      if (automatic && banker) {
        const OrderingReport figures = inertc::ordering_report(graph, *banker, "BANKER");
        report_.profile_banker = figures.profile_after;
        report_.bandwidth_banker = figures.bandwidth_after;
      }
    } else {
      report_.method = name;
      report_.unknowns = graph.size();
    }
    report_.requested = ordering_.name;
    if (automatic)
      for (std::size_t c = 0; c < candidates.size(); ++c)
        report_.candidates.push_back(
            {ordering_.candidates[c].name, solver_.costs()[c].nonzeros, solver_.costs()[c].flops});
    report_.factor_nonzeros = solver_.factor_nonzeros();
    report_.seconds = elapsed.count();
    const FactorCost& cost = solver_.costs()[chosen];
    refined_ = refine_
                   ? *refine_
                   : cost.flops >= kRefineFromFlopsPerNonzero * static_cast<double>(cost.nonzeros);
  }
};

IterationRecord largest_correction(const Deck& deck, const UnknownIndex& index,
                                   const Eigen::VectorXd& x, const Eigen::VectorXd& correction) {
  IterationRecord record;
  for (int k = 0; k < index.station_unknowns(); ++k) {
    const double metres = std::abs(correction[k]) * metres_per_unit(deck, index, x, k);
    if (record.largest_unknown < 0 || metres > record.largest_correction) {
      record.largest_correction = metres;
      record.largest_unknown = k;
    }
  }
  return record;
}

// a Q a' of one row, Q = D Z D from the selected inverse (all pairs of a row's unknowns are
// coupled in N, hence on the factor's pattern).
double row_cofactor(const AdjustmentResult& result, const LinearisedRow& row) {
  const std::optional<Eigen::MatrixXd> block = result.cofactors.entries(
      std::span<const int>(row.unknowns.data(), static_cast<std::size_t>(row.size)));
  if (!block) throw std::logic_error("an observation's unknowns off the pattern of the factor");
  double q = 0.0;
  for (int a = 0; a < row.size; ++a) {
    q += row.partials[a] * row.partials[a] * (*block)(a, a);
    for (int b = a + 1; b < row.size; ++b)  // Q is symmetric: each pair once, twice over
      q += 2.0 * row.partials[a] * row.partials[b] * (*block)(a, b);
  }
  return q;
}

// V'PV at x, by evaluating every observation there.
double vtpv_at(const std::vector<Observation>& observations, const std::vector<double>& weights,
               const Eigen::VectorXd& x) {
  double vtpv = 0.0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const double v = evaluate(observations[i], x) - observations[i].observed;
    vtpv += weights[i] * v * v;
  }
  return vtpv;
}

void fill_statistics(const Deck& deck, const std::vector<double>& weights,
                     const NormalSystem& system, CovarianceFactor factor,
                     bool observation_statistics, AdjustmentResult& result) {
  const double variance = result.a_priori_variance;
  const Eigen::VectorXd& z = factor.scaled_diagonal;
  const Eigen::VectorXd& scale = system.scale();
  result.cofactors = std::move(factor.cofactors);
  result.pivot_ratios = system.pivot_ratios();
  result.ordering_report = system.ordering_report();
  result.standard_deviations.resize(result.unknown_count());
  for (int k = 0; k < result.unknown_count(); ++k)
    result.standard_deviations[k] = std::sqrt(variance * z[k]) * scale[k];
  // 1 / (N_kk Q_kk) = 1 / ((D N D)_kk (D N D)^-1_kk): the scaling cancels.
  result.determinacies = system.scaled_diagonal().cwiseProduct(z).cwiseInverse();
  for (int k = 0; k < result.unknown_count(); ++k)
    if (result.determinacies[k] < kPoorDeterminacy)
      result.poorly_determined.push_back({k, result.determinacies[k], result.pivot_ratios[k],
                                          describe_unknown(deck, result.unknowns, k)});
  if (!observation_statistics) return;
  result.residuals.resize(result.observations.size());
  for (std::size_t i = 0; i < result.observations.size(); ++i) {
    const LinearisedRow& row = system.rows()[i];
    ObservationResult& r = result.residuals[i];
    r.computed = row.value;
    r.residual = row.value - result.observations[i].observed;
    const double q = row_cofactor(result, row);
    r.redundancy = 1.0 - weights[i] * q;
    r.residual_sd = std::sqrt(std::max(0.0, variance * (1.0 / weights[i] - q)));
  }
}

}  // namespace

std::string describe_unknown(const Deck& deck, const UnknownIndex& index, int unknown) {
  const Unknown& u = index[unknown];
  if (u.kind == Unknown::Kind::StationCoordinate)
    return to_string(u.component) + " of " + station_words(deck.network.stations[u.station]);
  std::vector<std::string> legs;
  for (std::size_t leg : deck.allocation.legs_using(u.category, u.number))
    legs.push_back(std::to_string(deck.network.legs[leg].number));
  const std::string where = legs.empty()       ? "no leg"
                            : legs.size() == 1 ? "leg " + legs.front()
                                               : fmt::format("legs {}", fmt::join(legs, ", "));
  std::ostringstream out;  // (not string + std::to_string(): GCC 12 warns falsely, -Wrestrict)
  out << system_parameter_name(u.category) << " parameter " << u.number << " (" << where << ")";
  return out.str();
}

AdjustmentResult adjust(const Deck& deck, const AdjustmentOptions& options) {
  check_datum(deck.network);
  const Ordering ordering =
      options.ordering ? *options.ordering : ordering_for(deck.options.ordering);
  AdjustmentResult result;
  result.unknowns = UnknownIndex(deck.network.stations.size(), deck.allocation);
  result.observations = observations(deck, result.unknowns);
  result.initial = initial_values(deck.network, result.unknowns);
  result.degrees_of_freedom = result.observation_count() - result.unknown_count();
  result.a_priori_variance = deck.options.variance;
  if (!options.variance_factors.empty() &&
      options.variance_factors.size() != result.observations.size())
    throw std::invalid_argument("one variance factor per observation expected");
  std::vector<double> weights;
  for (std::size_t i = 0; i < result.observations.size(); ++i)
    weights.push_back(weight(result.observations[i], deck.options.variance) /
                      (options.variance_factors.empty() ? 1.0 : options.variance_factors[i]));

  NormalSystem system(deck, result.unknowns, result.observations, weights, ordering,
                      options.ordering_figures, options.refined_iterations, options.progress);
  if (options.start && options.start->size() != result.unknown_count())
    throw std::invalid_argument("one start value per unknown expected");
  Eigen::VectorXd x = options.start ? *options.start : result.initial;
  // An iteration's V'PV is that of the solution it reaches, which the next linearisation (the
  // next iteration's, or the final one below) evaluates.
  const auto reached = [&] {
    if (result.iterations.empty()) return;
    IterationRecord& last = result.iterations.back();
    last.vtpv = system.vtpv();
    last.variance_of_unit_weight = variance_of_unit_weight(last.vtpv, result.degrees_of_freedom);
  };
  for (int iteration = 1; iteration <= deck.options.max_iterations; ++iteration) {
    std::string phase;
    if (options.progress) {
      phase = "iteration " + std::to_string(iteration) + " of " +
              std::to_string(deck.options.max_iterations) + " (MAXITER)";
      if (!result.iterations.empty())
        phase += fmt::format(", the last corrected by up to {:.4g} m",
                             result.iterations.back().largest_correction);
    }
    const auto [correction, steps, factor_of_iteration] = system.correction_at(x, phase);
    reached();
    if (!correction.allFinite())
      throw AdjustmentError("the adjustment diverged in iteration " + std::to_string(iteration) +
                            ": the corrections are not finite numbers");
    IterationRecord record = largest_correction(deck, result.unknowns, x, correction);
    x += correction;
    record.number = iteration;
    record.conjugate_gradient_steps = steps;
    record.factor_of_iteration = factor_of_iteration;
    record.degrees_of_freedom = result.degrees_of_freedom;
    result.iterations.push_back(record);
    if (record.largest_correction < deck.options.converge) {
      result.converged = true;
      break;
    }
  }
  result.values = x;
  std::optional<CovarianceFactor> factor;
  if (options.covariances) {
    // Cofactors, residuals and redundancies belong to the final solution: linearise there.
    report_phase(options.progress,
                 "covariances: the factor at the solution and its selected "
                 "inverse");
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::vector<int>> cliques =
        options.covariance_cliques
            ? options.covariance_cliques(deck, result.unknowns, result.observations)
            : std::vector<std::vector<int>>{};
    const std::chrono::duration<double> made = std::chrono::steady_clock::now() - start;
    factor = system.factor_for_covariances(x, std::move(cliques), made.count(),
                                           options.cofactor_counters);
    reached();
    result.vtpv = system.vtpv();
  } else {
    result.vtpv = vtpv_at(result.observations, weights, x);
    if (!result.iterations.empty()) {
      result.iterations.back().vtpv = result.vtpv;
      result.iterations.back().variance_of_unit_weight =
          variance_of_unit_weight(result.vtpv, result.degrees_of_freedom);
    }
  }
  result.variance_of_unit_weight = variance_of_unit_weight(result.vtpv, result.degrees_of_freedom);
  if (result.degrees_of_freedom > 0)
    result.chi_square = chi_square_test(result.vtpv, result.degrees_of_freedom,
                                        deck.options.variance, deck.options.alpha);
  if (factor) {
    fill_statistics(deck, weights, system, std::move(*factor), options.observation_statistics,
                    result);
  } else {
    result.pivot_ratios = system.pivot_ratios();
    result.ordering_report = system.ordering_report();
  }
  result.weights = std::move(weights);
  return result;
}

LinearisedSystem system_at_solution(const AdjustmentResult& result) {
  return linearised_system(result.observations, result.weights, result.values);
}

std::string parameter_label(const UnknownIndex& index, int unknown) {
  const Unknown& u = index[unknown];
  std::ostringstream out;  // (not string + std::to_string(): GCC 12 warns falsely, -Wrestrict)
  out << system_parameter_name(u.category) << '-' << u.number;
  return out.str();
}

std::string convergence_failure(const Deck& deck, const AdjustmentResult& result) {
  if (result.converged) return {};
  std::ostringstream out;
  out << "the adjustment did not converge in " << result.iterations.size()
      << " iterations (CONVERGE=" << deck.options.converge << " m); largest corrections:";
  const std::size_t shown = std::min<std::size_t>(3, result.iterations.size());
  for (std::size_t i = result.iterations.size() - shown; i < result.iterations.size(); ++i) {
    const IterationRecord& r = result.iterations[i];
    out << (i + shown == result.iterations.size() ? " " : "; ") << "iteration " << r.number << ": "
        << r.largest_correction << " m ("
        << describe_unknown(deck, result.unknowns, r.largest_unknown) << ")";
  }
  return out.str();
}

}  // namespace inertc
