// What the benches that time the normal matrix share: the grid course's deck and the
// adjustment's own normal equations at the preliminary values.
#pragma once

#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/simulator/simulator.hpp"
#include "inertc/solve/normal_equations.hpp"
#include "inertc/solve/observation_equations.hpp"

namespace inertc::bench {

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
