// A reading left out of an adjustment and tested back in (left_out_readings.hpp). The second
// method is the reading's own test in the adjustment with it (reading_tests.hpp), which
// exists wherever that adjustment converges: for a blunder of metres the two must agree to
// the linearisation's precision, since both are the same likelihood ratio test, one at the
// solution with the reading, the other one Gauss-Newton step from the solution without it.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/left_out_readings.hpp"
#include "inertc/report/listing_quality.hpp"
#include "inertc/results/run_results.hpp"
#include "support/deck_edits.hpp"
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

// A far reading accepted when tested back in whose deck does not converge with it put back (a
// path no shipped or simulated deck has reached: a reading that fits the solution without it
// converges from there) stays out with the rejected ones, but is no suspect: the summary says it
// was accepted and asks for its card to be checked. The trial is made by hand here, on the
// Arizona deck's own results: line 40 rejected back in, lines 41 and 42 accepted.
TEST_CASE("A far reading accepted back in but left out is no suspect, and the summary says so") {
  const Deck deck = arizona_deck();
  RunResults r = compute_results(deck);
  REQUIRE(r.blunders.has_value());
  FarReadingTrial t;
  t.lines = {40, 41, 42};
  const std::vector<ReadingRef> refs = readings_on_lines(deck, t.lines);
  REQUIRE(refs.size() == 3);
  t.converged = true;
  t.adopted = true;
  t.level = r.blunders->level.in_force;
  for (std::size_t k = 0; k < 3; ++k) {
    ReadingTest test;
    test.ref = refs[k];
    test.line = t.lines[k];
    test.testable = true;
    test.statistic = k == 0 ? 4.0e9 : 3.0 - static_cast<double>(k);
    test.rejected = k == 0;
    test.information = Eigen::Matrix3d::Identity();
    t.tests.push_back(test);
  }
  t.put_back_failed = "with them put back the adjustment did not converge";
  t.kept_out = t.lines;
  CHECK(t.not_put_back() == std::vector<int>{41, 42});
  CHECK(t.rejected_lines() == std::vector<int>{40});

  const std::vector<const ReadingTest*> rejected = t.rejected_back_in();
  REQUIRE(rejected.size() == 1);
  CHECK(rejected[0]->line == 40);

  SnoopingResult s = *r.blunders;
  const std::size_t before = s.suspects.size();
  name_far_readings_first(s, t, deck.options.variance);
  REQUIRE(s.suspects.size() == before + 1);
  CHECK(s.suspects[0].line == 40);
  CHECK(s.suspects[0].left_out);
  CHECK(s.suspects[0].round == 1);
  for (std::size_t k = 1; k < s.suspects.size(); ++k) {
    CHECK(s.suspects[k].line != 41);
    CHECK(s.suspects[k].line != 42);
    CHECK(s.suspects[k].round == r.blunders->suspects[k - 1].round + 1);
  }

  r.without_far_readings = t;
  const QualitySummary summary = summarize_quality(deck, r);
  const std::string said = test::joined(summary.far_readings);
  INFO(said);
  CHECK(said.find("LINE 40 LEFT OUT: TESTED BACK IN, REJECTED: T(Q=3) 4.000E+09 > ") !=
        std::string::npos);
  CHECK(said.find("EVERY FIGURE HERE IS OF THE DECK WITHOUT LINES 40, 41, 42") !=
        std::string::npos);
  CHECK(said.find("LINES 41, 42 LEFT OUT THOUGH TESTED BACK IN AND NOT REJECTED: WITH THEM PUT "
                  "BACK THE ADJUSTMENT DID NOT CONVERGE; CHECK THEIR STATION NUMBERS, THEN "
                  "ADJUST AGAIN") != std::string::npos);
  CHECK(said.find("PUT BACK: TESTED BACK IN") == std::string::npos);

  // Only accepted ones left out: the line that names them says whose figures these are.
  t.kept_out = {41, 42};
  t.lines = {41, 42};
  t.tests.erase(t.tests.begin());
  CHECK(t.rejected_back_in().empty());
  r.without_far_readings = t;
  const std::string alone = test::joined(summarize_quality(deck, r).far_readings);
  INFO(alone);
  CHECK(alone.find("LINES 41, 42 LEFT OUT THOUGH TESTED BACK IN AND NOT REJECTED: WITH THEM PUT "
                   "BACK THE ADJUSTMENT DID NOT CONVERGE; CHECK THEIR STATION NUMBERS, THEN "
                   "ADJUST AGAIN; EVERY FIGURE HERE IS OF THE DECK WITHOUT THEM") !=
        std::string::npos);
  CHECK(alone.find("TESTED BACK IN, REJECTED") == std::string::npos);
}
