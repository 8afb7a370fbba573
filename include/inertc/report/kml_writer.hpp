#pragma once
/// \file kml_writer.hpp
/// `inertc --kml FILE`: the adjusted network as KML 2.2 for Google Earth, the content of the
/// GeoJSON export (geojson_writer.hpp) in four folders: the stations (Points, styled held, known
/// or new, their figures in ExtendedData), their error ellipses at the level in force (CONFIDENCE=,
/// ELLIPSES=) as Polygons at true size, the legs (LineStrings coloured by direction of travel) and
/// the lines of listing section 9 (the weakest one drawn thicker). Positions are on the deck's
/// datum, not transformed to WGS 84, as the document's description says.

#include <string>

namespace inertc {

struct NetworkMap;  // network_map.hpp

[[nodiscard]] std::string kml_document(const NetworkMap& map);

}  // namespace inertc
