#include "inertc/run_results.hpp"

namespace inertc {

int RunResults::adjustments() const {
  return 1 + (study.has_value() ? static_cast<int>(study->rows.size()) : 0);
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
  return r;
}

}  // namespace inertc
