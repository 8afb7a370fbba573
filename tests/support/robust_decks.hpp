#pragma once
// The decks of the robust estimation's calibration (tests/unit/test_robust_estimation.cpp):
// simulated Arizona decks (DCA, free network, the simulator's
// noise) with 1-3 blunders of 5-10 MDB each, planted by the simulator in distinct random
// testable readings along each reading's least detectable direction, and the outcome of
// ESTIMATOR=DANISH on them at the deck's own level (SNOOPLEVEL=FAMILY).

#include <cstdint>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/robust_estimation.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"

namespace inertc::test {

struct RobustDeck {
  Deck deck;
  Truth truth;  ///< the planted blunders, with their deck lines
};

/// The deck of `seed` with `blunders` (1-3) blunders of 5-10 MDB (uniform) in random readings,
/// written as cards and read back, so that the lines are the deck's.
inline RobustDeck robust_deck(std::uint64_t seed, int blunders) {
  SimulationOptions options;
  options.seed = seed;
  options.held = HeldMode::Free;
  options.deck_scheme = "DCA";
  Simulation simulation = simulate(options);
  std::mt19937_64 engine(seed * 7919 + 17);
  std::uniform_real_distribution<double> size(5.0, 10.0);
  std::vector<BlunderRequest> requests(static_cast<std::size_t>(blunders));
  for (BlunderRequest& r : requests) r.mdb_multiple = size(engine);
  plant(simulation, requests, {}, seed);
  std::ostringstream cards;
  write_deck(simulation.deck, cards);
  RobustDeck out{read_deck(cards.str()), std::move(simulation.truth)};
  record_deck_lines(out.truth, out.deck);
  return out;
}

struct RobustOutcome {
  bool exact = false;  ///< the readings below 0.1 are the planted ones, no more, no fewer
  bool converged = false;
  std::string planted;  ///< their deck lines, for the message of a failure
  std::string below;
  int iterations = 0;
};

/// DANISH on the deck of `seed` with 1 + seed % 3 blunders.
inline RobustOutcome robust_outcome(std::uint64_t seed) {
  const RobustDeck planted = robust_deck(seed, 1 + static_cast<int>(seed % 3));
  const AdjustmentResult lsq = adjust(planted.deck);
  const Cofactors cofactors = reading_cofactors(lsq);
  const LevelledReadingTests levelled = test_readings_at_deck_level(planted.deck, lsq, cofactors);
  const RobustResult robust =
      robust_estimate(planted.deck, lsq, Estimator::Danish, levelled.tests.levels);
  std::set<int> truth;
  std::set<int> below;
  RobustOutcome out;
  for (const PlantedBlunder& b : planted.truth.blunders) {
    truth.insert(b.line);
    out.planted += std::to_string(b.line) + " ";
  }
  for (const RobustReading& r : robust.readings)
    if (r.weight < 0.1) {
      below.insert(r.line);
      out.below += std::to_string(r.line) + " ";
    }
  out.exact = truth == below;
  out.converged = robust.converged;
  out.iterations = static_cast<int>(robust.iterations.size());
  return out;
}

}  // namespace inertc::test
