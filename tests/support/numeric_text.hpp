#pragma once
// Compares two listings as text whose decimal numbers may differ in their last printed digit:
// lines must have the same length and the same words, except that a word holding a decimal
// number (a point or an exponent) may differ by two units of its last printed digit plus one
// part in a million, and so may a ratio "1:N" (section 14 prints the external reliability's
// ratios of about 1:10^9 to every digit, where the last digits are the summation order's
// noise). Integers (SSNs, counts, degrees) and every other word compare exactly.
// Test support only.

#include <cmath>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/text_files.hpp"

namespace inertc::test {

/// A decimal number as printed, with the size of one unit of its last digit.
struct PrintedNumber {
  double value = 0.0;
  double unit = 0.0;
};

inline std::optional<PrintedNumber> printed_number(const std::string& word) {
  // Fixed with a point ("-0.0395", "07.39636") or E-notation ("1.2E-05", "1E-03").
  static const std::regex pattern(R"([+-]?(\d+\.\d*|\.\d+|\d+(?=[eE]))([eE][+-]?\d+)?)");
  std::smatch m;
  if (!std::regex_match(word, m, pattern)) return std::nullopt;
  const std::string mantissa = m[1];
  const auto point = mantissa.find('.');
  const int decimals =
      point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const int exponent = m[2].matched ? std::stoi(m[2].str().substr(1)) : 0;
  return PrintedNumber{std::stod(word), std::pow(10.0, exponent - decimals)};
}

inline std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

/// A ratio "1:N" as printed: N, whose last digit is a unit.
inline std::optional<PrintedNumber> printed_ratio(const std::string& word) {
  static const std::regex pattern(R"(1:(\d+))");
  std::smatch m;
  if (!std::regex_match(word, m, pattern)) return std::nullopt;
  return PrintedNumber{std::stod(m[1].str()), 1.0};
}

/// Empty when `actual` matches `expected`, else the first difference in words.
inline std::string first_difference(const std::string& expected, const std::string& actual) {
  const std::vector<std::string> e = lines_of(expected), a = lines_of(actual);
  for (std::size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    const std::string where = "line " + std::to_string(i + 1) + ": ";
    if (i >= e.size()) return where + "unexpected \"" + a[i] + "\"";
    if (i >= a.size()) return where + "missing \"" + e[i] + "\"";
    if (e[i].size() != a[i].size())
      return where + "length differs\n  expected \"" + e[i] + "\"\n  actual   \"" + a[i] + "\"";
    const std::vector<std::string> ew = split_words(e[i]), aw = split_words(a[i]);
    if (ew.size() != aw.size())
      return where + "words differ\n  expected \"" + e[i] + "\"\n  actual   \"" + a[i] + "\"";
    for (std::size_t k = 0; k < ew.size(); ++k) {
      if (ew[k] == aw[k]) continue;
      auto x = printed_number(ew[k]);
      auto y = printed_number(aw[k]);
      if (!x && !y) {
        x = printed_ratio(ew[k]);
        y = printed_ratio(aw[k]);
      }
      const bool close =
          x && y && std::abs(x->value - y->value) <= 2.0 * x->unit + 1e-6 * std::abs(x->value);
      if (!close)
        return where + "\"" + aw[k] + "\" where \"" + ew[k] + "\" was expected\n  expected \"" +
               e[i] + "\"\n  actual   \"" + a[i] + "\"";
    }
  }
  return {};
}

}  // namespace inertc::test
