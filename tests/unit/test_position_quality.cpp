// Station and relative error ellipses of an adjustment: checked against a dense inverse of the
// normal matrix, and calibrated by simulation (the true position lies inside the 95 % ellipse
// in 95 % of the cases).
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

// Q = (A'PA)^-1 formed densely from the final linearisation (equilibrated, then LDL'): a
// second method sharing nothing with the factor, the selected inverse or the column solves.
Eigen::MatrixXd dense_cofactors(const AdjustmentResult& result) {
  const int u = result.unknown_count();
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(u, u);
  for (const Observation& o : result.observations) {
    const LinearisedRow row = linearise(o, result.values);
    const double p = weight(o, result.a_priori_variance);
    for (int a = 0; a < row.size; ++a)
      for (int b = 0; b < row.size; ++b)
        n(row.unknowns[a], row.unknowns[b]) += p * row.partials[a] * row.partials[b];
  }
  const Eigen::VectorXd d = n.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * n * d.asDiagonal();
  const Eigen::MatrixXd inverse = scaled.ldlt().solve(Eigen::MatrixXd::Identity(u, u));
  return d.asDiagonal() * inverse * d.asDiagonal();
}

// The semi-axes and the azimuth of the major axis of a 2x2 covariance by Eigen's symmetric
// eigen-decomposition.
struct Axes {
  double major, minor, azimuth;
};
Axes eigen_axes(const Eigen::Matrix2d& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(c);
  const Eigen::Vector2d v = solver.eigenvectors().col(1);
  double azimuth = std::atan2(v(1), v(0));
  if (azimuth < 0.0) azimuth += std::numbers::pi;
  if (azimuth >= std::numbers::pi) azimuth -= std::numbers::pi;
  return {std::sqrt(solver.eigenvalues()(1)), std::sqrt(solver.eigenvalues()(0)), azimuth};
}

// How far two computations of the major axis' azimuth may differ: a relative error e of the
// covariance turns the eigenvectors by about e (a^2 + b^2) / (a^2 - b^2), which grows without
// bound as the ellipse becomes a circle (a held station's, 1 mm by 1 mm).
double azimuth_tolerance(const Axes& axes) {
  const double a2 = axes.major * axes.major, b2 = axes.minor * axes.minor;
  return 1e-9 * (a2 + b2) / (a2 - b2);
}

double axis_difference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

}  // namespace

TEST_CASE("Station and relative ellipses agree with a dense inverse", "[position_quality]") {
  const Simulation sim = free_arizona(7);
  const AdjustmentResult result = adjust(sim.deck);
  const Eigen::MatrixXd q = dense_cofactors(result);
  const Ellipsoid& e = sim.deck.ellipsoid;
  const std::vector<StationQuality> stations = station_qualities(sim.deck, result);
  REQUIRE(stations.size() == sim.deck.network.stations.size());
  for (const StationQuality& s : stations) {
    const int lat = result.unknowns.station(s.station, Component::Latitude);
    const int lon = result.unknowns.station(s.station, Component::Longitude);
    const double phi = result.values[lat];
    const double m = e.meridian_radius(phi), n = e.prime_vertical_radius(phi) * std::cos(phi);
    Eigen::Matrix2d c;
    c << m * m * q(lat, lat), m * n * q(lat, lon), m * n * q(lon, lat), n * n * q(lon, lon);
    const Axes axes = eigen_axes(result.a_priori_variance * c);
    INFO("station " << s.ssn);
    CHECK(s.quality.standard.semi_major == Approx(axes.major).epsilon(1e-9));
    CHECK(s.quality.standard.semi_minor == Approx(axes.minor).epsilon(1e-9));
    CHECK(axis_difference(s.quality.standard.azimuth, axes.azimuth) < azimuth_tolerance(axes));
    CHECK(s.quality.sd_up ==
          Approx(std::sqrt(result.a_priori_variance * q(lat + 2, lat + 2))).epsilon(1e-9));
    CHECK(s.quality.confidence.semi_major ==
          Approx(axes.major * std::sqrt(-2.0 * std::log(0.05))).epsilon(1e-9));
    CHECK(s.quality.up_interval == Approx(1.959963984540054 * s.quality.sd_up).epsilon(1e-12));
  }

  const std::vector<Line> lines = directly_connected_lines(sim.deck.network);
  const std::vector<RelativeQuality> relative = relative_qualities(sim.deck, result, lines);
  REQUIRE(relative.size() == lines.size());
  for (const RelativeQuality& r : relative) {
    const int a = result.unknowns.station(r.line.from, Component::Latitude);
    const int b = result.unknowns.station(r.line.to, Component::Latitude);
    const double phi = 0.5 * (result.values[a] + result.values[b]);
    const double m = e.meridian_radius(phi), n = e.prime_vertical_radius(phi) * std::cos(phi);
    // var(x_b - x_a) = Q_aa + Q_bb - Q_ab - Q_ba, component by component.
    const auto diff = [&](int i, int j) {
      return q(b + i, b + j) + q(a + i, a + j) - q(a + i, b + j) - q(b + i, a + j);
    };
    Eigen::Matrix2d c;
    c << m * m * diff(0, 0), m * n * diff(0, 1), m * n * diff(1, 0), n * n * diff(1, 1);
    const Axes axes = eigen_axes(result.a_priori_variance * c);
    INFO("line " << r.from_ssn << "-" << r.to_ssn);
    CHECK(r.quality.standard.semi_major == Approx(axes.major).epsilon(1e-9));
    CHECK(r.quality.standard.semi_minor == Approx(axes.minor).epsilon(1e-9));
    CHECK(axis_difference(r.quality.standard.azimuth, axes.azimuth) < azimuth_tolerance(axes));
    CHECK(r.quality.sd_up ==
          Approx(std::sqrt(result.a_priori_variance * diff(2, 2))).epsilon(1e-9));
  }
}

TEST_CASE("The true position lies inside the 95 % ellipse in 95 % of the cases",
          "[position_quality][simulation]") {
  // 200 simulated free Arizona decks (noise 0.1 m, the a-priori SDLAT/SDLON/SDHGT), 19 stations
  // not held in each: 3800 station cases. Cases within one deck are correlated (they share
  // the noise of the legs), so the band is the 95 +- 2 % rather than a binomial one.
  int cases = 0, horizontal = 0, vertical = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Simulation sim = free_arizona(1000 + seed);
    const AdjustmentResult result = adjust(sim.deck, {.observation_statistics = false});
    REQUIRE(result.converged);
    const std::vector<StationQuality> stations = station_qualities(sim.deck, result);
    for (const Station& truth : sim.truth.stations) {
      if (is_held(sim.deck, truth.ssn)) continue;
      const std::size_t s = *sim.deck.network.find_station(truth.ssn);
      const auto [north, east, up] = truth_offset(sim.deck, result, truth);
      const PositionQuality& q = stations[s].quality;
      ++cases;
      horizontal += inside_ellipse(q.confidence, north, east);
      vertical += std::abs(up) <= q.up_interval;
    }
  }
  REQUIRE(cases == 200 * 19);
  const double rate = static_cast<double>(horizontal) / cases;
  const double vertical_rate = static_cast<double>(vertical) / cases;
  INFO("inside the 95 % ellipse: " << horizontal << " of " << cases << " = " << rate);
  INFO("inside the 95 % vertical interval: " << vertical << " of " << cases);
  CHECK(rate >= 0.93);
  CHECK(rate <= 0.97);
  CHECK(vertical_rate >= 0.93);
  CHECK(vertical_rate <= 0.97);
}
