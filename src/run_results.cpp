#include "inertc/run_results.hpp"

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

RunResults compute_results(const Deck& deck) {
  RunResults r;
  r.adjustment = adjust(deck);
  r.accuracy = analyse_accuracy(deck, r.adjustment);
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
    r.search = Computed<AllocationSearch>::made(
        run_allocation_search(deck, AllocationScreen(deck, stations), asked));
  }
  return r;
}

}  // namespace inertc
