// --geojson, --kml and --csv of the Arizona deck, read by strict readers: the GeoJSON against
// the rules of RFC 7946 (sections 3 and 7), the KML by libxml2 as well-formed XML with the
// placemarks the network has, the CSV as one row per station. The figures are checked against
// the deck itself (its *80* positions, its legs' readings) and against the station covariance
// computed a second way (a column of Q by forward and back substitution).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/deck/angle.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/report/geojson_writer.hpp"
#include "inertc/report/kml_writer.hpp"
#include "inertc/report/network_figure.hpp"
#include "inertc/report/stations_csv.hpp"
#include "inertc/results/network_map.hpp"
#include "inertc/solve/cofactors.hpp"
#include "support/run_process.hpp"
#include "support/truth_decks.hpp"
#include "support/xml_document.hpp"

namespace {

using nlohmann::json;

struct Arizona {
  inertc::Deck deck;
  inertc::AdjustmentResult result;
  inertc::AccuracyAnalysis accuracy;
  inertc::NetworkMap map;
};

const Arizona& arizona() {
  static const Arizona a = [] {
    Arizona x{inertc::read_deck(inertc::test::arizona_text()), {}, {}, {}};
    x.result = inertc::adjust(x.deck);
    x.accuracy = inertc::analyse_accuracy(x.deck, x.result);
    x.map = inertc::network_map(x.deck, x.result, x.accuracy,
                                inertc::station_qualities(x.deck, x.result));
    return x;
  }();
  return a;
}

// ---- RFC 7946, strictly --------------------------------------------------------------------

/// Throws with the JSON pointer of the first rule broken.
struct GeoJsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void require(bool ok, const std::string& where, const std::string& rule) {
  if (!ok) throw GeoJsonError(where + ": " + rule);
}

void check_position(const json& p, const std::string& where) {
  require(p.is_array() && (p.size() == 2 || p.size() == 3), where,
          "a position is an array of 2 or 3 numbers (3.1.1)");
  for (const json& n : p) require(n.is_number() && std::isfinite(n.get<double>()), where, "number");
  require(std::abs(p[0].get<double>()) <= 180.0, where, "longitude first, within +-180 (3.1.1)");
  require(std::abs(p[1].get<double>()) <= 90.0, where, "latitude second, within +-90 (3.1.1)");
}

void check_geometry(const json& g, const std::string& where) {
  if (g.is_null()) return;  // 3.2: an unlocated feature
  require(g.is_object() && g.contains("type") && g["type"].is_string(), where,
          "a geometry is an object with a type (3.1)");
  const std::string type = g["type"];
  require(g.contains("coordinates") && g["coordinates"].is_array(), where, "coordinates (3.1)");
  for (const char* member : {"geometry", "properties", "features"})
    require(!g.contains(member), where, std::string("no ") + member + " in a geometry (7.1)");
  const json& c = g["coordinates"];
  if (type == "Point") {
    check_position(c, where + "/coordinates");
  } else if (type == "LineString") {
    require(c.size() >= 2, where, "a LineString has two or more positions (3.1.4)");
    for (std::size_t i = 0; i < c.size(); ++i)
      check_position(c[i], where + "/coordinates/" + std::to_string(i));
  } else if (type == "Polygon") {
    for (const json& ring : c) {
      require(ring.size() >= 4 && ring.front() == ring.back(), where,
              "a linear ring is closed with four or more positions (3.1.6)");
      for (const json& p : ring) check_position(p, where);
    }
  } else {
    require(false, where, "a geometry type of this document (Point, LineString, Polygon)");
  }
}

void check_feature_collection(const json& d) {
  require(d.is_object() && d.value("type", "") == "FeatureCollection", "", "FeatureCollection");
  require(!d.contains("crs"), "", "no crs member: RFC 7946 removed it (4)");
  require(d.contains("features") && d["features"].is_array(), "", "features array (3.3)");
  if (d.contains("bbox")) {
    const json& b = d["bbox"];
    require(b.is_array() && b.size() == 4, "/bbox", "2 x 2 numbers (5)");
    require(b[0] <= b[2] && b[1] <= b[3], "/bbox", "west, south, east, north (5)");
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < d["features"].size(); ++i) {
    const json& f = d["features"][i];
    const std::string where = "/features/" + std::to_string(i);
    require(f.is_object() && f.value("type", "") == "Feature", where, "a Feature (3.2)");
    require(f.contains("geometry"), where, "a geometry member, an object or null (3.2)");
    require(f.contains("properties") && (f["properties"].is_object() || f["properties"].is_null()),
            where, "a properties member, an object or null (3.2)");
    if (f.contains("id")) {
      require(f["id"].is_string() || f["id"].is_number(), where, "id a string or number (3.2)");
      require(ids.insert(f["id"].dump()).second, where, "ids unique in this document");
    }
    for (const char* member : {"coordinates", "geometries", "features"})
      require(!f.contains(member), where, std::string("no ") + member + " in a Feature (7.1)");
    check_geometry(f["geometry"], where + "/geometry");
    for (const auto& [key, value] : f["properties"].items())
      require(!value.is_object() && !value.is_array(), where + "/properties/" + key,
              "flat properties, so that a GIS shows them as columns");
  }
}

std::vector<json> features_of(const json& d, const std::string& kind) {
  std::vector<json> out;
  for (const json& f : d["features"])
    if (f["properties"]["feature"] == kind) out.push_back(f);
  return out;
}

}  // namespace

