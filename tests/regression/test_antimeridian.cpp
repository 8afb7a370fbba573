// The tutorial network moved in longitude adjusts to the same results as where it is: eq. 3.2's
// longitude differences, the shifts, the length relative accuracies, the map's bounding box and
// the planner's simulated surveys do not depend on where the meridian of 180° (or of
// Greenwich) falls. The moved deck is the
// shipped one with every longitude on its `*80*`, `*UP*` and `*MK*` cards moved by a whole
// number of 1e-5 arc-seconds, so the move is exact on the cards; the reference is the unmoved
// deck adjusted in the same test.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "inertc/deck/angle.hpp"
#include "inertc/report/geojson_writer.hpp"
#include "inertc/results/survey_plan.hpp"
#include "inertc/simulator/error_model.hpp"
#include "support/deck_edits.hpp"
#include "support/run_in_process.hpp"
#include "support/xml_document.hpp"

using inertc::test::is_record;
using inertc::test::joined;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_in_process;

namespace {

constexpr std::int64_t kUnitsPerDegree = 3600LL * 100000LL;  // units of 1e-5 arc-second

/// The card's longitude field `DDDMMSSsssss` at 1-based column `first`, hemisphere letter in the
/// next column, moved east by `east_units` and written back in the same columns, reduced to
/// (-180°, 180°] (180° itself written E).
void move_longitude(std::string& card, std::size_t first, std::int64_t east_units) {
  const std::string digits = card.substr(first - 1, 12);
  const char hemisphere = card.at(first - 1 + 12);
  REQUIRE((hemisphere == 'E' || hemisphere == 'W'));
  const std::int64_t magnitude = std::stoll(digits.substr(0, 3)) * kUnitsPerDegree +
                                 std::stoll(digits.substr(3, 2)) * 60 * 100000 +
                                 std::stoll(digits.substr(5, 7));
  std::int64_t east = (hemisphere == 'E' ? magnitude : -magnitude) + east_units;
  const std::int64_t half = 180 * kUnitsPerDegree;
  while (east > half) east -= 2 * half;
  while (east <= -half) east += 2 * half;
  const std::int64_t m = east < 0 ? -east : east;
  const std::int64_t degrees = m / kUnitsPerDegree;
  const std::int64_t minutes = m % kUnitsPerDegree / (60 * 100000);
  const std::int64_t seconds5 = m % (60 * 100000);
  char field[14];
  std::snprintf(field, sizeof field, "%03lld%02lld%07lld%c", static_cast<long long>(degrees),
                static_cast<long long>(minutes), static_cast<long long>(seconds5),
                east < 0 ? 'W' : 'E');
  card.replace(first - 1, 13, field);
}

/// The deck with every longitude moved east by `degrees` (a multiple of 1e-5").
std::string moved_east(const std::string& deck, double degrees) {
  const auto units = static_cast<std::int64_t>(std::llround(degrees * kUnitsPerDegree));
  std::vector<std::string> lines = lines_of(deck);
  int moved = 0;
  for (std::string& line : lines) {
    if (is_record(line, "*80*")) {
      move_longitude(line, 57, units);
      ++moved;
    } else if (is_record(line, "*UP*") || is_record(line, "*MK*")) {
      move_longitude(line, 36, units);
      ++moved;
    }
  }
  REQUIRE(moved > 20);
  return joined(lines);
}

struct Outputs {
  nlohmann::json adjustment;  ///< the JSON's first adjustment
  nlohmann::json geojson;
  std::string kml;
};

/// The JSON's plan of `inertc --plan --simulate 3 --errors thesis`: the simulator's readings
/// and the thesis error model's position field, both across 180° in the moved deck.
nlohmann::json plan(const std::string& deck, const std::string& name) {
  const auto json =
      std::filesystem::temp_directory_path() / ("inertc-antimeridian-" + name + "-plan.json");
  inertc::AdjustmentRequest request;
  request.json_path = json.string();
  request.plan = inertc::PlanRequest{3, inertc::error_model_by_name("thesis"), 1};
  const auto r = run_in_process(deck, request);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(read_file(json))["plan"];
  std::filesystem::remove(json);
  return j;
}

/// The deck on WGS 84: the GeoJSON is carried to WGS 84 (map_datum.hpp), and a NAD 27 deck
/// moved into the Pacific would get another datum shift there than at home, which this test of
/// the geometry across 180 degrees is not about. On WGS 84 the shift is none in both places.
std::string on_wgs84(const std::string& deck) {
  std::vector<std::string> lines = lines_of(deck);
  for (std::string& line : lines)
    if (is_record(line, "*13*"))
      line = line.substr(0, 10) + "WORLD GEODETIC SYSTEM 1984              63781370002982572236";
  return joined(lines);
}

Outputs adjust(const std::string& given, const std::string& name) {
  const std::string deck = on_wgs84(given);
  const auto dir = std::filesystem::temp_directory_path();
  const auto json = dir / ("inertc-antimeridian-" + name + ".json");
  const auto geojson = dir / ("inertc-antimeridian-" + name + ".geojson");
  const auto kml = dir / ("inertc-antimeridian-" + name + ".kml");
  inertc::AdjustmentRequest request;
  request.json_path = json.string();
  request.exports.geojson_path = geojson.string();
  request.exports.kml_path = kml.string();
  const auto r = run_in_process(deck, request);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  Outputs o{nlohmann::json::parse(read_file(json))["adjustments"][0],
            nlohmann::json::parse(read_file(geojson)), read_file(kml)};
  std::filesystem::remove(json);
  std::filesystem::remove(geojson);
  std::filesystem::remove(kml);
  // The GeoJSON's companion files, one per feature kind.
  for (const auto layer : {inertc::MapLayer::Stations, inertc::MapLayer::Ellipses,
                           inertc::MapLayer::Legs, inertc::MapLayer::Lines})
    std::filesystem::remove(inertc::geojson_layer_path(geojson.string(), layer));
  return o;
}

/// `a - b` in degrees reduced to (-180, 180].
double degrees_apart(double a, double b) {
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  return inertc::longitude_difference(a * kDegree, b * kDegree) / kDegree;
}

void same_results(const Outputs& moved, const Outputs& home, double east_degrees) {
  const nlohmann::json& a = moved.adjustment;
  const nlohmann::json& b = home.adjustment;
  const double vtpv = a["vtpv"].get<double>(), vtpv_home = b["vtpv"].get<double>();
  INFO("V'PV moved " << vtpv << ", unmoved " << vtpv_home);
  CHECK(vtpv == Approx(vtpv_home).epsilon(1e-6));
  CHECK(a["degrees_of_freedom"] == b["degrees_of_freedom"]);

  REQUIRE(a["stations"].size() == b["stations"].size());
  for (std::size_t s = 0; s < a["stations"].size(); ++s) {
    const nlohmann::json& x = a["stations"][s];
    const nlohmann::json& y = b["stations"][s];
    INFO("station " << x["ssn"]);
    CHECK(x["ssn"] == y["ssn"]);
    for (const char* key :
         {"shift_north_m", "shift_east_m", "shift_up_m", "sd_north_m", "sd_east_m", "sd_up_m"})
      CHECK(x[key].get<double>() == Approx(y[key].get<double>()).margin(1e-6));
    const double longitude = x["longitude_deg"].get<double>();
    CHECK(longitude > -180.0);
    CHECK(longitude <= 180.0);
    // The adjusted position is the unmoved one moved (1e-9 degree is 0.1 mm).
    CHECK(degrees_apart(longitude, y["longitude_deg"].get<double>()) ==
          Approx(east_degrees).margin(1e-9));
    CHECK(x["latitude_deg"].get<double>() == Approx(y["latitude_deg"].get<double>()).margin(1e-9));
  }

  const nlohmann::json& la = a["length_relative_accuracies"];
  const nlohmann::json& lb = b["length_relative_accuracies"];
  REQUIRE(la.size() == lb.size());
  REQUIRE(la.size() > 0);
  for (std::size_t k = 0; k < la.size(); ++k) {
    INFO("line " << la[k]["from"] << "-" << la[k]["to"]);
    for (const char* key : {"length_m", "sd_m", "shift_m"})
      CHECK(la[k][key].get<double>() ==
            Approx(lb[k][key].get<double>()).epsilon(1e-6).margin(1e-7));
    for (const char* key : {"ratio_propagated", "ratio_shift"})
      if (la[k][key].is_number())
        CHECK(la[k][key].get<double>() == Approx(lb[k][key].get<double>()).epsilon(1e-5));
  }
  CHECK(a["min_ratio_propagated"].get<double>() ==
        Approx(b["min_ratio_propagated"].get<double>()).epsilon(1e-6));
  CHECK(a["min_ratio_shift"].get<double>() ==
        Approx(b["min_ratio_shift"].get<double>()).epsilon(1e-6));
  CHECK(a["fgcc_class"] == b["fgcc_class"]);

  // The bounding box, west, south, east, north: the unmoved one moved (RFC 7946 5.2 lets west
  // exceed east across the antimeridian).
  const nlohmann::json& ba = moved.geojson["bbox"];
  const nlohmann::json& bb = home.geojson["bbox"];
  for (int k : {0, 2})
    CHECK(degrees_apart(ba[k].get<double>(), bb[k].get<double>()) ==
          Approx(east_degrees).margin(1e-9));
  for (int k : {1, 3}) CHECK(ba[k].get<double>() == Approx(bb[k].get<double>()).margin(1e-9));
}

}  // namespace

