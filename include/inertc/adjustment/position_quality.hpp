#pragma once
/// \file position_quality.hpp
/// How well an adjustment determines its stations: the north/east/up covariance of every
/// station, its standard (1 sigma) and confidence error ellipse and the vertical standard
/// deviation with its confidence interval; and the same for the difference of the two ends of
/// every line of the length relative accuracies (relative ellipses).
///
/// Covariances are s^2 J Q J' with the cofactors Q of eq. 3.10 and J = diag(M, N cos(phi), 1)
/// turning radians into metres on the ground (at the adjusted latitude of the station, at the
/// mean adjusted latitude of a line's ends), as the standard deviations of the adjusted
/// positions are. The level in force (ConfidenceLevel, the deck's `*OP*CONFIDENCE=` and
/// `ELLIPSES=`) chooses s^2 and the factors: the a-priori variance of unit weight sigma0^2,
/// taken as known, with chi-square (2 DF) and normal factors (the default); or the a-posteriori
/// sigma0_hat^2 = V'PV / DF with the F(2, DF) and t(DF) factors, which allow for the error of
/// that estimate (error_ellipse.hpp). Units: metres, metres^2, radians.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// The level of the confidence ellipses and intervals and the variance of unit weight they rest
/// on: what every output prints beside them (kConfidence, a-priori, by default).
struct ConfidenceLevel {
  double probability = kConfidence;                     ///< CONFIDENCE, 0.5 to 0.9999
  EllipseVariance variance = EllipseVariance::APriori;  ///< the variant in force
  /// DF of sigma0_hat^2, the F and t factors' second degrees of freedom (APosteriori only).
  int degrees_of_freedom = 0;
  /// The variance of unit weight s^2 that scales the cofactors: sigma0^2 (VARIANCE) a-priori,
  /// sigma0_hat^2 = V'PV / DF a-posteriori. Dimensionless.
  double unit_variance = 1.0;
  /// ELLIPSES=APOSTERIORI was asked for but the adjustment has no DF (or did not give V'PV):
  /// there is no sigma0_hat^2, so the a-priori variant is in force; the listing says so.
  bool a_posteriori_unavailable = false;

  /// Factor from the standard (1 sigma) ellipse to the one of probability `p` in this variant:
  /// sqrt(chi2_2(p)) a-priori, sqrt(2 F(2, DF; p)) a-posteriori.
  [[nodiscard]] double ellipse_factor(double p) const;
  [[nodiscard]] double ellipse_factor() const { return ellipse_factor(probability); }
  /// Factor from a standard deviation to the half-width of the two-sided interval of
  /// probability `p`: z_{(1+p)/2} a-priori, t_{(1+p)/2}(DF) a-posteriori.
  [[nodiscard]] double interval_factor(double p) const;
  [[nodiscard]] double interval_factor() const { return interval_factor(probability); }
  /// Whether the a-posteriori variant is in force.
  [[nodiscard]] bool a_posteriori() const { return variance == EllipseVariance::APosteriori; }
};

/// The level the deck's options ask for, with the a-posteriori variance of `result` when
/// ELLIPSES=APOSTERIORI (and the a-priori variant, flagged, when it has none).
[[nodiscard]] ConfidenceLevel confidence_level(const Options& options,
                                               const AdjustmentResult& result);

/// The variant as the JSON and the GeoJSON name it: "a_priori" or "a_posteriori".
[[nodiscard]] const char* variance_name(const ConfidenceLevel& level);
/// The variant in words for headings and captions: "a-priori" or "a-posteriori".
[[nodiscard]] const char* variance_words(const ConfidenceLevel& level);

/// The probability as the listing and the maps print it: "95 %", "99.5 %".
[[nodiscard]] std::string percent_text(double probability);
/// The level for the maps' captions: "95 %" a-priori (the default's words, unchanged),
/// "99 % a-posteriori" under ELLIPSES=APOSTERIORI.
[[nodiscard]] std::string level_words(const ConfidenceLevel& level);

/// A covariance of a horizontal position and a height, and what the listing prints of it.
struct PositionQuality {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< north, east, up; m^2, s^2 J Q J'
  ErrorEllipse standard;                                 ///< 1 sigma, from the north/east block
  ErrorEllipse confidence;   ///< standard scaled by level.ellipse_factor()
  double sd_up = 0.0;        ///< metres
  double up_interval = 0.0;  ///< half-width of the vertical confidence interval, metres
  ConfidenceLevel level;     ///< of `confidence` and `up_interval`

  /// The ellipse and the vertical half-width at another probability, same variant: the JSON's
  /// and the maps' `*95*` members keep their name's 95 % at every CONFIDENCE.
  [[nodiscard]] ErrorEllipse ellipse_at(double p) const {
    return standard.scaled(level.ellipse_factor(p));
  }
  [[nodiscard]] double up_interval_at(double p) const { return sd_up * level.interval_factor(p); }
};

/// The quality of a north/east/up covariance (m^2, already scaled by level.unit_variance) at
/// the level `level`.
[[nodiscard]] PositionQuality position_quality(const Eigen::Matrix3d& covariance,
                                               const ConfidenceLevel& level = {});

/// One station's quality.
struct StationQuality {
  std::size_t station = 0;  ///< index into Network::stations
  int ssn = 0;
  PositionQuality quality;
};

/// Every station in Network::stations order, at `level`. The 3x3 blocks lie on the Cholesky
/// factor's pattern (a station's coordinates share observations), so no column is solved for.
[[nodiscard]] std::vector<StationQuality> station_qualities(const Deck& deck,
                                                            const AdjustmentResult& result,
                                                            const ConfidenceLevel& level);
/// The same at the level the deck's options ask for (confidence_level()).
[[nodiscard]] std::vector<StationQuality> station_qualities(const Deck& deck,
                                                            const AdjustmentResult& result);

/// One line's relative quality: of (to - from), north/east/up.
struct RelativeQuality {
  Line line;
  int from_ssn = 0;
  int to_ssn = 0;
  PositionQuality quality;
};

/// The relative quality of every line in `lines` (the lines of the length relative
/// accuracies) at `level`, by default the deck's (confidence_level()). A 6x6 block with entries
/// off the factor's pattern takes the columns it lacks from substitutions with the factor;
/// `columns_solved`, when given, counts them.
[[nodiscard]] std::vector<RelativeQuality> relative_qualities(
    const Deck& deck, const AdjustmentResult& result, const std::vector<Line>& lines,
    const std::optional<ConfidenceLevel>& level = std::nullopt, int* columns_solved = nullptr);

}  // namespace inertc
