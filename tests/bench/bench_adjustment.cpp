// Processor time and peak memory of one adjustment of data/arizona.dat (target: at most
// 5 ms of processor time; it was 20 ms when the whole program was first timed). The deck
// is read once; the adjustment is repeated and timed with std::clock (processor time of the
// process); peak resident memory from getrusage. Then an allocation study's kind of
// adjustment (no per-observation statistics), with and without the ordering's profile figures
// (AdjustmentOptions::ordering_figures), interleaved: what a study saves by printing no section 3
// for its schemes.
//
// Usage: bench_adjustment [repetitions, default 50]. Exit status 1 when the median exceeds the
// target, so that `ctest --preset bench` shows a regression.

#include <sys/resource.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"

namespace {

constexpr double kTargetMs = 5.0;

double median_of(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

double processor_ms() {
  return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

long peak_resident_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  const int repetitions = argc > 1 ? std::max(1, std::stoi(argv[1])) : 50;
  std::ifstream in(INERTC_DATA_DIR "/arizona.dat");
  std::stringstream text;
  text << in.rdbuf();
  const inertc::Deck deck = inertc::read_deck(text.str());
  const long before = peak_resident_kib();

  std::vector<double> times;
  int unknowns = 0, iterations = 0;
  long factor = 0;
  for (int k = 0; k < repetitions; ++k) {
    const double start = processor_ms();
    const inertc::AdjustmentResult result = inertc::adjust(deck);
    times.push_back(processor_ms() - start);
    unknowns = result.unknown_count();
    iterations = static_cast<int>(result.iterations.size());
    factor = result.ordering_report.factor_nonzeros;
  }
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  std::cout << "adjustment of data/arizona.dat (" << unknowns << " unknowns, " << iterations
            << " iterations, factor " << factor << " non-zeros), " << repetitions
            << " repetitions\n"
            << "processor time per adjustment: min " << times.front() << " ms, median " << median
            << " ms, max " << times.back() << " ms (target " << kTargetMs << " ms)\n"
            << "peak resident memory: " << peak_resident_kib() << " KiB (" << before
            << " KiB after reading the deck)\n";

  std::vector<double> with_figures, without_figures;
  for (int k = 0; k < repetitions; ++k)
    for (const bool figures : {true, false}) {
      inertc::AdjustmentOptions options;
      options.observation_statistics = false;
      options.ordering_figures = figures;
      const double start = processor_ms();
      const inertc::AdjustmentResult result = inertc::adjust(deck, options);
      (figures ? with_figures : without_figures).push_back(processor_ms() - start);
    }
  const double with_ms = median_of(with_figures), without_ms = median_of(without_figures);
  std::cout << "a study scheme's adjustment (no observation statistics): median " << with_ms
            << " ms with the ordering's profile figures, " << without_ms << " ms without ("
            << 100.0 * (with_ms - without_ms) / with_ms << " % for the figures)\n";
  return median <= kTargetMs ? 0 : 1;
}
