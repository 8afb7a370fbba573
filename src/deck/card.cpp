#include "inertc/deck/card.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "inertc/deck/angle.hpp"

namespace inertc {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), is_digit);
}

long long digits_value(std::string_view s) {
  long long v = 0;
  for (char c : s) v = v * 10 + (c - '0');
  return v;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(' ');
  return s.substr(first, last - first + 1);
}

}  // namespace

std::vector<DeckDiagnostic> Diagnostics::sorted() const {
  std::vector<DeckDiagnostic> out = list_;
  std::stable_sort(out.begin(), out.end(), [](const DeckDiagnostic& a, const DeckDiagnostic& b) {
    return a.line != b.line ? a.line < b.line : a.first_column < b.first_column;
  });
  if (out.size() > kMaxDeckDiagnostics) out.resize(kMaxDeckDiagnostics);
  return out;
}

Card::Card(std::string_view image, int line) : image_(image), line_(line) {
  image_.resize(kWidth, ' ');
}

std::string_view Card::text(int first, int last) const {
  return std::string_view(image_).substr(static_cast<std::size_t>(first - 1),
                                         static_cast<std::size_t>(last - first + 1));
}

bool Card::blank(const Field& f) const {
  return trim(text(f)).empty();
}

std::string Card::trimmed(const Field& f) const {
  return std::string(trim(text(f)));
}

std::string Card::trimmed_right(const Field& f) const {
  const std::string_view s = text(f);
  const auto last = s.find_last_not_of(' ');
  return last == std::string_view::npos ? std::string() : std::string(s.substr(0, last + 1));
}

std::vector<Token> Card::tokens(const Field& f) const {
  std::vector<Token> out;
  const std::string_view s = text(f);
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ') ++i;
    out.push_back({std::string(s.substr(start, i - start)), f.first + static_cast<int>(start),
                   f.first + static_cast<int>(i) - 1});
  }
  return out;
}

DeckDiagnostic Card::error(const Field& f, std::string expected) const {
  return error(f, std::move(expected), std::string(text(f)));
}

DeckDiagnostic Card::error(const Field& f, std::string expected, std::string found) const {
  return {line_,
          f.first,
          f.last,
          std::string(code()),
          std::string(f.name),
          std::move(expected),
          std::move(found)};
}

std::optional<DeckDiagnostic> require_blank(const Card& card, const Field& f) {
  if (card.blank(f)) return std::nullopt;
  return card.error(f, "blank columns");
}

namespace {

std::string integer_text(long long min, long long max, Justify justify) {
  return fmt::format("an integer {}-{}{}", min, max,
                     justify == Justify::Right ? ", right-justified" : "");
}

/// Blank: nothing. Otherwise digits (at most 18, so no overflow) in [min, max].
Parsed<std::optional<long long>> read_optional_long(const Card& card, const Field& f,
                                                    Justify justify, long long min, long long max) {
  const std::string_view raw = card.text(f);
  const std::string_view core = trim(raw);
  if (core.empty()) return std::optional<long long>{};
  const bool right_justified = raw.back() != ' ';
  if (!all_digits(core) || core.size() > 18 || (justify == Justify::Right && !right_justified))
    return card.error(f, integer_text(min, max, justify));
  const long long value = digits_value(core);
  if (value < min || value > max) return card.error(f, integer_text(min, max, justify));
  return std::optional<long long>{value};
}

}  // namespace

Parsed<std::optional<int>> read_optional_integer(const Card& card, const Field& f, Justify justify,
                                                 int min, int max) {
  const auto parsed = read_optional_long(card, f, justify, min, max);
  if (!parsed.ok()) return parsed.error();
  if (!parsed.value()) return std::optional<int>{};
  return std::optional<int>{static_cast<int>(*parsed.value())};
}

Parsed<int> read_integer(const Card& card, const Field& f, Justify justify, int min, int max) {
  const auto parsed = read_long(card, f, justify, min, max);
  if (!parsed.ok()) return parsed.error();
  return static_cast<int>(parsed.value());
}

Parsed<long long> read_long(const Card& card, const Field& f, Justify justify, long long min,
                            long long max) {
  const auto parsed = read_optional_long(card, f, justify, min, max);
  if (!parsed.ok()) return parsed.error();
  if (!parsed.value()) return card.error(f, integer_text(min, max, justify));
  return *parsed.value();
}

