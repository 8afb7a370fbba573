// Allocation search throughput on the Arizona deck (data/arizona-study.dat): schemes screened
// per processor second by the tree walk (allocation_search.hpp), and the processor time of a
// SEARCH. Targets: >= 10,000 schemes per second (the 6^9 space in under 20 minutes on two
// cores), SEARCH under 5 s. Processor time is measured, the machine being shared; the first
// argument, if any, is the number of schemes to screen (default 600,000).

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/study/allocation_search.hpp"

using namespace inertc;

namespace {

double cpu() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  std::ifstream in(INERTC_DATA_DIR "/arizona-study.dat", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const Deck deck = read_deck(text.str());
  const AdjustmentResult main = adjust(deck);
  const std::vector<double> stations(main.values.data(),
                                     main.values.data() + main.unknowns.station_unknowns());
  double t0 = cpu();
  const AllocationScreen screen(deck, stations);
  const double setup = cpu() - t0;

  const std::uint64_t count = argc > 1 ? std::stoull(argv[1]) : 600000;
  // A slice from the middle of the space: every category's letters vary within it.
  const SearchSlice slice{kSearchSpaceSize / 2, kSearchSpaceSize / 2 + count};
  std::uint64_t seen = 0;
  double sum = 0.0;
  t0 = cpu();
  screen.screen_all(slice, [&](const ScreenedScheme& s) {
    ++seen;
    if (!s.singular) sum += s.vtpv;
  });
  const double walk = cpu() - t0;
  const double rate = static_cast<double>(seen) / walk;

  SearchRequest request;
  request.mode = SearchMode::Search;
  request.exact = 0;
  t0 = cpu();
  const AllocationSearch search = run_allocation_search(deck, screen, request);
  const double stepwise = cpu() - t0;

  std::printf("reduced system: %.3f s processor\n", setup);
  std::printf(
      "screened %llu schemes in %.3f s processor: %.0f schemes/s on one core "
      "(checksum %.6e)\n",
      static_cast<unsigned long long>(seen), walk, rate, sum);
  std::printf("6^9 on two cores at this rate: %.1f minutes\n",
              static_cast<double>(kSearchSpaceSize) / rate / 2.0 / 60.0);
  std::printf("SEARCH: %.3f s processor, %llu schemes, best %s\n", stepwise,
              static_cast<unsigned long long>(search.schemes_screened),
              search.ranking[*search.best].code.c_str());
  const bool ok = rate >= 10000.0 / 2.0 && stepwise < 5.0;  // 10,000/s on two cores
  std::printf("%s\n", ok ? "targets met" : "TARGETS MISSED");
  return ok ? 0 : 1;
}