TEST_CASE("The strict GeoJSON reader rejects what RFC 7946 forbids", "[geojson]") {
  const json good = json::parse(R"({"type":"FeatureCollection","features":[
    {"type":"Feature","geometry":{"type":"Point","coordinates":[-114.4,32.6]},"properties":{}}]})");
  CHECK_NOTHROW(check_feature_collection(good));
  json swapped = good;
  swapped["features"][0]["geometry"]["coordinates"] = {32.6, -114.4};
  CHECK_THROWS_AS(check_feature_collection(swapped), GeoJsonError);
  json crs = good;
  crs["crs"] = {{"type", "name"}};
  CHECK_THROWS_AS(check_feature_collection(crs), GeoJsonError);
  json no_properties = good;
  no_properties["features"][0].erase("properties");
  CHECK_THROWS_AS(check_feature_collection(no_properties), GeoJsonError);
  json short_line = good;
  short_line["features"][0]["geometry"] = {{"type", "LineString"},
                                           {"coordinates", {{-114.4, 32.6}}}};
  CHECK_THROWS_AS(check_feature_collection(short_line), GeoJsonError);
}

TEST_CASE("The GeoJSON of the Arizona deck is RFC 7946 and holds its network", "[geojson]") {
  const Arizona& a = arizona();
  REQUIRE(a.result.converged);
  std::ostringstream text;
  inertc::write_json(text, inertc::geojson_document(a.map));
  const json d = json::parse(text.str());  // strict: throws on anything but JSON
  REQUIRE_NOTHROW(check_feature_collection(d));
  CHECK(d["inertc"]["datum"] == a.deck.ellipsoid.name());

  const auto stations = features_of(d, "station");
  const auto legs = features_of(d, "leg");
  const auto lines = features_of(d, "line");
  CHECK(stations.size() == 24);
  CHECK(legs.size() == 36);
  CHECK(lines.size() == inertc::directly_connected_lines(a.deck.network).size());
  const auto ellipses = features_of(d, "ellipse");
  CHECK(ellipses.size() == 24);
  CHECK(d["features"].size() == stations.size() + legs.size() + lines.size() + ellipses.size());

  int held = 0;
  for (const json& f : stations) {
    const auto& p = f["properties"];
    const auto index = a.deck.network.find_station(p["ssn"].get<int>());
    REQUIRE(index);
    const inertc::Station& known = a.deck.network.stations[*index];
    const double lon = f["geometry"]["coordinates"][0], lat = f["geometry"]["coordinates"][1];
    // Adjusted positions stay within a few decimetres of the *80* ones (1e-5 deg is ~1 m).
    CHECK(std::abs(lat * inertc::kRadiansPerDegree - known.latitude) <
          1e-5 * inertc::kRadiansPerDegree);
    CHECK(std::abs(lon * inertc::kRadiansPerDegree - known.longitude) <
          1e-5 * inertc::kRadiansPerDegree);
    if (p["role"] == "held") ++held;
    // The 95 % ellipse's semi-axes: a^2 + b^2 is the trace of the covariance times the
    // chi-square(2) quantile -2 ln(0.05), the eigenvalues' sum whatever the rotation.
    const double a95 = p["ellipse95_semi_major_m"], b95 = p["ellipse95_semi_minor_m"];
    const double sn = p["sd_north_m"], se = p["sd_east_m"];
    CHECK(a95 * a95 + b95 * b95 == Approx(-2.0 * std::log(0.05) * (sn * sn + se * se)));
    CHECK(a95 >= b95);
  }
  CHECK(held == 5);

  // A leg's path: the stations its readings visit, a repeat reading once.
  for (std::size_t l = 0; l < legs.size(); ++l) {
    const inertc::Leg& leg = a.deck.network.legs[l];
    std::vector<int> visited;
    for (const inertc::Reading& r : leg.readings)
      if (visited.empty() || visited.back() != r.ssn) visited.push_back(r.ssn);
    const json& p = legs[l]["properties"];
    CHECK(p["leg"] == leg.number);
    CHECK(p["from"] == visited.front());
    CHECK(p["to"] == visited.back());
    CHECK(legs[l]["geometry"]["coordinates"].size() == visited.size());
  }

  // Section 9's lines: the ratios and their FGCC class agree with the length and sd given.
  int weakest = 0;
  for (const json& f : lines) {
    const auto& p = f["properties"];
    REQUIRE(p["not_evaluated"].is_null());
    CHECK(p["ratio_propagated"].get<double>() ==
          Approx(p["length_m"].get<double>() / p["sd_m"].get<double>()));
    const double ratio = p["ratio_propagated"];
    const std::string expected = ratio >= 100000  ? "FIRST ORDER"
                                 : ratio >= 50000 ? "SECOND ORDER CLASS I"
                                 : ratio >= 20000 ? "SECOND ORDER CLASS II"
                                 : ratio >= 10000 ? "THIRD ORDER CLASS I"
                                 : ratio >= 5000  ? "THIRD ORDER CLASS II"
                                                  : "BELOW THIRD ORDER CLASS II";
    CHECK(p["fgcc_class_propagated"] == expected);
    if (p["weakest_shift"].get<bool>()) ++weakest;
  }
  CHECK(weakest == 1);
}

