#pragma once
/// \file options.hpp
/// The `*OP*` options (data/DECK-FORMAT.md) with their defaults.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

/// CONFIDENCE's default: the level of the listing's, the JSON's and the maps' confidence
/// ellipses and intervals (position_quality.hpp).
inline constexpr double kConfidence = 0.95;

/// Reordering of the unknowns before the Cholesky factorisation (thesis §4.1). Metis is
/// CHOLMOD's nested dissection and Auto the choice among AMD, METIS and Banker's by the cost of
/// the factor (ordering.hpp), both extensions of the deck contract's list.
enum class OrderingMethod { Banker, ReverseCuthillMcKee, Amd, Natural, Metis, Auto };
/// Observation model; only eq. 3.2 of the thesis for now.
enum class ObservationModelKind { Challstrom };
/// Origin t0 of the time terms of eq. 3.2.
enum class TimeOrigin { Leg, Run };
/// Iterated data snooping of the readings (`SNOOP=`): REPORT lists the suspects and what the
/// adjustment without them gives, REMOVE prints that adjustment, OFF tests nothing.
enum class SnoopMode { Report, Remove, Off };
/// The level at which the snooping names a reading suspect (`SNOOPLEVEL=`). FAMILY: the list of
/// suspects as a whole, so that a deck without blunders names any suspect with probability at
/// most ALPHAF (Sidak's per-reading level 1 - (1 - ALPHAF)^(1/m) over the m readings tested);
/// READING: each reading at the B-method's own level (ALPHA0, BETA0), the level for judging one
/// reading, under which a deck of many readings names some by chance. SIMULATED: the list as a
/// whole, its critical value the (1 - ALPHAF) quantile of the largest T_q of SIMULATIONS decks
/// without blunders simulated from the deck's own model (Lehmann 2012): exact up to the
/// simulation's error where FAMILY's Sidak bound is conservative.
enum class SnoopLevel { Family, Reading, Simulated };
/// The external reliability of section 14 (`EXTERNAL=`): EXACT solves the normal equations once
/// per testable reading for the shifts its undetected MDB causes; BOUND gives Baarda's bound on
/// them from the bias-to-noise ratio, which needs no solve; AUTO is EXACT up to
/// kExactExternalReadings testable readings and BOUND beyond (reading_tests.hpp).
enum class ExternalMethod { Auto, Exact, Bound };
/// Variance component estimation (`VCE=`): none, or one factor per component (latitude,
/// longitude, elevation differences), per component and direction of travel, day or run.
enum class VarianceGrouping { Off, Component, Direction, Day, Run };
/// The widths of the station, leg and run numbers on the cards (`NUMBERS=`): the Blue Book's
/// 4 digits, or 7 for stations and 6 for legs and runs (card_layout.hpp, `layout::*_wide`).
enum class Numbering { Standard, Wide };
/// The estimator of the robust adjustment (`ESTIMATOR=`, robust_estimation.hpp): LSQ makes none
/// (least squares alone, the default); HUBER and DANISH reweight each reading by its q = 3
/// statistic T, with Huber's weight min(1, c / sqrt(T)) (Huber 1964, 1981) or the Danish
/// method's exp(1 - T / c^2) beyond c^2 (Krarup, Juhl and Kubik 1980; Kubik, Weng and
/// Frederiksen 1985), c^2 the critical value of the reading test at the level in force. The
/// positions printed stay least squares'.
enum class Estimator { Lsq, Huber, Danish };
/// The variance of unit weight the confidence ellipses and intervals assume (`ELLIPSES=`).
/// APRIORI: sigma0^2 of VARIANCE taken as known, factors from chi-square (2 DF) and the normal
/// distribution; APOSTERIORI: the covariances scaled by the estimate sigma0_hat^2 = V'PV / DF
/// and the factors from F(2, DF) and Student's t(DF), which allow for that estimate's own
/// error (Mikhail 1976, Observations and Least Squares).
enum class EllipseVariance { APriori, APosteriori };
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
  OrderingMethod ordering = OrderingMethod::Auto;                 ///< ORDER
  ObservationModelKind model = ObservationModelKind::Challstrom;  ///< MODEL
  TimeOrigin t0 = TimeOrigin::Leg;                                ///< T0
  double alpha0 = 0.001;  ///< ALPHA0, level of the one-dimensional w-test (B-method)
  double beta0 = 0.80;    ///< BETA0, power of every blunder test at the MDB (B-method)
  SnoopMode snoop = SnoopMode::Report;          ///< SNOOP
  SnoopLevel snoop_level = SnoopLevel::Family;  ///< SNOOPLEVEL
  double alpha_family = 0.05;  ///< ALPHAF, family-wise level of the list of suspects
  int max_suspects = 0;        ///< SNOOPMAX; 0: AUTO (data_snooping.hpp, suspect_limit())
  int simulations = 1000;      ///< SIMULATIONS, of SNOOPLEVEL=SIMULATED
  ExternalMethod external = ExternalMethod::Auto;  ///< EXTERNAL
  Estimator estimator = Estimator::Lsq;            ///< ESTIMATOR
  VarianceGrouping vce = VarianceGrouping::Off;    ///< VCE
  Numbering numbering = Numbering::Standard;       ///< NUMBERS
  /// CONFIDENCE, the probability of every confidence ellipse and vertical interval (not of the
  /// FGCC classes of section 9, 1 sigma by their definition, nor of the FGDC accuracies, 95 %
  /// by theirs).
  double confidence = kConfidence;
  EllipseVariance ellipses = EllipseVariance::APriori;                            ///< ELLIPSES
  std::set<PrintSection> print{PrintSection::Residuals, PrintSection::Accuracy};  ///< PRINT
  /// FARREADING, metres: a reading farther than this from its station's `*80*` position, once
  /// the leg's drift there is removed, is warned about before the adjustment (deck_checks.hpp).
  double far_reading = 50.0;

  /// Keys given explicitly in the deck ("SDLAT", ...); the listing marks the others as defaults.
  std::set<std::string> explicit_keys;

  [[nodiscard]] bool is_default(const std::string& key) const {
    return explicit_keys.count(key) == 0;
  }
  [[nodiscard]] bool prints(PrintSection s) const { return print.count(s) != 0; }
};

