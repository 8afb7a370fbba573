#pragma once
/// \file geojson_writer.hpp
/// `inertc --geojson FILE`: the adjusted network as an RFC 7946 FeatureCollection, for QGIS and
/// other GIS: the stations as Points, the legs as LineStrings through the adjusted positions of
/// the stations their readings visit, and the lines of listing section 9 as LineStrings with
/// their length relative accuracies and FGCC classes. Positions are [longitude, latitude] in
/// degrees (RFC 7946's axis order), with no altitude: the elevations are not heights above
/// the ellipsoid and are a property instead.
///
/// RFC 7946 takes every position to be WGS 84: the program writes the map carried there by
/// PROJ (on_wgs84(), map_datum.hpp), and the collection's "inertc" member names the deck's
/// datum, the operation PROJ used and the accuracy EPSG states for it. A map not carried there
/// (the library's caller's choice) says so in "datum_note".
///
/// The error ellipses at the level in force (CONFIDENCE=, ELLIPSES=; "probability" and
/// "variance" of the feature, "ellipse_probability" of the collection) are Polygons
/// (counter-clockwise exterior rings, RFC 7946 3.1.6) of feature "ellipse". GIS formats with one
/// geometry type per layer (a Shapefile) cannot take the mixed collection: geojson_layer() gives
/// one kind alone, which `ogr2ogr` converts.
///
/// Properties are flat (numbers, strings, booleans, null) so that a GIS shows them as columns:
/// every feature has "feature" ("station", "leg" or "line"). Keys keep their order and numbers
/// their full precision (json_writer.hpp).

#include "inertc/report/json_writer.hpp"

namespace inertc {

struct NetworkMap;  // network_map.hpp

/// The feature kinds, one layer each.
enum class MapLayer { Stations, Ellipses, Legs, Lines };
inline constexpr MapLayer kMapLayers[] = {MapLayer::Stations, MapLayer::Ellipses, MapLayer::Legs,
                                          MapLayer::Lines};
/// "stations", "ellipses", "legs", "lines": the suffix of the layer's file.
[[nodiscard]] const char* layer_name(MapLayer layer);

/// The file of one layer beside the collection's `path`: "net.geojson" gives
/// "net-stations.geojson" (the extension, .geojson or .json, is put back after the layer).
[[nodiscard]] std::string geojson_layer_path(const std::string& path, MapLayer layer);

/// Every feature of the map in one collection.
[[nodiscard]] Json geojson_document(const NetworkMap& map);
/// The features of one kind, a collection of its own with the same "inertc" member.
[[nodiscard]] Json geojson_layer(const NetworkMap& map, MapLayer layer);

}  // namespace inertc
