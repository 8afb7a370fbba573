#pragma once
/// \file ellipsoid.hpp
/// The deck's reference ellipsoid (`*13*`; GRS 80 by default) and the radii of curvature that
/// turn metre standard errors into radians (thesis §4.3.3).

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <string>

namespace inertc {

/// Metres per radian of latitude (M) and of longitude (N cos phi) at one latitude.
struct MetresPerRadian {
  double latitude = 0.0;
  double longitude = 0.0;
};

/// A position on the ellipsoid.
struct GeodeticPoint {
  double latitude = 0.0;   ///< radians
  double longitude = 0.0;  ///< radians, positive east
};

class Ellipsoid {
 public:
  /// \param name datum / ellipsoid name as on the `*13*` card
  /// \param a semi-major axis, metres
  /// \param inverse_flattening 1/f
  Ellipsoid(std::string name, double a, double inverse_flattening);

  /// GRS 80: a = 6378137 m, 1/f = 298.257222101 (the default without a `*13*` record).
  [[nodiscard]] static Ellipsoid grs80();

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] double a() const { return a_; }
  [[nodiscard]] double inverse_flattening() const { return inverse_flattening_; }
  [[nodiscard]] double flattening() const { return 1.0 / inverse_flattening_; }

  /// Meridian radius of curvature M at latitude phi (radians), metres.
  [[nodiscard]] double meridian_radius(double phi) const;
  /// Prime-vertical radius of curvature N at latitude phi (radians), metres.
  [[nodiscard]] double prime_vertical_radius(double phi) const;
  /// M and N cos(phi) at latitude phi (radians): what turns metres on the ground into radians
  /// of latitude and longitude there.
  [[nodiscard]] MetresPerRadian metres_per_radian(double phi) const {
    return {meridian_radius(phi), prime_vertical_radius(phi) * std::cos(phi)};
  }
  /// GeographicLib geodesic calculations on this ellipsoid.
  [[nodiscard]] const GeographicLib::Geodesic& geodesic() const { return geodesic_; }

 private:
  std::string name_;
  double a_;
  double inverse_flattening_;
  GeographicLib::Geodesic geodesic_;
};

}  // namespace inertc
