#include "inertc/results/run_results.hpp"

#include <algorithm>
#include <vector>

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

// The deck without the far readings of `checks`, adjusted for its figures alone; none when
// the check found none.
std::optional<FarReadingTrial> far_reading_trial(const Deck& deck, const DeckChecks& checks,
                                                 const ProgressSink& progress) {
  FarReadingTrial trial;
  std::vector<ReadingRef> refs;
  for (const DeckWarning& w : checks.warnings) {
    if (w.kind != WarningKind::FarReading) continue;
    for (std::size_t l = 0; l < deck.network.legs.size(); ++l)
      for (std::size_t k = 0; k < deck.network.legs[l].readings.size(); ++k)
        if (deck.network.legs[l].readings[k].line == w.deck_line) {
          refs.push_back({l, k});
          trial.lines.push_back(w.deck_line);
        }
  }
  if (refs.empty()) return std::nullopt;
  report_phase(progress, "adjustment without the " + std::to_string(refs.size()) +
                             " far readings (the deck's own did not converge)");
  // Removed last first, so that the indices of the others in their legs still hold.
  std::sort(refs.begin(), refs.end(), [](const ReadingRef& a, const ReadingRef& b) {
    return a.leg != b.leg ? a.leg > b.leg : a.reading > b.reading;
  });
  Deck without = deck;
  for (const ReadingRef& ref : refs) without = without_reading(without, ref);
  try {
    const AdjustmentResult a = adjust(without, {.covariances = false, .ordering_figures = false});
    trial.converged = a.converged;
    trial.iterations = static_cast<int>(a.iterations.size());
    trial.figures = summary_of(a);
  } catch (const AdjustmentError& e) {
    trial.failure = e.what();
  }
  return trial;
}

}  // namespace

RunResults compute_results(const Deck& deck) {
  return compute_results(deck, check_deck(deck, deck_check_options(deck)));
}

RunResults compute_results(const Deck& deck, DeckChecks checks, const ProgressSink& progress) {
  RunResults r;
  r.checks = std::move(checks);
  // With VCE= the adjustment with the estimated weights replaces this one before the reading
  // tests, so this one needs no pairs for them.
  report_phase(progress, "adjustment: " + std::to_string(deck.network.stations.size()) +
                             " stations, " + std::to_string(deck.network.legs.size()) + " legs");
  r.adjustment = adjust(
      deck, {.reading_tests = deck.options.vce == VarianceGrouping::Off, .progress = progress});
  if (!r.adjustment.converged) r.without_far_readings = far_reading_trial(deck, r.checks, progress);
  VarianceModel model;
  if (deck.options.vce == VarianceGrouping::Off) {
    r.variance_components = Computed<VarianceEstimation>::left_out("not asked for (VCE=OFF)");
  } else if (!r.adjustment.converged) {
    r.variance_components = Computed<VarianceEstimation>::left_out(
        "not made: the adjustment with the a-priori weights did not converge");
  } else {
    report_phase(progress, "variance component estimation (VCE=)");
    VarianceEstimation e = estimate_variance_components(deck, r.adjustment);
    r.adjustment = std::move(e.final);
    model = e.model;
    r.variance_components = Computed<VarianceEstimation>::made(std::move(e));
  }
  if (!r.adjustment.converged) {
    r.blunders = Computed<SnoopingResult>::left_out(
        "not made: the adjustment did not converge (section 4 says why)");
  } else {
    SnoopingResult s = snoop(deck, r.adjustment, model, SnoopRounds::Updated, progress);
    if (deck.options.snoop == SnoopMode::Remove && s.cleaned) {
      r.adjustment = std::move(*s.cleaned);
      s.cleaned.reset();
      r.printed_deck = std::move(s.cleaned_deck);
      s.cleaned_deck.reset();
    } else {
      s.cleaned.reset();  // its figures are in cleaned_summary
      s.cleaned_deck.reset();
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
    r.study = Computed<Study>::made(run_study(printed));
  }
  if (!deck.search) {
    r.search = Computed<AllocationSearch>::left_out("no *ST*SEARCH or *ST*EXHAUSTIVE record");
  } else if (!r.adjustment.converged) {
    r.search = Computed<AllocationSearch>::left_out(
        "not run: the main adjustment did not converge (section 4 says why)");
  } else {
    const AdjustmentResult& a = r.adjustment;
    const std::vector<double> stations(a.values.data(),
                                       a.values.data() + a.unknowns.station_unknowns());
    SearchRequest asked;
    asked.mode = *deck.search;
    report_phase(progress, std::string("allocation search (*ST*") +
                               (asked.mode == SearchMode::Exhaustive ? "EXHAUSTIVE" : "SEARCH") +
                               ")");
    r.search = Computed<AllocationSearch>::made(
        run_allocation_search(printed, AllocationScreen(printed, stations), asked));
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
