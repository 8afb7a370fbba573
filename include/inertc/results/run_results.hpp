#pragma once
/// \file run_results.hpp
/// The results of one run of a deck, computed once: compute once, print many. compute_results()
/// makes every computation a run asks for — the main adjustment, its accuracy analysis, the
/// correlations of the system parameters, the allocation study — and nothing else computes.
/// The outputs are pure functions of the deck and of this value:
///  - the listing: write_listing() (listing_adjustment.hpp), one entry per section in the
///    section table of listing_adjustment.cpp;
///  - the JSON document: results_json() (json_writer.hpp), the one JSON writer;
///  - the plots: plot_results() (plots.hpp).
///
/// How to add a result (one computation, one printer each):
///  1. Give RunResults a member. A result that not every run computes is a Computed<T>, whose
///     `reason` says in words why it is absent (the listing's end, section 16, prints it).
///  2. Compute it in compute_results() (run_results.cpp), from the deck and the members above
///     it. Only there: the printers get `const RunResults&` and call no analysis.
///  3. Print it: a writer `void write_xxx(Listing&, const Deck&, const Xxx&)` for its section
///     (listing.hpp numbers the sections), and one entry in kSections of
///     listing_adjustment.cpp that says when the section is left out and calls the writer.
///  4. Add its JSON member in put_results() (json_writer.cpp, which results_json() and the
///     streamed write_results_json() share), beside the others of its kind (per adjustment, or
///     per run): a large array row by row (put_rows), so that the file is never held whole,
///     and the largest member by member (stream_rows, or a put_ function of json_quality.hpp
///     that opens and closes each row in the sink), so that no row is a Json of its own; and
///     document the member in README.md.
/// A result within an existing section (a column, a line) is the same with steps 3 and 4
/// editing that section's writer and JSON member.

#include <optional>
#include <string>
#include <utility>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/correlations.hpp"
#include "inertc/adjustment/fgdc_accuracy.hpp"
#include "inertc/adjustment/geometry_notes.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/robust_estimation.hpp"
#include "inertc/quality/variance_components.hpp"
#include "inertc/results/network_map.hpp"
#include "inertc/results/survey_plan.hpp"
#include "inertc/study/allocation_search.hpp"
#include "inertc/study/study.hpp"

namespace inertc {

/// A result that a run may leave out, and why.
template <typename T>
struct Computed {
  std::optional<T> value;
  std::string reason;  ///< why there is no value, in lower case words ("not asked for ...")

  [[nodiscard]] static Computed made(T v) { return {std::move(v), {}}; }
  [[nodiscard]] static Computed left_out(std::string why) { return {std::nullopt, std::move(why)}; }
  [[nodiscard]] bool has_value() const { return value.has_value(); }
  [[nodiscard]] const T& operator*() const { return *value; }
  [[nodiscard]] const T* operator->() const { return &*value; }
};

/// The adjustment of a deck without the readings the far-reading check warned of, made when
/// the deck's own did not converge: whether they are its cause (a wrong station number moves
/// a reading kilometres, far outside eq. 3.2's linear range). When it converges, each of them
/// is tested back in (left_out_readings.hpp); those the test rejects stay out and the main
/// adjustment is of the deck without them (`adopted`), the others are put back.
struct FarReadingTrial {
  std::vector<int> lines;  ///< deck lines of the readings left out
  /// Those readings as their cards stand in the deck as read, in the order of `lines` (the
  /// JSON names each; the deck printed may be without them).
  struct Reading {
    int line = 0;
    std::string sequence;  ///< columns 1-6
    int ssn = 0;
    int leg_number = 0;  ///< Leg::number
  };
  std::vector<Reading> readings;
  bool converged = false;
  int iterations = 0;
  CleanedSummary figures;   ///< when it converged
  std::string failure;      ///< why it could not be made (undetermined without them), if so
  int deck_iterations = 0;  ///< the iterations the deck as read made before it was given up
  /// Each reading of `lines` tested back in, in that order, at `level` (made when the trial
  /// converged): T_q of the deck with it, linearised at the solution without them.
  std::vector<ReadingTest> tests;
  /// The level of those tests: the deck's (detection_level()) for the readings that enter a
  /// difference; SNOOPLEVEL=SIMULATED takes FAMILY's Sidak bound, which is conservative, since
  /// no simulation of a deck without a solution can be made.
  BMethodLevels level;
  /// True when the main adjustment is of the deck without the readings of `kept_out` (then
  /// RunResults::printed_deck is that deck, and every result is of it).
  bool adopted = false;
  /// Lines of the readings left out for good, in the order of `lines`: those rejected when
  /// tested back in (or not testable), and those of not_put_back().
  std::vector<int> kept_out;
  /// When readings tested back in were put back but that deck did not converge: why the main
  /// adjustment leaves them out all the same; empty otherwise.
  std::string put_back_failed;
  /// The lines of `kept_out` that their test back in rejects (or cannot test), in its order.
  [[nodiscard]] std::vector<int> rejected_lines() const;
  /// The others of `kept_out` (only when put_back_failed): accepted when tested back in, so no
  /// suspects, but left out (their station numbers are to be checked all the same).
  [[nodiscard]] std::vector<int> not_put_back() const;
  /// The tests of rejected_lines(), most significant first: the first suspects
  /// (name_far_readings_first()).
  [[nodiscard]] std::vector<const ReadingTest*> rejected_back_in() const;

