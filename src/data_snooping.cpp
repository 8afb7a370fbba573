#include "inertc/data_snooping.hpp"

#include <algorithm>

namespace inertc {

Deck without_reading(const Deck& deck, ReadingRef ref) {
  Deck out = deck;
  auto& readings = out.network.legs.at(ref.leg).readings;
  readings.erase(readings.begin() + static_cast<std::ptrdiff_t>(ref.reading));
  return out;
}

namespace {

// The most significant rejected reading: largest T_q, the earlier card on a tie.
const ReadingTest* most_significant(const ReadingTests& tests) {
  const ReadingTest* best = nullptr;
  for (const ReadingTest& t : tests.readings)
    if (t.testable && t.rejected &&
        (!best || t.statistic > best->statistic ||
         (t.statistic == best->statistic && t.line < best->line)))
      best = &t;
  return best;
}

CleanedSummary summary_of(const AdjustmentResult& r) {
  return {r.degrees_of_freedom, r.vtpv, r.variance_of_unit_weight, r.chi_square};
}

// How a round adjusts the deck without one more reading: from the solution with it (a
// reading's removal moves the solution by about its blunder, so one iteration and the final
// linearisation instead of the three or four from the preliminary values), with the ordering
// the first adjustment took (the pattern of N barely changes: ORDER=AUTO's comparison of its
// candidates is not repeated) and without section 3's profile figures, which a round does not
// print. The values it gives are those of a full adjustment to within CONVERGE.
AdjustmentOptions round_options(const AdjustmentResult& previous) {
  AdjustmentOptions options;
  if (const auto taken = ordering_method_named(previous.ordering_report.method))
    options.ordering = ordering_for(*taken);
  options.ordering_figures = false;
  options.start = previous.values;
  return options;
}

}  // namespace

SnoopingResult snoop(const Deck& deck, const AdjustmentResult& result, const VarianceModel& model) {
  SnoopingResult out;
  out.all_readings = summary_of(result);
  const BMethodLevels levels = b_method(deck.options.alpha0, deck.options.beta0, 3);
  {
    const ReadingCofactors cofactors(result);
    out.tests = test_readings(deck, result, cofactors, levels);
    out.external = external_reliability(deck, result, cofactors, out.tests);
  }
  if (deck.options.snoop == SnoopMode::Off) return out;
  // original[l][k]: index in the given deck's leg l of reading k of the current deck's leg l.
  std::vector<std::vector<std::size_t>> original(deck.network.legs.size());
  for (std::size_t l = 0; l < original.size(); ++l) {
    original[l].resize(deck.network.legs[l].readings.size());
    for (std::size_t k = 0; k < original[l].size(); ++k) original[l][k] = k;
  }
  Deck current_deck = deck;
  std::optional<AdjustmentResult> current;
  const ReadingTests* tests = &out.tests;
  ReadingTests later;
  for (int round = 1; round <= kSnoopRounds; ++round) {
    const ReadingTest* worst = most_significant(*tests);
    if (!worst) break;
    const int df = current ? current->degrees_of_freedom : result.degrees_of_freedom;
    if (df <= 3) {
      out.stopped = "no degrees of freedom would be left after removing the reading on line " +
                    std::to_string(worst->line);
      break;
    }
    Suspect s;
    s.ref = {worst->ref.leg, original[worst->ref.leg][worst->ref.reading]};
    s.line = worst->line;
    s.sequence = worst->sequence;
    s.ssn = worst->ssn;
    s.leg_number = worst->leg_number;
    s.round = round;
    s.statistic = worst->statistic;
    s.critical = levels.critical_q;
    s.f_statistic = worst->f_statistic;
    s.blunder = worst->blunder;
    Deck next = without_reading(current_deck, worst->ref);
    AdjustmentResult adjusted;
    try {
      adjusted = adjust_with(next, model, round_options(current ? *current : result));
    } catch (const AdjustmentError& e) {
      out.suspects.push_back(s);
      out.stopped = "removing the reading on line " + std::to_string(s.line) +
                    " leaves the adjustment undetermined: " + e.what();
      break;
    }
    out.suspects.push_back(s);
    auto& map = original[worst->ref.leg];
    map.erase(map.begin() + static_cast<std::ptrdiff_t>(worst->ref.reading));
    current_deck = std::move(next);
    current = std::move(adjusted);
    later = test_readings(current_deck, *current, levels);
    tests = &later;
    if (round == kSnoopRounds && most_significant(*tests))
      out.stopped = "the snooping stopped after " + std::to_string(kSnoopRounds) + " suspects";
  }
  if (current && deck.options.snoop == SnoopMode::Remove) {
    // SNOOP=REMOVE prints the cleaned adjustment in full (sections 3 to 16): it is made again
    // from the deck's preliminary values with the deck's own ordering, as the listing of that
    // deck alone would show it.
    current = adjust_with(current_deck, model);
  }
  if (current) {
    out.cleaned_summary = summary_of(*current);
    out.cleaned_deck = std::move(current_deck);
    out.cleaned = std::move(current);
  }
  return out;
}

}  // namespace inertc
