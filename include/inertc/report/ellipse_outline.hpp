#pragma once
/// \file ellipse_outline.hpp
/// The outline of an error ellipse (error_ellipse.hpp, position_quality.hpp) on the ellipsoid,
/// for the maps (--geojson, --kml) and the network figure of --plots.

#include <vector>

#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/adjustment/length_relative_accuracy.hpp"

namespace inertc {

/// `points` points counter-clockwise (the first repeated at the end, so that a ring is closed;
/// the first at the end of the semi-major axis at its azimuth) of `ellipse`
/// magnified by `magnification` around `centre`, on the deck's ellipsoid: a north offset n
/// moves the latitude by n / M, an east offset e the longitude by e / (N cos phi), M and N at
/// the centre (the ellipses are metres across, where this is exact to far below a millimetre).
[[nodiscard]] std::vector<GeodeticPoint> ellipse_outline(const Ellipsoid& ellipsoid,
                                                         GeodeticPoint centre,
                                                         const ErrorEllipse& ellipse,
                                                         double magnification = 1.0,
                                                         int points = 72);

}  // namespace inertc
