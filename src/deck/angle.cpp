#include "inertc/deck/angle.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace inertc {

Dms to_dms(double radians) {
  // Round once, in integer units of 1e-5 arc-second, then split: the carries are exact.
  constexpr long long kPerSecond = 100000;
  constexpr long long kPerMinute = 60 * kPerSecond;
  constexpr long long kPerDegree = 60 * kPerMinute;
  const double value = degrees(radians);
  const long long units = std::llround(std::abs(value) * static_cast<double>(kPerDegree));
  Dms dms;
  dms.degrees = static_cast<int>(units / kPerDegree);
  dms.minutes = static_cast<int>(units % kPerDegree / kPerMinute);
  dms.seconds = static_cast<int>(units % kPerMinute / kPerSecond);
  dms.seconds_fraction = static_cast<int>(units % kPerSecond);
  dms.negative = value < 0.0 && units != 0;
  return dms;
}

double longitude_difference(double to, double from) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // std::remainder is exact and gives [-pi, pi]; -pi is the same meridian as pi.
  const double d = std::remainder(to - from, kTwoPi);
  return d <= -std::numbers::pi ? d + kTwoPi : d;
}

std::string card_angle_digits(const Dms& angle, int degree_digits) {
  return fmt::format("{:0{}}{:02}{:02}{:05}", angle.degrees, degree_digits, angle.minutes,
                     angle.seconds, angle.seconds_fraction);
}

}  // namespace inertc
