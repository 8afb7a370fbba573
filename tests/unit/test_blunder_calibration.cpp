// The blunder tests and the variance component estimation calibrated by simulation: planted
// blunders of a known size in MDBs are found as often as the B-method promises, clean decks
// reject as often as the tests' level says, and the variance factors recover the noise the
// simulator drew. The truth is the simulator's; nothing here is copied from inertc's output.

#include <boost/math/distributions/binomial.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/variance_components.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

namespace {

SimulationOptions calibration_options(std::uint64_t seed, HeldMode held = HeldMode::Free) {
  SimulationOptions options;
  options.seed = seed;
  options.held = held;
  options.deck_scheme = "DCA";
  return options;
}

// The MDBs of the Arizona design (they depend on the geometry and weights, not on the noise
// drawn), from one clean deck.
const ReadingTests& design_tests() {
  static const ReadingTests tests = [] {
    const Deck deck = simulate(calibration_options(1000)).deck;
    return test_readings(deck, adjust(deck), b_method(0.001, 0.8, 3));
  }();
  return tests;
}

std::vector<const ReadingTest*> testable(const ReadingTests& tests) {
  std::vector<const ReadingTest*> out;
  for (const ReadingTest& t : tests.readings)
    if (t.testable) out.push_back(&t);
  return out;
}

// A deck with `multiple` MDBs planted in a reading drawn with `engine`; returns the reading.
ReadingRef planted_deck(std::uint64_t seed, double multiple, std::mt19937_64& engine, Deck& deck) {
  const auto candidates = testable(design_tests());
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  const ReadingTest& chosen = *candidates[pick(engine)];
  Simulation simulation = simulate(calibration_options(seed));
  BlunderRequest request;
  request.leg = simulation.deck.network.legs[chosen.ref.leg].number;
  request.reading = static_cast<int>(chosen.ref.reading) + 1;
  for (int k = 0; k < 3; ++k) request.metres[k] = multiple * chosen.mdb_vector[k];
  plant(simulation, {request}, {}, seed);
  deck = std::move(simulation.deck);
  return chosen.ref;
}

const ReadingTest* first_suspect(const ReadingTests& tests) {
  const ReadingTest* best = nullptr;
  for (const ReadingTest& t : tests.readings)
    if (t.rejected && (!best || t.statistic > best->statistic)) best = &t;
  return best;
}

}  // namespace

TEST_CASE("Blunders of 10 MDB: the planted reading is the first suspect in >= 95 of 100 decks",
          "[calibration]") {
  std::mt19937_64 engine(10);
  int first = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    Deck deck;
    const ReadingRef ref = planted_deck(seed, 10.0, engine, deck);
    const ReadingTests tests = test_readings(deck, adjust(deck), b_method(0.001, 0.8, 3));
    const ReadingTest* suspect = first_suspect(tests);
    if (suspect && suspect->ref == ref) ++first;
  }
  CHECK(first >= 95);
}

TEST_CASE("Blunders of 1 MDB are detected in beta0 +- 6 % of 200 decks", "[calibration]") {
  std::mt19937_64 engine(1);
  int detected = 0;
  for (std::uint64_t seed = 101; seed <= 300; ++seed) {
    Deck deck;
    const ReadingRef ref = planted_deck(seed, 1.0, engine, deck);
    const ReadingTests tests = test_readings(deck, adjust(deck), b_method(0.001, 0.8, 3));
    for (const ReadingTest& t : tests.readings)
      if (t.ref == ref && t.rejected) ++detected;
  }
  INFO("detected in " << detected << " of 200");
  CHECK(detected >= 148);  // 0.74 * 200
  CHECK(detected <= 172);  // 0.86 * 200
}

TEST_CASE("Clean decks: rejected readings within the binomial 99 % interval of the level",
          "[calibration]") {
  int rejected = 0;
  long tested = 0;
  double alpha_q = 0.0;
  int w_rejected = 0;
  long differences = 0;
  for (std::uint64_t seed = 301; seed <= 500; ++seed) {
    const Deck deck = simulate(calibration_options(seed)).deck;
    const ReadingTests tests = test_readings(deck, adjust(deck), b_method(0.001, 0.8, 3));
    alpha_q = tests.levels.alpha_q;
    for (const ReadingTest& t : tests.readings)
      if (t.testable) {
        ++tested;
        rejected += t.rejected ? 1 : 0;
      }
    for (const DifferenceTest& d : tests.differences) {
      ++differences;
      w_rejected += d.w_rejected ? 1 : 0;
    }
  }
  const boost::math::binomial readings(static_cast<double>(tested), alpha_q);
  INFO("rejected " << rejected << " of " << tested << " readings at alpha_q " << alpha_q);
  CHECK(rejected >= boost::math::quantile(readings, 0.005));
  CHECK(rejected <= boost::math::quantile(boost::math::complement(readings, 0.005)));
  const boost::math::binomial diffs(static_cast<double>(differences), 0.001);
  INFO("w-test rejected " << w_rejected << " of " << differences << " differences");
  CHECK(w_rejected >= boost::math::quantile(diffs, 0.005));
  CHECK(w_rejected <= boost::math::quantile(boost::math::complement(diffs, 0.005)));
}

