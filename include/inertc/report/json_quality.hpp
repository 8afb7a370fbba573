#pragma once
/// \file json_quality.hpp
/// The JSON's members of the quality control (json_writer.hpp assembles them into the
/// document): the checks before the adjustment (closures, forward against reverse, warnings),
/// the station and relative ellipses, the blunder tests, the robust estimation, the
/// reliability and the variance components. Pure functions of what deck_checks.hpp,
/// position_quality.hpp, data_snooping.hpp, robust_estimation.hpp and variance_components.hpp
/// computed; the listing's view of the same results is listing_quality.hpp and
/// quality_report.hpp.

#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/report/json_stream.hpp"
#include "inertc/report/json_writer.hpp"

namespace inertc {

struct RelativeQuality;     // position_quality.hpp
struct RobustResult;        // robust_estimation.hpp
struct SnoopingResult;      // data_snooping.hpp
struct StationQuality;      // position_quality.hpp
struct VarianceEstimation;  // variance_components.hpp

/// JSON: `error_ellipses` [{ssn, semi_major_m, semi_minor_m, azimuth_deg, semi_major_95_m,
/// semi_minor_95_m, sd_up_m, up_95_m, confidence_semi_major_m, confidence_semi_minor_m,
/// confidence_up_m, covariance_neu_m2 (3x3, rows north, east, up)}]: the `_95_` members at 95 %,
/// the `confidence_` ones at CONFIDENCE, both with the variance of ELLIPSES=. Written as the
/// next value of `sink`, row by row (as are the other put_ functions' arrays): one row per
/// station or reading, and no row is made as a Json of its own.
void put_error_ellipses(JsonSink& sink, const std::vector<StationQuality>& stations);
/// JSON: `relative_ellipses` [{from, to, semi_major_m, semi_minor_m, azimuth_deg,
/// semi_major_95_m, semi_minor_95_m, sd_up_m, up_95_m}], as the next value of `sink`.
void put_relative_ellipses(JsonSink& sink, const std::vector<RelativeQuality>& lines);
/// JSON: `closures` [{leg, ssn, deck_line, sequence, north_m, east_m, up_m, length_m, ppm}].
[[nodiscard]] Json closures_json(const DeckChecks& checks);
/// JSON: `run_comparisons` [{run, forward_leg, reverse_leg, ssn, north_m, east_m, up_m}].
[[nodiscard]] Json run_comparisons_json(const DeckChecks& checks);
/// JSON: top-level `warnings` [{kind, deck_line, sequence, ssn, message}].
[[nodiscard]] Json warnings_json(const std::vector<DeckWarning>& warnings);
/// `blunder_detection`: {alpha0, beta0, lambda0, levels, snoop, suspects [...], ...,
/// readings [...], differences [...]}, as the next value of `sink`.
void put_blunder_detection(JsonSink& sink, const Deck& deck, const SnoopingResult& snooping);
/// `robust`: {estimator, critical_q, converged, stopped, readings_tested, iterations [...],
/// readings [...], largest shifts}; the numbers section 13A prints.
[[nodiscard]] Json robust_json(const RobustResult& robust);
/// `reliability`: one element per reading, as the next value of `sink`.
void put_reliability(JsonSink& sink, const SnoopingResult& snooping);
/// `external_reliability`: how section 14's external reliability was made (exact or bound, by
/// EXTERNAL=) and, for bounds, the standard deviations they scale.
[[nodiscard]] Json external_reliability_json(const SnoopingResult& snooping);
/// `variance_components`: one element per group ({group, component, observations, redundancy,
/// factor, factor_sd, applied, sd, sd_a_priori}).
[[nodiscard]] Json variance_components_json(const VarianceEstimation& estimation);

}  // namespace inertc