TEST_CASE("The tutorial moved across 180 degrees adjusts as it does where it is",
          "[antimeridian]") {
  const std::string home = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const Outputs unmoved = adjust(home, "home");
  // The tutorial spans 114°04' to 114°25' W; 65°45' further west puts 180° at 114°15' W,
  // between its stations, so its east-west legs cross it.
  const double east = -65.75;
  const std::string across = moved_east(home, east);
  REQUIRE(across.find("E   104.") != std::string::npos);  // 1001, west of 114°15' W, now east
  REQUIRE(across.find("W   84.3") != std::string::npos);  // 1004, east of it, stays west
  const Outputs moved = adjust(across, "across");
  same_results(moved, unmoved, east);
  // West of the box is in the eastern hemisphere, east of it in the western.
  CHECK(moved.geojson["bbox"][0].get<double>() > 179.0);
  CHECK(moved.geojson["bbox"][2].get<double>() < -179.0);
  // The legs and lines that cross 180° are cut there (RFC 7946 3.1.9): no part spans the
  // world, each cut ends on the meridian, and the parts hold the line's stations.
  int cut = 0;
  for (std::size_t f = 0; f < moved.geojson["features"].size(); ++f) {
    const nlohmann::json& g = moved.geojson["features"][f]["geometry"];
    const nlohmann::json& home_geometry = unmoved.geojson["features"][f]["geometry"];
    if (g.is_null()) continue;
    INFO("feature " << f << ": " << g.dump());
    std::vector<nlohmann::json> parts;
    if (g["type"] == "MultiLineString") {
      ++cut;
      for (const auto& part : g["coordinates"]) parts.push_back(part);
      CHECK(std::abs(parts.front().back()[0].get<double>()) == 180.0);
      CHECK(std::abs(parts.back().front()[0].get<double>()) == 180.0);
    } else if (g["type"] == "LineString") {
      parts.push_back(g["coordinates"]);
    }
    std::size_t stations = 0;
    for (const auto& part : parts) {
      REQUIRE(part.size() >= 2);
      for (std::size_t k = 1; k < part.size(); ++k)
        CHECK(std::abs(part[k][0].get<double>() - part[k - 1][0].get<double>()) < 1.0);
      stations += part.size();
    }
    if (g["type"] == "MultiLineString") stations -= 2 * (parts.size() - 1);  // the cuts' ends
    if (home_geometry["type"] == "LineString")  // the unmoved tutorial crosses nothing
      CHECK(stations == home_geometry["coordinates"].size());
  }
  CHECK(cut >= 4);  // the east-west legs
}

