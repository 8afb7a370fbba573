#include "inertc/deck/ellipsoid.hpp"

#include <cmath>

namespace inertc {

Ellipsoid::Ellipsoid(std::string name, double a, double inverse_flattening)
    : name_(std::move(name)),
      a_(a),
      inverse_flattening_(inverse_flattening),
      geodesic_(a, 1.0 / inverse_flattening) {}

Ellipsoid Ellipsoid::grs80() {
  return {"GRS 80", 6378137.0, 298.257222101};
}

// M = a(1 - e^2) / (1 - e^2 sin^2 phi)^(3/2),  N = a / (1 - e^2 sin^2 phi)^(1/2).
double Ellipsoid::meridian_radius(double phi) const {
  const double f = flattening();
  const double e2 = f * (2.0 - f);
  const double w2 = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  return a_ * (1.0 - e2) / (w2 * std::sqrt(w2));
}

double Ellipsoid::prime_vertical_radius(double phi) const {
  const double f = flattening();
  const double e2 = f * (2.0 - f);
  return a_ / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
}

}  // namespace inertc
