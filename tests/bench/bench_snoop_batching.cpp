// What several removals in one snooping round could save while keeping the suspects, their
// order and their statistics of one removal a round (SnoopRounds::Updated). For grids with
// blunders of 10 MDB planted far apart it prints, per suspect b_j (j >= 2, found in round j):
//  - whether its round was predicted by the low-rank update or adjusted (the prediction's
//    nonlinearity above the rounds' 1e-4 standard errors);
//  - the relative difference between its T_q in round j and in round 1 (before any removal):
//    what a round that took b_j together with b_1 .. b_j-1, with the statistic it had when the
//    round began, would report wrongly;
//  - the relative difference between its T_q in round j and the update's prediction from the
//    first adjustment of the deck without b_1 .. b_j-1 (RemovalUpdate, as a batched round
//    would predict it without adjusting), that prediction's nonlinearity, and whether the
//    prediction's largest T_q is b_j's (the order of one removal a round kept);
// Then the processor time of one removal a round, split into the rounds the update predicted
// (what several removals a round could save at most: all but one of their tests) and the
// rounds that adjusted again (an adjustment, a factor with its selected inverse, the tests);
// and the rounds, adjustments and time of several removals a round (SnoopRounds::Batched, the
// default), whether it names the same suspects in the same order, and its largest relative
// difference of T_q from one removal a round's.
//
// Usage: bench_snoop_batching [grid lines, default 24] [blunders, default 12] [*AS* scheme,
// default AAA]. With blunders 0 and scheme NONE the grid's truth scheme DCA is left unmodelled
// (inertc-sim --truth-scheme DCA --scheme NONE): suspects everywhere, every round predicted.
// Exit status 0.

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/program/program.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/removal_update.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"