TEST_CASE("A plan of the tutorial moved across 180 degrees simulates as it does where it is",
          "[antimeridian]") {
  const std::string home = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const nlohmann::json a = plan(moved_east(home, -65.75), "across");
  const nlohmann::json b = plan(home, "home");
  CHECK(a["min_ratio_propagated"].get<double>() ==
        Approx(b["min_ratio_propagated"].get<double>()).epsilon(1e-6));
  REQUIRE(a["simulations"].size() == 3);
  REQUIRE(b["simulations"].size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("simulation " << k + 1);
    CHECK(a["simulations"][k]["variance_of_unit_weight"].get<double>() ==
          Approx(b["simulations"][k]["variance_of_unit_weight"].get<double>()).epsilon(1e-6));
    CHECK(a["simulations"][k]["min_ratio_shift"].get<double>() ==
          Approx(b["simulations"][k]["min_ratio_shift"].get<double>()).epsilon(1e-6));
  }
}

namespace {

/// The network figure's data (fig01-network.csv of --plots, without gnuplot) of `deck`.
std::vector<std::vector<std::string>> network_figure_cells(const std::string& deck,
                                                           const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("inertc-antimeridian-plots-" + name);
  std::filesystem::remove_all(dir);
  inertc::AdjustmentRequest request;
  request.plots.dir = dir.string();
  request.plots.gnuplot = "/nonexistent/gnuplot";  // the data without the drawing
  const auto r = run_in_process(deck, request);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::vector<std::vector<std::string>> cells;
  for (const std::string& line : lines_of(read_file(dir / "fig01-network.csv"))) {
    std::vector<std::string> row;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      row.push_back(line.substr(start, comma - start));
    row.push_back(line.substr(start));
    cells.push_back(std::move(row));
  }
  std::filesystem::remove_all(dir);
  return cells;
}

}  // namespace

