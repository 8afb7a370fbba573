// Benchmark: the allocation study of the Arizona deck (issue 6: the ALL216 study under 1 s wall
// time on two cores), with and without the reuse between schemes (study_context.hpp).
//
//   build/tests/bench/bench_study            ALL96 (the deck's *ST*) and ALL216, both modes
//
// Prints, per study and mode, the wall and processor time of run_study and the time per scheme,
// and checks that both modes give the same rows (DF equal, V'PV and minimum shift ratio to 1e-12
// relative); exits 1 when a scheme failed or the modes disagree.
//
// Measured 2026-12-13 on the shared 2-core machine (load average 4-5 from other jobs, so the
// wall times vary by +-50 % between runs; the instruction counts are the stable measure):
//   callgrind Ir of the ALL216 schemes' adjustments (adjust_scheme, all 216):
//     before 10.77e9 (49.8e6 per scheme), after: see the report in the commit message.
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "inertc/deck_reader.hpp"
#include "inertc/study.hpp"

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

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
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
  std::ifstream file(INERTC_DATA_DIR "/arizona-study.dat", std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  inertc::Deck deck = inertc::read_deck(std::string_view(text));
  int status = 0;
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
  }
  std::cout << "target: ALL216 under 1 s wall on 2 cores\n";
  return status;
}