TEST_CASE("A station's north/east covariance is its block of Q, in metres", "[geojson]") {
  // The second way: the columns of Q for the station's latitude and longitude by forward and
  // back substitution with the factor, instead of the selected inverse.
  const Arizona& a = arizona();
  for (const std::size_t s : {std::size_t{0}, std::size_t{5}, std::size_t{20}}) {
    const int lat = a.result.unknowns.station(s, inertc::Component::Latitude);
    const int lon = a.result.unknowns.station(s, inertc::Component::Longitude);
    const Eigen::VectorXd q_lat = a.result.cofactors.column(lat);
    const Eigen::VectorXd q_lon = a.result.cofactors.column(lon);
    const double phi = a.result.values[lat];
    const double m = a.deck.ellipsoid.meridian_radius(phi);
    const double nc = a.deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi);
    const Eigen::Matrix3d c = a.map.stations[s].quality.covariance;
    const double v = a.result.a_priori_variance;
    CHECK(c(0, 0) == Approx(v * q_lat[lat] * m * m).epsilon(1e-9));
    CHECK(c(1, 1) == Approx(v * q_lon[lon] * nc * nc).epsilon(1e-9));
    // The cross term is much smaller than the variances: its tolerance is relative to them.
    CHECK(c(1, 0) == Approx(v * q_lat[lon] * m * nc).margin(1e-9 * c(0, 0)));
    CHECK(c(0, 1) == c(1, 0));
  }
}