/// The option keys of the contract, in the order the listing prints them.
[[nodiscard]] const std::vector<std::string>& option_keys();

/// Card spelling of enum values: "BANKER", "RCM", "AMD", "NATURAL", "METIS", "AUTO"; "LEG"/"RUN";
/// ...
[[nodiscard]] std::string to_string(OrderingMethod m);
[[nodiscard]] std::string to_string(ObservationModelKind m);
[[nodiscard]] std::string to_string(TimeOrigin t);
[[nodiscard]] std::string to_string(PrintSection s);
[[nodiscard]] std::string to_string(SnoopMode m);
[[nodiscard]] std::string to_string(SnoopLevel l);
[[nodiscard]] std::string to_string(ExternalMethod m);
[[nodiscard]] std::string to_string(VarianceGrouping g);
[[nodiscard]] std::string to_string(Numbering n);
[[nodiscard]] std::string to_string(Estimator e);
[[nodiscard]] std::string to_string(EllipseVariance v);

/// The value a card's word names, the inverse of to_string; nothing for any other word (the
/// spelling is exact: upper case, no blanks).
[[nodiscard]] std::optional<OrderingMethod> ordering_method_named(std::string_view word);
[[nodiscard]] std::optional<SnoopMode> snoop_mode_named(std::string_view word);
[[nodiscard]] std::optional<SnoopLevel> snoop_level_named(std::string_view word);
[[nodiscard]] std::optional<ExternalMethod> external_method_named(std::string_view word);
[[nodiscard]] std::optional<VarianceGrouping> variance_grouping_named(std::string_view word);
[[nodiscard]] std::optional<Estimator> estimator_named(std::string_view word);
[[nodiscard]] std::optional<EllipseVariance> ellipse_variance_named(std::string_view word);

/// The PRINT= list in force as a card spells it ("RESIDUALS,ACCURACY"; "NONE" when empty).
[[nodiscard]] std::string print_list(const Options& options);
/// Why an optional result or section is left out: "not asked for (PRINT=...)".
[[nodiscard]] std::string not_asked_for(const Options& options);

}  // namespace inertc
