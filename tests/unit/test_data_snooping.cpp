// The rounds of data snooping predict the deck without one more reading from the adjustment
// with it, or adjust it from that solution (AdjustmentOptions::start). The second methods here
// are the plain adjustment of the cleaned deck from its preliminary values, whose results the
// rounds must give, and rounds that adjust every time (SnoopRounds::Readjusted).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/variance_components.hpp"
#include "inertc/simulator/blunder_planting.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/robust_decks.hpp"

using namespace inertc;

namespace {

Deck arizona_at_reading_level() {
  std::ifstream in(INERTC_DATA_DIR "/arizona.dat");
  std::stringstream text;
  text << in.rdbuf();
  // The rounds are exercised at the B-method's level per reading (SNOOPLEVEL=READING), at
  // which data/arizona.dat names three suspects of noise size; the family-wise level of the
  // default names none (test_family_wise_level.cpp).
  Deck deck = read_deck(text.str());
  deck.options.snoop_level = SnoopLevel::Reading;
  return deck;
}

// The largest difference of two solutions in metres on the ground (CONVERGE's unit) over the
// station coordinates, and the largest relative difference over the system parameters.
struct Difference {
  double metres = 0.0;
  double parameters = 0.0;
};

Difference difference(const Deck& deck, const AdjustmentResult& a, const AdjustmentResult& b) {
  Difference d;
  for (int k = 0; k < a.unknown_count(); ++k) {
    const Unknown& u = a.unknowns[k];
    const double delta = std::abs(a.values[k] - b.values[k]);
    if (u.kind == Unknown::Kind::StationCoordinate) {
      const double radius = u.component == Component::Elevation ? 1.0 : deck.ellipsoid.a();
      d.metres = std::max(d.metres, delta * radius);
    } else {
      d.parameters = std::max(d.parameters, delta / std::max(std::abs(a.values[k]), 1e-30));
    }
  }
  return d;
}

}  // namespace

TEST_CASE("An adjustment started near its solution converges to the same solution, sooner") {
  const Deck deck = arizona_at_reading_level();
  const AdjustmentResult cold = adjust(deck);
  REQUIRE(cold.converged);
  // A start 0.3 m off in every coordinate, as a removed blunder leaves it.
  Eigen::VectorXd start = cold.values;
  for (int k = 0; k < cold.unknowns.station_unknowns(); ++k)
    start[k] += cold.unknowns[k].component == Component::Elevation ? 0.3 : 0.3 / deck.ellipsoid.a();
  const AdjustmentResult warm = adjust(deck, {.start = start});
  REQUIRE(warm.converged);
  CHECK(warm.iterations.size() < cold.iterations.size());
  // The preliminary values (and so the shifts printed) stay the deck's.
  CHECK(warm.initial == cold.initial);
  const Difference d = difference(deck, cold, warm);
  CHECK(d.metres < deck.options.converge);
  CHECK(warm.vtpv == Approx(cold.vtpv).epsilon(1e-9));
  CHECK(warm.degrees_of_freedom == cold.degrees_of_freedom);
  CHECK_THROWS_AS(adjust(deck, {.start = Eigen::VectorXd::Zero(3)}), std::invalid_argument);
}

TEST_CASE("An adjustment without covariances reaches the same solution and statistics") {
  // The snooping's adjustment of the cleaned deck makes no covariances: its solution, V'PV
  // (evaluated at the solution instead of linearised there), DF and chi-square test must be the
  // full adjustment's, and it must hold no cofactors or observation statistics.
  const Deck deck = arizona_at_reading_level();
  const AdjustmentResult full = adjust(deck);
  const AdjustmentResult bare = adjust(deck, {.covariances = false});
  REQUIRE(full.converged);
  REQUIRE(bare.converged);
  CHECK(bare.iterations.size() == full.iterations.size());
  CHECK(difference(deck, full, bare).metres < 1e-9);
  CHECK(bare.vtpv == Approx(full.vtpv).epsilon(1e-9));
  CHECK(bare.iterations.back().vtpv == Approx(full.iterations.back().vtpv).epsilon(1e-9));
  CHECK(bare.degrees_of_freedom == full.degrees_of_freedom);
  REQUIRE(bare.chi_square.has_value());
  CHECK(bare.chi_square->accepted == full.chi_square->accepted);
  CHECK(bare.ordering_report.method == full.ordering_report.method);
  CHECK(bare.residuals.empty());
  CHECK(bare.standard_deviations.size() == 0);
  CHECK(bare.cofactors.size() == 0);
}

