#pragma once
/// \file station_ellipses.hpp
/// The horizontal covariance of each adjusted station, north and east in metres, from the
/// adjustment's station block: sigma0^2 Q (eq. 3.10, a-priori variance of unit weight) of its
/// (latitude, longitude), turned into metres on the ground with the radii M and N cos(phi) at
/// the adjusted latitude, as AdjustedStation's standard deviations are; its error ellipses
/// (error_ellipse.hpp); and the outline of an ellipse on the ellipsoid for maps and figures.

#include <Eigen/Core>
#include <vector>

#include "inertc/adjustment.hpp"
#include "inertc/deck.hpp"
#include "inertc/error_ellipse.hpp"
#include "inertc/length_relative_accuracy.hpp"

namespace inertc {

/// The probability of the confidence ellipses the exports draw.
inline constexpr double kEllipseProbability = 0.95;

/// One station's horizontal accuracy.
struct StationEllipse {
  std::size_t index = 0;  ///< into Network::stations
  /// [[c_nn, c_ne], [c_ne, c_ee]], m^2, north first.
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  ErrorEllipse standard;    ///< 1 sigma
  ErrorEllipse confidence;  ///< kEllipseProbability, with the a-priori variance of unit weight
};

/// The north/east covariance of station `station` (index into Network::stations), m^2.
[[nodiscard]] Eigen::Matrix2d station_north_east_covariance(const Deck& deck,
                                                            const AdjustmentResult& result,
                                                            std::size_t station);

/// Every station's ellipses, in Network::stations order.
[[nodiscard]] std::vector<StationEllipse> station_ellipses(const Deck& deck,
                                                           const AdjustmentResult& result);

/// `points` points (the first repeated at the end, so that a ring is closed) of `ellipse`
/// magnified by `magnification` around `centre`, on the deck's ellipsoid: a north offset n
/// moves the latitude by n / M, an east offset e the longitude by e / (N cos phi), M and N at
/// the centre (the ellipses are metres across, where this is exact to far below a millimetre).
[[nodiscard]] std::vector<GeodeticPoint> ellipse_outline(const Ellipsoid& ellipsoid,
                                                         GeodeticPoint centre,
                                                         const ErrorEllipse& ellipse,
                                                         double magnification = 1.0,
                                                         int points = 72);

}  // namespace inertc
