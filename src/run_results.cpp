#include "inertc/run_results.hpp"

namespace inertc {

int RunResults::adjustments() const {
  return 1 + (study.has_value() ? static_cast<int>(study->rows.size()) : 0);
}

RunResults compute_results(const Deck& deck) {
  return compute_results(deck, check_deck(deck, deck_check_options(deck)));
}

RunResults compute_results(const Deck& deck, DeckChecks checks) {
  RunResults r;
  r.checks = std::move(checks);
  r.adjustment = adjust(deck);
  r.accuracy = analyse_accuracy(deck, r.adjustment);
  r.station_quality = station_qualities(deck, r.adjustment);
  std::vector<Line> lines;
  for (const LineResult& line : r.accuracy.lines) lines.push_back(line.line);
  r.relative_quality = relative_qualities(deck, r.adjustment, lines);
  r.geometry = collinear_held_stations(deck);
  r.network = network_map(deck, r.adjustment, r.accuracy, r.station_quality);
  if (deck.options.prints(PrintSection::Correlations))
    r.correlations =
        Computed<ParameterCorrelations>::made(parameter_correlations(deck, r.adjustment));
  else
    r.correlations = Computed<ParameterCorrelations>::left_out(not_asked_for(deck.options));
  // The schemes of a study are compared with the main adjustment's solution: without one
  // there is nothing to compare them with.
  if (deck.study.empty())
    r.study = Computed<Study>::left_out("no *ST* record in the deck");
  else if (!r.adjustment.converged)
    r.study = Computed<Study>::left_out(
        "not run: the main adjustment did not converge (section 4 says why)");
  else
    r.study = Computed<Study>::made(run_study(deck));
  return r;
}

}  // namespace inertc
