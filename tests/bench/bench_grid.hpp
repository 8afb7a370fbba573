// What the benches that time the normal matrix share: the grid course's deck and the
// adjustment's own normal equations at the preliminary values.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/observation_equations.hpp"

namespace inertc::bench {

/// The grids a bench is asked for: its arguments as numbers of lines (at least 2 each), else
/// `defaults`.
inline std::vector<int> grid_lines(int argc, char** argv, std::vector<int> defaults) {
  std::vector<int> lines;
  for (int a = 1; a < argc; ++a) lines.push_back(std::max(2, std::atoi(argv[a])));
  return lines.empty() ? defaults : lines;
}

/// Wall seconds since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The peak resident memory of this process so far, MiB.
inline long peak_resident_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;  // KiB on Linux
}

/// The first line of a grid bench's table: the course and the thread setting it ran with.
inline std::string grid_bench_heading() {
  const char* threads = std::getenv("OMP_NUM_THREADS");
  return std::string("grid course, scheme AAA, ordered by AMD; OMP_NUM_THREADS=") +
         (threads ? threads : "(unset: one)") + "\n";
}

/// The grid course of `lines` x `lines` stations, scheme AAA, seed 1
/// (`inertc-sim --course grid --lines N --scheme AAA`).
inline Deck grid(int lines) {
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = lines;
  options.seed = 1;
  options.deck_scheme = "AAA";
  return simulate(options).deck;
}

/// The deck's normal equations (eq. 3.7) linearised at its preliminary values, scaled as the
/// adjustment scales them.
inline NormalEquations preliminary_normal_equations(const Deck& deck, const UnknownIndex& index) {
  const std::vector<Observation> obs = observations(deck, index);
  NormalEquations normal(obs, index.size());
  const Eigen::VectorXd x = initial_values(deck.network, index);
  std::vector<double> weights;
  for (const Observation& o : obs) weights.push_back(weight(o, deck.options.variance));
  const LinearisedSystem system = linearised_system(obs, std::move(weights), x);
  normal.assemble(system.rows, system.weights, system.misclosures);
  return normal;
}

}  // namespace inertc::bench