namespace {

/// An ellipse of the figure by what does not depend on where its outline starts (a held
/// station's is a circle, whose starting point rounding decides): its centre and its largest
/// and smallest distances from it, km.
std::array<double, 4> ellipse_shape(const std::vector<std::array<double, 2>>& points) {
  double x = 0.0, y = 0.0;
  for (const auto& p : points) {
    x += p[0] / static_cast<double>(points.size());
    y += p[1] / static_cast<double>(points.size());
  }
  double largest = 0.0, smallest = 1e300;
  for (const auto& p : points) {
    largest = std::max(largest, std::hypot(p[0] - x, p[1] - y));
    smallest = std::min(smallest, std::hypot(p[0] - x, p[1] - y));
  }
  return {x, y, largest, smallest};
}

}  // namespace

TEST_CASE("The network figure of the tutorial moved across 180 degrees is the same figure",
          "[antimeridian]") {
  const std::string home = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const auto a = network_figure_cells(moved_east(home, -65.75), "across");
  const auto b = network_figure_cells(home, "home");
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() > 10);
  int numbers = 0;
  std::map<std::string, std::vector<std::array<double, 2>>> outline_a, outline_b;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].size() == b[i].size());
    REQUIRE(a[i].size() == 6);  // series, label, x_km, y_km, dx_km, dy_km
    CHECK(a[i][0] == b[i][0]);
    CHECK(a[i][1] == b[i][1]);
    if (i == 0) continue;
    if (b[i][0] == "ellipses") {
      outline_a[a[i][1]].push_back({std::stod(a[i][2]), std::stod(a[i][3])});
      outline_b[b[i][1]].push_back({std::stod(b[i][2]), std::stod(b[i][3])});
      continue;
    }
    for (std::size_t k = 2; k < 6; ++k) {
      INFO("row " << i + 1 << ", column " << k + 1 << ": " << a[i][k] << " against " << b[i][k]);
      CHECK(std::stod(a[i][k]) == Approx(std::stod(b[i][k])).margin(1e-8));  // km: 0.01 mm
      ++numbers;
    }
  }
  CHECK(numbers > 40);
  REQUIRE(outline_a.size() == outline_b.size());
  REQUIRE(outline_b.size() >= 9);  // one ellipse per station
  for (const auto& [ssn, points] : outline_b) {
    INFO("ellipse of " << ssn);
    const auto shape_a = ellipse_shape(outline_a[ssn]);
    const auto shape_b = ellipse_shape(points);
    for (std::size_t k = 0; k < 4; ++k) CHECK(shape_a[k] == Approx(shape_b[k]).margin(1e-8));
  }
}

TEST_CASE("The tutorial moved across Greenwich adjusts as it does where it is", "[antimeridian]") {
  const std::string home = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const Outputs unmoved = adjust(home, "home-g");
  const double east = 114.25;  // 0° at 114°15' W
  const std::string across = moved_east(home, east);
  const Outputs moved = adjust(across, "greenwich");
  same_results(moved, unmoved, east);
  CHECK(moved.geojson["bbox"][0].get<double>() < 0.0);
  CHECK(moved.geojson["bbox"][2].get<double>() > 0.0);
}

