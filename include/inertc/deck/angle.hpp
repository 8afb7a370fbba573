#pragma once
/// \file angle.hpp
/// The one rounding and splitting of an angle into degrees, minutes and seconds with 5 decimals
/// of arc-seconds (0.3 mm on the ground), shared by the deck's `DDMMSSsssss` fields and the
/// listing's `DD MM SS.sssss` columns so that a card and a listing never disagree on a digit or
/// a hemisphere.

#include <numbers>
#include <string>

namespace inertc {

/// Radians in a degree, rounded once: both conversions below use it, so that every stage turns
/// an angle into degrees alike and two outputs of one angle never differ in a last digit.
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

/// Degrees from radians.
[[nodiscard]] constexpr double degrees(double radians) {
  return radians / kRadiansPerDegree;
}

/// Radians from degrees, as the deck's angle fields are read (card.hpp).
[[nodiscard]] constexpr double radians(double degrees) {
  return degrees * kRadiansPerDegree;
}

/// An angle split into degrees, minutes and seconds, rounded to 1e-5 arc-second first so that
/// the rounding carries into minutes and degrees (59.999996" becomes the next minute).
struct Dms {
  int degrees = 0;
  int minutes = 0;
  int seconds = 0;           ///< whole seconds, 0..59
  int seconds_fraction = 0;  ///< the 5 decimals of the seconds, 0..99999
  /// South or west. Never set when every field is zero: a value that rounds to zero (-0.0, or
  /// -1e-13 left by a sum) has no hemisphere of its own and is shown N or E.
  bool negative = false;
};

/// Splits an angle given in radians.
[[nodiscard]] Dms to_dms(double radians);

/// The digits of a card angle field: `DDMMSSsssss` with degree_digits = 2 (latitude),
/// `DDDMMSSsssss` with 3 (longitude).
[[nodiscard]] std::string card_angle_digits(const Dms& angle, int degree_digits);

/// The longitude difference `to - from`, radians, reduced to (-pi, pi]: the short way round the
/// parallel. Longitudes are kept in (-pi, pi] (the card's 180° limit), so a raw difference
/// across the antimeridian is off by 2 pi; every longitude difference the program forms (eq. 3.2,
/// the checks, the simulator, figures and maps) goes through this one function. With from = 0
/// it reduces an absolute longitude (one moved past 180° by an adjustment or a simulation) to
/// (-pi, pi].
[[nodiscard]] double longitude_difference(double to, double from);

/// `positive` (N or E) or `negative` (S or W).
[[nodiscard]] inline char hemisphere(const Dms& angle, char positive, char negative) {
  return angle.negative ? negative : positive;
}

}  // namespace inertc
