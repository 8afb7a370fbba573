#include "inertc/results/run_results.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/quality/left_out_readings.hpp"

namespace inertc {

int RunResults::adjustments() const {
  int count = 1 + (study.has_value() ? static_cast<int>(study->rows.size()) : 0);
  if (search.has_value()) {  // the re-adjusted rows (SEARCH's path starts at the finest)
    count += search->finest.exact_iterations ? 1 : 0;
    for (const SearchRow& row : search->ranking)
      count += row.exact_iterations && row.code != search->finest.code ? 1 : 0;
  }
  return count;
}

namespace {

// The readings of the deck that enter a difference: the m of the deck's level.
int readings_tested(const Deck& deck) {
  int m = 0;
  for (const Leg& leg : deck.network.legs)
    if (leg.readings.size() >= 2) m += static_cast<int>(leg.readings.size());
  return m;
}

// The level at which far readings are tested back in: the deck's own where it needs no
// solution; SIMULATED's simulation needs one, so FAMILY's Sidak bound (conservative) stands in.
BMethodLevels far_reading_level(const Deck& deck) {
  Options options = deck.options;
  if (options.snoop_level == SnoopLevel::Simulated) options.snoop_level = SnoopLevel::Family;
  return detection_level(options, readings_tested(deck)).in_force;
}

// What the trial adopted: the deck without the readings kept out, and its adjustment.
struct Adopted {
  Deck deck;
  AdjustmentResult adjustment;
};

// The deck without the far readings of `checks`, adjusted when the deck's own did not
// converge; none when the check found none. When it converges, each far reading is tested
// back in; `adopted` then receives the deck without those rejected and its adjustment.
std::optional<FarReadingTrial> far_reading_trial(const Deck& deck, const DeckChecks& checks,
                                                 const AdjustmentOptions& options,
                                                 const ProgressSink& progress,
                                                 std::optional<Adopted>& adopted) {
  FarReadingTrial trial;
  for (const DeckWarning& w : checks.warnings)
    if (w.kind == WarningKind::FarReading) trial.lines.push_back(w.deck_line);
  const std::vector<ReadingRef> refs = readings_on_lines(deck, trial.lines);
  if (refs.empty()) return std::nullopt;
  trial.lines.clear();
  for (const ReadingRef& ref : refs) {
    const Leg& leg = deck.network.legs[ref.leg];
    const Reading& reading = leg.readings[ref.reading];
    trial.lines.push_back(reading.line);
    trial.readings.push_back({reading.line, reading.sequence, reading.ssn, leg.number});
  }
  report_phase(progress, "adjustment without the " + std::to_string(refs.size()) +
                             " far readings (the deck's own did not converge)");
  const Deck without = without_readings(deck, refs);
  std::optional<AdjustmentResult> a;
  try {
    a = adjust(without, options);
    trial.converged = a->converged;
    trial.iterations = static_cast<int>(a->iterations.size());
    trial.figures = summary_of(*a);
  } catch (const AdjustmentError& e) {
    trial.failure = e.what();
  }
  if (!trial.converged) return trial;

  // Each tested back in alone, in the deck without the others, at the solution without them.
  report_phase(progress, "the far readings tested back in");
  trial.level = far_reading_level(deck);
  std::vector<ReadingRef> kept_out;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    std::vector<ReadingRef> others = refs;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));
    const Deck with_it = without_readings(deck, others);
    const std::vector<ReadingRef> own = readings_on_lines(with_it, {trial.lines[k]});
    ReadingTest test;
    try {
      test = test_left_out_reading(with_it, own.at(0), a->values, trial.level);
    } catch (const std::invalid_argument&) {
      test.line = trial.lines[k];  // enters no difference: untestable, and stays out
    }
    test.ref = refs[k];  // as its card stands in the deck as read
    if (!test.testable || test.rejected) {
      kept_out.push_back(refs[k]);
      trial.kept_out.push_back(trial.lines[k]);
    }
    trial.tests.push_back(std::move(test));
  }
  trial.adopted = true;
  if (kept_out.size() == refs.size()) {
    adopted = Adopted{without, std::move(*a)};
    return trial;
  }
  // The others back in, from the solution without them, which they fit.
  report_phase(progress, "adjustment with the far readings the tests accept put back");
  Deck back = without_readings(deck, kept_out);
  AdjustmentOptions from_trial = options;
  from_trial.start = a->values;
  try {
    AdjustmentResult b = adjust(back, from_trial);
    if (b.converged) {
      adopted = Adopted{std::move(back), std::move(b)};
      return trial;
    }
    trial.put_back_failed = "with them put back the adjustment did not converge";
  } catch (const AdjustmentError& e) {
    trial.put_back_failed = e.what();
  }
  // All stay out: the deck with the others has no solution. The accepted ones are no
  // suspects (FarReadingTrial::not_put_back), but their cards are to be checked all the same.
  trial.kept_out = trial.lines;
  adopted = Adopted{without, std::move(*a)};
  return trial;
}

}  // namespace

