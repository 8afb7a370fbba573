// Processor time of the blunder tests: (1) compute_results() of data/arizona.dat with the default
// SNOOP=REPORT against SNOOP=OFF (target: at most 2x; the tests and the reliability run with
// either, SNOOP=OFF skipping only the snooping rounds, so the comparison that matters is also
// printed: REPORT against the bare adjustment); (2) the reading tests on grid courses of
// growing size, in their two parts: the factorisation with the readings' couplings and its
// selected inverse (ReadingCofactors), which grows as a factorisation does (n^1.5 on a grid,
// whatever the method), and the tests themselves, a fixed amount of work per reading: their
// time per reading must stay flat (linear growth), target: the largest grid's at most 3x the
// smallest's.
//
// Usage: bench_blunders [repetitions, default 10]. Exit status 1 when a target is missed.

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/results/run_results.hpp"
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

  std::vector<double> per_reading;
  for (int lines : {6, 12, 24, 48}) {
    inertc::SimulationOptions options;
    options.course = "grid";
    options.grid_lines = lines;
    options.deck_scheme = "DCA";
    const inertc::Deck deck = inertc::simulate(options).deck;
    const inertc::AdjustmentResult result = inertc::adjust(deck);
    const auto levels = inertc::b_method(0.001, 0.8, 3);
    const int reps = std::max(1, repetitions / (lines >= 48 ? 10 : 3));
    std::optional<inertc::ReadingCofactors> cofactors;
    const double factor_ms = median_ms(reps, [&] { cofactors.emplace(result); });
    std::size_t readings = 0;
    const double ms = median_ms(reps, [&] {
      readings = inertc::test_readings(deck, result, *cofactors, levels).readings.size();
    });
    per_reading.push_back(ms / static_cast<double>(readings));
    std::cout << "grid " << lines << "x" << lines << ": " << readings << " readings, "
              << result.unknown_count() << " unknowns: reading cofactors "
              << (result.reading_couplings_covered ? "(the adjustment's own, shared) "
                                                   : "(a factorisation and selected inverse) ")
              << factor_ms << " ms, reading tests " << ms << " ms, " << 1000.0 * per_reading.back()
              << " us per reading\n";
  }
  ok = ok && per_reading.back() <= 3.0 * per_reading.front();
  std::cout << (ok ? "targets met" : "TARGET MISSED") << '\n';
  return ok ? 0 : 1;
}
