#include "inertc/quality/data_snooping.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/quality/removal_update.hpp"

namespace inertc {

CleanedSummary summary_of(const AdjustmentResult& r) {
  return {r.degrees_of_freedom, r.vtpv, r.variance_of_unit_weight, r.chi_square};
}

Deck without_reading(const Deck& deck, ReadingRef ref) {
  return without_readings(deck, {ref});
}

Deck without_readings(const Deck& deck, std::vector<ReadingRef> refs) {
  // Removed last first, so that the indices of the others in their legs still hold.
  std::sort(refs.begin(), refs.end(), [](const ReadingRef& a, const ReadingRef& b) {
    return a.leg != b.leg ? a.leg > b.leg : a.reading > b.reading;
  });
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  Deck out = deck;
  for (const ReadingRef& ref : refs) {
    auto& readings = out.network.legs.at(ref.leg).readings;
    readings.erase(readings.begin() + static_cast<std::ptrdiff_t>(ref.reading));
  }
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
  options.covariance_cliques = listing_cliques(true);
  options.start = previous.values;
  return options;
}

// The most nonlinearity (RemovalUpdate::Prediction) a round's update may have (see snoop()).
constexpr double kUpdateNonlinearity = 1e-4;

// The most significant rejected reading of `p` when it may join the round whose earlier
// removals `p` predicts (SnoopRounds::Batched): the linearisation holds at its own rows and at
// those of every reading whose T_q is a quarter of its own or more, so that its statistics and
// its rank are as sure as a predicted round's. Nothing when it may not.
const ReadingTest* joins_round(const RemovalUpdate::Prediction& p) {
  const ReadingTest* next = most_significant(p.tests);
  if (!next) return nullptr;
  const double near = next->statistic / 4.0;
  for (std::size_t i = 0; i < p.tests.readings.size(); ++i) {
    const ReadingTest& t = p.tests.readings[i];
    if ((&t == next || (t.testable && t.statistic >= near)) &&
        !(p.reading_nonlinearity[i] <= kUpdateNonlinearity))
      return nullptr;
  }
  return next;
}

// The largest distance in metres on the ground between the station coordinates of two
// solutions (CONVERGE's measure, with the meridian and parallel radii at each latitude).
double largest_shift(const Deck& deck, const AdjustmentResult& result, const Eigen::VectorXd& a,
                     const Eigen::VectorXd& b) {
  double largest = 0.0;
  for (int k = 0; k < result.unknowns.station_unknowns(); ++k)
    largest = std::max(largest, std::abs(a[k] - b[k]) * station_metres(deck, result, k));
  return largest;
}

}  // namespace

Suspect suspect_from(const ReadingTest& worst, ReadingRef ref, int round,
                     const BMethodLevels& levels, double variance, int tested) {
  Suspect s;
  s.ref = ref;
  s.line = worst.line;
  s.sequence = worst.sequence;
  s.ssn = worst.ssn;
  s.leg_number = worst.leg_number;
  s.round = round;
  s.statistic = worst.statistic;
  s.critical = levels.critical_q;
  s.f_statistic = worst.f_statistic;
  s.blunder = worst.blunder;
  s.p_value = chi_square_p_value(levels.q, worst.statistic);
  s.p_value_family = family_level(s.p_value, tested);
  const Eigen::Matrix3d covariance = variance * worst.information.inverse();
  s.blunder_sd = covariance.diagonal().cwiseSqrt();
  return s;
}

int suspect_limit(const Options& options, int tested) {
  if (options.max_suspects > 0) return options.max_suspects;
  return std::max(kSnoopRounds, tested / 20);
}