const ReadingTest* FarReadingTrial::test_of(int line) const {
  for (const ReadingTest& t : tests)
    if (t.line == line) return &t;
  return nullptr;
}

std::vector<int> FarReadingTrial::kept_out_where(bool rejected) const {
  std::vector<int> out;
  for (const int line : kept_out) {
    const ReadingTest* t = test_of(line);
    if ((!t || !t->testable || t->rejected) == rejected) out.push_back(line);
  }
  return out;
}

std::vector<int> FarReadingTrial::rejected_lines() const {
  return kept_out_where(true);
}

std::vector<int> FarReadingTrial::not_put_back() const {
  return kept_out_where(false);
}

std::vector<const ReadingTest*> FarReadingTrial::rejected_back_in() const {
  std::vector<const ReadingTest*> rejected;
  for (const int line : rejected_lines())
    if (const ReadingTest* t = test_of(line)) rejected.push_back(t);
  std::stable_sort(
      rejected.begin(), rejected.end(),
      [](const ReadingTest* a, const ReadingTest* b) { return a->statistic > b->statistic; });
  return rejected;
}

// Rejected at the deck's level (m readings and these), a reading is rejected at that of the m
// others, whose critical value is lower; under SIMULATED the Sidak bound they were judged at
// lies above the simulated one.
void name_far_readings_first(SnoopingResult& s, const FarReadingTrial& trial, double variance) {
  const std::vector<const ReadingTest*> kept = trial.rejected_back_in();
  // The list's m counts every reading left out and tested back in, accepted or not.
  const int tested = s.level.tested + static_cast<int>(trial.kept_out.size());
  std::vector<Suspect> first;
  for (const ReadingTest* t : kept) {
    first.push_back(suspect_from(*t, t->ref, static_cast<int>(first.size()) + 1, s.level.in_force,
                                 variance, tested));
    first.back().left_out = true;
  }
  for (Suspect& later : s.suspects) later.round += static_cast<int>(first.size());
  s.suspects.insert(s.suspects.begin(), first.begin(), first.end());
}

RunResults compute_results(const Deck& deck) {
  return compute_results(deck, check_deck(deck, deck_check_options(deck)));
}