// ---- KML by libxml2 --------------------------------------------------------------------------

using inertc::test::kml_positions;
using inertc::test::XmlDocument;

TEST_CASE("The KML of the Arizona deck is well-formed with the expected placemarks", "[kml]") {
  const Arizona& a = arizona();
  const std::string kml = inertc::kml_document(a.map);
  const XmlDocument xml(kml);
  REQUIRE(xml.doc != nullptr);  // well-formed, or libxml2 gives no document
  CHECK(XmlDocument("<kml><Document></kml>").doc == nullptr);  // the reader is strict

  const std::string folder = "/k:kml/k:Document/k:Folder";
  CHECK(xml.texts((folder + "/k:name").c_str()).size() == 4);
  const auto station_names = xml.texts((folder + "[1]/k:Placemark/k:name").c_str());
  REQUIRE(station_names.size() == 24);
  CHECK(station_names.front() == "1001");
  CHECK(xml.texts((folder + "[1]/k:Placemark/k:Point/k:coordinates").c_str()).size() == 24);
  const auto rings = xml.texts((folder + "[2]/k:Placemark/k:Polygon/k:outerBoundaryIs/k:LinearRing/"
                                         "k:coordinates")
                                   .c_str());
  REQUIRE(rings.size() == 24);
  CHECK(xml.texts((folder + "[3]/k:Placemark/k:LineString").c_str()).size() == 36);
  CHECK(xml.texts((folder + "[4]/k:Placemark/k:LineString").c_str()).size() ==
        inertc::directly_connected_lines(a.deck.network).size());
  CHECK(xml.texts((folder + "[4]/k:Placemark[k:styleUrl='#weakest-line']").c_str()).size() >= 1);

  // Each ellipse ring is closed and lies between the semi-minor and semi-major axis from its
  // station, on the ground (M and N cos(phi) of the deck's ellipsoid).
  for (std::size_t s = 0; s < rings.size(); ++s) {
    const auto ring = kml_positions(rings[s]);
    REQUIRE(ring.size() >= 4);
    CHECK(ring.front() == ring.back());
    const inertc::MapStation& station = a.map.stations[s];
    const double phi = station.adjusted.latitude;
    const double m = a.deck.ellipsoid.meridian_radius(phi);
    const double nc = a.deck.ellipsoid.prime_vertical_radius(phi) * std::cos(phi);
    for (const auto& [lon, lat] : ring) {
      const double north = (lat * inertc::kRadiansPerDegree - phi) * m;
      const double east = (lon * inertc::kRadiansPerDegree - station.adjusted.longitude) * nc;
      const double r = std::hypot(north, east);
      CHECK(r <= station.quality.confidence.semi_major * (1 + 1e-6) + 2e-5);
      CHECK(r >= station.quality.confidence.semi_minor * (1 - 1e-6) - 2e-5);
    }
  }
}

TEST_CASE("The stations CSV has one row per station and the header's columns", "[csv]") {
  const Arizona& a = arizona();
  std::istringstream in(inertc::stations_csv(a.map));
  std::string header;
  std::getline(in, header);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  CHECK(columns == 18);
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    INFO(line);
    CHECK(std::count(line.begin(), line.end(), ',') + 1 == columns);  // no name has a comma
    CHECK(std::stoi(line) == a.deck.network.stations[static_cast<std::size_t>(rows)].ssn);
  }
  CHECK(rows == 24);
}