namespace {

double processor_ms() {
  return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Where reading `ref` of the given deck stands once the readings `gone` (of the given deck)
// are removed: earlier readings of its leg that went move it forward.
inertc::ReadingRef shifted(inertc::ReadingRef ref, const std::vector<inertc::ReadingRef>& gone) {
  std::size_t before = 0;
  for (const inertc::ReadingRef& g : gone)
    if (g.leg == ref.leg && g.reading < ref.reading) ++before;
  return {ref.leg, ref.reading - before};
}

const inertc::ReadingTest* test_of(const inertc::ReadingTests& tests, inertc::ReadingRef ref) {
  for (const inertc::ReadingTest& t : tests.readings)
    if (t.ref == ref) return &t;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();
  const int lines = argc > 1 ? std::max(6, std::stoi(argv[1])) : 24;
  const int count = argc > 2 ? std::max(0, std::stoi(argv[2])) : 12;
  inertc::SimulationOptions options;
  options.course = "grid";
  options.grid_lines = lines;
  options.seed = 5;
  // NONE as inertc-sim spells it: no category estimated (nine dashes on the *AS* card).
  const std::string scheme = argc > 3 ? argv[3] : "AAA";
  options.deck_scheme = scheme == "NONE" ? std::string(9, '-') : scheme;
  inertc::Simulation simulation = inertc::simulate(options);
  std::vector<inertc::BlunderRequest> blunders(static_cast<std::size_t>(count));
  for (inertc::BlunderRequest& b : blunders) b.mdb_multiple = 10.0;
  inertc::plant(simulation, blunders, {}, 7);
  const inertc::Deck& deck = simulation.deck;

  const double started = processor_ms();
  const inertc::AdjustmentResult result = inertc::adjust_with(deck, {});
  const double adjusted_ms = processor_ms() - started;
  // The rounds' phases: "data snooping round k" begins a round, "data snooping: the
  // adjustment ..." says that it (or the end of the rounds) adjusts.
  double mark = processor_ms(), predicted_ms = 0.0, adjusted_rounds_ms = 0.0;
  bool adjusting = false;
  int predicted_rounds = 0, adjusted_rounds = 0;
  const auto close_round = [&] {
    const double now = processor_ms();
    (adjusting ? adjusted_rounds_ms : predicted_ms) += now - mark;
    ++(adjusting ? adjusted_rounds : predicted_rounds);
    mark = now;
    adjusting = false;
  };
  bool in_rounds = false;
  const inertc::ProgressSink progress = [&](const std::string& phase) {
    if (phase.rfind("data snooping round", 0) == 0) {
      if (in_rounds) close_round();
      in_rounds = true;
      mark = processor_ms();
    } else if (phase.rfind("data snooping: the adjustment", 0) == 0) {
      adjusting = true;
    }
  };
  const inertc::SnoopingResult singly =
      inertc::snoop(deck, result, {}, inertc::SnoopRounds::Updated, progress);
  if (in_rounds) close_round();
  const double snoop_ms = processor_ms() - started - adjusted_ms;
  std::cout << "grid " << lines << "x" << lines << " (seed 5, " << scheme << "), " << count
            << " blunders of 10 MDB (seed 7): adjustment " << adjusted_ms << " ms, snooping "
            << snoop_ms << " ms: " << singly.suspects.size() << " suspects, one a round; "
            << singly.adjustments << " adjustments\n"
            << "  rounds predicted by the update: " << predicted_rounds << ", " << predicted_ms
            << " ms; rounds that adjusted again: " << adjusted_rounds << ", " << adjusted_rounds_ms
            << " ms (the last round's includes the cleaned deck's)\n";

  // The default, several removals a round where the readings do not interact.
  const double batched_started = processor_ms();
  const inertc::SnoopingResult batched =
      inertc::snoop(deck, result, {}, inertc::SnoopRounds::Batched);
  const double batched_ms = processor_ms() - batched_started;
  bool same = batched.suspects.size() == singly.suspects.size();
  double batched_worst = 0.0;
  for (std::size_t j = 0; same && j < batched.suspects.size(); ++j) {
    same = batched.suspects[j].line == singly.suspects[j].line;
    batched_worst =
        std::max(batched_worst,
                 std::abs(batched.suspects[j].statistic / singly.suspects[j].statistic - 1.0));
  }
  const int batched_rounds = batched.suspects.empty() ? 0 : batched.suspects.back().round;
  std::cout << "  several removals a round (SnoopRounds::Batched): " << batched_ms << " ms, "
            << batched.suspects.size() << " suspects in " << batched_rounds << " rounds, "
            << batched.adjustments
            << " adjustments; the same suspects in the same order: " << (same ? "yes" : "NO")
            << ", T_q to " << batched_worst << " relative\n";

  // The update from the first adjustment, predicting the deck without b_1 .. b_j-1 for each j.
  const inertc::Cofactors cofactors = inertc::reading_cofactors(result);
  const inertc::RemovalUpdate update(deck, result, cofactors, {});
  const inertc::BMethodLevels levels = singly.level.in_force;
  std::vector<inertc::ReadingRef> gone;
  double worst_start = 0.0, worst_update = 0.0, predicting_ms = 0.0;
  std::size_t kept_order = 0;
  std::cout << std::setw(4) << "j" << std::setw(8) << "leg" << std::setw(10) << "T_q"
            << std::setw(14) << "vs round 1" << std::setw(14) << "vs update" << std::setw(14)
            << "nonlinearity" << std::setw(16) << "rank in round 1" << std::setw(10) << "largest\n";
  // The first 40 suspects (on the DCA deck the rounds name hundreds).
  const std::size_t shown = std::min<std::size_t>(singly.suspects.size(), 40);
  for (std::size_t j = 0; j < shown; ++j) {
    const inertc::Suspect& s = singly.suspects[j];
    const inertc::ReadingTest* first = test_of(singly.tests, s.ref);
    // Its rank among the round-1 statistics: j + 1 when the rounds take the readings in the
    // order they had before any removal.
    std::size_t rank = 1;
    if (first)
      for (const inertc::ReadingTest& t : singly.tests.readings)
        rank += t.testable && t.statistic > first->statistic;
    const double start = first ? std::abs(first->statistic / s.statistic - 1.0) : NAN;
    double predicted = NAN, nonlinearity = NAN;
    bool largest = j == 0;
    if (j > 0) {
      const double before = processor_ms();
      const std::optional<inertc::RemovalUpdate::Prediction> p =
          update(inertc::without_readings(deck, gone), levels);
      predicting_ms += processor_ms() - before;
      if (p) {
        nonlinearity = p->nonlinearity;
        const inertc::ReadingRef here = shifted(s.ref, gone);
        if (const inertc::ReadingTest* t = test_of(p->tests, here))
          predicted = std::abs(t->statistic / s.statistic - 1.0);
        const inertc::ReadingTest* top = nullptr;
        for (const inertc::ReadingTest& t : p->tests.readings)
          if (t.testable && (!top || t.statistic > top->statistic)) top = &t;
        largest = top && top->ref == here;
      }
      worst_start = std::max(worst_start, start);
      worst_update = std::max(worst_update, predicted);
    }
    std::cout << std::setw(4) << j + 1 << std::setw(8) << s.leg_number << std::setw(10)
              << std::fixed << std::setprecision(1) << s.statistic << std::scientific
              << std::setprecision(2) << std::setw(14) << start << std::setw(14) << predicted
              << std::setw(14) << nonlinearity << std::defaultfloat << std::setw(16) << rank
              << std::setw(10) << (largest ? "yes" : "NO") << '\n';
    kept_order += largest;
    gone.push_back(s.ref);
  }
  std::cout << "largest relative difference of a suspect's T_q from one removal a round's: "
            << "with the round-1 statistic " << worst_start << ", with the update's prediction "
            << worst_update << "; the update's predictions took " << predicting_ms << " ms for "
            << shown - 1 << " rounds, and their largest T_q was the next suspect in " << kept_order
            << " of " << shown << '\n';
  return 0;
}
