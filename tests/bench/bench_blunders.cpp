// Processor time of the blunder tests: (1) compute_results() of data/arizona.dat with the default
// SNOOP=REPORT against SNOOP=OFF (target: at most 2x; the tests and the reliability run with
// either, SNOOP=OFF skipping only the snooping rounds, so the comparison that matters is also
// printed: REPORT against the bare adjustment); (2) the reading tests on grid courses of
// growing size, in their two parts: the factorisation with the readings' couplings and its
// selected inverse (reading_cofactors()), which grows as a factorisation does (n^1.5 on a grid,
// whatever the method), and the tests themselves, a fixed amount of work per reading: their
// time per reading must stay flat (linear growth), target: the largest grid's at most 3x the
// smallest's; (3) SNOOPLEVEL=SIMULATED against the default FAMILY on data/arizona.dat (target:
// at most 5x); (4) a clean 70 x 70 grid's results with the default snooping against SNOOP=OFF
// (target: at most 1.3x, and no suspect); (5) that grid with 20 blunders of 10 MDB: exactly
// they are named; (6) that grid with a wrong station number: named first.
//
// Usage: bench_blunders [repetitions, default 10]. Exit status 1 when a target is missed.

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/program/program.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/results/run_results.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"

namespace {

double processor_ms() {
  return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

template <typename F>
double median_ms(int repetitions, F&& f) {
  std::vector<double> times;
  for (int k = 0; k < repetitions; ++k) {
    const double start = processor_ms();
    f();
    times.push_back(processor_ms() - start);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  const int repetitions = argc > 1 ? std::max(1, std::stoi(argv[1])) : 10;
  std::ifstream in(INERTC_DATA_DIR "/arizona.dat");
  std::stringstream text;
  text << in.rdbuf();
  inertc::Deck report = inertc::read_deck(text.str());
  inertc::Deck off = report;
  off.options.snoop = inertc::SnoopMode::Off;
  const double bare = median_ms(repetitions, [&] { (void)inertc::adjust(report); });
  const double t_off = median_ms(repetitions, [&] { (void)inertc::compute_results(off); });
  const double t_report = median_ms(repetitions, [&] { (void)inertc::compute_results(report); });
  std::cout << "data/arizona.dat, median of " << repetitions << ": adjustment " << bare
            << " ms, results with SNOOP=OFF " << t_off << " ms, with SNOOP=REPORT " << t_report
            << " ms: REPORT/OFF " << t_report / t_off << ", REPORT/adjustment " << t_report / bare
            << '\n';
  bool ok = t_report <= 2.0 * t_off;

  // (3) SNOOPLEVEL=SIMULATED against the default FAMILY on the same deck (target: at most 5x):
  // the simulation's solves and tests beside Sidak's closed form.
  inertc::Deck simulated = report;
  simulated.options.snoop_level = inertc::SnoopLevel::Simulated;
  const double t_simulated =
      median_ms(repetitions, [&] { (void)inertc::compute_results(simulated); });
  std::cout << "data/arizona.dat: SNOOPLEVEL=SIMULATED (" << simulated.options.simulations
            << " decks) " << t_simulated << " ms against FAMILY " << t_report
            << " ms: SIMULATED/FAMILY " << t_simulated / t_report << '\n';
  ok = ok && t_simulated <= 5.0 * t_report;

  // (4) A clean 70 x 70 grid (inertc-sim --course grid --lines 70 --seed 5 --scheme AAA): the
  // default snooping at the family-wise level names no suspect, so it costs little more than
  // SNOOP=OFF (target: at most 1.3x; at the per-reading level it was 3.4-3.9x).
  {
    inertc::SimulationOptions options;
    options.course = "grid";
    options.grid_lines = 70;
    options.seed = 5;
    options.deck_scheme = "AAA";
    const inertc::Deck grid = inertc::simulate(options).deck;
    inertc::Deck grid_off = grid;
    grid_off.options.snoop = inertc::SnoopMode::Off;
    const int reps = std::max(1, repetitions / 5);
    std::size_t suspects = 0;
    const double t_grid = median_ms(reps, [&] {
      const inertc::RunResults r = inertc::compute_results(grid);
      suspects = r.blunders.has_value() ? r.blunders->suspects.size() : 0;
    });
    const double t_grid_off = median_ms(reps, [&] { (void)inertc::compute_results(grid_off); });
    std::cout << "grid 70x70 (seed 5, AAA): results with the default snooping " << t_grid << " ms ("
              << suspects << " suspects), with SNOOP=OFF " << t_grid_off << " ms: default/OFF "
              << t_grid / t_grid_off << '\n';
    ok = ok && suspects == 0 && t_grid <= 1.3 * t_grid_off;
  }

  // (5) The same grid with 20 blunders of 10 MDB planted in random readings (seed 7): the
  // snooping names exactly the 20 planted readings, nothing else (the quality-control criterion).
  // (6) And with one reading written with a station number 256 km away (leg 10, reading 5,
  // station 102 for 566): the deck as read diverges; left out and tested back in, it is the
  // first suspect.
  {
    inertc::SimulationOptions options;
    options.course = "grid";
    options.grid_lines = 70;
    options.seed = 5;
    options.deck_scheme = "AAA";
    inertc::Simulation blundered = inertc::simulate(options);
    std::vector<inertc::BlunderRequest> twenty(20);
    for (inertc::BlunderRequest& b : twenty) b.mdb_multiple = 10.0;
    inertc::plant(blundered, twenty, {}, 7);
    const double started = processor_ms();
    const inertc::RunResults r = inertc::compute_results(blundered.deck);
    const double t_blundered = processor_ms() - started;
    std::vector<std::pair<int, int>> planted, named;
    for (const inertc::PlantedBlunder& b : blundered.truth.blunders)
      planted.emplace_back(b.leg, b.reading);
    if (r.blunders.has_value())
      for (const inertc::Suspect& x : r.blunders->suspects)
        named.emplace_back(x.leg_number, static_cast<int>(x.ref.reading) + 1);
    std::sort(planted.begin(), planted.end());
    std::sort(named.begin(), named.end());
    std::size_t found = 0;
    for (const auto& p : planted) found += std::binary_search(named.begin(), named.end(), p);
    std::cout << "grid 70x70 with " << planted.size() << " blunders of 10 MDB: " << named.size()
              << " suspects, " << found << " of them planted, " << t_blundered << " ms\n";
    ok = ok && planted.size() == 20 && found == 20 && named.size() == 20;

    inertc::Simulation typo = inertc::simulate(options);
    inertc::plant(typo, {}, {{10, 5, 102}}, 7);
    // As read from its text, as inertc reads it: the far-reading check names deck lines.
    const inertc::Deck typo_deck = inertc::read_deck(inertc::deck_text(typo.deck));
    const double typo_started = processor_ms();
    const inertc::RunResults t = inertc::compute_results(typo_deck);
    const double t_typo = processor_ms() - typo_started;
    const bool first = t.adjustment.converged && t.blunders.has_value() &&
                       !t.blunders->suspects.empty() && t.blunders->suspects[0].left_out &&
                       t.blunders->suspects[0].leg_number == 10 &&
                       t.blunders->suspects[0].ref.reading == 4;
    std::cout << "grid 70x70 with reading 5 of leg 10 written as station 102: "
              << (first ? "converged without it, named first" : "NOT NAMED FIRST") << ", " << t_typo
              << " ms\n";
    ok = ok && first;
  }

  std::vector<double> per_reading;
  for (int lines : {6, 12, 24, 48}) {
    inertc::SimulationOptions options;
    options.course = "grid";
    options.grid_lines = lines;
    options.deck_scheme = "DCA";
    const inertc::Deck deck = inertc::simulate(options).deck;
    const inertc::AdjustmentResult result =
        inertc::adjust(deck, {.covariance_cliques = inertc::listing_cliques(true)});
    const auto levels = inertc::b_method(0.001, 0.8, 3);
    const int reps = std::max(1, repetitions / (lines >= 48 ? 10 : 3));
    std::optional<inertc::Cofactors> cofactors;
    inertc::CofactorCounters counted;
    const double factor_ms =
        median_ms(reps, [&] { cofactors.emplace(inertc::reading_cofactors(result, &counted)); });
    std::size_t readings = 0;
    const double ms = median_ms(reps, [&] {
      readings = inertc::test_readings(deck, result, *cofactors, levels).readings.size();
    });
    per_reading.push_back(ms / static_cast<double>(readings));
    std::cout << "grid " << lines << "x" << lines << ": " << readings << " readings, "
              << result.unknown_count() << " unknowns: reading cofactors "
              << (counted.factorisations == 0 ? "(the adjustment's own, shared) "
                                              : "(a factorisation and selected inverse) ")
              << factor_ms << " ms, reading tests " << ms << " ms, " << 1000.0 * per_reading.back()
              << " us per reading\n";
  }
  ok = ok && per_reading.back() <= 3.0 * per_reading.front();
  std::cout << (ok ? "targets met" : "TARGET MISSED") << '\n';
  return ok ? 0 : 1;
}
