// The grid course of the simulator (data/README.md): the layout worked by hand for 3 x 3, the
// spacing by an independent geodesic, and a noise-free simulated deck adjusted back to its truth.
#include <GeographicLib/Geodesic.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/simulator/simulator.hpp"

using namespace inertc;

TEST_CASE("grid course 3 x 3: stations, lines and runs by hand", "[simulator]") {
  const Course c = grid_course(3);
  REQUIRE(c.stations.size() == 9);
  // Row r, column c -> SSN 100 (r + 1) + c + 1, rows first.
  CHECK(c.stations[0].ssn == 101);
  CHECK(c.stations[2].ssn == 103);
  CHECK(c.stations[3].ssn == 201);
  CHECK(c.stations[8].ssn == 303);
  REQUIRE(c.lines.size() == 6);
  CHECK(c.lines[0].stations == std::vector<int>{101, 102, 103});
  CHECK(c.lines[0].outbound == Direction::East);
  CHECK(c.lines[0].midpoint == 102);
  CHECK(c.lines[3].stations == std::vector<int>{101, 201, 301});
  CHECK(c.lines[3].outbound == Direction::North);
  CHECK(c.lines[5].midpoint == 203);
  REQUIRE(c.runs.size() == 6);
  CHECK(c.runs[0].date == CivilDate{1982, 4, 1});
  CHECK(c.runs[5].date == CivilDate{1982, 4, 6});
  CHECK(c.runs[5].line == 5);
  CHECK(c.repeat_marks.empty());
  CHECK_THROWS_AS(grid_course(1), std::invalid_argument);
  CHECK_THROWS_AS(grid_course(kMostGridLines + 1), std::invalid_argument);
  // Beyond 99 lines the row is numbered in thousands (the wide numbering): 100 lines end at
  // row 100, column 100.
  const Course wide = grid_course(100);
  CHECK(wide.stations.front().ssn == 1001);
  CHECK(wide.stations.back().ssn == 100100);
  CHECK(wide.lines.front().stations[1] == 1002);
  // Neighbours 4 km apart on the ideal grid, the marks moved north 300 sin(1.7 c + 0.9 r) m and
  // east 300 cos(1.3 r + 0.5 c) m: (0,0) -> (1,0) is hypot(4000 + 300 sin 0.9, 300 cos 1.3 - 300)
  // = 4240.7 m, (0,0) -> (0,1) hypot(300 sin 1.7, 4000 + 300 cos 0.5 - 300) = 3974.4 m, to the
  // flat-grid approximation (< 1 m over 4 km here). Checked by independent geodesics.
  const auto& g = GeographicLib::Geodesic::WGS84();  // differs from GRS 80 by < 0.1 mm here
  const double deg = 180.0 / std::numbers::pi;
  double east = 0.0, north = 0.0;
  g.Inverse(c.stations[0].latitude * deg, c.stations[0].longitude * deg,
            c.stations[1].latitude * deg, c.stations[1].longitude * deg, east);
  g.Inverse(c.stations[0].latitude * deg, c.stations[0].longitude * deg,
            c.stations[3].latitude * deg, c.stations[3].longitude * deg, north);
  CHECK(north == Approx(4240.7).margin(1.0));
  CHECK(east == Approx(3974.4).margin(1.0));
}

TEST_CASE("grid course: a noise-free deck adjusts back to its truth", "[simulator][adjustment]") {
  SimulationOptions options;
  options.course = "grid";
  options.grid_lines = 5;
  options.noise = 0.0;
  options.seed = 3;
  options.truth_scheme = *SchemeCode::parse("AAA");
  options.truth_scheme_text = "AAA";
  options.deck_scheme = "AAA";
  const Simulation sim = simulate(options);
  CHECK(sim.deck.network.stations.size() == 25);
  CHECK(sim.deck.network.legs.size() == 20);
  const AdjustmentResult result = adjust(sim.deck);
  REQUIRE(result.converged);
  const Ellipsoid& e = sim.deck.ellipsoid;
  for (std::size_t s = 0; s < sim.truth.stations.size(); ++s) {
    const Station& t = sim.truth.stations[s];
    INFO("station " << t.ssn);
    // Held stations carry their published (not true) coordinates with 1 mm / 0.1 m weights, so
    // the free ones follow to a few millimetres, elevations to the held 0.1 m.
    CHECK(std::abs(result.station_value(s, Component::Latitude) - t.latitude) *
              e.meridian_radius(t.latitude) <
          0.01);
    CHECK(std::abs(result.station_value(s, Component::Elevation) - t.elevation) < 0.3);
  }
}
