// Processor time and peak memory of one adjustment of data/arizona.dat (target: at most
// 5 ms of processor time; it was 20 ms when the whole program was first timed). The deck
// is read once; the adjustment is repeated and timed with std::clock (processor time of the
// process); peak resident memory from getrusage.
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

#include "inertc/adjustment.hpp"
#include "inertc/deck_reader.hpp"

namespace {

constexpr double kTargetMs = 5.0;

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
  return median <= kTargetMs ? 0 : 1;
}