 private:
  // The test back in of the reading on `line`, if it has one.
  [[nodiscard]] const ReadingTest* test_of(int line) const;
  // The lines of `kept_out` whose test rejects them (or cannot test them) or, `rejected`
  // false, accepts them.
  [[nodiscard]] std::vector<int> kept_out_where(bool rejected) const;
};

/// Names the far readings `trial` rejected back in as the first suspects of `s`, in rounds 1,
/// 2, ... by T_q, before those the snooping of the deck without them names, at its level;
/// `variance` is the a-priori variance of unit weight.
void name_far_readings_first(SnoopingResult& s, const FarReadingTrial& trial, double variance);

/// Everything a run of a deck computed.
struct RunResults {
  /// The checks made before the adjustment (closures, forward/reverse, warnings) on the deck
  /// as read, unobserved stations included. Section 1 and the top-level JSON `warnings`.
  DeckChecks checks;
  /// The deck's main adjustment (its `*AS*` or `*AL*` allocation). Listing sections 3-8.
  AdjustmentResult adjustment;
  /// When the deck as read did not converge and there are far readings: the trial without them
  /// (the summary's LIKELY CAUSE), and, when it converged, their tests back in; `adjustment` is
  /// then of the deck without those the tests reject (FarReadingTrial::adopted).
  std::optional<FarReadingTrial> without_far_readings;
  /// The length relative accuracies of the main adjustment (§3.3.3). Always computed: the
  /// JSON has them whatever PRINT= says. Section 9.
  AccuracyAnalysis accuracy;
  /// The network as the map exports (--geojson, --kml, --csv) and the network figure of
  /// --plots show it: stations with their error ellipses, legs, the lines above.
  NetworkMap network;
  /// The level (CONFIDENCE=) and the variance of unit weight (ELLIPSES=) of every confidence
  /// ellipse and interval below and in the maps.
  ConfidenceLevel confidence;
  /// Every station's north/east/up covariance and error ellipses. Section 6.
  std::vector<StationQuality> station_quality;
  /// The relative ellipses of the lines of the length relative accuracies. Section 9.
  std::vector<RelativeQuality> relative_quality;
  /// FGDC-STD-007.2-1998 network and local accuracies from the two above. Section 9.
  FgdcAccuracies fgdc;
  /// The adjusted positions in the CRS of --crs, with convergence and scale factor (none
  /// without it; set by add_projection()). Section 6.
  std::optional<ProjectedCoordinates> projected;
  /// Held stations nearly on one line (the geometry behind poorly determined unknowns).
  /// Section 5.
  std::vector<CollinearHeldStations> geometry;
  /// The correlations of the system parameters (Appendix 4), with PRINT=CORRELATIONS.
  /// Section 10.
  Computed<ParameterCorrelations> correlations;
  /// The allocation study of the deck's `*ST*` schemes (§3.3.1), run only when the main
  /// adjustment converged. Section 11.
  Computed<Study> study;
  /// What the planned survey achieves (`inertc --plan`, planner.hpp): made only by
  /// plan_survey(), whose design adjustment the members above then are.
  Computed<SurveyPlan> plan = Computed<SurveyPlan>::left_out("not a plan (inertc --plan)");
  /// Variance component estimation (VCE=), made first: with it `adjustment` is the adjustment
  /// with the estimated weights. Section 12.
  Computed<VarianceEstimation> variance_components;
  /// The blunder tests of the readings and differences, the iterated data snooping (SNOOP=)
  /// and the reliability, of the adjustment of all readings. Sections 13 and 14.
  Computed<SnoopingResult> blunders;
  /// The robust estimation (ESTIMATOR=HUBER or DANISH) from the adjustment of all readings, at
  /// the level of `blunders`' tests. Section 13A, after section 13; nothing else uses it (the
  /// positions printed stay least squares').
  Computed<RobustResult> robust;
  /// With SNOOP=REMOVE and suspects, or far readings left out (FarReadingTrial::adopted): the
  /// deck without their cards. `adjustment` (and every result made from it) is then that
  /// deck's adjustment, and the outputs print this deck.
  std::optional<Deck> printed_deck;
  /// The allocation search of `*ST*SEARCH` or `*ST*EXHAUSTIVE` (allocation_search.hpp),
  /// linearised at the main adjustment's station coordinates, run only when it converged.
  /// Section 11, after the study.
  Computed<AllocationSearch> search;

  /// Adjustments made: the main one and one per scheme of the study.
  [[nodiscard]] int adjustments() const;
};

/// Adjusts the deck and computes every result the deck asks for. Throws AdjustmentError when
/// the main adjustment cannot be made (nothing to print then). A main adjustment that does
/// not converge still gives results (its listing says why); the analyses that need a
/// solution (the study) are then left out with that reason.
[[nodiscard]] RunResults compute_results(const Deck& deck);
/// How compute_results() runs; none of it changes a result.
struct ComputeOptions {
  /// Hears each phase begin: the main adjustment's (AdjustmentOptions::progress), the variance
  /// components, the snooping's (snoop()), the accuracies, the study and the search.
  ProgressSink progress = {};
  /// The threads of the study, the allocation search and the snooping's tests (--threads);
  /// 0: available_threads().
  unsigned threads = 0;
  /// When given, counts what the main adjustment's cofactors are asked for
  /// (AdjustmentOptions::cofactor_counters); it must outlive the results.
  CofactorCounters* counters = nullptr;
};

/// The same with the checks made on the deck as read (`deck` is then the deck without its
/// unobserved stations, without_unobserved_stations()).
[[nodiscard]] RunResults compute_results(const Deck& deck, DeckChecks checks,
                                         const ComputeOptions& options = {});

/// Sets `results.projected`: the adjusted stations of `results.network` projected into `crs`
/// ("EPSG:NNNN") from the deck's datum; nothing for an empty `crs`. Throws MapDatumError.
void add_projection(RunResults& results, const Deck& deck, const std::string& crs);

}  // namespace inertc
