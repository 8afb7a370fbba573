#include "inertc/adjustment/error_ellipse.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

void require_probability(double p) {
  if (!(std::isfinite(p) && p > 0.0 && p < 1.0))
    throw std::invalid_argument("confidence level must lie strictly between 0 and 1, got " +
                                std::to_string(p));
}

void require_df(int df) {
  if (df <= 0)
    throw std::invalid_argument("degrees of freedom must be > 0, got " + std::to_string(df));
}

}  // namespace

double ErrorEllipse::azimuth_degrees() const {
  return degrees(azimuth);
}

ErrorEllipse ErrorEllipse::scaled(double factor) const {
  return {semi_major * factor, semi_minor * factor, azimuth};
}

ErrorEllipse error_ellipse(double c_nn, double c_ne, double c_ee) {
  if (!(std::isfinite(c_nn) && std::isfinite(c_ne) && std::isfinite(c_ee)) || c_nn < 0.0 ||
      c_ee < 0.0)
    throw std::invalid_argument(
        "error ellipse: the north/east covariance must be finite with "
        "non-negative variances, got [" +
        std::to_string(c_nn) + ", " + std::to_string(c_ne) + "; " + std::to_string(c_ee) + "]");
  // Eigenvalues of a symmetric 2x2 matrix: mean +- radius. The smaller one is taken as
  // det / larger, which keeps its relative accuracy when the ellipse is very flat (the
  // difference mean - radius would cancel).
  const double mean = 0.5 * (c_nn + c_ee);
  const double radius = std::hypot(0.5 * (c_nn - c_ee), c_ne);
  const double larger = mean + radius;
  double determinant = c_nn * c_ee - c_ne * c_ne;
  if (determinant < 0.0) {
    if (determinant < -1e-12 * larger * larger)
      throw std::invalid_argument(
          "error ellipse: the north/east covariance is not positive "
          "semi-definite (determinant " +
          std::to_string(determinant) + ")");
    determinant = 0.0;
  }
  const double smaller = larger > 0.0 ? std::min(determinant / larger, larger) : 0.0;
  // The major axis makes the angle theta with north (toward east) where
  // tan 2 theta = 2 c_ne / (c_nn - c_ee).
  double azimuth = 0.5 * std::atan2(2.0 * c_ne, c_nn - c_ee);
  if (azimuth < 0.0) azimuth += std::numbers::pi;
  if (azimuth >= std::numbers::pi) azimuth -= std::numbers::pi;
  return {std::sqrt(larger), std::sqrt(smaller), azimuth};
}

double ellipse_scale(double probability) {
  require_probability(probability);
  return std::sqrt(boost::math::quantile(boost::math::chi_squared(2.0), probability));
}

double ellipse_scale(double probability, int df) {
  require_probability(probability);
  require_df(df);
  return std::sqrt(2.0 * boost::math::quantile(boost::math::fisher_f(2.0, df), probability));
}

double interval_scale(double probability) {
  require_probability(probability);
  return boost::math::quantile(boost::math::normal(), 0.5 * (1.0 + probability));
}

double interval_scale(double probability, int df) {
  require_probability(probability);
  require_df(df);
  return boost::math::quantile(boost::math::students_t(df), 0.5 * (1.0 + probability));
}

}  // namespace inertc
