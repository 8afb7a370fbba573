#include "inertc/report/ellipse_outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inertc/deck/angle.hpp"

namespace inertc {

std::vector<GeodeticPoint> ellipse_outline(const Ellipsoid& ellipsoid, GeodeticPoint centre,
                                           const ErrorEllipse& ellipse, double magnification,
                                           int points) {
  const MetresPerRadian metres = ellipsoid.metres_per_radian(centre.latitude);
  const double m = metres.latitude;
  const double n_cos = metres.longitude;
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

std::vector<std::vector<GeodeticPoint>> cut_at_antimeridian(
    const std::vector<GeodeticPoint>& path) {
  std::vector<std::vector<GeodeticPoint>> parts(1);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const GeodeticPoint& b = path[k];
    if (k > 0) {
      const GeodeticPoint& a = path[k - 1];
      if (std::abs(b.longitude - a.longitude) > std::numbers::pi) {  // the short way crosses
        const double d = longitude_difference(b.longitude, a.longitude);
        const double meridian = d > 0.0 ? std::numbers::pi : -std::numbers::pi;
        const double t = (meridian - a.longitude) / d;
        const double latitude = a.latitude + t * (b.latitude - a.latitude);
        parts.back().push_back({latitude, meridian});
        parts.push_back({{latitude, -meridian}});
      }
    }
    parts.back().push_back(b);
  }
  return parts;
}

std::vector<std::vector<GeodeticPoint>> cut_ring_at_antimeridian(
    const std::vector<GeodeticPoint>& ring) {
  if (ring.size() < 2) return {ring};
  // The ring's longitudes made continuous from its first point, so that a ring across the
  // antimeridian reaches past +-pi on one side instead of jumping by 2 pi.
  std::vector<GeodeticPoint> unwrapped{ring.front()};
  bool crosses = false;
  for (std::size_t k = 1; k < ring.size(); ++k) {
    const double step = longitude_difference(ring[k].longitude, ring[k - 1].longitude);
    unwrapped.push_back({ring[k].latitude, unwrapped.back().longitude + step});
    crosses = crosses || std::abs(unwrapped.back().longitude) > std::numbers::pi;
  }
  if (!crosses) return {ring};
  const bool past_east =
      std::any_of(unwrapped.begin(), unwrapped.end(),
                  [](const GeodeticPoint& p) { return p.longitude > std::numbers::pi; });
  const double meridian = past_east ? std::numbers::pi : -std::numbers::pi;
  // Sutherland-Hodgman against the meridian, one side at a time (the ring's first point
  // repeated at its end closes it, so edge k runs from point k to point k + 1).
  const auto clipped = [&](bool east_side) {
    const auto inside = [&](const GeodeticPoint& p) {
      return east_side ? p.longitude >= meridian : p.longitude <= meridian;
    };
    std::vector<GeodeticPoint> part;
    for (std::size_t k = 0; k + 1 < unwrapped.size(); ++k) {
      const GeodeticPoint& p = unwrapped[k];
      const GeodeticPoint& q = unwrapped[k + 1];
      if (inside(p)) part.push_back(p);
      if (inside(p) != inside(q)) {
        const double t = (meridian - p.longitude) / (q.longitude - p.longitude);
        part.push_back({p.latitude + t * (q.latitude - p.latitude), meridian});
      }
    }
    // Back into (-pi, pi]: the part east of the meridian is in the western hemisphere.
    for (GeodeticPoint& p : part)
      p.longitude = p.longitude == meridian ? (east_side ? -std::numbers::pi : std::numbers::pi)
                                            : longitude_difference(p.longitude, 0.0);
    if (!part.empty()) part.push_back(part.front());
    return part;
  };
  std::vector<std::vector<GeodeticPoint>> parts;
  for (const bool east_side : {false, true})
    if (auto part = clipped(east_side); part.size() >= 4) parts.push_back(std::move(part));
  return parts;
}

}  // namespace inertc
