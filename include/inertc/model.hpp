#pragma once
/// \file model.hpp
/// The observation model of eq. 3.2 (Challstrom 1982, §3.1): the latitude, longitude and
/// elevation differences an inertial system shows between consecutive readings i, j of a leg,
/// given the true positions and the nine system parameters S1..S9.

#include <array>

namespace inertc {

/// System parameter values S1..S9 (index 0..8). S1, S2, S4, S5 unitless; S3, S6 rad/s^2;
/// S7, S8 metres per radian; S9 m/s. A category left out of the model is 0.
using SystemParameters = std::array<double, 9>;

/// A station position with the time of the reading made there.
struct TimedPosition {
  double latitude = 0.0;   ///< radians
  double longitude = 0.0;  ///< radians, positive east
  double elevation = 0.0;  ///< metres
  double time = 0.0;       ///< seconds since t0
};

/// Coordinate differences as shown by the system: radians, radians, metres.
struct CoordinateDifference {
  double latitude = 0.0;
  double longitude = 0.0;
  double elevation = 0.0;
};

/// Eq. 3.2: the differences shown between readings i and j.
[[nodiscard]] inline CoordinateDifference challstrom_difference(const SystemParameters& s,
                                                                const TimedPosition& i,
                                                                const TimedPosition& j) {
  const double dphi = j.latitude - i.latitude;
  const double dlam = j.longitude - i.longitude;
  const double dt2 = j.time * j.time - i.time * i.time;
  return {(1.0 + s[0]) * dphi + s[1] * dlam + s[2] * dt2,
          (1.0 + s[3]) * dlam + s[4] * dphi + s[5] * dt2,
          (j.elevation - i.elevation) + s[6] * dphi + s[7] * dlam + s[8] * (j.time - i.time)};
}

}  // namespace inertc