TEST_CASE(
    "A 15 m blunder in one reading of data/arizona.dat is the first suspect, its size "
    "within 10 %",
    "[calibration]") {
  std::ifstream in(INERTC_DATA_DIR "/arizona.dat", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  Deck deck = read_deck(text.str());
  Leg& leg = deck.network.legs[6];
  Reading& reading = leg.readings[2];
  const int line = reading.line;
  reading.latitude += 15.0 / reading_metres_per_unit(deck, reading)[0];
  const AdjustmentResult result = adjust(deck);
  const SnoopingResult snooped = snoop(deck, result);
  REQUIRE_FALSE(snooped.suspects.empty());
  const Suspect& s = snooped.suspects.front();
  CHECK(s.line == line);
  CHECK(s.blunder.norm() == Approx(15.0).epsilon(0.10));
  CHECK(s.blunder[0] == Approx(15.0).epsilon(0.10));
  REQUIRE(snooped.cleaned_summary);
  // Each suspect removed takes 3 degrees of freedom; at alpha_q = 0.0055 a few of the deck's
  // ~430 clean readings are expected to follow the planted one.
  CHECK(snooped.cleaned_summary->degrees_of_freedom ==
        result.degrees_of_freedom - 3 * static_cast<int>(snooped.suspects.size()));
  CHECK(snooped.cleaned_summary->vtpv < result.vtpv);
}

namespace {

// Mean factors over `decks` simulated decks with component noise `noise` and VCE=COMPONENT.
std::array<double, 3> mean_factors(std::array<double, 3> noise, HeldMode held, int decks) {
  std::array<double, 3> sum{};
  for (int d = 0; d < decks; ++d) {
    SimulationOptions options = calibration_options(700 + static_cast<std::uint64_t>(d), held);
    options.component_noise = noise;
    Deck deck = simulate(options).deck;
    deck.options.vce = VarianceGrouping::Component;
    const VarianceEstimation e = estimate_variance_components(deck, adjust(deck));
    REQUIRE(e.converged);
    REQUIRE(e.components.size() == 3);
    for (const VarianceComponent& c : e.components) {
      sum[static_cast<int>(c.group.component)] += c.factor;
      // Each deck's factor agrees with the noise drawn within 4 of its standard deviations.
      const double truth = std::pow(noise[static_cast<int>(c.group.component)] / 0.1, 2);
      CHECK(std::abs(c.factor - truth) < 4 * c.factor_sd);
    }
  }
  for (double& s : sum) s /= decks;
  return sum;
}

}  // namespace

TEST_CASE("VCE: noise 0.10/0.20/0.30 m against 0.10 m a priori gives factors 1/4/9",
          "[calibration]") {
  // The mean of 6 decks: one deck's factor has a relative standard deviation sqrt(2 / r_g),
  // about 8 % for r_g ~ 300, so a single deck would meet 10 % only four times in five.
  SECTION("calibration course, within 10 %") {
    const auto f = mean_factors({0.10, 0.20, 0.30}, HeldMode::All, 6);
    CHECK(f[0] == Approx(1.0).epsilon(0.10));
    CHECK(f[1] == Approx(4.0).epsilon(0.10));
    CHECK(f[2] == Approx(9.0).epsilon(0.10));
  }
  SECTION("free course, within 20 %") {
    const auto f = mean_factors({0.10, 0.20, 0.30}, HeldMode::Free, 6);
    CHECK(f[0] == Approx(1.0).epsilon(0.20));
    CHECK(f[1] == Approx(4.0).epsilon(0.20));
    CHECK(f[2] == Approx(9.0).epsilon(0.20));
  }
  SECTION("equal noise gives 1 +- 0.1") {
    const auto f = mean_factors({0.10, 0.10, 0.10}, HeldMode::Free, 6);
    for (double v : f) CHECK(v == Approx(1.0).margin(0.1));
  }
}

TEST_CASE("VCE applies a factor of a right a-priori variance as often as ALPHA says",
          "[calibration]") {
  // Noise drawn with the a-priori 0.10 m in every component: each of the three factors is
  // applied only when its test rejects 1, which at ALPHA = 0.05 should happen in about 5 % of
  // them. 20 decks give 60 tests; the binomial 99.9 % upper bound at 0.05 is 10. (40 decks,
  // seeds 5100-5139, applied 3 of 120: 2.5 %, the test a little conservative, as the sum of
  // weighted squares is only nearly chi-square.)
  int applied = 0, tests = 0;
  for (int d = 0; d < 20; ++d) {
    SimulationOptions options =
        calibration_options(5100 + static_cast<std::uint64_t>(d), HeldMode::Free);
    options.component_noise = {0.10, 0.10, 0.10};
    Deck deck = simulate(options).deck;
    deck.options.vce = VarianceGrouping::Component;
    const VarianceEstimation e = estimate_variance_components(deck, adjust(deck));
    for (const VarianceComponent& c : e.components) {
      ++tests;
      applied += c.applied ? 1 : 0;
      // Held at 1 when not applied: the adjustment printed has the a-priori weights there.
      if (!c.applied) CHECK(e.model.factors.at(c.group) == 1.0);
    }
  }
  const boost::math::binomial chance(tests, 0.05);
  const double upper = boost::math::quantile(boost::math::complement(chance, 0.001));
  INFO(applied << " of " << tests << " factors applied");
  CHECK(tests == 60);
  CHECK(applied <= upper);
  // And noise twice the a-priori (a factor of 4) is applied in every deck: the power.
  for (int d = 0; d < 2; ++d) {
    SimulationOptions options =
        calibration_options(5200 + static_cast<std::uint64_t>(d), HeldMode::Free);
    options.component_noise = {0.20, 0.20, 0.20};
    Deck deck = simulate(options).deck;
    deck.options.vce = VarianceGrouping::Component;
    for (const VarianceComponent& c : estimate_variance_components(deck, adjust(deck)).components)
      CHECK(c.applied);
  }
}