TEST_CASE("A longitude difference is the short way round, from -pi exclusive to pi",
          "[antimeridian]") {
  constexpr double pi = 3.14159265358979323846;
  constexpr double degree = pi / 180.0;
  using inertc::longitude_difference;
  CHECK(longitude_difference(-179.0 * degree, 179.0 * degree) == Approx(2.0 * degree));
  CHECK(longitude_difference(179.0 * degree, -179.0 * degree) == Approx(-2.0 * degree));
  CHECK(longitude_difference(pi, -pi) == 0.0);
  CHECK(longitude_difference(-pi, 0.0) == Approx(pi));  // -180° is 180°: (-pi, pi]
  CHECK(longitude_difference(pi, 0.0) == Approx(pi));
  CHECK(longitude_difference(0.3, 0.1) == 0.3 - 0.1);  // exact where no reduction is needed
  CHECK(longitude_difference(-2.0, 0.0) == -2.0);
}

namespace {

using inertc::test::kml_positions;
using inertc::test::XmlDocument;

/// The positions of each LineString (or Polygon ring) of each Placemark of the KML's folder
/// `folder` (1-based: 2 ellipses, 3 legs, 4 lines), in document order.
std::vector<std::vector<std::vector<std::array<double, 2>>>> kml_parts(const XmlDocument& xml,
                                                                       int folder,
                                                                       const char* geometry) {
  const std::string placemarks =
      "/k:kml/k:Document/k:Folder[" + std::to_string(folder) + "]/k:Placemark";
  const std::size_t count = xml.texts(placemarks.c_str()).size();
  std::vector<std::vector<std::vector<std::array<double, 2>>>> out;
  for (std::size_t p = 1; p <= count; ++p) {
    const std::string path =
        placemarks + "[" + std::to_string(p) + "]//k:" + geometry + "//k:coordinates";
    std::vector<std::vector<std::array<double, 2>>> parts;
    for (const std::string& text : xml.texts(path.c_str())) parts.push_back(kml_positions(text));
    out.push_back(std::move(parts));
  }
  return out;
}

/// Where the segment from `a` to `b` (longitude, latitude in degrees, not across 180°) crosses
/// the meridian `x`, if it does: the latitude interpolated linearly in longitude.
std::optional<double> crossing(const std::array<double, 2>& a, const std::array<double, 2>& b,
                               double x) {
  if ((a[0] - x) * (b[0] - x) >= 0.0) return std::nullopt;
  return a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
}

}  // namespace

TEST_CASE("The KML of the tutorial moved across 180 degrees cuts its legs and lines there",
          "[antimeridian][kml]") {
  // KML 2.2 leaves the way round between +179.9 and -179.9 degrees to the viewer, and a
  // LineString across 180 degrees was drawn round the world. Now each is a MultiGeometry of
  // the parts cut at the meridian. Where each must be cut is found from the unmoved network:
  // 180 degrees falls at 114°15' W there, so a step of a home LineString across 114°15' W is
  // cut, at the latitude where the home step crosses it.
  const std::string home = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const double east = -65.75;
  const double meridian_at_home = -180.0 - east;
  const Outputs unmoved = adjust(home, "kml-home");
  const Outputs moved = adjust(moved_east(home, east), "kml-across");
  const XmlDocument xml_home(unmoved.kml), xml_moved(moved.kml);
  REQUIRE(xml_home.doc != nullptr);
  REQUIRE(xml_moved.doc != nullptr);
  int cut = 0;
  for (const int folder : {3, 4}) {  // legs, lines
    const auto home_parts = kml_parts(xml_home, folder, "LineString");
    const auto moved_parts = kml_parts(xml_moved, folder, "LineString");
    REQUIRE(home_parts.size() == moved_parts.size());
    REQUIRE(!home_parts.empty());
    for (std::size_t p = 0; p < home_parts.size(); ++p) {
      INFO("folder " << folder << ", placemark " << p + 1);
      REQUIRE(home_parts[p].size() == 1);  // the tutorial at home crosses nothing
      const auto& line = home_parts[p][0];
      std::vector<double> cuts;
      for (std::size_t k = 1; k < line.size(); ++k)
        if (const auto latitude = crossing(line[k - 1], line[k], meridian_at_home))
          cuts.push_back(*latitude);
      const auto& parts = moved_parts[p];
      REQUIRE(parts.size() == cuts.size() + 1);
      std::size_t positions = 0;
      for (std::size_t q = 0; q < parts.size(); ++q) {
        REQUIRE(parts[q].size() >= 2);
        positions += parts[q].size();
        for (std::size_t k = 0; k < parts[q].size(); ++k) {
          CHECK(std::abs(parts[q][k][0]) <= 180.0);
          if (k > 0) CHECK(std::abs(parts[q][k][0] - parts[q][k - 1][0]) < 1.0);
        }
        if (q + 1 < parts.size()) {  // the cut: on the meridian, the same point both sides
          const auto& end = parts[q].back();
          const auto& start = parts[q + 1].front();
          CHECK(std::abs(end[0]) == 180.0);
          CHECK(start[0] == -end[0]);
          CHECK(end[1] == Approx(cuts[q]).margin(1e-9));
          CHECK(start[1] == end[1]);
          ++cut;
        }
      }
      CHECK(positions == line.size() + 2 * cuts.size());
    }
  }
  CHECK(cut >= 4);  // the east-west legs
  // One Placemark geometry each: a MultiGeometry only where a cut was made.
  CHECK(xml_moved.texts("//k:Placemark/k:MultiGeometry").size() > 0);
  CHECK(xml_home.texts("//k:Placemark/k:MultiGeometry").empty());
}

