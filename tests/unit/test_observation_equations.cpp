#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/solve/observation_equations.hpp"
#include "network_builder.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

// Two stations, one leg 1 -> 2 -> 1 with all nine parameters.
Deck two_station_deck(std::array<bool, 9> on = kAllOn) {
  Deck deck;
  deck.network.stations = {make_station(1, 0.57, -1.98, 350.0),
                           make_station(2, 0.571, -1.978, 420.0)};
  deck.network.held = {make_held(1)};
  Leg leg;
  leg.number = 1;
  leg.run = 1;
  leg.date = {1981, 3, 10};
  leg.direction = Direction::North;
  leg.readings = {make_reading(ReadingKind::Update, 1, 0.0, 0.57, -1.98, 350.0),
                  make_reading(ReadingKind::Mark, 2, 900.0, 0.5710001, -1.9780002, 420.3),
                  make_reading(ReadingKind::Update, 1, 2100.0, 0.5700003, -1.9799996, 349.1)};
  deck.network.legs = {leg};
  build_runs(deck.network);
  deck.allocation = per_leg_allocation(1, on);
  return deck;
}

}  // namespace

TEST_CASE("unknowns are numbered stations first, then parameters by category", "[observations]") {
  const Deck deck = two_station_deck();
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  CHECK(index.size() == 6 + 9);
  CHECK(index.station(1, Component::Longitude) == 4);
  CHECK(index.parameter(0, 1) == 6);
  CHECK(index.parameter(8, 1) == 14);
  CHECK(index[14].kind == Unknown::Kind::Parameter);
  CHECK(index[14].category == 8);
  CHECK(index[4].station == 1);
  CHECK(index[4].component == Component::Longitude);
}

TEST_CASE("observations: differences per reading pair, held coordinates, weights",
          "[observations]") {
  Deck deck = two_station_deck();
  deck.weights.push_back({2, std::nullopt, 1e-13, 1e-12, 0, 40});
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const auto obs = observations(deck, index);
  REQUIRE(obs.size() == 2 * 3 + 3 + 1);
  // Second pair, longitude: reading 1 -> 2, shown difference, sd 0.1 m over N cos(phi_mid).
  const Observation& o = obs[4];
  CHECK(o.kind == ObservationKind::InertialDifference);
  CHECK(o.component == Component::Longitude);
  CHECK(o.station_from == 1);
  CHECK(o.station_to == 0);
  CHECK(o.t_from == 900.0);
  CHECK(o.t_to == 2100.0);
  CHECK(o.observed == Approx(-1.9799996 - -1.9780002).epsilon(1e-14));
  const double mid = 0.5 * (0.5710001 + 0.5700003);
  CHECK(o.sd * deck.ellipsoid.prime_vertical_radius(mid) * std::cos(mid) == Approx(0.1));
  CHECK(o.parameters ==
        std::array<int, 3>{index.parameter(3, 1), index.parameter(4, 1), index.parameter(5, 1)});
  // Held latitude of station 1: 0.001 m over M at its latitude.
  const Observation& held = obs[6];
  CHECK(held.kind == ObservationKind::HeldCoordinate);
  CHECK(held.unknown == 0);
  CHECK(held.sd * deck.ellipsoid.meridian_radius(0.57) == Approx(0.001));
  CHECK(obs[8].sd == 0.01);  // held elevation as given
  CHECK(obs[9].kind == ObservationKind::ParameterWeight);
  CHECK(obs[9].unknown == index.parameter(2, 1));
  CHECK(weight(obs[9], 1.0) == Approx(1e24));
}

TEST_CASE("T0=RUN measures the time terms from the run's first reading", "[observations]") {
  Deck deck = two_station_deck(kAllOff);
  Leg second = deck.network.legs[0];
  second.number = 2;
  for (Reading& r : second.readings) r.clock += 3600.0;  // started an hour after the first
  deck.network.legs.push_back(second);
  build_runs(deck.network);
  deck.allocation = per_leg_allocation(2, kAllOff);
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  CHECK(observations(deck, index)[6].t_from == 0.0);
  deck.options.t0 = TimeOrigin::Run;
  const auto obs = observations(deck, index);
  CHECK(obs[0].t_from == 0.0);
  CHECK(obs[6].t_from == 3600.0);
  CHECK(obs[9].t_to == 3600.0 + 2100.0);
}

TEST_CASE("analytic partial derivatives match central finite differences", "[observations]") {
  const Deck deck = two_station_deck();
  const UnknownIndex index(deck.network.stations.size(), deck.allocation);
  const auto obs = observations(deck, index);
  Eigen::VectorXd x = initial_values(deck.network, index);
  // Parameter values of realistic size, so that every cross term is active.
  const double s[9] = {2e-5, -3e-5, 4e-13, -1e-5, 5e-5, -2e-13, 12.0, -7.0, 3e-4};
  for (int c = 0; c < 9; ++c) x[index.parameter(c, 1)] = s[c];
  // Steps: 1e-7 rad, 1e-3 m, and 1e-3 of each parameter's size.
  Eigen::VectorXd step(index.size());
  for (int k = 0; k < index.size(); ++k) {
    const Unknown& u = index[k];
    step[k] = u.kind == Unknown::Kind::Parameter    ? 1e-3 * std::abs(s[u.category])
              : u.component == Component::Elevation ? 1e-3
                                                    : 1e-7;
  }
  int checked = 0;
  for (int i = 0; i < 6; ++i) {  // the six difference observations: all three components
    const LinearisedRow row = linearise(obs[i], x);
    CHECK(row.value == Approx(evaluate(obs[i], x)));
    Eigen::VectorXd analytic = Eigen::VectorXd::Zero(index.size());
    for (int k = 0; k < row.size; ++k) analytic[row.unknowns[k]] += row.partials[k];
    for (int k = 0; k < index.size(); ++k) {
      Eigen::VectorXd plus = x, minus = x;
      plus[k] += step[k];
      minus[k] -= step[k];
      const double numeric = (evaluate(obs[i], plus) - evaluate(obs[i], minus)) / (2 * step[k]);
      const double scale = std::max(std::abs(numeric), std::abs(analytic[k]));
      CHECK(std::abs(numeric - analytic[k]) <= 1e-6 * scale + 1e-12);
      if (analytic[k] != 0.0) ++checked;
    }
    // The structural pattern holds exactly the unknowns of the row.
    std::vector<int> unknowns(row.unknowns.begin(), row.unknowns.begin() + row.size);
    std::sort(unknowns.begin(), unknowns.end());
    CHECK(unknowns == row_pattern(obs[i]));
  }
  // Latitude: 4 coordinates + 3 S; longitude: 4 + 3; elevation: 6 + 3; two pairs.
  CHECK(checked == 2 * (7 + 7 + 9));
}
