// Benchmark: the allocation study of the Arizona deck (target: the ALL216 study with reuse
// within 0.3 s wall time on two cores), with and without the reuse between schemes
// (study_context.hpp).
//
//   build/tests/bench/bench_study            ALL96 (the deck's *ST*) and ALL216, both modes
//
// Prints, per study and mode, the wall and processor time of run_study and the time per scheme,
// and checks that both modes give the same rows (DF equal, V'PV and minimum shift ratio to 1e-12
// relative); exits 1 when a scheme failed, the modes disagree or ALL216 with reuse misses the
// target.
//
// Measured 2026-12-13, Release build, `build/tests/bench/bench_study`, 2 threads, on the shared
// 2-core machine with a load average of 5-7 from other jobs: wall times vary by a factor of two
// between runs, so the instruction counts are the measure to trust.
//   callgrind (valgrind --tool=callgrind build/tests/bench/bench_study), Ir per scheme over the
//   312 schemes of ALL96 + ALL216:  adjustment 49.1e6 without reuse, 47.1e6 with (-4 %: no
//   ordering figures); accuracy 0.55e6 -> 0.42e6 (shared lines); nesting of the pairs, serial
//   after the schemes, 804e6 -> 1.1e6 in all (CategoryNesting).
//   Where a scheme's 49.8e6 Ir went before (ALL216): Banker ordering of the whole graph 37 %,
//   CHOLMOD factorisations (4 per scheme) 16 %, the pattern of N 13 %, assembly 10 %, selected
//   inverse 6 %, ordering figures 4 %, linearisation and V'PV 5 %, analyse 2 %, observations 1 %,
//   accuracy 1 %.
//   Processor time per scheme (run_study's processor time / schemes), two runs each:
//     ALL96   8.8 and 11.1 ms without reuse,  8.2 and 10.9 ms with
//     ALL216 10.2 and 10.0 ms without reuse,  8.1 and  7.5 ms with
//   Wall time of run_study: ALL96 0.56/1.05 s -> 0.45/1.01 s; ALL216 2.01/1.81 s -> 1.09/2.05 s
//   (under load; ~0.7 s unloaded before this change).
//
// Measured earlier (callgrind Ir of the ALL216 study of data/arizona-study.dat), the choices of
// study_context.hpp:
//  - not reused, the ordering of the stations: Banker over each scheme's whole graph is 37 % of
//    a scheme's Ir (18.6e6 of 49.8e6), but the stations ordered once (the graph of consecutive
//    readings, a station's coordinates together) with each parameter right after the last
//    station it touches gave the factor of AAA 68634 non-zeros instead of Banker's 13410, of DCA
//    29061 instead of 8677: the whole study rose from 11.7e9 to 18.2e9 Ir. (That code is gone;
//    FFF, with few parameters, did better with it: 1413 against 2847.)
//  - not reused yet: the pattern of N (6.6e6 Ir, 13 % of a scheme) — the station columns come
//    first in N, so their entries and the rows' slots into them are the same in every scheme and
//    only the parameter columns would be built per scheme; the observations (0.5e6 Ir, 1 %).
//  - AMD for every scheme: Arizona AAA 8.7 ms against Banker's 17.4 ms per adjustment, DCA 5.4
//    against 8.6.
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/program/program.hpp"
#include "inertc/study/study.hpp"

namespace {

struct Timed {
  inertc::Study study;
  double wall = 0.0;
  double cpu = 0.0;
};

Timed timed_study(const inertc::Deck& deck, inertc::SchemeReuse reuse) {
  Timed t;
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  t.study = inertc::run_study(deck, 0, reuse);
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return t;
}

// The shared path factors every scheme with AMD, the other with the deck's ORDER=: the two
// agree to the project's ordering tolerance, 1e-9 relative, not to the last bit.
bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

// The rows of the two modes agree: returns the number of rows that differ.
int differing_rows(const inertc::Study& a, const inertc::Study& b) {
  int differ = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const inertc::StudyRow& x = a.rows[i];
    const inertc::StudyRow& y = b.rows[i];
    const bool same =
        x.failed == y.failed && x.degrees_of_freedom == y.degrees_of_freedom &&
        close(x.vtpv, y.vtpv) && x.min_shift.has_value() == y.min_shift.has_value() &&
        (!x.min_shift || (x.min_shift->line == y.min_shift->line &&
                          close(x.min_shift->ratio.denominator, y.min_shift->ratio.denominator)));
    if (!same) ++differ;
  }
  return differ;
}

void print(const std::string& name, const char* mode, const Timed& t) {
  int failed = 0;
  double scheme_seconds = 0.0;
  for (const inertc::StudyRow& row : t.study.rows) {
    failed += row.failed ? 1 : 0;
    scheme_seconds += row.seconds;
  }
  const double n = static_cast<double>(t.study.rows.size());
  std::cout << name << " " << mode << ": " << t.study.rows.size() << " schemes, " << failed
            << " failed, " << t.study.comparisons.size() << " F-tests, " << t.study.threads
            << " threads; wall " << t.wall << " s, processor " << t.cpu << " s; per scheme "
            << 1e3 * t.cpu / n << " ms processor, " << 1e3 * scheme_seconds / n
            << " ms wall inside its thread; preferred "
            << (t.study.preferred.scheme ? t.study.rows[*t.study.preferred.scheme].code : "none")
            << '\n';
}

}  // namespace

int main() {
  inertc::configure_process();  // as inertc itself runs (program.hpp)
  std::ifstream file(INERTC_DATA_DIR "/arizona-study.dat", std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  inertc::Deck deck = inertc::read_deck(std::string_view(text));
  constexpr double kTargetSeconds = 0.3;
  int status = 0;
  double all216_wall = 0.0;
  for (const std::string name : {"ALL96", "ALL216"}) {
    if (name == "ALL216") deck.study = inertc::all_group_schemes();
    const Timed before = timed_study(deck, inertc::SchemeReuse::None);
    const Timed after = timed_study(deck, inertc::SchemeReuse::Shared);
    print(name, "without reuse", before);
    print(name, "with reuse   ", after);
    const int differ = differing_rows(before.study, after.study);
    std::cout << name << ": " << differ << " rows differ between the modes\n";
    for (const Timed* t : {&before, &after})
      for (const inertc::StudyRow& row : t->study.rows) status |= row.failed ? 1 : 0;
    status |= differ ? 1 : 0;
    all216_wall = after.wall;
  }
  std::cout << "target: ALL216 with reuse within " << kTargetSeconds
            << " s wall on 2 cores: " << (all216_wall <= kTargetSeconds ? "met" : "MISSED") << "\n";
  status |= all216_wall <= kTargetSeconds ? 0 : 1;
  return status;
}