TEST_CASE("Snooping rounds give what the adjustment of the cleaned deck gives") {
  // data/arizona.dat: three suspects (listing section 13), so three rounds from a warm start.
  const Deck deck = arizona_at_reading_level();
  REQUIRE(deck.options.snoop == SnoopMode::Report);
  const AdjustmentResult result = adjust(deck);
  const SnoopingResult report = snoop(deck, result);
  REQUIRE(report.suspects.size() >= 2);
  REQUIRE(report.cleaned_deck);
  REQUIRE(report.cleaned_summary);
  const AdjustmentResult fresh = adjust(*report.cleaned_deck);
  CHECK(report.cleaned_summary->degrees_of_freedom == fresh.degrees_of_freedom);
  CHECK(report.cleaned_summary->vtpv == Approx(fresh.vtpv).epsilon(1e-9));
  REQUIRE(report.cleaned);
  CHECK(difference(deck, fresh, *report.cleaned).metres < deck.options.converge);

  // SNOOP=REMOVE prints the cleaned adjustment whole: it is that fresh adjustment itself,
  // iterations included, not the last round's warm-started one.
  Deck remove = deck;
  remove.options.snoop = SnoopMode::Remove;
  const SnoopingResult removed = snoop(remove, result);
  REQUIRE(removed.cleaned);
  CHECK(removed.suspects.size() == report.suspects.size());
  CHECK(removed.cleaned->iterations.size() == fresh.iterations.size());
  CHECK(removed.cleaned->values == fresh.values);
  CHECK(removed.cleaned->ordering_report.method == fresh.ordering_report.method);
  CHECK(removed.cleaned->ordering_report.profile_after == fresh.ordering_report.profile_after);
}

namespace {

// Moves reading `reading` (0-based) of the leg with index `leg` by metres north, east, up.
void plant_blunder(Deck& deck, std::size_t leg, std::size_t reading, double north, double east,
                   double up) {
  Reading& r = deck.network.legs.at(leg).readings.at(reading);
  r.latitude += north / deck.ellipsoid.meridian_radius(r.latitude);
  r.longitude += east / (deck.ellipsoid.prime_vertical_radius(r.latitude) * std::cos(r.latitude));
  r.elevation += up;
}

// `a` names the suspects of `b` in the same order, with the same figures to the
// linearisation's 1e-5 relative (the JSON's digits; the listing prints three decimals), stops
// alike and leaves the same cleaned adjustment. The estimated blunders agree to
// `blunder_relative` and to a hundredth of their standard deviations.
void same_suspects(const SnoopingResult& a, const SnoopingResult& b,
                   double blunder_relative = 1e-5) {
  REQUIRE(a.suspects.size() == b.suspects.size());
  for (std::size_t k = 0; k < a.suspects.size(); ++k) {
    const Suspect& x = a.suspects[k];
    const Suspect& y = b.suspects[k];
    INFO("suspect " << k + 1 << ": line " << y.line);
    CHECK(x.line == y.line);
    CHECK(x.ref == y.ref);
    CHECK(x.statistic == Approx(y.statistic).epsilon(1e-5));
    CHECK(x.f_statistic == Approx(y.f_statistic).epsilon(1e-5));
    CHECK((x.blunder - y.blunder).norm() < blunder_relative * std::max(1.0, y.blunder.norm()));
    CHECK(((x.blunder - y.blunder).cwiseQuotient(y.blunder_sd)).cwiseAbs().maxCoeff() < 0.01);
  }
  CHECK(a.stopped == b.stopped);
  REQUIRE(a.cleaned_summary);
  REQUIRE(b.cleaned_summary);
  CHECK(a.cleaned_summary->degrees_of_freedom == b.cleaned_summary->degrees_of_freedom);
  CHECK(a.cleaned_summary->vtpv == Approx(b.cleaned_summary->vtpv).epsilon(1e-9));
}

// What the three kinds of rounds made of one deck.
struct ThreeWays {
  int updated = 0;  // the adjustments of one removal a round by the update
  int batched = 0;  // those of several removals a round (the default)
  int batched_rounds = 0;
};

// The second method is SnoopRounds::Readjusted, which adjusts the deck again in every round:
// the update, one removal a round (Updated) and several (Batched), must find its suspects in
// its order with its figures (same_suspects). A round of several removals keeps its number for
// all of them, and the rounds of one removal are those of Readjusted.
ThreeWays same_snooping(const Deck& deck, std::size_t expected_suspects,
                        const VarianceModel& model = {}) {
  const AdjustmentResult result = adjust_with(deck, model);
  const SnoopingResult updated = snoop(deck, result, model, SnoopRounds::Updated);
  const SnoopingResult batched = snoop(deck, result, model, SnoopRounds::Batched);
  const SnoopingResult readjusted = snoop(deck, result, model, SnoopRounds::Readjusted);
  REQUIRE(readjusted.suspects.size() >= expected_suspects);
  CHECK(readjusted.adjustments == static_cast<int>(readjusted.suspects.size()));
  CHECK(updated.adjustments < readjusted.adjustments);
  CHECK(batched.adjustments <= updated.adjustments);
  {
    INFO("one removal a round");
    same_suspects(updated, readjusted);
  }
  {
    // A later suspect of a round of several removals has the update's figures for a solution
    // that the round's first removal moved by decimetres elsewhere: its T_q and F stay within
    // 1e-5 (the criterion), its estimated blunder within 1e-4 (24 x 24 grid below: 2.9e-5, a
    // thousandth of its standard deviation).
    INFO("several removals a round");
    same_suspects(batched, readjusted, 1e-4);
  }
  for (std::size_t k = 0; k < readjusted.suspects.size(); ++k) {
    CHECK(updated.suspects[k].round == readjusted.suspects[k].round);
    CHECK(batched.suspects[k].round >= (k == 0 ? 1 : batched.suspects[k - 1].round));
    CHECK(batched.suspects[k].round <= readjusted.suspects[k].round);
  }
  const int rounds = batched.suspects.empty() ? 0 : batched.suspects.back().round;
  return {updated.adjustments, batched.adjustments, rounds};
}

}  // namespace

