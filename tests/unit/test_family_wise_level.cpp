// The family-wise level of the list of suspects (SNOOPLEVEL=FAMILY, the default): its levels
// follow from Sidak's per-reading level and the B-method run backwards, and by simulation a
// deck without blunders names a suspect at most ALPHAF of the time while a blunder of one MDB
// at that level is still found with power BETA0. The truth is the simulator's; nothing here is
// copied from inertc's output.

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/chi_squared.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/testing_theory.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

TEST_CASE("The B-method from the reading test's level is the inverse of the B-method") {
  for (const double alpha0 : {0.05, 0.001, 1e-6}) {
    const BMethodLevels forward = b_method(alpha0, 0.8, 3);
    const BMethodLevels back = b_method_at_level_q(forward.alpha_q, 0.8, 3);
    CHECK(back.alpha0 == Approx(alpha0).epsilon(1e-8));
    CHECK(back.lambda0 == Approx(forward.lambda0).epsilon(1e-8));
    CHECK(back.critical_q == Approx(forward.critical_q).epsilon(1e-10));
    CHECK(back.critical_w == Approx(forward.critical_w).epsilon(1e-8));
    // The power at lambda0 is beta0, as the B-method promises.
    CHECK(chi_square_power(3, back.critical_q, back.lambda0) == Approx(0.8).epsilon(1e-8));
  }
  CHECK_THROWS_AS(b_method_at_level_q(0.0, 0.8, 3), std::invalid_argument);
  CHECK_THROWS_AS(b_method_at_level_q(0.2, 1.0, 3), std::invalid_argument);
}

TEST_CASE("A reading test at a level as high as its power finds every blunder: lambda0 is 0") {
  // The deck's corner: ALPHAF = BETA0 = 0.5 with one reading tested, so Sidak's level is 0.5.
  const BMethodLevels corner = b_method_at_level_q(sidak_level(0.5, 1), 0.5, 3);
  CHECK(corner.lambda0 == 0.0);
  CHECK(corner.critical_w == 0.0);
  CHECK(corner.alpha0 == Approx(1.0));
  // chi-square(3) median by hand: 2.365973884 (the tables' 2.366).
  CHECK(corner.critical_q == Approx(2.365973884).epsilon(1e-8));
  // Without a blunder the test already rejects half the time: the power asked for.
  CHECK(chi_square_power(3, corner.critical_q, 0.0) == Approx(0.5).epsilon(1e-10));
  // A level past the power (a simulated quantile a little beyond it) is no different.
  CHECK(b_method_at_level_q(0.9, 0.8, 3).lambda0 == 0.0);
}

TEST_CASE("The family-wise level of m tests is the inverse of Sidak's level") {
  CHECK(family_level(0.05, 1) == Approx(0.05).epsilon(1e-14));
  CHECK(family_level(0.05, 0) == 0.0);
  // By hand: 1 - 0.95^2 = 0.0975.
  CHECK(family_level(0.05, 2) == Approx(0.0975).epsilon(1e-14));
  for (const int m : {3, 481, 100000})
    CHECK(family_level(sidak_level(0.05, m), m) == Approx(0.05).epsilon(1e-12));
  // Small levels over many tests keep their digits: m a = 1e-10 to first order.
  CHECK(family_level(1e-15, 100000) == Approx(1e-10).epsilon(1e-6));
  CHECK_THROWS_AS(family_level(-0.1, 3), std::invalid_argument);
}

TEST_CASE("Sidak's level keeps m independent tests at the family-wise level") {
  CHECK(sidak_level(0.05, 1) == Approx(0.05).epsilon(1e-14));
  for (const int m : {2, 481, 100000}) {
    const double a = sidak_level(0.05, m);
    CHECK(std::pow(1.0 - a, m) == Approx(0.95).epsilon(1e-10));
    CHECK(a < 0.05 / m * 1.03);  // close to Bonferroni's, and above it
    CHECK(a > 0.05 / m);
  }
  CHECK_THROWS_AS(sidak_level(0.05, 0), std::invalid_argument);
}

