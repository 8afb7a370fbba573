#include "inertc/adjustment/length_relative_accuracy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

// Network::find_station searches linearly; one map keeps a large network's walk linear.
std::map<int, std::size_t> index_by_ssn(const Network& network) {
  std::map<int, std::size_t> index;
  for (std::size_t i = 0; i < network.stations.size(); ++i)
    index.emplace(network.stations[i].ssn, i);
  return index;
}

std::size_t station_index(const std::map<int, std::size_t>& index, const Leg& leg,
                          const Reading& reading) {
  const auto found = index.find(reading.ssn);
  if (found == index.end()) {
    throw std::invalid_argument("line " + std::to_string(reading.line) + ": leg " +
                                std::to_string(leg.number) + " reads station " +
                                std::to_string(reading.ssn) + ", which the network lacks");
  }
  return found->second;
}

// GeographicLib returns azimuths in (-180, 180]; surveyors read them from 0 to 360.
// (A tiny negative azimuth rounds to 360 itself, which is north again.)
double full_circle(double degrees) {
  const double turned = degrees < 0.0 ? degrees + 360.0 : degrees;
  return turned >= 360.0 ? 0.0 : turned;
}

// The variance of s may come out a little below zero when sigma is singular along G (both ends
// held, say) and rounding has its say; anything beyond rounding means a broken covariance.
double length_variance(const Eigen::RowVector4d& g, const Eigen::Matrix4d& sigma) {
  if (!sigma.allFinite()) {
    throw std::invalid_argument("length relative accuracy: the covariance has non-finite entries");
  }
  const double variance = g * sigma * g.transpose();
  const double scale = g.cwiseAbs() * sigma.cwiseAbs() * g.cwiseAbs().transpose();
  if (variance >= 0.0) return variance;
  if (-variance <= 1e-12 * scale) return 0.0;
  throw std::invalid_argument(
      fmt::format("length relative accuracy: the covariance gives the length a negative "
                  "variance ({:.3e} m^2); it is not positive semidefinite",
                  variance));
}

MinimumAccuracy minimum_of(std::span<const LineAccuracy> lines,
                           RelativeAccuracy LineAccuracy::*ratio) {
  const auto worst = std::min_element(
      lines.begin(), lines.end(),
      [ratio](const LineAccuracy& a, const LineAccuracy& b) { return a.*ratio < b.*ratio; });
  const RelativeAccuracy accuracy = (*worst).*ratio;
  return {static_cast<std::size_t>(worst - lines.begin()), accuracy, FgccClass::of(accuracy)};
}

}  // namespace

std::vector<Line> directly_connected_lines(const Network& network) {
  const std::map<int, std::size_t> index = index_by_ssn(network);
  std::vector<Line> lines;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (const Leg& leg : network.legs) {
    for (std::size_t k = 1; k < leg.readings.size(); ++k) {
      const std::size_t i = station_index(index, leg, leg.readings[k - 1]);
      const std::size_t j = station_index(index, leg, leg.readings[k]);
      if (i == j || !network.stations[i].known || !network.stations[j].known) continue;
      const Line line{std::min(i, j), std::max(i, j)};
      if (seen.insert({line.from, line.to}).second) lines.push_back(line);
    }
  }
  return lines;
}

LineGeodesic line_geodesic(const Ellipsoid& ellipsoid, GeodeticPoint from, GeodeticPoint to) {
  LineGeodesic g;
  double azi1_deg = 0.0;
  double azi2_deg = 0.0;
  ellipsoid.geodesic().Inverse(degrees(from.latitude), degrees(from.longitude),
                               degrees(to.latitude), degrees(to.longitude), g.length, azi1_deg,
                               azi2_deg);
  if (!(g.length > 0.0)) {
    throw CoincidentLineEnds("geodesic: the two points coincide, so the line has no direction");
  }
  g.azimuth1 = radians(full_circle(azi1_deg));
  g.azimuth2 = radians(full_circle(azi2_deg));
  const MetresPerRadian at1 = ellipsoid.metres_per_radian(from.latitude);
  const MetresPerRadian at2 = ellipsoid.metres_per_radian(to.latitude);
  g.gradient << -at1.latitude * std::cos(g.azimuth1), -at1.longitude * std::sin(g.azimuth1),
      at2.latitude * std::cos(g.azimuth2), at2.longitude * std::sin(g.azimuth2);
  return g;
}

LineAccuracy line_accuracy(const Ellipsoid& ellipsoid, const LineCoordinates& coordinates,
                           double posterior_factor) {
  if (!std::isfinite(posterior_factor) || posterior_factor < 0.0) {
    throw std::invalid_argument(
        fmt::format("length relative accuracy: sigma0_hat / sigma0 must be finite and >= 0, got {}",
                    posterior_factor));
  }
  const LineGeodesic adjusted =
      line_geodesic(ellipsoid, coordinates.adjusted_from, coordinates.adjusted_to);
  double preliminary_length = 0.0;
  ellipsoid.geodesic().Inverse(degrees(coordinates.preliminary_from.latitude),
                               degrees(coordinates.preliminary_from.longitude),
                               degrees(coordinates.preliminary_to.latitude),
                               degrees(coordinates.preliminary_to.longitude), preliminary_length);

  LineAccuracy a;
  a.length = adjusted.length;
  a.preliminary_length = preliminary_length;
  a.sd = std::sqrt(length_variance(adjusted.gradient, coordinates.covariance));
  a.propagated = RelativeAccuracy::of(a.length, a.sd);
  a.shift = a.length - a.preliminary_length;
  a.from_shift = RelativeAccuracy::of(a.length, a.shift);
  a.three_sigma = 3.0 * a.sd * posterior_factor;
  a.sd_posterior = a.sd * posterior_factor;
  a.propagated_posterior = RelativeAccuracy::of(a.length, a.sd_posterior);
  return a;
}

std::optional<AccuracySummary> summarize_accuracies(std::span<const LineAccuracy> lines) {
  if (lines.empty()) return std::nullopt;
  return AccuracySummary{minimum_of(lines, &LineAccuracy::propagated),
                         minimum_of(lines, &LineAccuracy::from_shift),
                         minimum_of(lines, &LineAccuracy::propagated_posterior)};
}

}  // namespace inertc
