#include "inertc/report/format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <numbers>

namespace inertc {

namespace {

/// True when the text holds a minus sign and no digit other than 0 ("-0.000").
bool negative_zero(const std::string& text) {
  if (text.find('-') == std::string::npos) return false;
  for (const char c : text)
    if (c >= '1' && c <= '9') return false;
  return true;
}

/// The widest E-notation of `value` with at most `digits` decimals that fits in `width`, or
/// the one with no decimals when none fits (wider than asked, but never asterisks).
std::string e_notation(double value, int width, int digits) {
  for (int d = digits; d >= 0; --d) {
    std::string text = fmt::format("{:.{}E}", value, d);
    if (static_cast<int>(text.size()) <= width || d == 0) return fmt::format("{:>{}}", text, width);
  }
  return {};  // not reached: the loop returns at d == 0
}

}  // namespace

std::string column(std::string_view text, int width) {
  if (text.size() >= static_cast<std::size_t>(width)) {
    std::string out(1, ' ');  // (not " " + std::string: GCC 12 warns falsely, -Wrestrict)
    out.append(text);
    return out;
  }
  return fmt::format("{:>{}}", text, width);
}

std::string fixed(double value, int width, int decimals) {
  if (!std::isfinite(value)) return fmt::format("{:>{}}", std::isnan(value) ? "NAN" : "INF", width);
  std::string text = fmt::format("{:>{}.{}f}", value, width, decimals);
  if (negative_zero(text)) text = fmt::format("{:>{}.{}f}", 0.0, width, decimals);
  if (static_cast<int>(text.size()) <= width) return text;
  // The fixed form overflows: keep every significant digit that still fits.
  return e_notation(value, width, width);
}

std::string scientific(double value, int width, int digits) {
  if (!std::isfinite(value)) return fmt::format("{:>{}}", std::isnan(value) ? "NAN" : "INF", width);
  return e_notation(value == 0.0 ? 0.0 : value, width, digits);
}

std::string metres(double value, int width, int decimals) {
  return fixed(value, width, decimals) + " m";
}

namespace {
std::string dms_text(const Dms& d, int degree_width, char positive, char negative) {
  return fmt::format("{:>{}} {:02} {:02}.{:05} {}", d.degrees, degree_width, d.minutes, d.seconds,
                     d.seconds_fraction, hemisphere(d, positive, negative));
}
}  // namespace

std::string latitude_dms(double radians) {
  return dms_text(to_dms(radians), 2, 'N', 'S');
}

std::string longitude_dms(double radians) {
  return dms_text(to_dms(radians), 3, 'E', 'W');
}

std::string utc_date_time(std::int64_t seconds_since_epoch) {
  using namespace std::chrono;
  const sys_seconds time{seconds{seconds_since_epoch}};
  const sys_days day = floor<days>(time);
  const year_month_day date{day};
  const hh_mm_ss clock{time - day};
  return fmt::format("{:04}-{:02}-{:02} {:02}:{:02}:{:02} UTC", static_cast<int>(date.year()),
                     static_cast<unsigned>(date.month()), static_cast<unsigned>(date.day()),
                     clock.hours().count(), clock.minutes().count(), clock.seconds().count());
}

std::string in_capitals(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

std::string in_lower_case(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string markup_escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<std::string> wrap_words(std::string_view text, std::size_t width,
                                    std::string_view indent, std::string_view continuation) {
  std::vector<std::string> lines;
  std::string line(indent);
  bool has_words = false;
  for (std::size_t start = 0; start < text.size();) {
    // A word with the blanks before it: they separate it from the previous one on its line.
    const std::size_t first = text.find_first_not_of(' ', start);
    if (first == std::string_view::npos) break;
    const std::size_t end = std::min(text.find(' ', first), text.size());
    const std::string_view word = text.substr(first, end - first);
    const std::string_view blanks = has_words ? text.substr(start, first - start) : "";
    if (has_words && line.size() + blanks.size() + word.size() > width) {
      lines.push_back(std::move(line));
      line = std::string(continuation);
      line += word;
    } else {
      line += blanks;
      line += word;
    }
    has_words = true;
    start = end;
  }
  if (has_words) lines.push_back(std::move(line));
  return lines;
}

}  // namespace inertc
