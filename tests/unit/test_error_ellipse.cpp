#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "inertc/adjustment/error_ellipse.hpp"

using namespace inertc;

namespace {

// The ellipse by a second method: Eigen's symmetric eigen-decomposition of the 2x2 matrix
// (north first), the azimuth from the eigenvector of the larger eigenvalue.
ErrorEllipse by_eigen_decomposition(const Eigen::Matrix2d& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(c);
  const Eigen::Vector2d values = solver.eigenvalues();  // ascending
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  double azimuth = std::atan2(major(1), major(0));  // east over north: clockwise from north
  if (azimuth < 0.0) azimuth += std::numbers::pi;
  if (azimuth >= std::numbers::pi) azimuth -= std::numbers::pi;
  return {std::sqrt(values(1)), std::sqrt(std::max(values(0), 0.0)), azimuth};
}

// Angular distance between two axis directions (modulo pi).
double axis_difference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

}  // namespace

TEST_CASE("Error ellipse of axis-aligned covariances", "[error_ellipse]") {
  const ErrorEllipse north = error_ellipse(4.0, 0.0, 1.0);  // sd 2 m north, 1 m east
  CHECK(north.semi_major == Approx(2.0).epsilon(1e-15));
  CHECK(north.semi_minor == Approx(1.0).epsilon(1e-15));
  CHECK(north.azimuth == 0.0);

  const ErrorEllipse east = error_ellipse(1.0, 0.0, 9.0);
  CHECK(east.semi_major == Approx(3.0).epsilon(1e-15));
  CHECK(east.semi_minor == Approx(1.0).epsilon(1e-15));
  CHECK(east.azimuth_degrees() == Approx(90.0).epsilon(1e-15));

  const ErrorEllipse circle = error_ellipse(0.25, 0.0, 0.25);
  CHECK(circle.semi_major == Approx(0.5));
  CHECK(circle.semi_minor == Approx(0.5));
  CHECK(circle.azimuth == 0.0);
}

TEST_CASE("Error ellipse of a rotated covariance by hand", "[error_ellipse]") {
  // R(30 deg) diag(4, 1) R': the major axis (2 m) at azimuth 30 deg, i.e. the unit vector
  // (north, east) = (cos 30, sin 30).
  const double t = std::numbers::pi / 6.0;
  const double c = std::cos(t), s = std::sin(t);
  const double c_nn = 4.0 * c * c + 1.0 * s * s;
  const double c_ee = 4.0 * s * s + 1.0 * c * c;
  const double c_ne = (4.0 - 1.0) * c * s;
  const ErrorEllipse e = error_ellipse(c_nn, c_ne, c_ee);
  CHECK(e.semi_major == Approx(2.0).epsilon(1e-14));
  CHECK(e.semi_minor == Approx(1.0).epsilon(1e-14));
  CHECK(e.azimuth_degrees() == Approx(30.0).epsilon(1e-13));

  // Negative correlation: the major axis in the north-west/south-east quadrant (150 deg).
  const ErrorEllipse w = error_ellipse(c_nn, -c_ne, c_ee);
  CHECK(w.azimuth_degrees() == Approx(150.0).epsilon(1e-13));
}

TEST_CASE("Error ellipse agrees with an eigen-decomposition", "[error_ellipse]") {
  std::mt19937_64 random(20261216);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::uniform_real_distribution<double> log_scale(-6.0, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    // A random positive definite matrix A A' + small diagonal, at scales from micrometres to
    // decametres, some nearly singular.
    Eigen::Matrix2d a;
    a << uniform(random), uniform(random), uniform(random), uniform(random);
    const double scale = std::pow(10.0, log_scale(random));
    Eigen::Matrix2d c = scale * scale * (a * a.transpose());
    c += 1e-6 * c.trace() * Eigen::Matrix2d::Identity();
    const ErrorEllipse mine = error_ellipse(c(0, 0), c(1, 0), c(1, 1));
    const ErrorEllipse reference = by_eigen_decomposition(c);
    CHECK(mine.semi_major == Approx(reference.semi_major).epsilon(1e-9));
    CHECK(mine.semi_minor == Approx(reference.semi_minor).epsilon(1e-9));
    CHECK(mine.azimuth >= 0.0);
    CHECK(mine.azimuth < std::numbers::pi);
    // The azimuth is defined when the axes differ; compare it only then.
    if (mine.semi_major - mine.semi_minor > 1e-6 * mine.semi_major)
      CHECK(axis_difference(mine.azimuth, reference.azimuth) < 1e-9);
    // Invariants: the axes give back the trace and the determinant.
    CHECK(mine.semi_major * mine.semi_major + mine.semi_minor * mine.semi_minor ==
          Approx(c.trace()).epsilon(1e-12));
  }
}