RunResults compute_results(const Deck& deck, DeckChecks checks, const ComputeOptions& options) {
  const ProgressSink& progress = options.progress;
  RunResults r;
  r.checks = std::move(checks);
  // With VCE= the adjustment with the estimated weights replaces this one before the reading
  // tests, so this one needs no pairs for them.
  report_phase(progress, "adjustment: " + std::to_string(deck.network.stations.size()) +
                             " stations, " + std::to_string(deck.network.legs.size()) + " legs");
  const AdjustmentOptions main_options{
      .covariance_cliques = listing_cliques(deck.options.vce == VarianceGrouping::Off),
      .progress = progress,
      .cofactor_counters = options.counters};
  r.adjustment = adjust(deck, main_options);
  std::optional<Deck> without_far;  // the deck as read without the far readings kept out
  if (!r.adjustment.converged) {
    std::optional<Adopted> adopted;
    AdjustmentOptions trial_options = main_options;
    trial_options.progress = {};
    r.without_far_readings = far_reading_trial(deck, r.checks, trial_options, progress, adopted);
    if (r.without_far_readings)
      r.without_far_readings->deck_iterations = static_cast<int>(r.adjustment.iterations.size());
    if (adopted) {
      r.adjustment = std::move(adopted->adjustment);
      without_far = std::move(adopted->deck);
    }
  }
  // The deck the adjustment is of: as read, or without the far readings kept out.
  const Deck& adjusted = without_far ? *without_far : deck;
  VarianceModel model;
  if (deck.options.vce == VarianceGrouping::Off) {
    r.variance_components = Computed<VarianceEstimation>::left_out("not asked for (VCE=OFF)");
  } else if (!r.adjustment.converged) {
    r.variance_components = Computed<VarianceEstimation>::left_out(
        "not made: the adjustment with the a-priori weights did not converge");
  } else {
    report_phase(progress, "variance component estimation (VCE=)");
    VarianceEstimation e = estimate_variance_components(adjusted, r.adjustment);
    r.adjustment = std::move(e.final);
    model = e.model;
    r.variance_components = Computed<VarianceEstimation>::made(std::move(e));
  }
  if (!r.adjustment.converged) {
    r.blunders = Computed<SnoopingResult>::left_out(
        "not made: the adjustment did not converge (section 4 says why)");
    r.robust = Computed<RobustResult>::left_out(
        "not made: the adjustment did not converge (section 4 says why)");
  } else {
    SnoopingResult s =
        snoop(adjusted, r.adjustment, model, SnoopRounds::Batched, progress, options.threads);
    if (r.without_far_readings && r.without_far_readings->adopted &&
        deck.options.snoop != SnoopMode::Off)
      name_far_readings_first(s, *r.without_far_readings, r.adjustment.a_priori_variance);
    if (deck.options.estimator == Estimator::Lsq) {
      r.robust = Computed<RobustResult>::left_out("not asked for (ESTIMATOR=LSQ)");
    } else {
      report_phase(progress,
                   "robust estimation (ESTIMATOR=" + to_string(deck.options.estimator) + ")");
      r.robust = Computed<RobustResult>::made(robust_estimate(
          adjusted, r.adjustment, deck.options.estimator, s.tests.levels, model, s.suspects));
    }
    if (deck.options.snoop == SnoopMode::Remove && s.cleaned) {
      r.adjustment = std::move(*s.cleaned);
      s.cleaned.reset();
      r.printed_deck = std::move(s.cleaned_deck);
      s.cleaned_deck.reset();
    } else {
      s.cleaned.reset();  // its figures are in cleaned_summary
      s.cleaned_deck.reset();
      if (without_far) r.printed_deck = *without_far;
    }
    r.blunders = Computed<SnoopingResult>::made(std::move(s));
  }
  // The deck of record: with SNOOP=REMOVE and suspects, the deck without their cards. Every
  // analysis below, the study and the search among them, is of that deck, so that every
  // section of the listing is of one deck.
  const Deck& printed = r.printed_deck ? *r.printed_deck : deck;
  report_phase(progress, "accuracy: lines, stations and their ellipses");
  r.accuracy = analyse_accuracy(printed, r.adjustment);
  r.confidence = confidence_level(printed.options, r.adjustment);
  r.station_quality = station_qualities(printed, r.adjustment, r.confidence);
  std::vector<Line> lines;
  for (const LineResult& line : r.accuracy.lines) lines.push_back(line.line);
  r.relative_quality = relative_qualities(printed, r.adjustment, lines, r.confidence);
  r.fgdc = fgdc_accuracies(r.station_quality, r.relative_quality,
                           r.adjustment.a_priori_variance / r.confidence.unit_variance);
  r.geometry = collinear_held_stations(printed);
  r.network = network_map(printed, r.adjustment, r.accuracy, r.station_quality);
  add_quality_control(r.network, r.checks,
                      r.blunders.has_value() ? r.blunders->suspects : std::vector<Suspect>{});
  if (deck.options.prints(PrintSection::Correlations))
    r.correlations =
        Computed<ParameterCorrelations>::made(parameter_correlations(printed, r.adjustment));
  else
    r.correlations = Computed<ParameterCorrelations>::left_out(not_asked_for(deck.options));
  // The schemes of a study are compared with the main adjustment's solution: without one
  // there is nothing to compare them with.
  if (deck.study.empty())
    r.study = Computed<Study>::left_out("no *ST* record in the deck");
  else if (!r.adjustment.converged)
    r.study = Computed<Study>::left_out(
        "not run: the main adjustment did not converge (section 4 says why)");
  else {
    report_phase(progress, "allocation study: " + std::to_string(deck.study.size()) + " schemes");
    r.study = Computed<Study>::made(run_study(printed, options.threads));
  }
  if (!deck.search) {
    r.search = Computed<AllocationSearch>::left_out("no *ST*SEARCH or *ST*EXHAUSTIVE record");
  } else if (!r.adjustment.converged) {
    r.search = Computed<AllocationSearch>::left_out(
        "not run: the main adjustment did not converge (section 4 says why)");
  } else {
    SearchRequest asked;
    asked.mode = *deck.search;
    asked.threads = options.threads;
    report_phase(progress, std::string("allocation search (*ST*") +
                               (asked.mode == SearchMode::Exhaustive ? "EXHAUSTIVE" : "SEARCH") +
                               ")");
    r.search = Computed<AllocationSearch>::made(
        run_allocation_search(printed, AllocationScreen(printed, r.adjustment), asked));
  }
  return r;
}

void add_projection(RunResults& results, const Deck& deck, const std::string& crs) {
  if (crs.empty()) return;
  std::vector<GeographicPosition> positions;
  for (const MapStation& s : results.network.stations)
    positions.push_back({s.adjusted.latitude, s.adjusted.longitude});
  results.projected =
      project(map_datum_epsg(deck.ellipsoid, deck.ellipsoid_from_deck), crs, positions);
}

}  // namespace inertc
