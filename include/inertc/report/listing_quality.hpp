#pragma once
/// \file listing_quality.hpp
/// The quality-control parts of the listing (their JSON: json_quality.hpp): the checks before the
/// adjustment (closures, forward against reverse, warnings; in section 1), the station error
/// ellipses (in section 6), the relative ellipses of the lines (in section 9), and the one-page
/// summary at the head of the listing. Pure functions of the deck and of what deck_checks.hpp,
/// position_quality.hpp and geometry_notes.hpp computed.

#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/adjustment/fgcc.hpp"
#include "inertc/adjustment/geometry_notes.hpp"
#include "inertc/adjustment/statistics.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/report/listing.hpp"
#include "inertc/results/map_datum.hpp"

namespace inertc {

struct AccuracyAnalysis;  // accuracy.hpp
struct AdjustmentResult;  // adjustment.hpp
struct ConfidenceLevel;   // position_quality.hpp
struct FgdcAccuracies;    // fgdc_accuracy.hpp
struct RelativeQuality;   // position_quality.hpp
struct RunResults;        // run_results.hpp
struct SnoopingResult;    // data_snooping.hpp
struct StationQuality;    // position_quality.hpp

/// The checks before the adjustment: leg closures, the largest forward-reverse difference of
/// each run (with every mark that differs by more than 1 m horizontally), the warnings.
void write_deck_checks(Listing& listing, const Deck& deck, const DeckChecks& checks);

/// The standard and confidence ellipse of every station, its vertical sd and confidence
/// interval, at `level` (CONFIDENCE=, ELLIPSES=; its probability, variance and factors are
/// printed above the table).
void write_station_ellipses(Listing& listing, const Deck& deck,
                            const std::vector<StationQuality>& stations,
                            const ConfidenceLevel& level);

/// Section 9's lines with the a-posteriori variance of unit weight: sd and 1:a, and the minimum.
void write_posterior_accuracies(Listing& listing, const Deck& deck,
                                const AccuracyAnalysis& analysis);

/// The relative ellipses of the lines of section 9, at `level` as section 6's.
void write_relative_ellipses(Listing& listing, const std::vector<RelativeQuality>& lines,
                             const ConfidenceLevel& level);
/// Section 6's positions in the CRS of --crs (map_datum.hpp), one row per station of
/// `stations` (Network::stations order, as the projection's).
void write_projected_positions(Listing& listing, const std::vector<StationQuality>& stations,
                               const ProjectedCoordinates& projected);

/// Section 9's FGDC-STD-007.2-1998 network and local accuracies (fgdc_accuracy.hpp).
void write_fgdc_accuracies(Listing& listing, const FgdcAccuracies& accuracies);

/// The geometric causes of poorly determined unknowns (section 5), if any.
void write_geometry_notes(Listing& listing, const std::vector<CollinearHeldStations>& notes);

/// One suspect reading for the summary (from the iterated data snooping, section 13).
struct SummarySuspect {
  /// "ROUND 1: LINE 298 (SEQ 2970), STATION 1010 IN LEG 19: ABOUT 0.295 M (N 0.111, E -0.243,
  /// U 0.127), T(Q=3) 16.528 > 12.633"
  std::string words;
  /// "P (LIST) 1.2E-05: REOBSERVE OR REMOVE LINE 298, THEN ADJUST AGAIN"
  std::string action;
};

/// The station with the largest confidence ellipse, as the summary prints it (a row of
/// numbers, not the station's covariance).
struct SummaryEllipse {
  int ssn = 0;
  ErrorEllipse confidence;    ///< at `probability`
  double probability = 0.0;   ///< ConfidenceLevel::probability
  bool a_posteriori = false;  ///< ConfidenceLevel::a_posteriori()
};

/// What the one-page summary at the head of the listing shows, each item with its section.
struct QualitySummary {
  std::optional<ChiSquareTest> chi_square;  ///< section 5
  std::optional<double> variance_of_unit_weight;
  int degrees_of_freedom = 0;
  bool converged = false;
  /// When it did not converge: its likely cause, in words (likely_divergence_cause()); the
  /// summary then gives no accuracy and no test of the solution it did not reach.
  std::string divergence_cause;
  /// And what the adjustment without the far readings gave (FarReadingTrial), in words; empty
  /// when it was not made.
  std::string divergence_trial;
  /// When the deck as read did not converge and the adjustment is of the deck without far
  /// readings (FarReadingTrial::adopted): lines that say so, which readings stay out and why.
  std::vector<std::string> far_readings;
  std::size_t poorly_determined = 0;
  std::vector<std::string> geometry;              ///< section 5
  std::optional<AccuracySummary> accuracies;      ///< section 9
  std::vector<std::string> minimum_lines;         ///< the lines of the three minima, words
  std::optional<SummaryEllipse> largest_ellipse;  ///< section 6, by confidence semi-major axis
  std::vector<DeckWarning> warnings;              ///< section 1
  /// Why no reading was searched for blunders, in words (SNOOP=OFF, or the tests not made);
  /// empty when the snooping ran.
  std::string suspects_not_searched;
  std::vector<SummarySuspect> suspects;  ///< most suspect first
  /// The level the suspects were named at: "AT FAMILY-WISE LEVEL 0.05 (481 READINGS TESTED)".
  std::string level;
  std::size_t flagged = 0;       ///< SnoopingResult::flagged
  std::string snooping_stopped;  ///< SnoopingResult::stopped
  /// With suspects, the other adjustment for comparison (section 13): under SNOOP=REPORT the
  /// one without the suspects (the figures above are of all readings), under SNOOP=REMOVE the
  /// one of all readings (the figures above are without the suspects).
  std::optional<CleanedSummary> other_adjustment;
  bool other_is_without_suspects = true;
  /// The weights are VCE='s estimates (section 5): the chi-square then equals about DF by
  /// construction and is no test of the a-priori weights.
  bool weights_estimated = false;
};

/// The summary of a run's results. `snooping`: the blunder detection, or null when it was
/// not made, `not_made` then saying why. `weights_estimated`: the variance components of VCE=
/// were estimated and their weights applied.
[[nodiscard]] QualitySummary summarize_quality(const Deck& deck, const AdjustmentResult& result,
                                               const AccuracyAnalysis& accuracy,
                                               const std::vector<StationQuality>& stations,
                                               const DeckChecks& checks,
                                               const std::vector<CollinearHeldStations>& geometry,
                                               const SnoopingResult* snooping,
                                               const std::string& not_made, bool weights_estimated);

/// The summary of a run's results (the call above, with the trial without the far readings).
[[nodiscard]] QualitySummary summarize_quality(const Deck& deck, const RunResults& results);

/// The summary's lines (without a section heading).
void write_quality_summary(Listing& listing, const QualitySummary& summary);

}  // namespace inertc