namespace {

/// The area in m² of a ring (longitude, latitude in degrees) on the ground near (lon0, lat0):
/// the shoelace formula in metres east and north, with the radii of curvature of WGS 84 at
/// lat0 (the rings are millimetres across). Positive when counter-clockwise.
double ring_area(const std::vector<std::array<double, 2>>& ring, double lon0, double lat0) {
  constexpr double pi = 3.14159265358979323846;
  constexpr double a = 6378137.0, f = 1.0 / 298.257223563;
  const double e2 = f * (2.0 - f);
  const double phi = lat0 * pi / 180.0;
  const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  const double m = a * (1.0 - e2) / (w * std::sqrt(w));
  const double n_cos = a / std::sqrt(w) * std::cos(phi);
  double twice = 0.0;
  for (std::size_t k = 1; k < ring.size(); ++k) {
    const double x1 = degrees_apart(ring[k - 1][0], lon0) * pi / 180.0 * n_cos;
    const double y1 = (ring[k - 1][1] - lat0) * pi / 180.0 * m;
    const double x2 = degrees_apart(ring[k][0], lon0) * pi / 180.0 * n_cos;
    const double y2 = (ring[k][1] - lat0) * pi / 180.0 * m;
    twice += x1 * y2 - x2 * y1;
  }
  return twice / 2.0;
}

/// Checks the parts of an ellipse ring cut at 180 degrees: each closed, on its own side, with
/// its cut along the meridian, counter-clockwise; together the area of the uncut ellipse, to
/// `tolerance` (relative).
void check_cut_ellipse(const std::vector<std::vector<std::array<double, 2>>>& parts, double area,
                       double lon0, double lat0, double tolerance) {
  REQUIRE(parts.size() == 2);
  double total = 0.0;
  for (const auto& ring : parts) {
    REQUIRE(ring.size() >= 4);
    CHECK(ring.front() == ring.back());
    const bool east = ring.front()[0] > 0.0;
    int on_meridian = 0;
    for (const auto& p : ring) {
      CHECK(std::abs(p[0]) <= 180.0);
      CHECK((p[0] > 0.0) == east);  // no point on the other side
      if (std::abs(p[0]) == 180.0) ++on_meridian;
    }
    CHECK(on_meridian >= 2);
    const double part = ring_area(ring, lon0, lat0);
    CHECK(part > 0.0);
    total += part;
  }
  CHECK(total == Approx(area).epsilon(tolerance));
}

}  // namespace

