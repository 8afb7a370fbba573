#pragma once
/// \file length_relative_accuracy.hpp
/// Length relative accuracies of the lines between directly connected, adjacent points of known
/// coordinates (thesis §3.3.3, §5.3, Table 3), by linear error propagation (§3.2) and from
/// length shifts, and their minimum with its FGCC class.
///
/// Pure functions of coordinates and covariance blocks, free of the adjustment's types: the
/// caller picks, per line, the adjusted and preliminary positions of its two ends and the 4x4
/// covariance of (phi1, lambda1, phi2, lambda2). Units: radians (longitude positive east),
/// radians^2, metres.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "inertc/adjustment/fgcc.hpp"
#include "inertc/deck/ellipsoid.hpp"
#include "inertc/deck/network.hpp"

namespace inertc {

/// A line between two stations, as indices into Network::stations. `from` is the station
/// that comes first in Network::stations (the deck order of the `*80*` records), whichever
/// way the legs travel it.
struct Line {
  std::size_t from = 0;
  std::size_t to = 0;
  friend bool operator==(const Line&, const Line&) = default;
};

/// Every pair of stations with known (`*80*`) coordinates that are consecutive readings of some
/// leg: the "directly connected, adjacent points" of §3.3.3 (§5.3: "all lines ... which
/// connected previous control points"). Each pair appears once, whatever the number of legs
/// or their directions, in the order in which it is first met walking the legs in deck order;
/// a repeat mark (the same station twice in a row) is not a line, nor is a pair with a new
/// point. Throws std::invalid_argument for a reading of a station the network lacks.
[[nodiscard]] std::vector<Line> directly_connected_lines(const Network& network);

/// The geodesic between two points and the partial derivatives of its length.
struct LineGeodesic {
  double length = 0.0;  ///< s, metres
  /// Forward azimuth at the first point, radians clockwise from north, in [0, 2 pi).
  double azimuth1 = 0.0;
  /// Forward azimuth at the second point (pointing away from the first), in [0, 2 pi).
  double azimuth2 = 0.0;
  /// G = ds / d(phi1, lambda1, phi2, lambda2), metres per radian.
  Eigen::RowVector4d gradient = Eigen::RowVector4d::Zero();
};

/// The two ends of a line coincide (its length is 0), so it has no direction and no relative
/// accuracy: a fact about the data (a mutated or badly digitised deck can produce it), which
/// callers report per line; any other std::invalid_argument is a programming error.
class CoincidentLineEnds : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The geodesic inverse on the deck's ellipsoid with the first variation of its length.
/// Moving an end point by a small displacement changes s by the displacement's component
/// along the geodesic's direction there, pointing away from the other end: at the second point
/// that direction is the forward azimuth alpha2, at the first point it is alpha1 + pi. With a
/// north displacement M dphi and an east one N cos(phi) dlambda (M, N the radii of curvature):
///   ds/dphi1 = -M1 cos alpha1,    ds/dlambda1 = -N1 cos(phi1) sin alpha1,
///   ds/dphi2 = +M2 cos alpha2,    ds/dlambda2 = +N2 cos(phi2) sin alpha2.
/// The reduced length m12 does not enter: it belongs to the derivatives of the azimuths.
/// Throws CoincidentLineEnds for coincident points, where the azimuths are undefined.
[[nodiscard]] LineGeodesic line_geodesic(const Ellipsoid& ellipsoid, GeodeticPoint from,
                                         GeodeticPoint to);

/// What one line's accuracies need.
struct LineCoordinates {
  GeodeticPoint adjusted_from;
  GeodeticPoint adjusted_to;
  GeodeticPoint preliminary_from;
  GeodeticPoint preliminary_to;
  /// Covariance of the adjusted (phi1, lambda1, phi2, lambda2), radians^2, cross-covariances
  /// included: sigma0^2 Q with the a-priori variance of unit weight sigma0^2 (eq. 3.10), not
  /// rescaled by the a-posteriori one.
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
};

/// One line's length relative accuracies (§3.3.3) and the 3-sigma level of Table 3.
struct LineAccuracy {
  double length = 0.0;              ///< adjusted geodesic length s, metres
  double preliminary_length = 0.0;  ///< geodesic length between the preliminary positions, m
  /// sigma_s = sqrt(G Sigma G'), metres, with the a-priori sigma0 (§3.2 linear error
  /// propagation; §3.3.3: "dependent on the a priori estimate for the variance of unit weight").
  double sd = 0.0;
  RelativeAccuracy propagated;  ///< 1:(s / sigma_s)
  double shift = 0.0;           ///< s_adjusted - s_preliminary, metres
  RelativeAccuracy from_shift;  ///< 1:(s / |shift|)
  /// 3 sigma_s (sigma0_hat / sigma0), metres: the a-posteriori 3-sigma level against which
  /// Table 3 compares the shift (§6.2.1: the standard deviation "multiplied by the a posteriori
  /// standard deviation of unit weight", the thesis' a-priori variance of unit weight being 1).
  double three_sigma = 0.0;
  /// sigma_s (sigma0_hat / sigma0), metres: the propagated standard deviation with the
  /// a-posteriori variance of unit weight (eq. 3.9) in place of the a-priori one.
  double sd_posterior = 0.0;
  RelativeAccuracy propagated_posterior;  ///< 1:(s / sd_posterior)
};

/// The accuracies of one line. `posterior_factor` is sigma0_hat / sigma0, the a-posteriori over
/// the a-priori standard deviation of unit weight (sqrt of eq. 3.9 over the a-priori value),
/// finite and >= 0. Throws std::invalid_argument for coincident adjusted ends, a non-finite
/// covariance, or one that gives the length a clearly negative variance.
[[nodiscard]] LineAccuracy line_accuracy(const Ellipsoid& ellipsoid,
                                         const LineCoordinates& coordinates,
                                         double posterior_factor);

/// The minima over `lines`; nothing when there are no lines.
[[nodiscard]] std::optional<AccuracySummary> summarize_accuracies(
    std::span<const LineAccuracy> lines);

}  // namespace inertc
