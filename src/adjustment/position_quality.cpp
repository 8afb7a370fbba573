#include "inertc/adjustment/position_quality.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "inertc/solve/cofactors.hpp"

namespace inertc {

namespace {

// Radians of latitude and longitude to metres north and east at latitude phi, metres up.
Eigen::Vector3d ground_scale(const Ellipsoid& ellipsoid, double phi) {
  const MetresPerRadian metres = ellipsoid.metres_per_radian(phi);
  return {metres.latitude, metres.longitude, 1.0};
}

std::array<int, 3> station_unknowns(const AdjustmentResult& result, std::size_t station) {
  return {result.unknowns.station(station, Component::Latitude),
          result.unknowns.station(station, Component::Longitude),
          result.unknowns.station(station, Component::Elevation)};
}

}  // namespace

double ConfidenceLevel::ellipse_factor(double p) const {
  return a_posteriori() ? ellipse_scale(p, degrees_of_freedom) : ellipse_scale(p);
}

double ConfidenceLevel::interval_factor(double p) const {
  return a_posteriori() ? interval_scale(p, degrees_of_freedom) : interval_scale(p);
}

ConfidenceLevel confidence_level(const Options& options, const AdjustmentResult& result) {
  ConfidenceLevel level;
  level.probability = options.confidence;
  level.unit_variance = result.a_priori_variance;
  if (options.ellipses != EllipseVariance::APosteriori) return level;
  // sigma0_hat^2 needs a redundancy; a zero V'PV (a deck that fits exactly) would make every
  // ellipse a point, which claims a certainty no survey has: both fall back to the a-priori.
  if (result.degrees_of_freedom > 0 && result.variance_of_unit_weight &&
      *result.variance_of_unit_weight > 0.0) {
    level.variance = EllipseVariance::APosteriori;
    level.degrees_of_freedom = result.degrees_of_freedom;
    level.unit_variance = *result.variance_of_unit_weight;
  } else {
    level.a_posteriori_unavailable = true;
  }
  return level;
}

const char* variance_name(const ConfidenceLevel& level) {
  return level.a_posteriori() ? "a_posteriori" : "a_priori";
}

const char* variance_words(const ConfidenceLevel& level) {
  return level.a_posteriori() ? "a-posteriori" : "a-priori";
}

std::string percent_text(double probability) {
  // Six significant digits hide the binary rounding of 100 p (95.00000000000001).
  return fmt::format("{:g} %", 100.0 * probability);
}

std::string level_words(const ConfidenceLevel& level) {
  return percent_text(level.probability) + (level.a_posteriori() ? " a-posteriori" : "");
}

PositionQuality position_quality(const Eigen::Matrix3d& covariance, const ConfidenceLevel& level) {
  PositionQuality q;
  // J Q J' is symmetric only to rounding; the exports print both off-diagonal entries.
  q.covariance = 0.5 * (covariance + covariance.transpose());
  q.level = level;
  q.standard = error_ellipse(q.covariance(0, 0), q.covariance(1, 0), q.covariance(1, 1));
  q.confidence = q.standard.scaled(level.ellipse_factor());
  q.sd_up = std::sqrt(std::max(q.covariance(2, 2), 0.0));
  q.up_interval = q.sd_up * level.interval_factor();
  return q;
}

std::vector<StationQuality> station_qualities(const Deck& deck, const AdjustmentResult& result) {
  return station_qualities(deck, result, confidence_level(deck.options, result));
}

std::vector<StationQuality> station_qualities(const Deck& deck, const AdjustmentResult& result,
                                              const ConfidenceLevel& level) {
  std::vector<StationQuality> rows;
  rows.reserve(deck.network.stations.size());
  for (std::size_t s = 0; s < deck.network.stations.size(); ++s) {
    const std::array<int, 3> unknowns = station_unknowns(result, s);
    const Eigen::Matrix3d q = result.cofactors.block(unknowns);
    const Eigen::Vector3d j = ground_scale(deck.ellipsoid, result.values[unknowns[0]]);
    const Eigen::Matrix3d covariance = level.unit_variance * (j.asDiagonal() * q * j.asDiagonal());
    rows.push_back({s, deck.network.stations[s].ssn, position_quality(covariance, level)});
  }
  return rows;
}

std::vector<RelativeQuality> relative_qualities(const Deck& deck, const AdjustmentResult& result,
                                                const std::vector<Line>& lines,
                                                const std::optional<ConfidenceLevel>& asked,
                                                int* columns_solved) {
  const ConfidenceLevel level = asked ? *asked : confidence_level(deck.options, result);
  std::vector<RelativeQuality> rows;
  rows.reserve(lines.size());
  for (const Line& line : lines) {
    const std::array<int, 3> a = station_unknowns(result, line.from);
    const std::array<int, 3> b = station_unknowns(result, line.to);
    const std::array<int, 6> unknowns{a[0], a[1], a[2], b[0], b[1], b[2]};
    const Eigen::MatrixXd q = result.cofactors.block(unknowns, columns_solved);
    const double phi = 0.5 * (result.values[a[0]] + result.values[b[0]]);
    const Eigen::Vector3d j = ground_scale(deck.ellipsoid, phi);
    // d(to - from) = [-J  J] d(x_from, x_to)
    Eigen::Matrix<double, 3, 6> g;
    g << -Eigen::Matrix3d(j.asDiagonal()), Eigen::Matrix3d(j.asDiagonal());
    const Eigen::Matrix3d covariance = level.unit_variance * (g * q * g.transpose());
    rows.push_back({line, deck.network.stations[line.from].ssn, deck.network.stations[line.to].ssn,
                    position_quality(covariance, level)});
  }
  return rows;
}

}  // namespace inertc
