#pragma once
/// \file ellipse_outline.hpp
/// The outline of an error ellipse (error_ellipse.hpp, position_quality.hpp) on the ellipsoid,
/// for the maps (--geojson, --kml) and the network figure of --plots; and the cut of the maps'
/// paths and rings at the antimeridian, which both maps share.

#include <vector>

#include "inertc/adjustment/error_ellipse.hpp"
#include "inertc/deck/ellipsoid.hpp"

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

/// `path` (longitudes in (-pi, pi]) in parts that do not cross the antimeridian: where a step
/// between two consecutive points crosses it the short way round, the path is cut there, the
/// part before ending at +-pi and the one after starting at -+pi, at the latitude interpolated
/// linearly in longitude along the step. A path that crosses nothing is one part, itself. A
/// line drawn from +179.9 to -179.9 degrees would otherwise span the world (RFC 7946 3.1.9).
[[nodiscard]] std::vector<std::vector<GeodeticPoint>> cut_at_antimeridian(
    const std::vector<GeodeticPoint>& path);

/// The closed ring `ring` (the first point repeated at the end, longitudes in (-pi, pi]) as the
/// closed rings of its parts east and west of the antimeridian, if it crosses it: the ring is
/// clipped to each side of the meridian (its edges taken the short way round, as
/// cut_at_antimeridian takes a path's steps), and each part closed along the meridian, at +pi
/// on the eastern side and -pi on the western. The parts keep the ring's orientation. A ring
/// that crosses nothing is one ring, itself.
[[nodiscard]] std::vector<std::vector<GeodeticPoint>> cut_ring_at_antimeridian(
    const std::vector<GeodeticPoint>& ring);

}  // namespace inertc
