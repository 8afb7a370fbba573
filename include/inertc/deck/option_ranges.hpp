#pragma once
/// \file option_ranges.hpp
/// The ranges of the numeric `*OP*` options and of the `*FX*` standard errors, and the one
/// function that reads a value within its range (data/DECK-FORMAT.md, "Options").

#include <optional>
#include <string>
#include <string_view>

namespace inertc {

/// The closed range of values in which an option means something (data/DECK-FORMAT.md,
/// "Options"): outside it a test's quantiles leave double precision, or the weights
/// (variance / sd^2) span more orders of magnitude than the normal equations can carry.
struct OptionRange {
  double min = 0.0;
  double max = 0.0;
  [[nodiscard]] bool contains(double v) const { return v >= min && v <= max; }
};

/// A significance level (ALPHA, and the level of any further test): from 1e-9, where the
/// chi-square and F quantiles are still finite and well conditioned, to 0.5, beyond which the
/// test rejects more often than it accepts a true hypothesis.
inline constexpr OptionRange kSignificanceRange{1e-9, 0.5};
/// A probability of a type II error (the beta of a reliability measure): 0.001 to 0.5.
inline constexpr OptionRange kTypeTwoErrorRange{1e-3, 0.5};
/// The power of a test against its minimal detectable blunder (BETA0 of the B-method): 0.5, a
/// blunder found as often as missed, to 0.999.
inline constexpr OptionRange kPowerRange{0.5, 0.999};
/// CONFIDENCE: the probability of a confidence ellipse or interval. Below 0.5 a region holds
/// the truth less often than not, which no one would call confidence; above 0.9999 the factors
/// rest on the far tail of the normal model, which inertial errors do not follow that closely.
inline constexpr OptionRange kConfidenceRange{0.5, 0.9999};
/// FARREADING: the distance from its station's `*80*` position beyond which a reading is
/// warned about, metres (a centimetre to a thousand kilometres).
inline constexpr OptionRange kFarReadingRange{0.01, 1e6};
/// SDLAT, SDLON, SDHGT: a-priori standard error of one coordinate difference, metres.
inline constexpr OptionRange kCoordinateDifferenceSdRange{1e-3, 1e3};
/// The standard errors of a held station (`*FX*` columns 15-44), metres.
inline constexpr OptionRange kHeldStationSdRange{1e-5, 1e3};
/// VARIANCE: the a-priori variance of unit weight.
inline constexpr OptionRange kVarianceRange{1e-6, 1e6};
/// CONVERGE: the largest coordinate correction that ends the iteration, metres.
inline constexpr OptionRange kConvergeRange{1e-9, 1e3};

/// The `*OP*` value `text` of option `key` read as a number within `range`; nothing (the
/// number left in `value`) when it is, else what was expected, for the deck error:
/// "ALPHA=a number from 1e-09 to 0.5". Reused by every numeric option with a range.
[[nodiscard]] std::optional<std::string> read_option_in_range(std::string_view key,
                                                              std::string_view text,
                                                              OptionRange range, double& value);
/// What a range asks for in words: "a number from 1e-09 to 0.5".
[[nodiscard]] std::string describe(OptionRange range);

}  // namespace inertc
