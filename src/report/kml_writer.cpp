#include "inertc/report/kml_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

#include "inertc/deck/angle.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/ellipse_outline.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/station_fields.hpp"
#include "inertc/results/network_map.hpp"

namespace inertc {

namespace {

// KML writes longitude,latitude[,altitude]; 10 decimals of a degree are 0.01 mm.
std::string coordinate(double latitude, double longitude) {
  return fmt::format("{:.10f},{:.10f}", degrees(longitude), degrees(latitude));
}

// KML separates the positions of a path by white space.
void append_position(std::string& text, const std::string& position) {
  if (!text.empty()) text += ' ';
  text += position;
}

std::string coordinate(const AdjustedStation& s) {
  return coordinate(s.latitude, s.longitude);
}

std::string data(std::string_view name, const std::string& value) {
  return fmt::format("<Data name=\"{}\"><value>{}</value></Data>", name, markup_escaped(value));
}

constexpr RatioStyle kKmlRatio{"unbounded (no discrepancy)", false, std::nullopt};

// KML colours are aabbggrr; these are the network figure's (Okabe and Ito).
constexpr std::string_view kStyles =
    "<Style id=\"held\"><IconStyle><color>ff0000d5</color><scale>1.2</scale><Icon><href>"
    "http://maps.google.com/mapfiles/kml/shapes/triangle.png</href></Icon></IconStyle>"
    "</Style>\n"
    "<Style id=\"known\"><IconStyle><color>ffb27200</color><Icon><href>"
    "http://maps.google.com/mapfiles/kml/shapes/placemark_circle.png</href></Icon></IconStyle>"
    "</Style>\n"
    "<Style id=\"new\"><IconStyle><color>ff739e00</color><Icon><href>"
    "http://maps.google.com/mapfiles/kml/shapes/square.png</href></Icon></IconStyle></Style>\n"
    "<Style id=\"ellipse\"><LineStyle><color>ffa779cc</color><width>2</width></LineStyle>"
    "<PolyStyle><color>40a779cc</color></PolyStyle></Style>\n"
    "<Style id=\"leg-north-south\"><LineStyle><color>ffb27200</color><width>2</width>"
    "</LineStyle></Style>\n"
    "<Style id=\"leg-east-west\"><LineStyle><color>ff005ed5</color><width>2</width>"
    "</LineStyle></Style>\n"
    "<Style id=\"line\"><LineStyle><color>ff000000</color><width>1</width></LineStyle></Style>\n"
    "<Style id=\"weakest-line\"><LineStyle><color>ff0000ff</color><width>5</width></LineStyle>"
    "</Style>\n";

std::string station_placemark(const MapStation& m) {
  const AdjustedStation& s = m.adjusted;
  std::string p = "<Placemark>";
  p += fmt::format("<name>{}</name>", s.ssn);
  p += fmt::format("<description>{} ({} station)</description>",
                   markup_escaped(s.name.empty() ? "new point" : s.name), role_name(m.role));
  p += fmt::format("<styleUrl>#{}</styleUrl><ExtendedData>", role_name(m.role));
  // The polygon drawn is at the level in force, which its description states.
  for (const StationField& f : station_fields(m)) {
    if (!f.in_maps) continue;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::string>)
            p += data(f.name, v);
          else if constexpr (std::is_same_v<T, int>)
            p += data(f.name, std::to_string(v));
          else
            p += data(f.name, f.decimals < 0 ? fmt::format("{}", v)
                                             : fmt::format("{:.{}f}", v, f.decimals));
        },
        f.value);
  }
  // Google Earth shows ExtendedData as a table: one row for all warnings, one for all suspects.
  std::string warnings;
  for (const std::string& w : m.warnings) warnings += (warnings.empty() ? "" : " | ") + w;
  p += data("warnings", warnings);
  std::string suspects;
  for (const MapSuspect& x : m.suspects)
    suspects += fmt::format(
        "{}deck line {} (leg {}): T(q=3) {:.3f} > {:.3f}, blunder N {:.3f} "
        "E {:.3f} U {:.3f} m",
        suspects.empty() ? "" : " | ", x.deck_line, x.leg, x.statistic, x.critical, x.north, x.east,
        x.up);
  p += data("suspects", suspects);
  p += "</ExtendedData>";
  p += fmt::format("<Point><coordinates>{}</coordinates></Point></Placemark>\n", coordinate(s));
  return p;
}

// KML's positions of a path or ring, separated by white space.
std::string positions(const std::vector<GeodeticPoint>& points) {
  std::string text;
  for (const GeodeticPoint& p : points) append_position(text, coordinate(p.latitude, p.longitude));
  return text;
}

// One geometry, or a MultiGeometry of its parts when it was cut at the antimeridian: KML 2.2
// leaves the way round between +179.9 and -179.9 degrees to the viewer, and some draw it
// round the world.
std::string geometry(const std::vector<std::string>& parts) {
  if (parts.size() == 1) return parts.front();
  std::string text = "<MultiGeometry>";
  for (const std::string& part : parts) text += part;
  return text + "</MultiGeometry>";
}

