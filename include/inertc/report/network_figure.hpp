#pragma once
/// \file network_figure.hpp
/// The network figure of `--plots`, the thesis' Figure 1 (the map of the test course) drawn
/// from the deck and its adjustment: held, known and new stations; the legs, coloured and
/// set slightly apart by direction of travel (a double run's two legs would otherwise lie on
/// one another); each station's error ellipse at the level in force (CONFIDENCE=) and its shift
/// (adjusted minus preliminary) as an arrow, each magnified by a factor the title states; and the
/// weakest line of listing section 9 (the minimum length relative accuracy that sets the FGCC
/// class) marked.
///
/// The map is a local plane: east and north in kilometres from the first station, by the
/// radii M and N cos(phi) at that station (equirectangular; over the Arizona course, 100 km,
/// its scale errs by well under 1 %, invisible at the figure's size).

#include "inertc/report/figure_data.hpp"

namespace inertc {

struct NetworkMap;  // network_map.hpp

/// A "nice" magnification (1, 2 or 5 times a power of ten, at least 1) that draws `largest`
/// metres as about `target` metres: the figure's ellipses and arrows take a few per cent of
/// the network's extent.
[[nodiscard]] double nice_magnification(double largest, double target);

/// The figure: its table (every element a segment x, y, dx, dy in km, or a point) and its own
/// gnuplot script (FigureTable::script).
[[nodiscard]] FigureTable network_figure(const NetworkMap& map);

}  // namespace inertc
