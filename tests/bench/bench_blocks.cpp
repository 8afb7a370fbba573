// The factor at the solution and the reading tests' blocks of Q, by the two methods
// covariance_factor() chooses between (PairMethod): the readings' couplings added to the
// factor's pattern as explicit zeros ("cliques"), or N's own pattern with the pairs off it by
// the Takahashi recurrence along the elimination tree (Cofactors::with_pairs()). For the grid
// course's normal matrix at the preliminary values (scheme AAA), with the cliques a default run
// asks for (listing_cliques(true)), each method: the factor's non-zeros and operations (CHOLMOD's
// analysis), the seconds of the analysis, the factorisation, the selected inverse, the pairs
// off the pattern (recurrence only) and of reading every pair of every reading's coupling, and
// the peak memory. Each grid and method runs in a process of its own (fork), so that each peak
// is its own; BASE MIB is the child's resident size before the analysis (deck and N).
//
// Usage: bench_blocks [LINES...] (default 24 40). OMP_NUM_THREADS sets the BLAS threads, as for
// inertc. Wall times of one run each. Exit status 1 when a child fails.

#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include "../src/solve/selected_inverse.hpp"  // the solve stage's own, timed here
#include "bench_grid.hpp"
#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/program/program.hpp"
#include "inertc/solve/cofactors.hpp"
#include "inertc/solve/covariance_factor.hpp"
#include "inertc/solve/solver.hpp"

using namespace inertc;

namespace {

// One grid by one method, in this (child) process; false on a failed factorisation.
bool measure(int lines, PairMethod method) {
  const Deck deck = bench::grid(lines);
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const std::vector<Observation> obs = observations(deck, index);
  const NormalEquations normal = bench::preliminary_normal_equations(deck, index);
  std::vector<std::vector<int>> cliques = listing_cliques(true)(deck, index, obs);
  std::vector<std::vector<int>> couplings = reading_couplings(obs);
  const long base_mib = bench::peak_resident_mib();

  // As covariance_factor() makes it, each stage timed.
  const bool on_pattern = method == PairMethod::OnPattern;
  auto start = std::chrono::steady_clock::now();
  CholeskySolver solver;
  if (on_pattern)
    solver.analyse(with_cliques(normal.scaled_matrix(), cliques), std::nullopt,
                   CholmodOrdering::Amd);
  else
    solver.analyse(normal.scaled_matrix(), std::nullopt, CholmodOrdering::Amd);
  const double analysis_seconds = bench::seconds_since(start);
  const FactorCost cost = solver.costs().front();
  start = std::chrono::steady_clock::now();
  if (!solver.factorise(normal.scaled_matrix())) return false;
  const double factor_seconds = bench::seconds_since(start);
  start = std::chrono::steady_clock::now();
  Cofactors q(solver.selected_inverse(), normal.scale());
  const double inverse_seconds = bench::seconds_since(start);
  start = std::chrono::steady_clock::now();
  long segments = 0;
  if (!on_pattern) q = q.with_pairs(cliques, &segments);
  const double pairs_seconds = bench::seconds_since(start);
  std::vector<std::vector<int>>().swap(cliques);

  // The reading tests' reads: every pair of every coupling.
  start = std::chrono::steady_clock::now();
  double sum = 0.0;
  for (const std::vector<int>& coupling : couplings)
    for (int a : coupling)
      for (int b : coupling) sum += std::abs(q.at(a, b));
  const double read_seconds = bench::seconds_since(start);
  const double total = analysis_seconds + factor_seconds + inverse_seconds + pairs_seconds;
  std::cout << fmt::format(
                   "{0:>4} x {0:<4} {1:>8} {2:<10} {3:>11.3e} {4:>10.3e} {5:>8.2f} {6:>8.2f} "
                   "{7:>8.2f} {8:>8.2f} {9:>7.3f} {10:>8.2f} {11:>9} {12:>8} {13:>9} {14:>9}\n",
                   lines, index.size(), on_pattern ? "cliques" : "recurrence", cost.nonzeros,
                   cost.flops, analysis_seconds, factor_seconds, inverse_seconds, pairs_seconds,
                   read_seconds, total, bench::peak_resident_mib(), base_mib, q.pairs_beside(),
                   segments)
            << std::flush;
  return std::isfinite(sum);
}

}  // namespace

int main(int argc, char** argv) {
  configure_process();  // as inertc itself runs (program.hpp)
  const std::vector<int> lines = bench::grid_lines(argc, argv, {24, 40});
  std::cout << bench::grid_bench_heading()
            << fmt::format(
                   "{:<11} {:>8} {:<10} {:>11} {:>10} {:>8} {:>8} {:>8} {:>8} {:>7} {:>8} {:>9} "
                   "{:>8} {:>9} {:>9}\n",
                   "grid", "UNKNOWNS", "METHOD", "L NONZEROS", "FLOPS", "ANALYSE", "FACTOR",
                   "SELINV", "PAIRS S", "READ S", "SUM S", "PEAK MIB", "BASE MIB", "BESIDE",
                   "SEGMENTS");
  bool ok = true;
  for (const int n : lines)
    for (const PairMethod method : {PairMethod::OnPattern, PairMethod::Recurrence}) {
      std::cout << std::flush;
      const pid_t child = fork();
      if (child == 0) std::_Exit(measure(n, method) ? 0 : 1);
      int status = 0;
      waitpid(child, &status, 0);
      ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
  return ok ? 0 : 1;
}
