// FGDC-STD-007.2-1998 network and local accuracies (fgdc_accuracy.hpp), against numbers NGS
// publishes and computed by hand, and the 95 % claim by simulation.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "inertc/adjustment/fgdc_accuracy.hpp"

namespace {

/// The covariance (cm^2) of standard deviations sn, se (cm) and correlation rho.
Eigen::Matrix2d covariance(double sn, double se, double rho) {
  Eigen::Matrix2d c;
  c << sn * sn, rho * sn * se, rho * sn * se, se * se;
  return c;
}

}  // namespace

TEST_CASE("FGDC 95 % radius: the accuracies on NGS's accuracy data sheets", "[fgdc]") {
  // NGS's "Local and Network Accuracy" data sheets (program lna_ret) print SD_N, SD_E (cm, to
  // 0.01) and CorrNE with the 95 % horizontal accuracy: the radius must agree to the rounding
  // of the printed SDs (0.005 cm each, a few hundredths on the radius).
  struct Sheet {
    double sn, se, rho, horizontal;
  };
  const Sheet sheets[] = {
      {1.09, 1.16, -0.29902673, 2.79},  // GV0652 NETWORK
      {0.80, 0.89, -0.10127264, 2.07},  // GV0652 LOCAL to GV6114
      {0.29, 0.29, -0.15585453, 0.71},  // HZ1629 NETWORK
      {0.42, 0.38, +0.74478411, 1.06},  // GW1129 LOCAL to GW2602
  };
  for (const Sheet& s : sheets) {
    INFO(s.sn << " " << s.se << " " << s.rho);
    CHECK(inertc::fgdc_radius_95(covariance(s.sn, s.se, s.rho)) ==
          Approx(s.horizontal).margin(0.015));
  }
}

TEST_CASE("FGDC 95 % radius: by hand, and the circular factor 1.7308", "[fgdc]") {
  // GV0652's network numbers by hand: eigenvalues of [[1.1881, -0.37808], [-0.37808, 1.3456]]
  // are 1.26685 +- 0.38612, so sigma_max = 1.28568, sigma_min = 0.93847, C = 0.72994 and
  // K = 1.960790 + 0.004071 C + 0.114276 C^2 + 0.371625 C^3 = 2.16918: r = 2.78887 cm.
  CHECK(inertc::fgdc_radius_95(covariance(1.09, 1.16, -0.29902673)) ==
        Approx(2.78887).epsilon(2e-5));
  // A circular error of 1 cm each way: K(1) = 2.450762, the exact 95 % radius is
  // 1.7308 sqrt(1 + 1) = 2.44773 (sqrt(chi2(0.95, 2)) = 2.44775): within 0.13 %.
  const double circle = inertc::fgdc_radius_95(covariance(1.0, 1.0, 0.0));
  CHECK(circle == Approx(2.450762).epsilon(1e-9));
  CHECK(circle == Approx(inertc::kCircular95Factor * std::sqrt(2.0)).epsilon(0.0013));
  // A degenerate ellipse (C = 0) is one-dimensional: K(0) = 1.96079, near the normal 1.95996.
  CHECK(inertc::fgdc_radius_95(covariance(0.0, 1.0, 0.0)) == Approx(1.960790).epsilon(1e-9));
  CHECK(inertc::fgdc_radius_95(Eigen::Matrix2d::Zero()) == 0.0);
}

TEST_CASE("FGDC 95 % radius: the circle holds 95 % of simulated positions", "[fgdc]") {
  std::mt19937_64 random(20240623);
  std::normal_distribution<double> normal;
  for (const double rho : {-0.6, 0.0, 0.3, 0.9}) {
    const Eigen::Matrix2d c = covariance(2.0, 1.0, rho);
    const double r = inertc::fgdc_radius_95(c);
    const Eigen::Matrix2d l = c.llt().matrixL();
    const int n = 200000;
    int inside = 0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d z(normal(random), normal(random));
      inside += (l * z).norm() <= r ? 1 : 0;
    }
    // Binomial sd of the fraction: sqrt(0.95 * 0.05 / n) = 0.0005; the approximation's
    // 0.4 % on the radius moves the probability by a few tenths of a percent at most.
    INFO("rho " << rho);
    CHECK(static_cast<double>(inside) / n == Approx(0.95).margin(0.004));
  }
}

TEST_CASE("FGDC accuracies: network per station, local per line and its median per station",
          "[fgdc]") {
  const auto quality = [](double sn, double se) {
    inertc::PositionQuality q;
    q.covariance = Eigen::Matrix3d::Zero();
    q.covariance(0, 0) = sn * sn;  // metres
    q.covariance(1, 1) = se * se;
    q.covariance(2, 2) = 1.0;
    return q;
  };
  std::vector<inertc::StationQuality> stations{
      {0, 1, quality(0.01, 0.01)}, {1, 2, quality(0.02, 0.02)}, {2, 3, quality(0.03, 0.03)}};
  std::vector<inertc::RelativeQuality> lines{{{0, 1}, 1, 2, quality(0.01, 0.01)},
                                             {{1, 2}, 2, 3, quality(0.02, 0.02)},
                                             {{0, 2}, 1, 3, quality(0.04, 0.04)}};
  const inertc::FgdcAccuracies a = inertc::fgdc_accuracies(stations, lines);
  REQUIRE(a.stations.size() == 3);
  REQUIRE(a.lines.size() == 3);
  const double k1 = 2.450762;  // K of a circle, cm per cm
  CHECK(a.stations[1].network_cm == Approx(2.0 * k1));
  CHECK(a.lines[2].local_cm == Approx(4.0 * k1));
  // Station 1 is on lines of 1 and 4 cm (median 2.5); station 2 on 1 and 2 (1.5).
  CHECK(*a.stations[0].local_cm == Approx(2.5 * k1));
  CHECK(*a.stations[1].local_cm == Approx(1.5 * k1));
}
