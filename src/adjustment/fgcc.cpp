#include "inertc/adjustment/fgcc.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace inertc {

namespace {

struct Threshold {
  FgccOrder order;
  double denominator;
  std::string_view words;
};

// Best first, so that the first threshold a ratio reaches is its class.
constexpr std::array<Threshold, 6> kThresholds{{
    {FgccOrder::First, 100000.0, "FIRST ORDER"},
    {FgccOrder::SecondClassI, 50000.0, "SECOND ORDER CLASS I"},
    {FgccOrder::SecondClassII, 20000.0, "SECOND ORDER CLASS II"},
    {FgccOrder::ThirdClassI, 10000.0, "THIRD ORDER CLASS I"},
    {FgccOrder::ThirdClassII, 5000.0, "THIRD ORDER CLASS II"},
    {FgccOrder::BelowThirdClassII, 0.0, "BELOW THIRD ORDER CLASS II"},
}};

const Threshold& threshold(FgccOrder order) {
  for (const Threshold& t : kThresholds) {
    if (t.order == order) return t;
  }
  throw std::invalid_argument("FGCC: unknown order " + std::to_string(static_cast<int>(order)));
}

}  // namespace

RelativeAccuracy RelativeAccuracy::of(double length, double discrepancy) {
  if (!std::isfinite(length) || length <= 0.0 || !std::isfinite(discrepancy)) {
    throw std::invalid_argument(fmt::format(
        "relative accuracy: need a finite length > 0 and a finite discrepancy, got length {} m, "
        "discrepancy {} m",
        length, discrepancy));
  }
  if (discrepancy == 0.0) return {std::numeric_limits<double>::infinity()};
  return {length / std::abs(discrepancy)};
}

bool RelativeAccuracy::unbounded() const {
  return std::isinf(denominator);
}

namespace {

std::string grouped_digits(const std::string& digits) {
  std::string out;
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out.push_back(',');
    out.push_back(digits[k]);
  }
  return out;
}

}  // namespace

std::string with_separators(unsigned long long value) {
  return grouped_digits(std::to_string(value));
}

std::string ratio_text(const RelativeAccuracy& accuracy, const RatioStyle& style) {
  if (accuracy.unbounded()) return std::string(style.unbounded);
  double a = std::floor(accuracy.denominator);
  std::string_view prefix = "1:";
  if (style.largest && accuracy.denominator >= static_cast<double>(*style.largest) + 1.0) {
    a = static_cast<double>(*style.largest) + 1.0;
    prefix = ">1:";
  }
  // The digits of the double itself: a ratio past 2^64 (a shift of 1e-16 m) has no integer type.
  const std::string digits = fmt::format("{:.0f}", a);
  return fmt::format("{}{}", prefix, style.grouped ? grouped_digits(digits) : digits);
}

FgccClass FgccClass::of(RelativeAccuracy accuracy) {
  for (const Threshold& t : kThresholds) {
    if (accuracy.denominator >= t.denominator) return {t.order};
  }
  // Only a NaN ratio gets here; it reaches nothing.
  return {FgccOrder::BelowThirdClassII};
}

std::string_view FgccClass::words() const {
  return threshold(order).words;
}

double FgccClass::minimum_denominator() const {
  return threshold(order).denominator;
}

}  // namespace inertc
