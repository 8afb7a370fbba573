#pragma once
/// \file planner.hpp
/// Survey planning (`inertc --plan DECK`): the computation (survey_plan.hpp holds its result;
/// the listing and the JSON print it as part of the run's results, run_results.hpp).

#include <cstdint>

#include "inertc/deck/deck.hpp"
#include "inertc/results/run_results.hpp"
#include "inertc/results/survey_plan.hpp"
#include "inertc/simulator/error_model.hpp"

namespace inertc {

/// A planned deck (with the noise-free readings, if the plan made them) and its results: the
/// design's adjustment, its accuracy analysis, and the plan.
struct PlannedSurvey {
  Deck deck;
  RunResults results;
};

/// The planned deck with readings that show the preliminary positions of their stations (a
/// NEW station, known only from its first reading, keeps that reading's coordinates).
[[nodiscard]] Deck noise_free_readings(const Deck& planned);

/// The readings an inertial system would show on the planned survey: true positions the
/// preliminary ones (held stations disturbed by the standard errors they are held with),
/// the deck's allocation with parameters drawn as the simulator draws them, the deck's
/// a-priori standard errors as white noise, and `errors` beyond.
[[nodiscard]] Deck simulated_readings(const Deck& planned, const ErrorModel& errors,
                                      std::uint64_t seed);

/// Plans the deck as `request` says. Throws AdjustmentError when the design itself cannot be
/// adjusted (a datum defect, an undetermined parameter): such a survey cannot be flown as
/// planned, and the message says why. The pools of each adjustment's analyses (the study, the
/// snooping's tests) run on up to `threads` threads (0: available_threads()).
[[nodiscard]] PlannedSurvey plan_survey(const Deck& deck, const PlanRequest& request,
                                        unsigned threads = 0);

}  // namespace inertc
