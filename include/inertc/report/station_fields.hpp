#pragma once
/// \file station_fields.hpp
/// The fields of an adjusted station that the exports of the network write (`--stations` CSV,
/// `--geojson`, `--kml`), in one list, so that the three give the same names, order and units.
///
/// Units, as each name says: degrees (longitude positive east), metres, square metres; the
/// ellipse's azimuth in degrees clockwise from north. The "95" of the ellipse's names is its
/// level at every CONFIDENCE (the maps draw the level in force besides).

#include <string>
#include <variant>
#include <vector>

namespace inertc {

struct MapStation;  // network_map.hpp

struct StationField {
  const char* name = "";  ///< CSV column, GeoJSON property and KML data name, with its unit
  std::variant<int, std::string, double> value;
  /// Decimals for an export that writes a fixed number of them (KML); -1: the shortest form
  /// that reads back to the same double, as the CSV and the GeoJSON write every number.
  int decimals = -1;
  /// False for the spreadsheet's own columns (latitude and longitude in DMS text), which the
  /// maps leave out: their geometry holds the position.
  bool in_maps = true;
};

/// ssn, name, role, latitude_deg, longitude_deg, latitude_dms, longitude_dms, elevation_m,
/// shift_{north,east,up}_m, sd_{north,east,up}_m, cov_north_east_m2 and
/// ellipse95_{semi_major_m,semi_minor_m,azimuth_deg}, in that order.
[[nodiscard]] std::vector<StationField> station_fields(const MapStation& station);

/// The names of station_fields(), in order: the CSV's header.
[[nodiscard]] std::vector<std::string> station_field_names();

}  // namespace inertc
