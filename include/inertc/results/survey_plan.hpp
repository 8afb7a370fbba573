#pragma once
/// \file survey_plan.hpp
/// What a survey plan found (`inertc --plan DECK`, planner.hpp computes it): what a planned
/// inertial survey will achieve before it is flown. The figures of linear error propagation — the
/// length relative accuracies and the FGCC order and class they reach (§3.3.3), and every other
/// a-priori figure of the adjustment — depend on the design (stations, held stations, legs, their
/// marks and times, the allocation and the a-priori standard errors), not on the readings: the
/// planner adjusts the planned deck with noise-free readings, which show the preliminary positions
/// of their stations, and reports those figures. With simulations it then flies the survey K times
/// in the simulator (simulator.hpp, error_model.hpp) and adjusts each: how often the FGCC
/// class is reached, the expected variance of unit weight, the chi-square verdicts.
///
/// A deck whose readings carry coordinates is planned with them as they are (its propagated
/// figures are then those of its adjustment); a deck of planned legs leaves the coordinate
/// fields of its readings blank (data/DECK-FORMAT.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/fgcc.hpp"
#include "inertc/simulator/error_model.hpp"

namespace inertc {

/// What `--plan` is asked for.
struct PlanRequest {
  int simulations = 0;     ///< --simulate K: surveys to simulate and adjust (0: none)
  ErrorModel errors;       ///< --errors: the error model of the simulated surveys
  std::uint64_t seed = 1;  ///< --seed: the first simulation's seed; the k-th uses seed + k - 1
};

/// One simulated survey of the plan and what its adjustment gave.
struct SimulatedSurvey {
  std::uint64_t seed = 0;
  bool adjusted = false;  ///< false: the adjustment failed (`failure` says why)
  std::string failure;
  bool converged = false;
  std::optional<double> variance_of_unit_weight;
  std::optional<bool> chi_square_accepted;
  std::optional<RelativeAccuracy> min_ratio_shift;  ///< by the length shifts of section 9
  /// The class the survey reaches: that of the smaller of its minimum ratios (propagated and
  /// by shifts), as section 9 classifies an adjustment.
  FgccClass fgcc_class;
};

/// How many simulated surveys reached at least an FGCC order and class, and the probability
/// the design predicts for it.
struct ClassReached {
  FgccClass fgcc_class;
  int surveys = 0;  ///< simulated surveys that reached this class or better
  /// The probability that a survey whose errors are those the adjustment assumes (ideal
  /// errors, a-priori standard errors) reaches this class or better by its length shifts and
  /// propagation: 0 when the propagated minimum does not reach it, else the product over the
  /// lines of P(|shift| <= length / a) with shift ~ N(0, sd^2). By Šidák's inequality
  /// (correlated Gaussian shifts) the product is a lower bound, exact for independent lines.
  double predicted = 0.0;
};

/// What a plan adds to the results of the design's adjustment (RunResults::plan).
struct SurveyPlan {
  bool readings_given = false;  ///< the deck's readings had coordinates and were used
  std::vector<SimulatedSurvey> simulations;
  std::vector<ClassReached> classes;  ///< first order ... third order class II, best first
  std::string error_model;            ///< the name of the simulations' error model
};

}  // namespace inertc
