#pragma once
/// \file fgcc.hpp
/// A length relative accuracy 1:a and the FGCC horizontal order and class it reaches
/// (thesis §3.3.3: surveys are classified by the minimum length relative accuracy between
/// directly connected, adjacent points; FGCC 1984 standards, notes/ngs-background.md).

#include <cstddef>
#include <optional>
#include <string>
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

/// How a ratio 1:a is written. a is truncated, not rounded, so that the number printed and
/// its FGCC class agree (1:99,999.6 is second order, and is printed 1:99,999).
struct RatioStyle {
  std::string_view unbounded;  ///< written for a zero discrepancy
  bool grouped = false;        ///< thousands separators: 1:1,234,567
  /// When set, a ratio better than 1:largest is written ">1:(largest + 1)": sub-millimetre
  /// discrepancies, whose digits would be rounding noise.
  std::optional<unsigned long long> largest;
};

/// The listing's section 8 and the survey plan: "1:28,258", ">1:10,000,000", "UNBOUNDED".
/// Beyond 1:10,000,000 a ratio says only that the discrepancy is far below the millimetre of
/// the control (a shift of 0.1 mm on a 5 km line is 1:50,000,000); the JSON keeps the number.
inline constexpr RatioStyle kListingRatio{"UNBOUNDED", true, 9'999'999ULL};
/// The study's table of schemes: "1:28,258", "NO SHIFT".
inline constexpr RatioStyle kStudyRatio{"NO SHIFT", true, std::nullopt};
/// The plots' and the KML's labels: "1:28258", "unbounded".
inline constexpr RatioStyle kPlotRatio{"unbounded", false, std::nullopt};

/// `accuracy` written in `style`.
[[nodiscard]] std::string ratio_text(const RelativeAccuracy& accuracy, const RatioStyle& style);

/// `value` in decimal with a comma between groups of three digits: 12,345,678.
[[nodiscard]] std::string with_separators(unsigned long long value);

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

/// The minimum of one kind of ratio over all lines.
struct MinimumAccuracy {
  std::size_t line = 0;  ///< index into the accuracies summarized (the first one on a tie)
  RelativeAccuracy accuracy;
  FgccClass fgcc;  ///< the order and class the survey reaches by this ratio
};

/// The classification of §3.3.3: "made using the minimum value for Length Relative Accuracy".
struct AccuracySummary {
  MinimumAccuracy propagated;  ///< by linear error propagation
  MinimumAccuracy from_shift;  ///< by length shifts (the thesis' Table 3)
  /// By linear error propagation with the a-posteriori variance of unit weight.
  MinimumAccuracy propagated_posterior;
};

}  // namespace inertc