TEST_CASE("Magnifications are 1, 2 or 5 times a power of ten", "[network_figure]") {
  CHECK(inertc::nice_magnification(2.0, 5280.0) == 2000.0);   // 2640 -> 2000
  CHECK(inertc::nice_magnification(0.5, 7040.0) == 10000.0);  // 14080 -> 10000
  CHECK(inertc::nice_magnification(0.01, 60.0) == 5000.0);    // 6000 -> 5000
  CHECK(inertc::nice_magnification(0.0, 60.0) == 1.0);        // nothing to magnify
  CHECK(inertc::nice_magnification(100.0, 60.0) == 1.0);      // never shrunk
}

TEST_CASE("The network figure of the Arizona deck draws its stations, legs and weakest line",
          "[network_figure]") {
  const Arizona& a = arizona();
  const inertc::FigureTable f = inertc::network_figure(a.map);
  CHECK(f.stem == "fig01-network");
  CHECK(f.thesis_figure == 1);
  REQUIRE(f.script);
  CHECK(f.script->find("fig01-network.csv") != std::string::npos);
  std::map<std::string, int> rows;
  for (const auto& row : f.rows) ++rows[std::get<std::string>(row[0])];
  CHECK(rows["held"] == 5);
  CHECK(rows["known"] == 19);
  CHECK(rows["new"] == 0);
  CHECK(rows["ellipses"] == 24 * 48);
  CHECK(rows["weakest line"] == 1);
  // One segment per pair of consecutive distinct stations of every leg, by its direction.
  std::map<char, int> segments;
  for (const inertc::Leg& leg : a.deck.network.legs) {
    int visited = 0;
    for (std::size_t i = 0; i < leg.readings.size(); ++i)
      visited += i == 0 || leg.readings[i].ssn != leg.readings[i - 1].ssn;
    segments[inertc::direction_letter(leg.direction)] += visited - 1;
  }
  for (const auto& [letter, count] : segments) CHECK(rows[std::string("legs ") + letter] == count);
  // The weakest line is the one whose ratio sets the FGCC class, named in the caption.
  const inertc::AccuracySummary& s = *a.accuracy.summary;
  const inertc::MinimumAccuracy& worst =
      s.from_shift.accuracy < s.propagated.accuracy ? s.from_shift : s.propagated;
  const inertc::Line& line = a.accuracy.lines[worst.line].line;
  const std::string label = std::to_string(a.deck.network.stations[line.from].ssn) + "-" +
                            std::to_string(a.deck.network.stations[line.to].ssn);
  CHECK(f.caption.find("weakest line " + label) != std::string::npos);
  CHECK(f.caption.find(std::string(worst.fgcc.words())) != std::string::npos);
}

TEST_CASE("inertc writes the exports it is asked for; an unwritable one is exit 64", "[exports]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("inertc-exports-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string files = " --bluebook '" + (dir / "a.bb").string() + "' --geojson '" +
                            (dir / "a.geojson").string() + "' --kml '" + (dir / "a.kml").string() +
                            "' --csv '" + (dir / "a.csv").string() + "'";
  const auto run = inertc::test::run_process("SOURCE_DATE_EPOCH=0 " + inertc::test::kInertcCommand +
                                             files + " '" INERTC_DATA_DIR "/arizona.dat'");
  CHECK(run.exit_code == 0);
  CHECK(run.err.empty());
  for (const char* name : {"a.bb", "a.geojson", "a.kml", "a.csv"}) {
    INFO(name);
    CHECK(fs::file_size(dir / name) > 1000);
  }
  // NGS's current layout, nothing before the first station: its *80* and then its *86*.
  CHECK(inertc::test::read_file(dir / "a.bb").rfind("    10*80*1001LANG 1960 RM 4", 0) == 0);
  CHECK(inertc::test::read_file(dir / "a.bb").find("\n    20*86*1001   104000\n") !=
        std::string::npos);
  const auto bad = inertc::test::run_process(inertc::test::kInertcCommand + " --kml '" +
                                             (dir / "no/such/dir/a.kml").string() + "' '" +
                                             INERTC_DATA_DIR "/arizona.dat'");
  // Found before the adjustment, with the system's reason: nothing is computed or printed.
  CHECK(bad.exit_code == 64);
  CHECK(bad.err.find("cannot write the --kml file") != std::string::npos);
  CHECK(bad.err.find("No such file or directory") != std::string::npos);
  CHECK(bad.out.empty());
  fs::remove_all(dir);
}

