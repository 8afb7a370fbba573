// Bad numerics on the Arizona deck: no held station, a parameter no
// observation determines, and a 100 m blunder in one reading.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "support/deck_cards.hpp"
#include "support/deck_edits.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

std::string adjustment_error(const Deck& deck) {
  try {
    (void)adjust(deck);
  } catch (const AdjustmentError& e) {
    return e.what();
  }
  return "(no AdjustmentError)";
}

// The inertial observation of largest |V / SDV| (residual over its standard deviation).
const Observation& largest_standardised_residual(const AdjustmentResult& result, double& ratio) {
  std::size_t worst = 0;
  ratio = 0.0;
  for (std::size_t i = 0; i < result.residuals.size(); ++i) {
    const ObservationResult& r = result.residuals[i];
    if (r.residual_sd <= 0.0) continue;  // redundancy 0: the residual is 0 too
    const double w = std::abs(r.residual / r.residual_sd);
    if (w > ratio) {
      ratio = w;
      worst = i;
    }
  }
  return result.observations[worst];
}

}  // namespace

TEST_CASE("Arizona without its held stations: the datum defect is named", "[bad-numerics]") {
  const Deck deck = read_deck(without_records(arizona_text(), "*FX*"));
  REQUIRE(deck.network.held.empty());
  CHECK(adjustment_error(deck) ==
        "no held station: latitude, longitude and elevation of all 24 stations are "
        "undetermined (datum defect)");
}

TEST_CASE("Arizona with a stationary leg of its own S1: the parameter is named", "[bad-numerics]") {
  // A 37th leg standing on 1001 for ten minutes (a stationary check: UPDATE, then a mark
  // reading of the same station) with a new S1 of its own. S1 multiplies the latitude change
  // of the leg, which is zero: no observation determines it, whatever the readings show.
  const Deck dca = read_deck(arizona_text());
  const int expected = dca.allocation.count(0) + 1;
  // The DCA allocation as *AL* records (a deck holds *AS* or *AL*, not both), then leg 37.
  const std::string text =
      with_controls(arizona_text(), controls_for(dca.allocation)) +
      deck_text(
          {control({"NEW", "", "", "", "", "", "", "", ""}),
           leg(37, 19, "19810401", 'E', "STATIONARY CHECK AT 1001"),
           reading("*UP*", 1001, "08000000", "32400739636", 'N', "114242994778", 'W', "104.000",
                   "UPDATE, START OF LEG"),
           reading("*MK*", 1001, "08100000", "32400739821", 'N', "114242994512", 'W', "104.070")});
  const Deck deck = read_deck(text);
  REQUIRE(deck.network.legs.size() == 37);
  REQUIRE(deck.allocation.count(0) == expected);
  const std::string message = adjustment_error(deck);
  INFO(message);
  CHECK(message == "S1 parameter " + std::to_string(expected) +
                       " (leg 37) is not determined by the observations");
}

TEST_CASE("a 100 m blunder in one reading stands out in V/SDV next to that reading",
          "[bad-numerics]") {
  struct Blunder {
    std::size_t leg;      ///< index into the legs
    std::size_t reading;  ///< index into the leg's readings
    Component component;
  };
  for (const Blunder b : {Blunder{12, 6, Component::Latitude}, Blunder{29, 4, Component::Elevation},
                          Blunder{3, 9, Component::Longitude}}) {
    Deck deck = read_deck(arizona_text());
    Reading& r = deck.network.legs[b.leg].readings[b.reading];
    switch (b.component) {
      case Component::Latitude:
        r.latitude += 100.0 / deck.ellipsoid.meridian_radius(r.latitude);
        break;
      case Component::Longitude:
        r.longitude +=
            100.0 / (deck.ellipsoid.prime_vertical_radius(r.latitude) * std::cos(r.latitude));
        break;
      case Component::Elevation:
        r.elevation += 100.0;
        break;
    }
    const AdjustmentResult result = adjust(deck);
    INFO("blunder in leg " << deck.network.legs[b.leg].number << ", reading " << b.reading + 1
                           << ", " << to_string(b.component));
    CHECK(result.converged);
    double ratio = 0.0;
    const Observation& worst = largest_standardised_residual(result, ratio);
    INFO("largest |V/SDV| " << ratio << " in leg " << deck.network.legs[worst.leg].number
                            << ", readings " << worst.from + 1 << "-" << worst.to + 1);
    CHECK(worst.kind == ObservationKind::InertialDifference);
    CHECK(worst.leg == b.leg);
    CHECK(worst.component == b.component);
    // The reading enters the differences (reading - 1, reading) and (reading, reading + 1).
    CHECK((worst.to == b.reading || worst.from == b.reading));
    CHECK(ratio > 20.0);
    REQUIRE(result.chi_square);
    CHECK_FALSE(result.chi_square->accepted);
  }
}
