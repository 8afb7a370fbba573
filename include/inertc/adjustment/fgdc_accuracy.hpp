#pragma once
/// \file fgdc_accuracy.hpp
/// Accuracy as NGS states it today, beside the FGCC 1984 classes of fgcc.hpp: the network and
/// local accuracies of FGDC-STD-007.2-1998 (Geospatial Positioning Accuracy Standards, Part 2:
/// Standards for Geodetic Networks), in centimetres at 95 % confidence. The network accuracy of
/// a station is the radius of the circle that holds its horizontal position with 95 %
/// probability, from its north/east covariance (the station ellipse, position_quality.hpp); the
/// local accuracy of a line is the same radius for the relative position of its two ends (the
/// relative ellipse); a station's local accuracy is the median over its lines, as NGS's
/// accuracy data sheets give it.
///
/// The radius is the standard's approximation (Leenhouts 1985) r = K sigma_max, K = 1.960790 +
/// 0.004071 C + 0.114276 C^2 + 0.371625 C^3, C = sigma_min / sigma_max, the semi-axes of the
/// standard ellipse: exact to 0.4 % or better for every C. For a circular error (C = 1) it is
/// 2.4508 sigma, against the exact 2.4477 sigma = 1.7308 sqrt(sigma_n^2 + sigma_e^2).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "inertc/adjustment/position_quality.hpp"

namespace inertc {

/// The exact factor of the 95 % circle of a circular error: r95 = 1.7308 sqrt(sn^2 + se^2).
inline constexpr double kCircular95Factor = 1.7308;

/// The radius (metres) of the 95 % confidence circle of a north/east covariance (m^2).
[[nodiscard]] double fgdc_radius_95(const Eigen::Matrix2d& north_east);

/// A station's FGDC accuracies, centimetres.
struct FgdcStationAccuracy {
  int ssn = 0;
  double network_cm = 0.0;
  std::optional<double> local_cm;  ///< median over its lines; none for a station on none
};

/// A line's local accuracy, centimetres.
struct FgdcLineAccuracy {
  int from_ssn = 0;
  int to_ssn = 0;
  double local_cm = 0.0;
};

struct FgdcAccuracies {
  std::vector<FgdcStationAccuracy> stations;  ///< in the order of the station qualities
  std::vector<FgdcLineAccuracy> lines;        ///< in the order of the relative qualities
};

/// The network accuracy of every station and the local accuracy of every line and station, at
/// the standard's 95 % whatever CONFIDENCE is. `to_a_priori` multiplies the qualities'
/// covariances back to the a-priori variance of unit weight (sigma0^2 / sigma0_hat^2 under
/// ELLIPSES=APOSTERIORI, else 1), so that these figures, like today's, do not move with the
/// ellipses' variant: the standard fixes its own 95 % and its r = K sigma_max assumes a known
/// covariance (a normal, not a t, distribution).
[[nodiscard]] FgdcAccuracies fgdc_accuracies(const std::vector<StationQuality>& stations,
                                             const std::vector<RelativeQuality>& lines,
                                             double to_a_priori = 1.0);

}  // namespace inertc