TEST_CASE("The deck's detection level: FAMILY by default, READING as the B-method gives it") {
  Options options;
  REQUIRE(options.snoop_level == SnoopLevel::Family);
  const DetectionLevel family = detection_level(options, 481);
  CHECK(family.alpha_family == 0.05);
  CHECK(family.in_force.alpha_q == Approx(1.0 - std::pow(0.95, 1.0 / 481)).epsilon(1e-12));
  const boost::math::chi_squared chi3(3);
  CHECK(family.in_force.critical_q ==
        Approx(boost::math::quantile(boost::math::complement(chi3, family.in_force.alpha_q)))
            .epsilon(1e-12));
  CHECK(family.in_force.critical_q > family.per_reading.critical_q);
  CHECK(family.per_reading.alpha0 == 0.001);
  options.snoop_level = SnoopLevel::Reading;
  const DetectionLevel reading = detection_level(options, 481);
  CHECK(reading.in_force.alpha_q == family.per_reading.alpha_q);
  CHECK(reading.alpha_family == Approx(1.0 - std::pow(1.0 - reading.in_force.alpha_q, 481)));
}

namespace {

SimulationOptions family_options(std::uint64_t seed) {
  SimulationOptions options;
  options.seed = seed;
  options.held = HeldMode::Free;
  options.deck_scheme = "DCA";
  return options;
}

// The tests of the Arizona design at the deck's level (the MDBs depend on the geometry and
// weights, not on the noise drawn), from one clean deck.
const ReadingTests& family_design() {
  static const ReadingTests tests = [] {
    const Deck deck = simulate(family_options(2000)).deck;
    const AdjustmentResult result = adjust(deck);
    return test_readings(deck, result, reading_cofactors(result));
  }();
  return tests;
}

}  // namespace

TEST_CASE("Clean decks name a suspect in at most ALPHAF of 200 at SNOOPLEVEL=FAMILY",
          "[calibration]") {
  int named = 0;
  int named_per_reading = 0;
  double alpha_family = 0.0;
  for (std::uint64_t seed = 3001; seed <= 3200; ++seed) {
    Deck deck = simulate(family_options(seed)).deck;
    REQUIRE(deck.options.snoop_level == SnoopLevel::Family);
    const AdjustmentResult result = adjust(deck);
    const SnoopingResult family = snoop(deck, result);
    alpha_family = family.level.alpha_family;
    named += family.suspects.empty() ? 0 : 1;
    // Every flagged reading is above the per-reading value and below the family-wise one.
    for (const Suspect& f : family.flagged) {
      CHECK(f.statistic > family.level.per_reading.critical_q);
      CHECK(f.statistic <= family.level.in_force.critical_q);
    }
    // The first round's rejections at the per-reading level name the READING level's list.
    int first_round = 0;
    for (const ReadingTest& t : family.tests.readings)
      first_round += t.testable && t.statistic > family.level.per_reading.critical_q ? 1 : 0;
    named_per_reading += first_round > 0 ? 1 : 0;
  }
  const boost::math::binomial promised(200.0, alpha_family);
  INFO(named << " of 200 clean decks name a suspect at the family-wise level " << alpha_family
             << "; " << named_per_reading << " at the level per reading");
  CHECK(alpha_family == 0.05);
  CHECK(named <= boost::math::quantile(boost::math::complement(promised, 0.005)));
  // The per-reading level names suspects in most clean decks: what the family-wise level is for.
  CHECK(named_per_reading > 100);
}

TEST_CASE("Blunders of 1 MDB at the family-wise level are detected in beta0 +- 6 % of 200 decks",
          "[calibration]") {
  std::vector<const ReadingTest*> candidates;
  for (const ReadingTest& t : family_design().readings)
    if (t.testable) candidates.push_back(&t);
  std::mt19937_64 engine(31);
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  int detected = 0;
  for (std::uint64_t seed = 3201; seed <= 3400; ++seed) {
    const ReadingTest& chosen = *candidates[pick(engine)];
    Simulation simulation = simulate(family_options(seed));
    // Planted in the reading's shown coordinates, as a blunder in the card's text would be.
    Reading& reading = simulation.deck.network.legs[chosen.ref.leg].readings[chosen.ref.reading];
    const Eigen::Vector3d metres = reading_metres_per_unit(simulation.deck, reading);
    reading.latitude += chosen.mdb_vector[0] / metres[0];
    reading.longitude += chosen.mdb_vector[1] / metres[1];
    reading.elevation += chosen.mdb_vector[2] / metres[2];
    const Deck& deck = simulation.deck;
    const AdjustmentResult result = adjust(deck);
    const ReadingTests tests = test_readings(deck, result, reading_cofactors(result));
    for (const ReadingTest& t : tests.readings)
      if (t.ref == chosen.ref && t.rejected) ++detected;
  }
  INFO("detected in " << detected << " of 200");
  CHECK(detected >= 148);  // (0.80 - 0.06) * 200
  CHECK(detected <= 172);  // (0.80 + 0.06) * 200
}