TEST_CASE("Rounds by the low-rank update find what rounds that adjust again find") {
  Deck deck = arizona_at_reading_level();
  SECTION("data/arizona.dat as shipped: three suspects, one adjustment") {
    const ThreeWays made = same_snooping(deck, 3);
    CHECK(made.updated == 1);
    CHECK(made.batched == 1);
    CHECK(made.batched_rounds == 3);
  }
  SECTION("small blunders inside legs, at a leg's ends and in consecutive readings") {
    // Of noise size, so that most rounds are the update's: merged differences, and a
    // difference merged twice (two consecutive readings). ALPHA0=0.05 below also takes the
    // first reading of legs, and so their time origin, and last readings.
    plant_blunder(deck, 4, 2, 0.35, 0.0, 0.0);
    plant_blunder(deck, 9, 0, 0.0, 0.0, 0.35);
    plant_blunder(deck, 11, deck.network.legs[11].readings.size() - 1, 0.0, -0.35, 0.0);
    plant_blunder(deck, 15, 3, 0.3, 0.3, 0.0);
    plant_blunder(deck, 15, 4, -0.3, 0.3, 0.2);
    same_snooping(deck, 6);
  }
  SECTION("ALPHA0=0.05: fifty suspects of noise size, among them first and last readings") {
    deck.options.alpha0 = 0.05;
    CHECK(same_snooping(deck, kSnoopRounds).updated < kSnoopRounds / 2);
  }
  SECTION("T0=RUN: the first reading of a run moves the time origin of all its legs") {
    deck.options.t0 = TimeOrigin::Run;
    deck.options.alpha0 = 0.05;
    same_snooping(deck, kSnoopRounds);
  }
  SECTION("blunders of metres: those rounds adjust") {
    plant_blunder(deck, 4, 2, 15.0, 0.0, 0.0);
    plant_blunder(deck, 9, 0, 0.0, 0.0, 3.0);
    plant_blunder(deck, 11, deck.network.legs[11].readings.size() - 1, 0.0, -8.0, 0.0);
    plant_blunder(deck, 15, 3, 4.0, 4.0, 0.0);
    plant_blunder(deck, 15, 4, -3.0, 5.0, 2.0);
    // They interact (five blunders of metres in a network of 24 stations): no round takes two.
    same_snooping(deck, 5);
  }
  SECTION("with estimated variance factors (VCE=COMPONENT)") {
    VarianceModel model;
    model.grouping = VarianceGrouping::Component;
    model.factors = {{{Component::Latitude, 0}, 2.0},
                     {{Component::Longitude, 0}, 0.5},
                     {{Component::Elevation, 0}, 1.5}};
    plant_blunder(deck, 4, 2, 0.6, 0.0, 0.0);
    same_snooping(deck, 1, model);
  }
}

