#include "inertc/report/geojson_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/ellipse_outline.hpp"
#include "inertc/report/station_fields.hpp"
#include "inertc/results/network_map.hpp"

namespace inertc {

namespace {

Json position(const AdjustedStation& s) {
  return Json::array({degrees(s.longitude), degrees(s.latitude)});
}

Json ratio(const RelativeAccuracy& r) {
  if (r.unbounded()) return nullptr;
  return r.denominator;
}

std::string iso_date(const CivilDate& d) {
  return fmt::format("{:04}-{:02}-{:02}", d.year, d.month, d.day);
}

// Properties stay flat (a GIS shows them as columns): the warnings as one text, and of the
// suspect readings their number, their words, and the figures of the most suspect one.
void add_quality_control(Json& properties, const MapStation& m) {
  std::string warnings;
  for (const std::string& w : m.warnings) warnings += (warnings.empty() ? "" : " | ") + w;
  properties["warnings"] = warnings;
  properties["warning_count"] = m.warnings.size();
  properties["suspect_count"] = m.suspects.size();
  std::string words;
  for (const MapSuspect& x : m.suspects)
    words += fmt::format("{}deck line {} (leg {}, round {})", words.empty() ? "" : " | ",
                         x.deck_line, x.leg, x.round);
  properties["suspects"] = words;
  const MapSuspect* first = m.suspects.empty() ? nullptr : &m.suspects.front();
  const auto value = [first](auto member) { return first ? Json(first->*member) : Json(nullptr); };
  properties["suspect_deck_line"] = value(&MapSuspect::deck_line);
  properties["suspect_round"] = value(&MapSuspect::round);
  properties["suspect_t_q"] = value(&MapSuspect::statistic);
  properties["suspect_critical"] = value(&MapSuspect::critical);
  properties["suspect_blunder_north_m"] = value(&MapSuspect::north);
  properties["suspect_blunder_east_m"] = value(&MapSuspect::east);
  properties["suspect_blunder_up_m"] = value(&MapSuspect::up);
}

Json station_feature(const MapStation& m) {
  const AdjustedStation& s = m.adjusted;
  Json properties{{"feature", "station"}};
  // The ellipse feature drawn is at the level in force ("ellipse_probability").
  for (const StationField& f : station_fields(m))
    if (f.in_maps) std::visit([&](const auto& v) { properties[f.name] = v; }, f.value);
  add_quality_control(properties, m);
  return {{"type", "Feature"},
          {"id", fmt::format("station-{}", s.ssn)},
          {"geometry", {{"type", "Point"}, {"coordinates", position(s)}}},
          {"properties", std::move(properties)}};
}

Json positions(const std::vector<GeodeticPoint>& points) {
  Json coordinates = Json::array();
  for (const GeodeticPoint& p : points)
    coordinates.push_back(Json::array({degrees(p.longitude), degrees(p.latitude)}));
  return coordinates;
}

// A line through the stations; one that crosses the antimeridian is a MultiLineString of the
// parts cut there (RFC 7946 3.1.9), so that no part spans the world.
Json line_string(const NetworkMap& map, const std::vector<std::size_t>& stations) {
  if (stations.size() < 2) return nullptr;  // RFC 7946 3.2: a Feature may have no geometry
  std::vector<GeodeticPoint> path;
  for (const std::size_t s : stations)
    path.push_back({map.stations[s].adjusted.latitude, map.stations[s].adjusted.longitude});
  const auto parts = cut_at_antimeridian(path);
  if (parts.size() == 1) return {{"type", "LineString"}, {"coordinates", positions(parts[0])}};
  Json coordinates = Json::array();
  for (const auto& part : parts) coordinates.push_back(positions(part));
  return {{"type", "MultiLineString"}, {"coordinates", std::move(coordinates)}};
}

Json leg_feature(const NetworkMap& map, const MapLeg& leg) {
  const auto ssn = [&](std::size_t s) { return map.stations[s].adjusted.ssn; };
  Json properties{{"feature", "leg"},
                  {"leg", leg.number},
                  {"run", leg.run},
                  {"date", iso_date(leg.date)},
                  {"direction", std::string(1, direction_letter(leg.direction))},
                  {"travel", leg.forward ? "forward" : "reverse"},
                  {"from", leg.stations.empty() ? Json(nullptr) : Json(ssn(leg.stations.front()))},
                  {"to", leg.stations.empty() ? Json(nullptr) : Json(ssn(leg.stations.back()))},
                  {"readings", leg.readings}};
  return {{"type", "Feature"},
          {"id", fmt::format("leg-{}", leg.number)},
          {"geometry", line_string(map, leg.stations)},
          {"properties", std::move(properties)}};
}

Json line_feature(const NetworkMap& map, const MapLine& line) {
  const int from = map.stations[line.from].adjusted.ssn;
  const int to = map.stations[line.to].adjusted.ssn;
  Json properties{{"feature", "line"}, {"from", from}, {"to", to}};
  if (line.accuracy) {
    const LineAccuracy& a = *line.accuracy;
    properties["length_m"] = a.length;
    properties["sd_m"] = a.sd;
    properties["ratio_propagated"] = ratio(a.propagated);
    properties["fgcc_class_propagated"] = std::string(FgccClass::of(a.propagated).words());
    properties["shift_m"] = a.shift;
    properties["ratio_shift"] = ratio(a.from_shift);
    properties["fgcc_class_shift"] = std::string(FgccClass::of(a.from_shift).words());
    properties["three_sigma_m"] = a.three_sigma;
    properties["shift_within_three_sigma"] = std::abs(a.shift) <= a.three_sigma;
    properties["weakest_propagated"] = line.weakest_propagated;
    properties["weakest_shift"] = line.weakest_shift;
    properties["not_evaluated"] = nullptr;
  } else {
    properties["not_evaluated"] = line.reason;
  }
  return {{"type", "Feature"},
          {"id", fmt::format("line-{}-{}", from, to)},
          {"geometry", line_string(map, {line.from, line.to})},
          {"properties", std::move(properties)}};
}

// The ellipse's ring, counter-clockwise as RFC 7946 3.1.6 asks of an exterior ring; an ellipse
// across the antimeridian is a MultiPolygon of its parts on either side (RFC 7946 3.1.9).
Json ellipse_feature(const NetworkMap& map, const MapStation& m) {
  const AdjustedStation& s = m.adjusted;
  const ErrorEllipse& e = m.quality.confidence;
  const auto rings =
      cut_ring_at_antimeridian(ellipse_outline(map.ellipsoid, {s.latitude, s.longitude}, e, 1.0));
  Json geometry;
  if (rings.size() == 1) {
    geometry = {{"type", "Polygon"}, {"coordinates", Json::array({positions(rings[0])})}};
  } else {
    Json polygons = Json::array();
    for (const auto& ring : rings) polygons.push_back(Json::array({positions(ring)}));
    geometry = {{"type", "MultiPolygon"}, {"coordinates", std::move(polygons)}};
  }
  Json properties{{"feature", "ellipse"},
                  {"ssn", s.ssn},
                  {"probability", map.ellipses.probability},
                  {"variance", variance_name(map.ellipses)},
                  {"semi_major_m", e.semi_major},
                  {"semi_minor_m", e.semi_minor},
                  {"azimuth_deg", e.azimuth_degrees()}};
  return {{"type", "Feature"},
          {"id", fmt::format("ellipse-{}", s.ssn)},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

Json features_of(const NetworkMap& map, MapLayer layer) {
  Json features = Json::array();
  switch (layer) {
    case MapLayer::Stations:
      for (const MapStation& s : map.stations) features.push_back(station_feature(s));
      break;
    case MapLayer::Ellipses:
      for (const MapStation& s : map.stations) features.push_back(ellipse_feature(map, s));
      break;
    case MapLayer::Legs:
      for (const MapLeg& leg : map.legs) features.push_back(leg_feature(map, leg));
      break;
    case MapLayer::Lines:
      for (const MapLine& line : map.lines) features.push_back(line_feature(map, line));
      break;
  }
  return features;
}

Json collection(const NetworkMap& map, Json features);

}  // namespace

const char* layer_name(MapLayer layer) {
  switch (layer) {
    case MapLayer::Stations:
      return "stations";
    case MapLayer::Ellipses:
      return "ellipses";
    case MapLayer::Legs:
      return "legs";
    case MapLayer::Lines:
      return "lines";
  }
  return "";
}

std::string geojson_layer_path(const std::string& path, MapLayer layer) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  const bool extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string stem = extension ? path.substr(0, dot) : path;
  return fmt::format("{}-{}{}", stem, layer_name(layer), extension ? path.substr(dot) : ".geojson");
}

Json geojson_document(const NetworkMap& map) {
  Json features = Json::array();
  for (const MapLayer layer :
       {MapLayer::Stations, MapLayer::Legs, MapLayer::Lines, MapLayer::Ellipses})
    for (Json& f : features_of(map, layer)) features.push_back(std::move(f));
  return collection(map, std::move(features));
}

Json geojson_layer(const NetworkMap& map, MapLayer layer) {
  return collection(map, features_of(map, layer));
}

namespace {

Json collection(const NetworkMap& map, Json features) {
  Json document{{"type", "FeatureCollection"}, {"name", map.title}};
  if (!map.stations.empty()) {  // RFC 7946 5: west, south, east, north
    // West and east as longitude differences from the first station, so that a network across
    // the antimeridian gets west > east (RFC 7946 5.2), not a box round the rest of the world.
    const double first = map.stations.front().adjusted.longitude;
    double west = 0.0, east = 0.0;
    double south = map.stations.front().adjusted.latitude, north = south;
    for (const MapStation& s : map.stations) {
      const double d = longitude_difference(s.adjusted.longitude, first);
      west = std::min(west, d);
      east = std::max(east, d);
      south = std::min(south, s.adjusted.latitude);
      north = std::max(north, s.adjusted.latitude);
    }
    west = longitude_difference(first + west, 0.0);
    east = longitude_difference(first + east, 0.0);
    document["bbox"] = Json::array({degrees(west), degrees(south), degrees(east), degrees(north)});
  }
  Json about{{"program", "inertc"},
             {"version", INERTC_VERSION},
             {"deck", map.title},
             {"scheme", map.scheme},
             {"converged", map.converged},
             {"datum", map.wgs84 ? map.wgs84->source_datum : map.ellipsoid.name()},
             {"ellipsoid_a_m", map.ellipsoid.a()},
             {"ellipsoid_inverse_flattening", map.ellipsoid.inverse_flattening()},
             {"crs", map.wgs84 ? Json("EPSG:4326") : Json(nullptr)},
             {"source_crs",
              map.wgs84 ? Json(fmt::format("EPSG:{}", map.wgs84->source_epsg)) : Json(nullptr)},
             {"transformation", map.wgs84 ? Json(operations_text(*map.wgs84)) : Json(nullptr)},
             {"transformation_accuracy_m",
              map.wgs84 && map.wgs84->accuracy_m ? Json(*map.wgs84->accuracy_m) : Json(nullptr)},
             {"datum_note", datum_note(map)},
             {"ellipse_probability", map.ellipses.probability},
             {"ellipse_variance", variance_name(map.ellipses)},
             {"fgcc_class", map.fgcc ? Json(std::string(map.fgcc->words())) : Json(nullptr)}};
  document["inertc"] = std::move(about);
  document["features"] = std::move(features);
  return document;
}

}  // namespace

}  // namespace inertc