TEST_CASE("An error ellipse across 180 degrees is cut there in the GeoJSON and the KML",
          "[antimeridian][kml]") {
  // The tutorial moved so that held station 1003 (114°15'52.09266" W) is at 180°: its 95 %
  // ellipse, millimetres across, straddles the meridian, and its ring was one polygon from
  // +179.99999 to -179.99999 degrees, round the world. Now it is two, one each side.
  const std::string home = read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
  const double station = -(114.0 + 15.0 / 60.0 + 52.09266 / 3600.0);
  const double east = -180.0 - station;
  const Outputs unmoved = adjust(home, "ellipse-home");
  const Outputs moved = adjust(moved_east(home, east), "ellipse-across");
  REQUIRE(
      moved_east(home, east).find("1003OVERPASS 1934                 32400924811N180000000000E") !=
      std::string::npos);
  const auto ellipse_of = [](const nlohmann::json& geojson, int ssn) {
    for (const auto& f : geojson["features"])
      if (f["properties"]["feature"] == "ellipse" && f["properties"]["ssn"] == ssn)
        return f["geometry"];
    FAIL("no ellipse of " << ssn);
    return nlohmann::json();
  };
  const auto as_ring = [](const nlohmann::json& coordinates) {
    std::vector<std::array<double, 2>> ring;
    for (const auto& p : coordinates) ring.push_back({p[0].get<double>(), p[1].get<double>()});
    return ring;
  };
  // The home ellipse: one ring, its area on the ground that of the 72-gon inscribed in the
  // ellipse of the semi-axes given, (72 / 2 pi) sin(2 pi / 72) pi a b.
  const nlohmann::json home_ellipse = ellipse_of(unmoved.geojson, 1003);
  REQUIRE(home_ellipse["type"] == "Polygon");
  const nlohmann::json home_station = [&] {
    for (const auto& s : unmoved.adjustment["stations"])
      if (s["ssn"] == 1003) return s;
    return nlohmann::json();
  }();
  const double lat0 = home_station["latitude_deg"].get<double>();
  const double home_lon0 = home_station["longitude_deg"].get<double>();
  const double area = ring_area(as_ring(home_ellipse["coordinates"][0]), home_lon0, lat0);
  const nlohmann::json semi = [&] {
    for (const auto& f : unmoved.geojson["features"])
      if (f["properties"]["feature"] == "ellipse" && f["properties"]["ssn"] == 1003)
        return f["properties"];
    return nlohmann::json();
  }();
  constexpr double pi = 3.14159265358979323846;
  CHECK(area == Approx(72.0 / (2.0 * pi) * std::sin(2.0 * pi / 72.0) * pi *
                       semi["semi_major_m"].get<double>() * semi["semi_minor_m"].get<double>())
                    .epsilon(1e-4));
  const double lon0 = degrees_apart(home_lon0 + east, 0.0);

  const nlohmann::json cut = ellipse_of(moved.geojson, 1003);
  REQUIRE(cut["type"] == "MultiPolygon");
  std::vector<std::vector<std::array<double, 2>>> geojson_parts;
  for (const auto& polygon : cut["coordinates"]) {
    REQUIRE(polygon.size() == 1);  // an exterior ring, no holes
    geojson_parts.push_back(as_ring(polygon[0]));
  }
  {
    INFO("GeoJSON");
    check_cut_ellipse(geojson_parts, area, lon0, lat0, 1e-6);
  }
  // The other ellipses, metres from 180° and more, stay one Polygon.
  int whole = 0;
  for (const auto& f : moved.geojson["features"])
    if (f["properties"]["feature"] == "ellipse" && f["properties"]["ssn"] != 1003) {
      CHECK(f["geometry"]["type"] == "Polygon");
      ++whole;
    }
  CHECK(whole >= 8);

  const XmlDocument xml(moved.kml);
  REQUIRE(xml.doc != nullptr);
  const auto rings = kml_parts(xml, 2, "Polygon");
  const auto names = xml.texts("/k:kml/k:Document/k:Folder[2]/k:Placemark/k:name");
  REQUIRE(names.size() == rings.size());
  for (std::size_t p = 0; p < names.size(); ++p) {
    INFO("KML " << names[p]);
    if (names[p] == "1003 ellipse")
      // 10 decimals of a degree, 0.01 mm, on an ellipse some millimetres across.
      check_cut_ellipse(rings[p], area, lon0, lat0, 1e-4);
    else
      CHECK(rings[p].size() == 1);
  }
}
