#include <catch2/catch.hpp>
#include <cmath>

#include "inertc/deck/ellipsoid.hpp"
#include "inertc/deck/network.hpp"

using namespace inertc;

TEST_CASE("CivilDate counts days like the calendar", "[network]") {
  // Reference values from Python's datetime.date subtraction.
  CHECK(CivilDate{1970, 1, 1}.days_since_epoch() == 0);
  CHECK(CivilDate{1981, 3, 19}.days_since_epoch() == 4095);
  CHECK(CivilDate{2000, 2, 29}.days_since_epoch() == 11016);
  CHECK(CivilDate{1981, 2, 29}.valid() == false);
  CHECK(CivilDate{2000, 2, 29}.valid());
  CHECK(CivilDate{1900, 2, 29}.valid() == false);
  CHECK(CivilDate{1981, 13, 1}.valid() == false);
}

TEST_CASE("Radii of curvature on GRS 80 at 45 degrees", "[ellipsoid]") {
  // M = a(1-e^2)/W^3, N = a/W with W^2 = 1 - e^2 sin^2 phi, evaluated independently.
  const Ellipsoid grs80 = Ellipsoid::grs80();
  const double phi = M_PI / 4;
  CHECK(grs80.meridian_radius(phi) == Approx(6367381.815566519).epsilon(1e-13));
  CHECK(grs80.prime_vertical_radius(phi) == Approx(6388838.290173647).epsilon(1e-13));
}

TEST_CASE("place_in_run: a leg's position in its run, forward leg first", "[network]") {
  // Legs in deck order: run 7 forward, run 9 (single), run 7 reverse, run 7 reverse again.
  Network network;
  for (const int run : {7, 9, 7, 7}) {
    Leg leg;
    leg.number = static_cast<int>(network.legs.size()) + 1;
    leg.run = run;
    network.legs.push_back(leg);
  }
  network.runs = {Run{7, {0, 2, 3}, {}, false}, Run{9, {1}, {}, false}};
  CHECK(place_in_run(network, 0).position == 0);
  CHECK(place_in_run(network, 0).legs == 3);
  CHECK(place_in_run(network, 1).position == 0);
  CHECK(place_in_run(network, 1).legs == 1);
  CHECK(place_in_run(network, 2).position == 1);
  CHECK(place_in_run(network, 3).position == 2);
  CHECK(is_forward_leg(network, 0));
  CHECK(is_forward_leg(network, 1));
  CHECK_FALSE(is_forward_leg(network, 2));
  CHECK_FALSE(is_forward_leg(network, 3));
  CHECK_THROWS(place_in_run(network, 4));
}

TEST_CASE("StationIndex finds what find_station finds, the first of a repeated SSN", "[network]") {
  Network network;
  for (const int ssn : {1001, 1005, 1003, 1005, 2001}) {
    Station s;
    s.ssn = ssn;
    network.stations.push_back(s);
  }
  const StationIndex index(network);
  for (const int ssn : {1001, 1003, 1005, 2001, 9999, 0})
    CHECK(index.find(ssn) == network.find_station(ssn));
  CHECK(index.find(1005) == std::optional<std::size_t>{1});
  CHECK_FALSE(index.find(9999).has_value());
}