SnoopingResult snoop(const Deck& deck, const AdjustmentResult& result, const VarianceModel& model,
                     SnoopRounds rounds, const ProgressSink& progress, unsigned threads) {
  SnoopingResult out;
  out.all_readings = summary_of(result);
  report_phase(progress, "reading tests: the cofactors of every reading's blunder test");
  auto cofactors = std::make_unique<Cofactors>(reading_cofactors(result));
  // The level follows from the readings the first round finds testable and stays for all
  // rounds: a family-wise level for the list the rounds make, not for each round's list.
  LevelledReadingTests first = test_readings_at_deck_level(deck, result, *cofactors);
  out.tests = std::move(first.tests);
  out.level = first.level;
  const int tested = out.tests.testable_count();
  const BMethodLevels levels = out.level.in_force;
  const int limit = suspect_limit(deck.options, tested);
  out.suspect_limit = limit;
  const double variance = deck.options.variance;
  report_phase(progress, "reliability: the minimal detectable blunders of " +
                             std::to_string(tested) + " readings");
  out.external = external_reliability(deck, result, *cofactors, out.tests, deck.options.external);
  if (deck.options.snoop == SnoopMode::Off) return out;
  // original[l][k]: index in the given deck's leg l of reading k of the current deck's leg l.
  std::vector<std::vector<std::size_t>> original(deck.network.legs.size());
  for (std::size_t l = 0; l < original.size(); ++l) {
    original[l].resize(deck.network.legs[l].readings.size());
    for (std::size_t k = 0; k < original[l].size(); ++k) original[l][k] = k;
  }
  // The last adjustment made (the base of the updates), its deck, and the deck without the
  // suspects found since, whose tests are `tests` (predicted from the base when `predicted`).
  const AdjustmentResult* base = &result;
  std::optional<AdjustmentResult> adjusted;
  Deck base_deck = deck;
  Deck current_deck = deck;
  std::optional<RemovalUpdate> update;
  if (rounds != SnoopRounds::Readjusted) update.emplace(deck, result, *cofactors, model, threads);
  std::optional<RemovalUpdate::Prediction> predicted;
  ReadingTests later;
  const ReadingTests* tests = &out.tests;
  bool tests_current = true;  // `tests` are of current_deck, whose readings `original` maps
  int df = result.degrees_of_freedom;
  // Adjusts the current deck from the base solution and makes it the base; false (with
  // out.stopped said) when it is undetermined.
  const auto adjust_current = [&](int cause_line, bool covariances) {
    // The update and its cofactors (a factor and its selected inverse) are made again from the
    // new base, if at all: freed first, they do not add to the peak memory of the adjustment.
    AdjustmentOptions options = round_options(*base);
    options.covariances = covariances;
    report_phase(progress, "data snooping: the adjustment without the " +
                               std::to_string(out.suspects.size()) + " suspect readings");
    update.reset();
    cofactors.reset();
    try {
      adjusted = adjust_with(current_deck, model, options);
    } catch (const AdjustmentError& e) {
      // A round of several removals names them all (SnoopRounds::Batched).
      std::string lines;
      for (const Suspect& x : out.suspects)
        if (x.round == out.suspects.back().round && x.line != cause_line)
          lines += std::to_string(x.line) + ", ";
      out.stopped = (lines.empty() ? "removing the reading on line "
                                   : "removing the readings on lines " + lines) +
                    std::to_string(cause_line) + " leaves the adjustment undetermined: " + e.what();
      return false;
    }
    ++out.adjustments;
    base = &*adjusted;
    base_deck = current_deck;
    df = base->degrees_of_freedom;
    return true;
  };
  // Tests the base's readings, from its own cofactors.
  const auto retest = [&] {
    update.reset();
    cofactors = std::make_unique<Cofactors>(reading_cofactors(*base));
    if (rounds != SnoopRounds::Readjusted)
      update.emplace(base_deck, *base, *cofactors, model, threads);
    later = test_readings(base_deck, *base, *cofactors, levels);
    tests = &later;
    tests_current = true;
    predicted.reset();
  };
  for (int round = 1;;) {
    const bool more = static_cast<int>(out.suspects.size()) < limit;
    if (more)
      report_phase(progress, "data snooping round " + std::to_string(round) + " (at most " +
                                 std::to_string(limit) + " suspects)");
    const ReadingTest* worst = more ? most_significant(*tests) : nullptr;
    if (!worst) {
      if (predicted) {
        // The predicted rounds end with the adjustment of the cleaned deck. A solution farther
        // than CONVERGE from the predicted one means the linearisation did not hold: the rounds
        // go on from the new solution, with tests of its own.
        // Its summary is all the listing prints of it: no covariances, unless the rounds go on.
        if (!adjust_current(out.suspects.back().line, false)) break;
        if (largest_shift(deck, *base, predicted->values, base->values) > deck.options.converge) {
          if (!adjust_current(out.suspects.back().line, true)) break;
          retest();
          if (more) continue;
        }
      }
      if (!more && most_significant(*tests))
        out.stopped =
            "the snooping stopped after " + std::to_string(limit) + " suspects (SNOOPMAX=)";
      break;
    }
    if (df <= 3) {
      out.stopped = "no degrees of freedom would be left after removing the reading on line " +
                    std::to_string(worst->line);
      if (predicted) adjust_current(out.suspects.back().line, false);
      break;
    }
    const Suspect s =
        suspect_from(*worst, {worst->ref.leg, original[worst->ref.leg][worst->ref.reading]}, round,
                     levels, variance, tested);
    Deck next = without_reading(current_deck, worst->ref);
    auto& map = original[worst->ref.leg];
    map.erase(map.begin() + static_cast<std::ptrdiff_t>(worst->ref.reading));
    tests_current = false;  // until the deck without the suspect is tested
    out.suspects.push_back(s);
    ++round;
    std::optional<RemovalUpdate::Prediction> guess;
    if (update) guess = (*update)(next, levels);
    current_deck = std::move(next);
    // The update is the model linearised at the base solution; eq. 3.2 multiplies parameters
    // with coordinate differences. Its statistics differ from an adjustment's by a few parts
    // in 10^6: on data/arizona.dat by 1.5e-7 in its three rounds, by at most 7e-6 in the
    // fifty of ALPHA0=0.05. A removal with more nonlinearity (Prediction::nonlinearity) than
    // kUpdateNonlinearity (a blunder that moves the solution by decimetres) is adjusted
    // instead: the update's figures would drift further.
    if (guess && guess->nonlinearity > kUpdateNonlinearity) {
      // Batched: the suspects this removal does not interact with join the round (joins_round),
      // each taken from the update's prediction of the deck without the round's suspects so
      // far; the round then adjusts once for all of them.
      while (rounds == SnoopRounds::Batched && guess &&
             static_cast<int>(out.suspects.size()) < limit && guess->degrees_of_freedom > 3) {
        const ReadingTest* with = joins_round(*guess);
        if (!with) break;
        out.suspects.push_back(
            suspect_from(*with, {with->ref.leg, original[with->ref.leg][with->ref.reading]},
                         s.round, levels, variance, tested));
        Deck fewer = without_reading(current_deck, with->ref);
        auto& leg_map = original[with->ref.leg];
        leg_map.erase(leg_map.begin() + static_cast<std::ptrdiff_t>(with->ref.reading));
        guess = (*update)(fewer, levels);
        current_deck = std::move(fewer);
      }
      guess.reset();
    }
    if (guess) {
      predicted = std::move(guess);
      tests_current = true;
      tests = &predicted->tests;
      df = predicted->degrees_of_freedom;
    } else {
      if (!adjust_current(out.suspects.back().line, true)) break;
      retest();
    }
  }
  // Flagged: above the B-method's per-reading value in the last round's tests, not suspect.
  // (Not when the snooping stopped on a removal that left the adjustment undetermined: the last
  // tests are then of the deck before that removal, and `original` no longer maps them.)
  if (tests_current && out.level.per_reading.critical_q < levels.critical_q) {
    for (const ReadingTest& t : tests->readings)
      if (t.testable && !t.rejected && t.statistic > out.level.per_reading.critical_q)
        out.flagged.push_back(suspect_from(t, {t.ref.leg, original[t.ref.leg][t.ref.reading]}, 0,
                                           levels, variance, tested));
    std::sort(out.flagged.begin(), out.flagged.end(), [](const Suspect& a, const Suspect& b) {
      return a.statistic != b.statistic ? a.statistic > b.statistic : a.line < b.line;
    });
  }
  if (adjusted && deck.options.snoop == SnoopMode::Remove) {
    // SNOOP=REMOVE prints the cleaned adjustment in full (sections 3 to 16): it is made again
    // from the deck's preliminary values with the deck's own ordering, as the listing of that
    // deck alone would show it.
    adjusted = adjust_with(base_deck, model, {.covariance_cliques = listing_cliques(true)});
  }
  if (adjusted) {
    out.cleaned_summary = summary_of(*adjusted);
    out.cleaned_deck = std::move(base_deck);
    out.cleaned = std::move(adjusted);
  }
  return out;
}

}  // namespace inertc