std::string ellipse_placemark(const NetworkMap& map, const MapStation& m) {
  const AdjustedStation& s = m.adjusted;
  const ErrorEllipse& e = m.quality.confidence;
  std::vector<std::string> polygons;
  for (const auto& ring :
       cut_ring_at_antimeridian(ellipse_outline(map.ellipsoid, {s.latitude, s.longitude}, e, 1.0)))
    polygons.push_back(
        "<Polygon><tessellate>1</tessellate><outerBoundaryIs><LinearRing><coordinates>" +
        positions(ring) + "</coordinates></LinearRing></outerBoundaryIs></Polygon>");
  return fmt::format(
      "<Placemark><name>{} ellipse</name><description>{} error ellipse of {}, true size: "
      "semi-axes {:.4f} m and {:.4f} m, major axis at {:.1f} deg</description>"
      "<styleUrl>#ellipse</styleUrl>{}</Placemark>\n",
      s.ssn, level_words(map.ellipses), s.ssn, e.semi_major, e.semi_minor, e.azimuth_degrees(),
      geometry(polygons));
}

// The LineString through the stations, or the LineStrings of its parts cut at the antimeridian.
std::string path(const NetworkMap& map, const std::vector<std::size_t>& stations) {
  std::vector<GeodeticPoint> points;
  for (const std::size_t s : stations)
    points.push_back({map.stations[s].adjusted.latitude, map.stations[s].adjusted.longitude});
  std::vector<std::string> lines;
  for (const auto& part : cut_at_antimeridian(points))
    lines.push_back("<LineString><tessellate>1</tessellate><coordinates>" + positions(part) +
                    "</coordinates></LineString>");
  return geometry(lines);
}

std::string leg_placemark(const NetworkMap& map, const MapLeg& leg) {
  if (leg.stations.size() < 2) return {};  // a LineString needs two positions
  const auto ssn = [&](std::size_t s) { return map.stations[s].adjusted.ssn; };
  return fmt::format(
      "<Placemark><name>leg {}</name><description>run {}, {:04}-{:02}-{:02}, direction {}, {} "
      "leg, {} to {}, {} readings</description><styleUrl>#{}</styleUrl>{}</Placemark>\n",
      leg.number, leg.run, leg.date.year, leg.date.month, leg.date.day,
      direction_letter(leg.direction), leg.forward ? "forward" : "reverse",
      ssn(leg.stations.front()), ssn(leg.stations.back()), leg.readings,
      north_south(leg.direction) ? "leg-north-south" : "leg-east-west", path(map, leg.stations));
}

std::string line_placemark(const NetworkMap& map, const MapLine& line) {
  const int from = map.stations[line.from].adjusted.ssn;
  const int to = map.stations[line.to].adjusted.ssn;
  std::string description;
  if (line.accuracy) {
    const LineAccuracy& a = *line.accuracy;
    description = fmt::format(
        "length {:.3f} m; propagated sd {:.4f} m, {} ({}); shift {:.4f} m, {} ({}); 3 sigma "
        "{:.4f} m{}",
        a.length, a.sd, ratio_text(a.propagated, kKmlRatio), FgccClass::of(a.propagated).words(),
        a.shift, ratio_text(a.from_shift, kKmlRatio), FgccClass::of(a.from_shift).words(),
        a.three_sigma, line.weakest_propagated || line.weakest_shift ? "; the weakest line" : "");
  } else {
    description = "not evaluated: " + line.reason;
  }
  const bool weakest = line.weakest_propagated || line.weakest_shift;
  return fmt::format(
      "<Placemark><name>{}-{}</name><description>{}</description><styleUrl>#{}</styleUrl>{}"
      "</Placemark>\n",
      from, to, markup_escaped(description), weakest ? "weakest-line" : "line",
      path(map, {line.from, line.to}));
}

}  // namespace

std::string kml_document(const NetworkMap& map) {
  std::string k = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  k += "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  k += fmt::format("<name>{}</name>\n", markup_escaped(map.title));
  k += fmt::format(
      "<description>inertc {}: scheme {}{}; datum {}: {}; FGCC {}</description>\n", INERTC_VERSION,
      markup_escaped(map.scheme), map.converged ? "" : " (NOT CONVERGED)",
      markup_escaped(map.wgs84 ? map.wgs84->source_datum : map.ellipsoid.name()),
      markup_escaped(datum_note(map)), map.fgcc ? map.fgcc->words() : "not classified (no lines)");
  k += kStyles;
  k += "<Folder><name>Stations</name>\n";
  for (const MapStation& s : map.stations) k += station_placemark(s);
  k += fmt::format("</Folder>\n<Folder><name>Error ellipses ({}, true size)</name>\n",
                   level_words(map.ellipses));
  for (const MapStation& s : map.stations) k += ellipse_placemark(map, s);
  k += "</Folder>\n<Folder><name>Legs</name>\n";
  for (const MapLeg& leg : map.legs) k += leg_placemark(map, leg);
  k += "</Folder>\n<Folder><name>Lines (length relative accuracy)</name>\n";
  for (const MapLine& line : map.lines) k += line_placemark(map, line);
  k += "</Folder>\n</Document>\n</kml>\n";
  return k;
}

}  // namespace inertc