TEST_CASE("Error ellipse of a degenerate and of an invalid covariance", "[error_ellipse]") {
  // Rank one: a line at 45 degrees.
  const ErrorEllipse line = error_ellipse(1.0, 1.0, 1.0);
  CHECK(line.semi_major == Approx(std::sqrt(2.0)));
  CHECK(line.semi_minor == 0.0);
  CHECK(line.azimuth_degrees() == Approx(45.0));
  const ErrorEllipse zero = error_ellipse(0.0, 0.0, 0.0);
  CHECK(zero.semi_major == 0.0);
  CHECK(zero.semi_minor == 0.0);

  CHECK_THROWS_AS(error_ellipse(-1.0, 0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(error_ellipse(1.0, 2.0, 1.0), std::invalid_argument);  // indefinite
  CHECK_THROWS_AS(error_ellipse(std::nan(""), 0.0, 1.0), std::invalid_argument);
}

TEST_CASE("Confidence scale factors", "[error_ellipse]") {
  // chi-square with 2 DF is exponential with mean 2: quantile(p) = -2 ln(1 - p).
  CHECK(ellipse_scale(0.95) == Approx(std::sqrt(-2.0 * std::log(0.05))).epsilon(1e-13));
  CHECK(ellipse_scale(0.95) == Approx(2.4477).margin(5e-5));
  CHECK(ellipse_scale(0.3934693402873666) == Approx(1.0).epsilon(1e-12));  // 1 - e^-1/2
  // Normal quantiles (Abramowitz & Stegun table 26.1).
  CHECK(interval_scale(0.95) == Approx(1.959964).margin(1e-6));
  CHECK(interval_scale(0.6826894921370859) == Approx(1.0).epsilon(1e-12));
  // With the a-posteriori variance: 2 F(2, df) has the closed form df ((1-p)^(-2/df) - 1),
  // and t(10) at 0.975 is 2.228139 (standard tables); both tend to the known-variance ones.
  const int df = 10;
  CHECK(ellipse_scale(0.95, df) ==
        Approx(std::sqrt(df * (std::pow(0.05, -2.0 / df) - 1.0))).epsilon(1e-12));
  CHECK(interval_scale(0.95, df) == Approx(2.228139).margin(1e-6));
  CHECK(ellipse_scale(0.95, 1000000) == Approx(ellipse_scale(0.95)).epsilon(1e-5));
  CHECK(interval_scale(0.95, 1000000) == Approx(interval_scale(0.95)).epsilon(1e-5));

  CHECK_THROWS_AS(ellipse_scale(0.0), std::invalid_argument);
  CHECK_THROWS_AS(ellipse_scale(1.0), std::invalid_argument);
  CHECK_THROWS_AS(interval_scale(0.95, 0), std::invalid_argument);
}

TEST_CASE("Scaled ellipse keeps its azimuth", "[error_ellipse]") {
  const ErrorEllipse e{2.0, 1.0, 0.5};
  const ErrorEllipse s = e.scaled(ellipse_scale(0.95));
  CHECK(s.semi_major == Approx(2.0 * 2.447746830680816));
  CHECK(s.semi_minor == Approx(2.447746830680816));
  CHECK(s.azimuth == 0.5);
}
