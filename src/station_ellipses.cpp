#include "inertc/station_ellipses.hpp"

#include <array>
#include <cmath>
#include <numbers>


namespace inertc {

Eigen::Matrix2d station_north_east_covariance(const Deck& deck, const AdjustmentResult& result,
                                              std::size_t station) {
  const int lat = result.unknowns.station(station, Component::Latitude);
  const int lon = result.unknowns.station(station, Component::Longitude);
  // A station's latitude and longitude share every reading of it, so the block lies on the
  // factor's pattern (Cofactors::block solves for a column only where it would not).
  const std::array<int, 2> unknowns{lat, lon};
  const Eigen::Matrix2d q = result.cofactors.block(unknowns);
  const double phi = result.values[lat];
  const double m = deck.ellipsoid.meridian_radius(phi);
  const double n_cos = deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi);
  const double v = result.a_priori_variance;
  const double c_ne = v * q(1, 0) * m * n_cos;
  Eigen::Matrix2d c;
  c << v * q(0, 0) * m * m, c_ne, c_ne, v * q(1, 1) * n_cos * n_cos;
  return c;
}

std::vector<StationEllipse> station_ellipses(const Deck& deck, const AdjustmentResult& result) {
  const double scale = ellipse_scale(kEllipseProbability);
  std::vector<StationEllipse> ellipses;
  ellipses.reserve(deck.network.stations.size());
  for (std::size_t s = 0; s < deck.network.stations.size(); ++s) {
    StationEllipse e;
    e.index = s;
    e.covariance = station_north_east_covariance(deck, result, s);
    e.standard = error_ellipse(e.covariance);
    e.confidence = e.standard.scaled(scale);
    ellipses.push_back(e);
  }
  return ellipses;
}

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
    const double t = 2.0 * std::numbers::pi * k / points;
    // The semi-major axis points at the azimuth (clockwise from north), the minor 90 deg on.
    const double north = a * std::cos(t) * ca - b * std::sin(t) * sa;
    const double east = a * std::cos(t) * sa + b * std::sin(t) * ca;
    outline.push_back({centre.latitude + north / m, centre.longitude + east / n_cos});
  }
  return outline;
}

}  // namespace inertc
