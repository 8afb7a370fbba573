#pragma once
/// \file geometry_notes.hpp
/// The geometric causes of poorly determined unknowns, in plain words. Station coordinates are
/// observed only through differences, so the held stations fix the network's position,
/// orientation and tilt (thesis §4.3.2: a free adjustment holds three points per traverse
/// line). Held stations that lie nearly on one line fix the rotation about that line only
/// weakly: the elevation tilt across the line, and with it the elevation parameters S7/S8 of
/// the legs that run across it, rest on the few decimetres by which the stations leave it.
///
/// Units: metres; positions in a plane tangent at the held stations' centroid (M and N cos(phi)
/// at its latitude), which over a survey of a hundred kilometres is exact to far better than
/// the distances these notes quote.

#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"

namespace inertc {

/// Held stations of one connected part of the network that lie nearly on one line.
struct CollinearHeldStations {
  std::vector<int> ssns;  ///< in `*FX*` order
  double offset = 0.0;    ///< largest distance of a held station from the best-fitting line, m
  double length = 0.0;    ///< extent of the held stations along it, m
  std::string words;  ///< "1001, 2007, 2012 lie within 458 m of a line 90 km long: rotation ..."
};

/// The ratio offset / length below which held stations count as nearly collinear.
inline constexpr double kNearlyCollinear = 0.02;

/// For every connected part of the network (stations linked by legs) whose held stations are
/// two, or three or more within kNearlyCollinear of a line, the note; in the order of the
/// parts' first held station.
[[nodiscard]] std::vector<CollinearHeldStations> collinear_held_stations(const Deck& deck);

}  // namespace inertc
