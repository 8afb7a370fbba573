#pragma once
/// \file format.hpp
/// Number formatting for the printed listing (docs/LISTING.md): fixed-width numbers
/// that never print asterisks, angles in degrees, minutes and seconds with 5 decimals of
/// arc-seconds (0.15 mm on the ground), metres with their unit, and the UTC date and time of
/// the page heading. Pure functions of their arguments (no locale, no environment).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/angle.hpp"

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

/// `text` right-aligned in `width` columns, with one blank before it when it fills them: so that
/// two such cells never run together (the 7-digit station numbers of NUMBERS=WIDE in a table
/// made for 4-digit ones), and a table of short numbers is the same as with "{:>width}".
[[nodiscard]] std::string column(std::string_view text, int width);

/// A length in metres with its unit: fixed(value, width, decimals) followed by " m".
[[nodiscard]] std::string metres(double value, int width, int decimals);

/// Latitude (radians) as `DD MM SS.sssss H`, H = N or S: 16 characters (to_dms()).
[[nodiscard]] std::string latitude_dms(double radians);
/// Longitude (radians, positive east) as `DDD MM SS.sssss H`, H = E or W: 17 characters.
[[nodiscard]] std::string longitude_dms(double radians);

/// `text` with its ASCII letters in capitals, as the listing's summary prints the reasons and
/// stops that come in lower-case words (no locale: the same bytes everywhere).
[[nodiscard]] std::string in_capitals(std::string text);
/// `text` with its ASCII letters in lower case, as the figures' file names are made.
[[nodiscard]] std::string in_lower_case(std::string text);

/// `text` with the characters that XML and HTML treat as markup (& < > ") escaped as
/// entities, for the KML and the figures' index page.
[[nodiscard]] std::string markup_escaped(std::string_view text);

/// Seconds since 1970-01-01 00:00:00 UTC as `YYYY-MM-DD HH:MM:SS UTC` (proleptic Gregorian).
[[nodiscard]] std::string utc_date_time(std::int64_t seconds_since_epoch);

/// `text` over as many lines of at most `width` characters as it needs, broken at blanks so
/// that no number or word is split (a word longer than the width stands alone on its line):
/// the first line begun by `indent`, the others by `continuation`. Blanks inside a line are kept
/// as the text has them; those at a break are dropped.
[[nodiscard]] std::vector<std::string> wrap_words(std::string_view text, std::size_t width,
                                                  std::string_view indent,
                                                  std::string_view continuation);

}  // namespace inertc