Parsed<long long> read_digits(const Card& card, const Field& f, std::string_view layout) {
  const std::string_view raw = card.text(f);
  if (!all_digits(raw)) return card.error(f, fmt::format("{} digits {}", raw.size(), layout));
  return digits_value(raw);
}

Parsed<char> read_letter(const Card& card, const Field& f, std::string_view allowed) {
  const char c = card.text(f).front();
  if (allowed.find(c) != std::string_view::npos && c != ' ') return c;
  std::string expected;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (i > 0) expected += i + 1 == allowed.size() ? " or " : ", ";
    expected += allowed[i];
  }
  return card.error(f, expected);
}

Parsed<double> read_angle(const Card& card, const Field& f, int degree_digits, int max_degrees) {
  const std::string layout = degree_digits == 2 ? "DDMMSSsssss" : "DDDMMSSsssss";
  const auto digits = read_digits(card, f, layout);
  if (!digits.ok()) return digits.error();
  const std::string_view raw = card.text(f);
  const auto d = static_cast<int>(digits_value(raw.substr(0, degree_digits)));
  const auto m = static_cast<int>(digits_value(raw.substr(degree_digits, 2)));
  const long long s = digits_value(raw.substr(degree_digits + 2));  // 1e-5 arc-seconds
  if (m >= 60) return card.error(f, fmt::format("minutes below 60 in {}", layout));
  if (s >= 6'000'000) return card.error(f, fmt::format("seconds below 60 in {}", layout));
  // Units of 1e-5 arc-second: an exact integer (below 2^53), so one division and one
  // multiplication are the only roundings.
  const long long units = (static_cast<long long>(d) * 3600 + m * 60) * 100'000 + s;
  if (units > static_cast<long long>(max_degrees) * 3600 * 100'000)
    return card.error(f, fmt::format("at most {} degrees", max_degrees));
  return radians(static_cast<double>(units) / 360'000'000.0);
}

Parsed<double> read_clock(const Card& card, const Field& f) {
  const auto digits = read_digits(card, f, "HHMMSSss");
  if (!digits.ok()) return digits.error();
  const std::string_view raw = card.text(f);
  const auto h = static_cast<int>(digits_value(raw.substr(0, 2)));
  const auto m = static_cast<int>(digits_value(raw.substr(2, 2)));
  const auto cs = static_cast<int>(digits_value(raw.substr(4)));  // centiseconds
  if (h >= 24 || m >= 60 || cs >= 6000)
    return card.error(f, "a time of day HHMMSSss (hours below 24, minutes and seconds below 60)");
  return h * 3600.0 + m * 60.0 + cs / 100.0;
}

Parsed<CivilDate> read_date(const Card& card, const Field& f) {
  const auto digits = read_digits(card, f, "YYYYMMDD");
  if (!digits.ok()) return digits.error();
  const long long v = digits.value();
  const CivilDate date{static_cast<int>(v / 10000), static_cast<int>(v / 100 % 100),
                       static_cast<int>(v % 100)};
  if (!date.valid()) return card.error(f, "a calendar date YYYYMMDD");
  return date;
}

std::optional<double> parse_number(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

Parsed<ExplicitDecimal> read_explicit(const Card& card, const Field& f, bool allow_sign) {
  const std::string core(trim(card.text(f)));
  const std::string expected =
      allow_sign ? "a signed number with a decimal point" : "a number with a decimal point";
  const auto point = core.find('.');
  std::string_view body = core;
  if (allow_sign && !body.empty() && (body.front() == '-' || body.front() == '+'))
    body.remove_prefix(1);
  const bool shape_ok =
      point != std::string::npos && core.find('.', point + 1) == std::string::npos &&
      body.size() > 1 &&
      std::all_of(body.begin(), body.end(), [](char c) { return is_digit(c) || c == '.'; });
  const auto value = shape_ok ? parse_number(core) : std::nullopt;
  if (!value) return card.error(f, expected, core);
  return ExplicitDecimal{*value, static_cast<int>(core.size() - point - 1)};
}

Parsed<double> read_real(const Card& card, const Field& f) {
  const std::string core(trim(card.text(f)));
  const bool has_form = core.find_first_of(".eE") != std::string::npos;
  const auto value = has_form ? parse_number(core) : std::nullopt;
  if (!value) return card.error(f, "a number with a decimal point or in E-notation", core);
  return *value;
}

}  // namespace inertc
