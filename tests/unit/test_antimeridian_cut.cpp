// The cut of the maps' paths and rings at the antimeridian (ellipse_outline.hpp), on figures
// worked by hand: a ring and a path crossing 180 degrees eastward and westward, whichever side
// they start on, and ones that cross nothing.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "inertc/report/ellipse_outline.hpp"

using inertc::GeodeticPoint;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

GeodeticPoint at(double latitude_deg, double longitude_deg) {
  return {latitude_deg * kDegree, longitude_deg * kDegree};
}

/// Twice the signed area of a closed ring in degrees, longitudes taken relative to 180° so
/// that both sides are continuous: positive counter-clockwise.
double twice_area(const std::vector<GeodeticPoint>& ring) {
  double sum = 0.0;
  const auto x = [](const GeodeticPoint& p) {
    const double d = p.longitude / kDegree;
    return d < 0.0 ? d + 360.0 : d;  // -179 is 181
  };
  for (std::size_t k = 1; k < ring.size(); ++k)
    sum +=
        x(ring[k - 1]) * ring[k].latitude / kDegree - x(ring[k]) * ring[k - 1].latitude / kDegree;
  return sum;
}

}  // namespace

TEST_CASE("A path across 180 degrees is cut there, at the interpolated latitude",
          "[antimeridian]") {
  // From 10 N 179 E to 12 N 179 W: 2 degrees of longitude the short way, the meridian half
  // way, at 11 N.
  const auto parts = inertc::cut_at_antimeridian({at(10, 179), at(12, -179), at(13, -178)});
  REQUIRE(parts.size() == 2);
  REQUIRE(parts[0].size() == 2);
  REQUIRE(parts[1].size() == 3);
  CHECK(parts[0][1].longitude == std::numbers::pi);
  CHECK(parts[0][1].latitude / kDegree == Approx(11.0));
  CHECK(parts[1][0].longitude == -std::numbers::pi);
  CHECK(parts[1][0].latitude == parts[0][1].latitude);
  // Westward: from 179 W to 178 E, a quarter of the 4 degrees from 20 S to 24 S.
  const auto west = inertc::cut_at_antimeridian({at(-20, -179), at(-24, 177)});
  REQUIRE(west.size() == 2);
  CHECK(west[0].back().longitude == -std::numbers::pi);
  CHECK(west[0].back().latitude / kDegree == Approx(-21.0));
  CHECK(west[1].front().longitude == std::numbers::pi);
  // Across Greenwich and nowhere near 180: one part, the path itself.
  const std::vector<GeodeticPoint> greenwich{at(50, -1), at(51, 1), at(52, 3)};
  const auto whole = inertc::cut_at_antimeridian(greenwich);
  REQUIRE(whole.size() == 1);
  CHECK(whole[0].size() == 3);
}

TEST_CASE("A ring across 180 degrees is two closed rings, one each side", "[antimeridian]") {
  // A square 2 degrees on a side centred on 180 degrees, counter-clockwise, started east of
  // the meridian and started west of it: each gives two squares 1 x 2 degrees.
  const std::vector<std::vector<GeodeticPoint>> rings = {
      {at(-1, 179), at(-1, -179), at(1, -179), at(1, 179), at(-1, 179)},
      {at(-1, -179), at(1, -179), at(1, 179), at(-1, 179), at(-1, -179)}};
  for (const auto& ring : rings) {
    INFO("first point at " << ring.front().longitude / kDegree);
    REQUIRE(twice_area(ring) == Approx(8.0));  // 2 x 2, counter-clockwise
    const auto parts = inertc::cut_ring_at_antimeridian(ring);
    REQUIRE(parts.size() == 2);
    double total = 0.0;
    for (const auto& part : parts) {
      REQUIRE(part.size() >= 4);
      CHECK(part.front().latitude == part.back().latitude);
      CHECK(part.front().longitude == part.back().longitude);
      const bool east = part.front().longitude > 0.0;
      int on_meridian = 0;
      for (const GeodeticPoint& p : part) {
        CHECK((p.longitude > 0.0) == east);
        if (std::abs(p.longitude) == std::numbers::pi) ++on_meridian;
      }
      CHECK(on_meridian >= 2);
      CHECK(twice_area(part) == Approx(4.0));  // 1 x 2, still counter-clockwise
      total += twice_area(part);
    }
    CHECK(total == Approx(8.0));
  }
  // A ring that crosses nothing is itself.
  const std::vector<GeodeticPoint> home{at(0, 10), at(0, 11), at(1, 11), at(0, 10)};
  const auto same = inertc::cut_ring_at_antimeridian(home);
  REQUIRE(same.size() == 1);
  CHECK(same[0].size() == home.size());
}
