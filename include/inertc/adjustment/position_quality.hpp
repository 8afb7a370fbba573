#pragma once
/// \file position_quality.hpp
/// How well an adjustment determines its stations: the north/east/up covariance of every
/// station, its standard (1 sigma) and confidence error ellipse and the vertical standard
/// deviation with its confidence interval; and the same for the difference of the two ends of
/// every line of the length relative accuracies (relative ellipses).
///
/// Covariances are sigma0^2 J Q J' with the a-priori variance of unit weight sigma0^2 and the
/// cofactors Q of eq. 3.10, J = diag(M, N cos(phi), 1) turning radians into metres on the
/// ground (at the adjusted latitude of the station, at the mean adjusted latitude of a line's
/// ends), as the standard deviations of the adjusted positions are. Confidence factors assume
/// sigma0^2 known (error_ellipse.hpp). Units: metres, metres^2, radians.

#include <Eigen/Core>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// The confidence level of the listing's and the JSON's confidence ellipses and intervals.
inline constexpr double kConfidence = 0.95;

/// A covariance of a horizontal position and a height, and what the listing prints of it.
struct PositionQuality {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< north, east, up; m^2
  ErrorEllipse standard;                                 ///< 1 sigma, from the north/east block
  ErrorEllipse confidence;   ///< standard scaled by ellipse_scale(probability)
  double sd_up = 0.0;        ///< metres
  double up_interval = 0.0;  ///< half-width of the vertical confidence interval, metres
  double probability = kConfidence;
};

/// The quality of a north/east/up covariance (m^2) at confidence `probability`.
[[nodiscard]] PositionQuality position_quality(const Eigen::Matrix3d& covariance,
                                               double probability = kConfidence);

/// One station's quality.
struct StationQuality {
  std::size_t station = 0;  ///< index into Network::stations
  int ssn = 0;
  PositionQuality quality;
};

/// Every station in Network::stations order. The 3x3 blocks lie on the Cholesky factor's
/// pattern (a station's coordinates share observations), so no column is solved for.
[[nodiscard]] std::vector<StationQuality> station_qualities(const Deck& deck,
                                                            const AdjustmentResult& result,
                                                            double probability = kConfidence);

/// One line's relative quality: of (to - from), north/east/up.
struct RelativeQuality {
  Line line;
  int from_ssn = 0;
  int to_ssn = 0;
  PositionQuality quality;
};

/// The relative quality of every line in `lines` (the lines of the length relative
/// accuracies). A 6x6 block with entries off the factor's pattern takes the columns it lacks
/// from substitutions with the factor; `columns_solved`, when given, counts them.
[[nodiscard]] std::vector<RelativeQuality> relative_qualities(const Deck& deck,
                                                              const AdjustmentResult& result,
                                                              const std::vector<Line>& lines,
                                                              double probability = kConfidence,
                                                              int* columns_solved = nullptr);

}  // namespace inertc
