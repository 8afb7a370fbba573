#pragma once
/// \file options.hpp
/// The `*OP*` options (../shared/deck-format.md) with their defaults.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

/// Reordering of the unknowns before the Cholesky factorisation (thesis §4.1). Metis is
/// CHOLMOD's nested dissection, an extension of the deck contract's list (issue 4).
enum class OrderingMethod { Banker, ReverseCuthillMcKee, Amd, Natural, Metis };
/// Observation model; only eq. 3.2 of the thesis for now.
enum class ObservationModelKind { Challstrom };
/// Origin t0 of the time terms of eq. 3.2.
enum class TimeOrigin { Leg, Run };
/// Optional listing sections (`PRINT=`).
enum class PrintSection { Residuals, Correlations, Accuracy, Echo };

/// The options in force for one deck. Defaults are those of the deck contract.
struct Options {
  double sd_latitude = 0.1;   ///< SDLAT, metres, one inertial latitude difference
  double sd_longitude = 0.1;  ///< SDLON, metres
  double sd_height = 0.1;     ///< SDHGT, metres
  double variance = 1.0;      ///< VARIANCE, a-priori variance of unit weight sigma0^2
  int max_iterations = 10;    ///< MAXITER
  double converge = 0.0001;   ///< CONVERGE, metres
  double alpha = 0.05;        ///< ALPHA, significance level of chi-square and F tests
  OrderingMethod ordering = OrderingMethod::Banker;                               ///< ORDER
  ObservationModelKind model = ObservationModelKind::Challstrom;                  ///< MODEL
  TimeOrigin t0 = TimeOrigin::Leg;                                                ///< T0
  std::set<PrintSection> print{PrintSection::Residuals, PrintSection::Accuracy};  ///< PRINT

  /// Keys given explicitly in the deck ("SDLAT", ...); the listing marks the others as defaults.
  std::set<std::string> explicit_keys;

  [[nodiscard]] bool is_default(const std::string& key) const {
    return explicit_keys.count(key) == 0;
  }
  [[nodiscard]] bool prints(PrintSection s) const { return print.count(s) != 0; }
};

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

/// The option keys of the contract, in the order the listing prints them.
[[nodiscard]] const std::vector<std::string>& option_keys();

/// Card spelling of enum values: "BANKER", "RCM", "AMD", "NATURAL", "METIS"; "LEG"/"RUN"; ...
[[nodiscard]] std::string to_string(OrderingMethod m);
[[nodiscard]] std::string to_string(ObservationModelKind m);
[[nodiscard]] std::string to_string(TimeOrigin t);
[[nodiscard]] std::string to_string(PrintSection s);

}  // namespace inertc
