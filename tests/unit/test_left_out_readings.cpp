// A reading left out of an adjustment and tested back in (left_out_readings.hpp). The second
// method is the reading's own test in the adjustment with it (reading_tests.hpp), which
// exists wherever that adjustment converges: for a blunder of metres the two must agree to
// the linearisation's precision, since both are the same likelihood ratio test, one at the
// solution with the reading, the other one Gauss-Newton step from the solution without it.

#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/left_out_readings.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using inertc::test::arizona_deck;

namespace {

// Moves reading `ref` by metres north, east, up.
void plant_blunder(Deck& deck, ReadingRef ref, double north, double east, double up) {
  Reading& r = deck.network.legs.at(ref.leg).readings.at(ref.reading);
  r.latitude += north / deck.ellipsoid.meridian_radius(r.latitude);
  r.longitude += east / (deck.ellipsoid.prime_vertical_radius(r.latitude) * std::cos(r.latitude));
  r.elevation += up;
}

const ReadingTest& test_of(const ReadingTests& tests, ReadingRef ref) {
  for (const ReadingTest& t : tests.readings)
    if (t.ref == ref) return t;
  FAIL("no test of the reading");
  return tests.readings.front();
}

}  // namespace

TEST_CASE("A reading tested back in has the test it has in the adjustment with it",
          "[left_out][quality]") {
  const BMethodLevels levels = b_method(0.001, 0.80, 3);
  // A reading inside a leg (two differences), the first of a leg (one difference, and the
  // leg's time origin), with a blunder of metres, and one without a blunder.
  struct Case {
    ReadingRef ref;
    Eigen::Vector3d blunder;
  };
  const Case cases[] = {
      {{4, 2}, {2.0, -1.5, 0.8}}, {{9, 0}, {0.0, 1.2, -1.0}}, {{6, 3}, {0, 0, 0}}};
  for (const Case& c : cases) {
    CAPTURE(c.ref.leg, c.ref.reading);
    Deck deck = arizona_deck();
    plant_blunder(deck, c.ref, c.blunder[0], c.blunder[1], c.blunder[2]);
    const AdjustmentResult with = adjust(deck);
    REQUIRE(with.converged);
    const ReadingTests tests = test_readings(deck, with, levels);
    const ReadingTest& own = test_of(tests, c.ref);
    REQUIRE(own.testable);

    const AdjustmentResult without = adjust(without_reading(deck, c.ref));
    REQUIRE(without.converged);
    const ReadingTest back = test_left_out_reading(deck, c.ref, without.values, levels);
    REQUIRE(back.testable);
    CHECK(back.line == own.line);
    CHECK(back.ssn == own.ssn);
    // The same statistic, blunder and MDB; a planted blunder is found at its size.
    CHECK(back.statistic == Approx(own.statistic).epsilon(1e-4).margin(1e-4));
    CHECK((back.blunder - own.blunder).norm() < 1e-4);
    CHECK(back.mdb == Approx(own.mdb).epsilon(1e-6));
    CHECK(back.rejected == own.rejected);
    if (c.blunder.norm() > 0) CHECK((back.blunder - c.blunder).norm() < 0.3);
  }
}

TEST_CASE("A reading typed with another station's number tests back in as a blunder",
          "[left_out][quality]") {
  // Line 40 of data/arizona.dat reads station 1005; with 1006, 6.2 km away, the adjustment
  // with it does not converge, so there is no test of it but this one.
  Deck deck = arizona_deck();
  const std::vector<ReadingRef> refs = readings_on_lines(deck, {40});
  REQUIRE(refs.size() == 1);
  Reading& r = deck.network.legs[refs[0].leg].readings[refs[0].reading];
  REQUIRE(r.ssn == 1005);
  r.ssn = 1006;
  REQUIRE_FALSE(adjust(deck).converged);

  const Deck without = without_readings(deck, refs);
  const AdjustmentResult a = adjust(without);
  REQUIRE(a.converged);
  const BMethodLevels levels = b_method(0.001, 0.80, 3);
  const ReadingTest back = test_left_out_reading(deck, refs[0], a.values, levels);
  REQUIRE(back.testable);
  CHECK(back.rejected);
  CHECK(back.line == 40);
  CHECK(back.ssn == 1006);
  // The estimated blunder is about the distance from 1006 to where the leg read 1005.
  CHECK(back.blunder.norm() > 5000.0);
  CHECK(back.blunder.norm() < 7500.0);
}

TEST_CASE("Readings are found by line and left out together", "[left_out][quality]") {
  const Deck deck = arizona_deck();
  const std::vector<ReadingRef> refs = readings_on_lines(deck, {40, 1, 0, 41});
  REQUIRE(refs.size() == 2);  // line 1 is the title; no reading has line 0 in a deck read
  const Deck without = without_readings(deck, refs);
  std::size_t before = 0, after = 0;
  for (const Leg& leg : deck.network.legs) before += leg.readings.size();
  for (const Leg& leg : without.network.legs) after += leg.readings.size();
  CHECK(after == before - 2);
  CHECK(readings_on_lines(without, {40, 41}).empty());
}
