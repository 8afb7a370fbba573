// Benchmark: the ALL216 study of the Arizona deck (issue 6: target under 1 s wall time on two
// cores). Prints the wall and processor time of the study and the mean time per scheme.
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "inertc/deck_reader.hpp"
#include "inertc/study.hpp"

int main() {
  std::ifstream file(INERTC_DATA_DIR "/arizona-study.dat", std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  inertc::Deck deck = inertc::read_deck(std::string_view(text));
  deck.study = inertc::all_group_schemes();

  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  const inertc::Study study = inertc::run_study(deck);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  double scheme_seconds = 0.0;
  int failed = 0;
  for (const inertc::StudyRow& row : study.rows) {
    scheme_seconds += row.seconds;
    failed += row.failed ? 1 : 0;
  }
  const double n = static_cast<double>(study.rows.size());
  std::cout << "ALL216 study of arizona-study.dat: " << study.rows.size() << " schemes, " << failed
            << " failed, " << study.comparisons.size() << " F-tests, " << study.threads
            << " threads\n"
            << "wall time " << wall << " s (target < 1 s on 2 cores), processor time " << cpu
            << " s\n"
            << "per scheme: " << 1e3 * scheme_seconds / n << " ms wall inside its thread, "
            << 1e3 * cpu / n << " ms processor\n"
            << "preferred: "
            << (study.preferred.scheme ? study.rows[*study.preferred.scheme].code : "none") << '\n';
  return failed == 0 ? 0 : 1;
}
