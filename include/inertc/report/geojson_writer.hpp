#pragma once
/// \file geojson_writer.hpp
/// `inertc --geojson FILE`: the adjusted network as an RFC 7946 FeatureCollection, for QGIS and
/// other GIS: the stations as Points, the legs as LineStrings through the adjusted positions of
/// the stations their readings visit, and the lines of listing section 9 as LineStrings with
/// their length relative accuracies and FGCC classes. Positions are [longitude, latitude] in
/// degrees (RFC 7946's axis order), with no altitude: the elevations are not heights above
/// the ellipsoid and are a property instead.
///
/// RFC 7946 takes every position to be WGS 84. inertc does not transform datums: positions are
/// on the deck's datum, which the collection's "inertc" member names; for a NAD 27 deck (the
/// Arizona course) they differ from WGS 84 by tens of metres.
///
/// Properties are flat (numbers, strings, booleans, null) so that a GIS shows them as columns:
/// every feature has "feature" ("station", "leg" or "line"). Keys keep their order and numbers
/// their full precision (json_writer.hpp).

#include "inertc/report/json_writer.hpp"
#include "inertc/results/network_map.hpp"

namespace inertc {

[[nodiscard]] Json geojson_document(const NetworkMap& map);

}  // namespace inertc