// A round of several removals cannot take the next rejected readings from the list of tests
// it starts with. On a 24 x 24 grid (AAA: each leg has its own parameters, and every leg
// crosses the grid) with 12 blunders of 10 MDB in readings of different legs, they move each
// other's T_q: a suspect's T_q in its round differs from its T_q before any removal by up to a
// tenth, and from the fourth on the rounds do not take them in the order of the first round's
// statistics. Each later suspect of a round is therefore the most significant reading of the
// update's prediction without the round's suspects so far (SnoopRounds::Batched), and joins
// only where that prediction holds; the rounds then find what rounds that adjust every time
// find (the second method), with one adjustment instead of ten.
TEST_CASE(
    "Blunders in different legs of a grid move each other's T_q: several removals a round "
    "take them from the update's prediction") {
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 24;
  options.seed = 5;
  options.deck_scheme = "AAA";
  Simulation simulation = simulate(options);
  std::vector<BlunderRequest> blunders(12);
  for (BlunderRequest& b : blunders) b.mdb_multiple = 10.0;
  plant(simulation, blunders, {}, 7);
  const Deck& deck = simulation.deck;
  const ThreeWays made = same_snooping(deck, 12);
  // The removals from the third on each move the solution by more than a predicted round's
  // gate: one removal a round adjusts for most of them, a round of several removals once.
  CHECK(made.updated >= 8);
  CHECK(made.batched < made.updated / 2);
  CHECK(made.batched_rounds < 12);

  const AdjustmentResult result = adjust_with(deck, {});
  const SnoopingResult s = snoop(deck, result);
  REQUIRE(s.suspects.size() == 12);
  std::set<std::pair<int, int>> planted, named, legs;
  for (const PlantedBlunder& b : simulation.truth.blunders) {
    planted.emplace(b.leg, b.reading);
    legs.emplace(b.leg, 0);
  }
  for (const Suspect& x : s.suspects)
    named.emplace(x.leg_number, static_cast<int>(x.ref.reading) + 1);
  CHECK(named == planted);
  CHECK(legs.size() == 12);
  std::size_t out_of_order = 0;
  double moved = 0.0;
  for (std::size_t j = 0; j < s.suspects.size(); ++j) {
    const Suspect& x = s.suspects[j];
    const auto first = std::find_if(s.tests.readings.begin(), s.tests.readings.end(),
                                    [&](const ReadingTest& t) { return t.ref == x.ref; });
    REQUIRE(first != s.tests.readings.end());
    std::size_t rank = 1;
    for (const ReadingTest& t : s.tests.readings)
      rank += t.testable && t.statistic > first->statistic;
    out_of_order += rank != j + 1;
    moved = std::max(moved, std::abs(first->statistic / x.statistic - 1.0));
  }
  CHECK(out_of_order >= 4);
  CHECK(moved > 0.01);
}

// The calibration decks of the robust estimation (simulated Arizona decks with 1-3 blunders of
// 5-10 MDB in random readings, written as cards and read back): several removals a round name
// the suspects of one removal a round, in its order, with its figures, at the default
// family-wise level; where blunders of metres each move the solution by decimetres, with fewer
// adjustments.
TEST_CASE("Several removals a round name one removal a round's suspects on planted decks") {
  int saved = 0, shared = 0, suspects = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const test::RobustDeck planted = test::robust_deck(seed, 1 + static_cast<int>(seed % 3));
    const AdjustmentResult result = adjust_with(planted.deck, {});
    const SnoopingResult updated = snoop(planted.deck, result, {}, SnoopRounds::Updated);
    const SnoopingResult batched = snoop(planted.deck, result, {}, SnoopRounds::Batched);
    INFO("seed " << seed);
    same_suspects(batched, updated, 1e-4);
    CHECK(batched.adjustments <= updated.adjustments);
    saved += updated.adjustments - batched.adjustments;
    suspects += static_cast<int>(batched.suspects.size());
    for (std::size_t k = 1; k < batched.suspects.size(); ++k)
      shared += batched.suspects[k].round == batched.suspects[k - 1].round;
  }
  INFO(suspects << " suspects, " << shared << " named in a round with the one before, " << saved
                << " adjustments saved");
  CHECK(suspects >= 40);
  CHECK(shared > 0);
  CHECK(saved > 0);
}
