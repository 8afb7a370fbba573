// The low-rank update (quality/removal_update.hpp) predicts the adjustment of a deck without
// some readings from the adjustment with them. The second method here is that adjustment
// itself, made from the preliminary values, and its reading tests from its own factor: the
// prediction must give its degrees of freedom exactly and its V'PV, solution and reading
// statistics to the linearisation's error (eq. 3.2 is not linear in the unknowns, so a few
// parts in 10^6 on data/arizona.dat, far below the listing's digits).

#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/adjustment/covariance_cliques.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/quality/removal_update.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using inertc::test::arizona_deck;

namespace {

// The update of a deck's adjustment, with what it refers to.
struct Updated {
  explicit Updated(const Deck& d)
      : deck(d),
        base(adjust(deck, {.covariance_cliques = listing_cliques(true)})),
        cofactors(reading_cofactors(base)) {}
  Deck deck;
  AdjustmentResult base;
  Cofactors cofactors;
  VarianceModel model;
  RemovalUpdate update{deck, base, cofactors, model};
  BMethodLevels levels = b_method(deck.options.alpha0, deck.options.beta0, 3);
};

// The linearisation's error the prediction may have, relative (see the file's comment).
constexpr double kLinearisation = 1e-5;

// The prediction against the adjustment of `without` and its reading tests.
void check_prediction(const RemovalUpdate::Prediction& predicted, const Deck& without,
                      const BMethodLevels& levels) {
  const AdjustmentResult adjusted = adjust(without);
  REQUIRE(adjusted.converged);
  const ReadingTests tests = test_readings(without, adjusted, reading_cofactors(adjusted), levels);
  CHECK(predicted.degrees_of_freedom == adjusted.degrees_of_freedom);
  CHECK(predicted.vtpv == Approx(adjusted.vtpv).epsilon(kLinearisation));
  // Station coordinates in metres on the ground (1e-4 m is CONVERGE's default), the system
  // parameters relative to their size.
  REQUIRE(predicted.values.size() == adjusted.values.size());
  for (int k = 0; k < adjusted.unknown_count(); ++k) {
    const Unknown& u = adjusted.unknowns[k];
    const double delta = std::abs(predicted.values[k] - adjusted.values[k]);
    if (u.kind == Unknown::Kind::StationCoordinate) {
      const double metres = u.component == Component::Elevation ? 1.0 : without.ellipsoid.a();
      CHECK(delta * metres < 1e-4);
    } else {
      // Parameters near zero have no relative size to speak of: in their standard deviations,
      // where a blunder of the order of the noise moves them by a fraction of one.
      CHECK(delta < 1e-4 * adjusted.standard_deviations[k]);
    }
  }
  REQUIRE(predicted.tests.readings.size() == tests.readings.size());
  for (std::size_t i = 0; i < tests.readings.size(); ++i) {
    const ReadingTest& p = predicted.tests.readings[i];
    const ReadingTest& a = tests.readings[i];
    CHECK(p.line == a.line);
    CHECK(p.testable == a.testable);
    if (!a.testable) continue;
    // Relative, or 1e-5 absolute for the small ones: T_q is chi-square(3), critical above 10.
    CHECK(p.statistic == Approx(a.statistic).epsilon(kLinearisation).margin(1e-5));
    CHECK(p.rejected == a.rejected);
    // No MDB: a round needs the tests alone (ReadingEvidence::reliability).
  }
  CHECK(predicted.nonlinearity < 1e-4);
}

}  // namespace

TEST_CASE("The low-rank update predicts the adjustment without a reading") {
  Deck deck = arizona_deck();
  SECTION("a reading inside a leg: its two differences merge into one") {
    const Updated u(deck);
    const Deck without = without_reading(deck, {4, 2});
    const auto predicted = u.update(without, u.levels);
    REQUIRE(predicted);
    CHECK(predicted->degrees_of_freedom == u.base.degrees_of_freedom - 3);
    check_prediction(*predicted, without, u.levels);
  }
  SECTION("the last reading of a leg: its one difference goes") {
    const Updated u(deck);
    const Deck without = without_reading(deck, {11, deck.network.legs[11].readings.size() - 1});
    const auto predicted = u.update(without, u.levels);
    REQUIRE(predicted);
    CHECK(predicted->degrees_of_freedom == u.base.degrees_of_freedom - 3);
    check_prediction(*predicted, without, u.levels);
  }
  SECTION("the first reading of a run with T0=RUN: the time origin of its legs moves") {
    deck.options.t0 = TimeOrigin::Run;
    const Updated u(deck);
    const Deck without = without_reading(deck, {0, 0});
    const auto predicted = u.update(without, u.levels);
    REQUIRE(predicted);
    check_prediction(*predicted, without, u.levels);
  }
}

TEST_CASE("Successive removals by one update equal the adjustment without all of them") {
  // The second call adds only the rows changed since the first (an increment of Q): it must
  // give the deck without both readings, not without the second alone.
  const Deck deck = arizona_deck();
  const Updated u(deck);
  const BMethodLevels& levels = u.levels;
  const RemovalUpdate& update = u.update;
  const Deck one = without_reading(deck, {4, 2});
  REQUIRE(update(one, levels));
  // The neighbour of the first: the merged difference across the gap is merged again.
  const Deck two = without_readings(deck, {{4, 2}, {4, 3}});
  const auto predicted = update(two, levels);
  REQUIRE(predicted);
  CHECK(predicted->degrees_of_freedom == u.base.degrees_of_freedom - 6);
  check_prediction(*predicted, two, levels);
  // And back to one removal: the update takes the second step away again.
  const auto again = update(one, levels);
  REQUIRE(again);
  check_prediction(*again, one, levels);
}

TEST_CASE("A deck with other unknowns than the base's is not predicted") {
  const Deck deck = arizona_deck();
  const Updated u(deck);
  Deck other = without_reading(deck, {4, 2});
  other.network.stations.push_back(other.network.stations.back());
  other.network.stations.back().ssn = 9999;
  CHECK_FALSE(u.update(other, u.levels));
}
