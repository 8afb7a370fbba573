// The robust estimation at the reading (robust_estimation.hpp): the weight functions at known
// statistics against hand-computed values, the first iteration against the reading tests of
// least squares, and the calibration by simulation: on decks with 1-3 blunders of 5-10 MDB
// planted by the simulator in random readings, the readings weighted below 0.1 are exactly the
// planted ones, in >= 90 of 100 decks (about 8 s on one core: the default suite runs all 100).

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <utility>

#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/robust_estimation.hpp"
#include "support/robust_decks.hpp"

using namespace inertc;

TEST_CASE("Robust weights at known statistics", "[robust]") {
  // LSQ weighs nothing; no estimator touches a reading at or below c^2.
  CHECK(robust_weight(Estimator::Lsq, 1e6, 9.0) == 1.0);
  CHECK(robust_weight(Estimator::Huber, 9.0, 9.0) == 1.0);
  CHECK(robust_weight(Estimator::Danish, 9.0, 9.0) == 1.0);
  CHECK(robust_weight(Estimator::Danish, 4.0, 9.0) == 1.0);
  // Huber: c / sqrt(T); c^2 = 9, T = 36: 3 / 6.
  CHECK(robust_weight(Estimator::Huber, 36.0, 9.0) == Approx(0.5).epsilon(1e-15));
  // T = 900: 3 / 30.
  CHECK(robust_weight(Estimator::Huber, 900.0, 9.0) == Approx(0.1).epsilon(1e-15));
  // Danish: exp(1 - T / c^2); c^2 = 10, T = 20: e^-1 = 0.36787944117144233.
  CHECK(robust_weight(Estimator::Danish, 20.0, 10.0) == Approx(0.36787944117144233).epsilon(1e-15));
  // T = 43: e^-3.3 = 0.036883167401240.
  CHECK(robust_weight(Estimator::Danish, 43.0, 10.0) == Approx(0.036883167401240).epsilon(1e-13));
  // Far out, the floor: e^-99 would make the normal equations singular in a reading's station.
  CHECK(robust_weight(Estimator::Danish, 1000.0, 10.0) == kRobustWeightFloor);
  // Continuous at c^2 from above.
  CHECK(robust_weight(Estimator::Danish, 10.0 * (1 + 1e-9), 10.0) == Approx(1.0));
  CHECK(robust_weight(Estimator::Huber, 10.0 * (1 + 1e-9), 10.0) == Approx(1.0));
}

TEST_CASE("The first robust iteration tests the least squares adjustment itself", "[robust]") {
  const test::RobustDeck planted = test::robust_deck(7, 1);
  const AdjustmentResult lsq = adjust(planted.deck);
  const Cofactors cofactors = reading_cofactors(lsq);
  const LevelledReadingTests levelled = test_readings_at_deck_level(planted.deck, lsq, cofactors);
  const RobustResult robust =
      robust_estimate(planted.deck, lsq, Estimator::Danish, levelled.tests.levels);
  REQUIRE(robust.iterations.size() >= 2);
  CHECK(robust.iterations.front().vtpv == Approx(lsq.vtpv).epsilon(1e-12));
  CHECK(robust.critical == levelled.tests.levels.critical_q);
  CHECK(robust.tested == levelled.tests.testable_count());
  // The first iteration down-weights among the readings least squares rejects: all but the
  // neighbours of a larger one (robust_estimation.cpp).
  const int rejected = levelled.tests.rejected_count();
  CHECK(robust.iterations.front().down_weighted >= 1);
  CHECK(robust.iterations.front().down_weighted <= rejected);
  CHECK(robust.converged);
  // The planted reading ends below 0.1 with its blunder estimated near what was planted.
  REQUIRE_FALSE(robust.readings.empty());
  const auto& truth = planted.truth.blunders.front();
  bool found = false;
  for (const RobustReading& r : robust.readings) {
    if (r.line != truth.line) continue;
    found = true;
    CHECK(r.weight < 0.1);
    for (int k = 0; k < 3; ++k) CHECK(std::abs(r.blunder[k] - truth.metres[k]) < 0.5);
  }
  CHECK(found);
  // HUBER bounds the influence without removing the reading: its weight stays above Danish's.
  const RobustResult huber =
      robust_estimate(planted.deck, lsq, Estimator::Huber, levelled.tests.levels);
  CHECK(huber.converged);
  for (const RobustReading& r : huber.readings)
    if (r.line == truth.line) CHECK(r.weight > 0.05);
  // LSQ makes nothing.
  CHECK(
      robust_estimate(planted.deck, lsq, Estimator::Lsq, levelled.tests.levels).iterations.empty());
}

TEST_CASE("Robust: 1-3 blunders of 5-10 MDB are exactly the readings below 0.1 in >= 90 of 100",
          "[robust][calibration]") {
  int exact = 0;
  int converged = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const test::RobustOutcome outcome = test::robust_outcome(seed);
    exact += outcome.exact ? 1 : 0;
    converged += outcome.converged ? 1 : 0;
    if (!outcome.exact)
      WARN("seed " << seed << ": planted " << outcome.planted << ", below 0.1 " << outcome.below);
  }
  INFO("exact in " << exact << " of 100, converged in " << converged);
  CHECK(exact >= 90);
  CHECK(converged >= 95);
}
