// The floor of an adjustment with covariances on a large network: for the grid course's normal
// matrix (scheme AAA, at the preliminary values, ordered by AMD as ORDER=AUTO takes it on grids),
// the factor's operations (CHOLMOD's analysis), one numeric factorisation, and the selected
// inverse from it made in the factor's storage (selected_inverse.hpp), with their rate,
// one solve with the factor (the refined iterations' step, refined_solve.hpp) and the
// factorisation's time in solves, the
// processor time of the two and the peak memory of the process. Every adjustment with covariances
// makes at least one factorisation and one selected inverse, so their sum bounds the time of a
// whole run from below, whatever else is made faster.
//
// Usage: bench_factor [LINES...] (default 70 100). A grid of N lines has N^2 stations
// (`inertc-sim --course grid --lines N --scheme AAA --seed 1`). The times are wall times, the best
// of three below one second (the machine may be shared), else of one; CPU S is the processor time
// (every thread's) of the factorisation and the selected inverse, the least of the repeats, which a
// loaded machine changes less. OMP_NUM_THREADS sets the BLAS threads, as for inertc. bench_scale
// reads the table's rows. Exit status 1 when a selected inverse takes more than twice its
// factorisation.

#include <fmt/format.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include "../src/solve/selected_inverse.hpp"  // the solve stage's own, timed here
#include "bench_grid.hpp"
#include "inertc/program/program.hpp"
#include "inertc/solve/ordering.hpp"
#include "inertc/solve/solver.hpp"

using namespace inertc;

namespace {

constexpr double kLargestRatio = 2.0;  // selected inverse against factorisation

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double wall = 1e300;
  double cpu = 1e300;
};

// The wall and processor time of one call.
template <typename Work>
Timing time_once(Work&& work) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  work();
  return {bench::seconds_since(start), process_cpu_seconds() - cpu_start};
}

// Prints one grid's line; false when the selected inverse takes more than kLargestRatio times
// the factorisation.
bool measure(int lines) {
  const Deck deck = bench::grid(lines);
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const NormalEquations normal = bench::preliminary_normal_equations(deck, index);
  CholeskySolver solver;
  solver.analyse_cheapest(normal.scaled_matrix(), {CholeskySolver::Candidate{std::nullopt}});
  const FactorCost cost = solver.costs().front();
  // Each repeat factorises and then makes the selected inverse in the factor's own storage, as
  // a run does (covariance_factor()), so the next repeat must factorise again.
  Timing factor, inverse;
  double solve = 1e300;  // one forward and one back substitution: a refined iteration's step
  for (int repeat = 0; repeat < 3 && (repeat == 0 || factor.wall + inverse.wall < 1.0); ++repeat) {
    bool factored = true;
    const Timing f = time_once([&] { factored = solver.factorise(normal.scaled_matrix()); });
    if (!factored) {
      std::cout << fmt::format("{0} x {0}: the factorisation failed\n", lines);
      return false;
    }
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(normal.size());
    const Timing once = time_once([&] { (void)solver.solve(ones); });
    const Timing z = time_once([&] { (void)solver.take_selected_inverse(normal.scaled_matrix()); });
    solve = std::min(solve, once.wall);
    factor = {std::min(factor.wall, f.wall), std::min(factor.cpu, f.cpu)};
    inverse = {std::min(inverse.wall, z.wall), std::min(inverse.cpu, z.cpu)};
  }
  const double factor_seconds = factor.wall;
  const double inverse_seconds = inverse.wall;
  const double ratio = inverse_seconds / factor_seconds;
  std::cout << fmt::format(
                   "{0:>4} x {0:<4} {1:>7} {2:>8} {3:>11.3e} {4:>10.3e} {5:>9.2f} {6:>8.1f} "
                   "{7:>9.2f} {8:>6.2f} {9:>9.2f} {10:>9.2f} {11:>9} {12:>9.4f} {13:>9.1f}\n",
                   lines, deck.network.stations.size(), index.size(), cost.nonzeros, cost.flops,
                   factor_seconds, cost.flops / factor_seconds / 1e9, inverse_seconds, ratio,
                   factor_seconds + inverse_seconds, factor.cpu + inverse.cpu,
                   bench::peak_resident_mib(), solve, factor_seconds / solve)
            << std::flush;
  return ratio <= kLargestRatio;
}

}  // namespace

int main(int argc, char** argv) {
  configure_process();  // as inertc itself runs (program.hpp)
  const std::vector<int> lines = bench::grid_lines(argc, argv, {70, 100});
  std::cout
      << bench::grid_bench_heading()
      << fmt::format(
             "{:<11} {:>7} {:>8} {:>11} {:>10} {:>9} {:>8} {:>9} {:>6} {:>9} {:>9} {:>9} {:>9} "
             "{:>9}\n",
             "grid", "STATNS", "UNKNOWNS", "L NONZEROS", "FLOPS", "FACTOR S", "GFLOP/S", "SELINV S",
             "RATIO", "SUM S", "CPU S", "PEAK MIB", "SOLVE S", "F / SOLVE");
  bool within = true;
  for (const int n : lines) within = measure(n) && within;
  std::cout << fmt::format("target: selected inverse at most {} x its factorisation: {}\n",
                           kLargestRatio, within ? "met" : "missed");
  return within ? 0 : 1;
}