TEST_CASE("The CSV, GeoJSON and KML give a station the same fields, in the same order",
          "[exports]") {
  // The fields README.md documents, in its order; the DMS texts are the spreadsheet's alone.
  const std::vector<std::string> documented = {"ssn",
                                               "name",
                                               "role",
                                               "latitude_deg",
                                               "longitude_deg",
                                               "latitude_dms",
                                               "longitude_dms",
                                               "elevation_m",
                                               "shift_north_m",
                                               "shift_east_m",
                                               "shift_up_m",
                                               "sd_north_m",
                                               "sd_east_m",
                                               "sd_up_m",
                                               "cov_north_east_m2",
                                               "ellipse95_semi_major_m",
                                               "ellipse95_semi_minor_m",
                                               "ellipse95_azimuth_deg"};
  std::vector<std::string> in_maps;
  for (const std::string& f : documented)
    if (f.find("_dms") == std::string::npos) in_maps.push_back(f);

  const Arizona& a = arizona();
  std::istringstream csv(inertc::stations_csv(a.map));
  std::string header, first_row;
  std::getline(csv, header);
  std::getline(csv, first_row);
  std::vector<std::string> columns, cells;
  for (std::istringstream h(header); std::getline(h, header, ',');) columns.push_back(header);
  for (std::istringstream r(first_row); std::getline(r, first_row, ',');)
    cells.push_back(first_row);
  CHECK(columns == documented);
  REQUIRE(cells.size() == documented.size());

  // In the document's own key order (ordered_json), which nlohmann::json would sort.
  const inertc::Json geojson = inertc::geojson_document(a.map);
  const inertc::Json* station = nullptr;
  for (const inertc::Json& f : geojson.at("features"))
    if (f.at("properties").at("feature") == "station") {
      station = &f;
      break;
    }
  REQUIRE(station != nullptr);
  std::vector<std::string> properties;
  for (const auto& [key, value] : station->at("properties").items()) {
    if (key == "warnings") break;  // the quality control's members follow the station's fields
    if (key != "feature") properties.push_back(key);
  }
  CHECK(properties == in_maps);

  const XmlDocument xml(inertc::kml_document(a.map));
  REQUIRE(xml.doc != nullptr);
  const std::string data = "/k:kml/k:Document/k:Folder[1]/k:Placemark[1]/k:ExtendedData/k:Data";
  std::vector<std::string> names = xml.texts((data + "/@name").c_str());
  names.erase(std::find(names.begin(), names.end(), "warnings"), names.end());
  CHECK(names == in_maps);
  const std::vector<std::string> values = xml.texts((data + "/k:value").c_str());

  // The same values: the CSV and GeoJSON to the last digit, the KML to its decimals.
  for (std::size_t k = 0; k < in_maps.size(); ++k) {
    const std::string& field = in_maps[k];
    const inertc::Json& g = station->at("properties").at(field);
    const std::size_t column = static_cast<std::size_t>(
        std::find(documented.begin(), documented.end(), field) - documented.begin());
    INFO(field << ": CSV " << cells[column] << ", GeoJSON " << g << ", KML " << values[k]);
    if (!g.is_number_float()) continue;
    CHECK(std::stod(cells[column]) == g.get<double>());
    const double decimals = field == "ellipse95_azimuth_deg" ? 1
                            : field == "cov_north_east_m2"   ? 6
                            : field.ends_with("_deg")        ? 12
                                                             : 4;
    CHECK(std::abs(std::stod(values[k]) - g.get<double>()) <=
          0.5 * std::pow(10.0, -decimals) * (1 + 1e-9) + 1e-12 * std::abs(g.get<double>()));
  }
}