TEST_CASE("Blunders of 10 MDB at the family-wise level are the first suspect in >= 95 of 100",
          "[calibration]") {
  std::vector<const ReadingTest*> candidates;
  for (const ReadingTest& t : family_design().readings)
    if (t.testable) candidates.push_back(&t);
  std::mt19937_64 engine(37);
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  int first = 0;
  for (std::uint64_t seed = 3401; seed <= 3500; ++seed) {
    const ReadingTest& chosen = *candidates[pick(engine)];
    Simulation simulation = simulate(family_options(seed));
    BlunderRequest request;
    request.leg = simulation.deck.network.legs[chosen.ref.leg].number;
    request.reading = static_cast<int>(chosen.ref.reading) + 1;
    for (int k = 0; k < 3; ++k) request.metres[k] = 10.0 * chosen.mdb_vector[k];
    plant(simulation, {request}, {}, seed);
    const Deck& deck = simulation.deck;
    const SnoopingResult s = snoop(deck, adjust(deck));
    if (!s.suspects.empty() && s.suspects.front().ref == chosen.ref) ++first;
  }
  INFO("first suspect in " << first << " of 100");
  CHECK(first >= 95);
}

TEST_CASE("A simulated reading's T(q=3) without blunders is chi-square with 3 degrees of freedom") {
  // The simulation of SNOOPLEVEL=SIMULATED restricted to one reading: its largest T_q is that
  // reading's T_q, chi-square(3) under H0 whatever the network (reading_tests.hpp).
  const Deck deck = simulate(family_options(2001)).deck;
  const AdjustmentResult result = adjust(deck);
  const Cofactors cofactors = reading_cofactors(result);
  ReadingTests tests = test_readings(deck, result, cofactors);
  bool kept = false;
  for (ReadingTest& t : tests.readings) {
    if (t.testable && !kept && t.ref.reading > 0) {
      kept = true;  // an inner reading: six rows, two differences
      continue;
    }
    t.testable = false;
  }
  REQUIRE(kept);
  const std::vector<double> t =
      simulated_largest_statistics(deck, result, cofactors, tests, 4000, 7);
  REQUIRE(t.size() == 4000);
  double mean = 0.0;
  for (const double x : t) mean += x / 4000.0;
  const boost::math::chi_squared chi3(3);
  // Mean 3, standard error sqrt(6 / 4000) = 0.039; the 0.95 quantile 7.815 within its error.
  CHECK(mean == Approx(3.0).margin(4 * std::sqrt(6.0 / 4000.0)));
  CHECK(t[3799] == Approx(boost::math::quantile(chi3, 0.95)).margin(0.5));
  CHECK(std::is_sorted(t.begin(), t.end()));
}

TEST_CASE("Clean decks name a suspect in ALPHAF of 200 at SNOOPLEVEL=SIMULATED", "[calibration]") {
  int named = 0;
  double sidak_critical = 0.0;
  double simulated_critical = 0.0;
  for (std::uint64_t seed = 3601; seed <= 3800; ++seed) {
    Deck deck = simulate(family_options(seed)).deck;
    deck.options.snoop_level = SnoopLevel::Simulated;
    const AdjustmentResult result = adjust(deck);
    const SnoopingResult s = snoop(deck, result);
    REQUIRE(s.level.simulations == 1000);
    named += s.suspects.empty() ? 0 : 1;
    simulated_critical = s.level.in_force.critical_q;
    sidak_critical = b_method_at_level_q(sidak_level(0.05, s.level.tested), 0.8, 3).critical_q;
  }
  const boost::math::binomial promised(200.0, 0.05);
  INFO(named << " of 200 clean decks name a suspect at the simulated level; critical value "
             << simulated_critical << " against Sidak's " << sidak_critical);
  CHECK(named >= boost::math::quantile(promised, 0.005));
  CHECK(named <= boost::math::quantile(boost::math::complement(promised, 0.005)));
  // Sidak's bound is conservative but close for weakly correlated readings.
  CHECK(simulated_critical == Approx(sidak_critical).margin(1.0));
}
