#pragma once
/// \file format.hpp
/// Number formatting for the printed listing (docs/LISTING.md): fixed-width numbers
/// that never print asterisks, angles in degrees, minutes and seconds with 5 decimals of
/// arc-seconds (0.15 mm on the ground), metres with their unit, and the UTC date and time of
/// the page heading. Pure functions of their arguments (no locale, no environment).

#include <cstdint>
#include <string>

namespace inertc {

/// `value` right-aligned in `width` columns with `decimals` decimals. When the fixed form is
/// wider than `width` it is printed in E-notation in the same width, with as many significant
/// digits as fit; only when not even one digit fits does the text exceed `width`, so that a
/// number is never lost to asterisks. A value that rounds to zero prints without a minus sign.
[[nodiscard]] std::string fixed(double value, int width, int decimals);

/// `value` right-aligned in `width` columns in E-notation with `digits` digits after the
/// point (fewer if they do not fit, as with fixed()). For the system parameters, whose size
/// ranges over many decades (S3, S6 in rad/s^2 are of the order of 1e-12).
[[nodiscard]] std::string scientific(double value, int width, int digits);

/// A length in metres with its unit: fixed(value, width, decimals) followed by " m".
[[nodiscard]] std::string metres(double value, int width, int decimals);

/// An angle split into degrees, minutes and seconds, rounded to 1e-5 arc-second first so that
/// the rounding carries into minutes and degrees (59.999996" becomes the next minute).
struct Dms {
  int degrees = 0;
  int minutes = 0;
  int seconds = 0;           ///< whole seconds, 0..59
  int seconds_fraction = 0;  ///< the 5 decimals of the seconds, 0..99999
  bool negative = false;     ///< south or west; never set when every field is zero
};

/// Splits an angle given in radians.
[[nodiscard]] Dms to_dms(double radians);

/// Latitude (radians) as `DD MM SS.sssss H`, H = N or S: 16 characters.
[[nodiscard]] std::string latitude_dms(double radians);
/// Longitude (radians, positive east) as `DDD MM SS.sssss H`, H = E or W: 17 characters.
[[nodiscard]] std::string longitude_dms(double radians);

/// Seconds since 1970-01-01 00:00:00 UTC as `YYYY-MM-DD HH:MM:SS UTC` (proleptic Gregorian).
[[nodiscard]] std::string utc_date_time(std::int64_t seconds_since_epoch);

}  // namespace inertc
