#include "inertc/report/ellipse_outline.hpp"

#include <cmath>
#include <numbers>

#include "inertc/deck/angle.hpp"

namespace inertc {

std::vector<GeodeticPoint> ellipse_outline(const Ellipsoid& ellipsoid, GeodeticPoint centre,
                                           const ErrorEllipse& ellipse, double magnification,
                                           int points) {
  const double m = ellipsoid.meridian_radius(centre.latitude);
  const double n_cos = ellipsoid.prime_vertical_radius(centre.latitude) * std::cos(centre.latitude);
  const double a = ellipse.semi_major * magnification;
  const double b = ellipse.semi_minor * magnification;
  const double ca = std::cos(ellipse.azimuth);
  const double sa = std::sin(ellipse.azimuth);
  std::vector<GeodeticPoint> outline;
  outline.reserve(static_cast<std::size_t>(points) + 1);
  for (int i = 0; i <= points; ++i) {
    const int k = i == points ? 0 : i;  // the ring closes on exactly its first point
    // Counter-clockwise (north, west, south, east as seen from above): the exterior ring of
    // RFC 7946 3.1.6 and of KML, as GIS tools take it for the outside of the polygon.
    const double t = -2.0 * std::numbers::pi * k / points;
    // The semi-major axis points at the azimuth (clockwise from north), the minor 90 deg on.
    const double north = a * std::cos(t) * ca - b * std::sin(t) * sa;
    const double east = a * std::cos(t) * sa + b * std::sin(t) * ca;
    outline.push_back(
        {centre.latitude + north / m, longitude_difference(centre.longitude + east / n_cos, 0.0)});
  }
  return outline;
}

}  // namespace inertc
