#pragma once
/// \file fgcc.hpp
/// A length relative accuracy 1:a and the FGCC horizontal order and class it reaches
/// (thesis §3.3.3: surveys are classified by the minimum length relative accuracy between
/// directly connected, adjacent points; FGCC 1984 standards, notes/ngs-background.md).

#include <string_view>

namespace inertc {

/// A length relative accuracy written 1:a, a = length / discrepancy (dimensionless).
/// A zero discrepancy (no shift, or a zero standard deviation) gives a = +infinity: it is
/// better than every finite ratio, reaches first order, and `unbounded()` tells the listing
/// to print it in words rather than as a number.
struct RelativeAccuracy {
  double denominator = 0.0;  ///< a in 1:a; >= 0, +infinity when the discrepancy is 0

  /// 1:(length / |discrepancy|) for a length > 0 and a discrepancy of either sign, metres.
  [[nodiscard]] static RelativeAccuracy of(double length, double discrepancy);
  [[nodiscard]] bool unbounded() const;
  /// Smaller a is worse; the summary looks for the minimum.
  friend auto operator<=>(const RelativeAccuracy&, const RelativeAccuracy&) = default;
};

/// The FGCC horizontal orders and classes, best first.
enum class FgccOrder {
  First,              ///< 1:100,000 or better
  SecondClassI,       ///< 1:50,000 or better
  SecondClassII,      ///< 1:20,000 or better
  ThirdClassI,        ///< 1:10,000 or better
  ThirdClassII,       ///< 1:5,000 or better
  BelowThirdClassII,  ///< worse than 1:5,000
};

/// The order and class a length relative accuracy reaches, with its words for the listing.
struct FgccClass {
  FgccOrder order = FgccOrder::BelowThirdClassII;

  /// Classifies the unrounded ratio: a = 99,999.6 is second order class I. A listing that
  /// prints a as an integer should therefore truncate it (1:99,999), not round it, so that the
  /// printed number and the printed class agree.
  [[nodiscard]] static FgccClass of(RelativeAccuracy accuracy);
  /// "FIRST ORDER", "SECOND ORDER CLASS I", ..., "BELOW THIRD ORDER CLASS II".
  [[nodiscard]] std::string_view words() const;
  /// The a of the order's threshold 1:a (100000 ... 5000); 0 for below third order class II.
  [[nodiscard]] double minimum_denominator() const;
  friend bool operator==(const FgccClass&, const FgccClass&) = default;
};

}  // namespace inertc
