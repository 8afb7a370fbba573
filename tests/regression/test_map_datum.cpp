// The maps on WGS 84 (map_datum.hpp): the datum shift of --geojson and --kml against PROJ's own
// command-line answer (cs2cs, Debian's proj-bin) for the deck's adjusted NAD 27 positions, the
// datum names, a datum the maps cannot place, and the layers and rings GIS tools need.
#include <unistd.h>

#include <GeographicLib/TransverseMercator.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/ellipsoid.hpp"
#include "inertc/results/map_datum.hpp"
#include "support/run_process.hpp"

namespace {

namespace fs = std::filesystem;
using inertc::test::has;
using inertc::test::read_file;
using inertc::test::run_process;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("inertc-map-datum-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  [[nodiscard]] std::string q(const fs::path& p) const {
    return std::string("'") + p.string() + "'";
  }
};

/// The CSV's rows: ssn, latitude_deg, longitude_deg (the deck's datum, full precision).
struct Row {
  int ssn;
  double latitude;
  double longitude;
};
std::vector<Row> csv_rows(const std::string& text) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
    rows.push_back({std::stoi(cells[0]), std::stod(cells[3]), std::stod(cells[4])});
  }
  return rows;
}

/// Metres between two positions in degrees, on a sphere of 6371 km (enough at 1 m).
double metres(double lat1, double lon1, double lat2, double lon2) {
  const double d = std::numbers::pi / 180.0;
  const double dn = (lat2 - lat1) * d * 6371000.0;
  const double de = (lon2 - lon1) * d * 6371000.0 * std::cos(lat1 * d);
  return std::hypot(dn, de);
}

/// "lat lon\n" with every digit, for cs2cs.
std::string fmt_row(double latitude, double longitude) {
  std::ostringstream out;
  out.precision(17);
  out << latitude << ' ' << longitude << '\n';
  return out.str();
}

/// Twice the signed area of a ring of [x, y] positions: positive counter-clockwise.
double signed_area(const std::vector<std::pair<double, double>>& ring) {
  // About the first position: a held station's ellipse is 1e-8 degree across, and the products
  // of raw longitudes and latitudes (114 x 32) would cancel it to nothing.
  const auto [x0, y0] = ring.front();
  double a = 0.0;
  for (std::size_t k = 0; k + 1 < ring.size(); ++k)
    a += (ring[k].first - x0) * (ring[k + 1].second - y0) -
         (ring[k + 1].first - x0) * (ring[k].second - y0);
  return a;
}

}  // namespace

TEST_CASE("Map datum: *13* names map to their EPSG codes, checked against the ellipsoid",
          "[map_datum]") {
  using inertc::epsg_of_datum;
  CHECK(epsg_of_datum("NORTH AMERICAN DATUM-27 CLARKE 1866") == 4267);
  CHECK(epsg_of_datum("NAD 27") == 4267);
  CHECK(epsg_of_datum("North American Datum 1927") == 4267);
  CHECK(epsg_of_datum("NORTH AMERICAN DATUM-83 GRS-80") == 4269);
  CHECK(epsg_of_datum("NAD83") == 4269);
  CHECK(epsg_of_datum("WGS 84") == 4326);
  CHECK(epsg_of_datum("WORLD GEODETIC SYSTEM 1984") == 4326);
  CHECK_FALSE(epsg_of_datum("TOKYO BESSEL"));
  CHECK_FALSE(epsg_of_datum("GRS 80"));
  const inertc::Ellipsoid clarke("NAD 27", 6378206.4, 294.978698214);
  CHECK(inertc::map_datum_epsg(clarke, true) == 4267);
  CHECK_THROWS_AS(inertc::map_datum_epsg(clarke, false), inertc::MapDatumError);
  const inertc::Ellipsoid wrong("NAD 27", 6378137.0, 298.257222101);
  CHECK_THROWS_WITH(inertc::map_datum_epsg(wrong, true),
                    Catch::Contains("Clarke 1866") && Catch::Contains("6378137"));
  const inertc::Ellipsoid tokyo("TOKYO", 6377397.155, 299.1528128);
  CHECK_THROWS_WITH(inertc::map_datum_epsg(tokyo, true), Catch::Contains("columns 11-50"));
}

TEST_CASE("Map datum: the GeoJSON and KML positions are cs2cs's NAD 27 -> WGS 84 within 1 m",
          "[map_datum][geojson][kml]") {
  const Scratch s;
  const auto run =
      run_process("SOURCE_DATE_EPOCH=0 " + inertc::test::kInertcCommand + " --geojson " +
                  s.q(s.dir / "a.geojson") + " --kml " + s.q(s.dir / "a.kml") + " --csv " +
                  s.q(s.dir / "a.csv") + " '" INERTC_DATA_DIR "/arizona.dat'");
  REQUIRE(run.exit_code == 0);
  const std::vector<Row> rows = csv_rows(read_file(s.dir / "a.csv"));
  REQUIRE(rows.size() == 24);

  // PROJ's own answer, from the command line, for the adjusted positions on the deck's datum.
  std::string input;
  for (const Row& r : rows) input += fmt_row(r.latitude, r.longitude);
  const auto cs2cs = run_process("cs2cs -d 10 EPSG:4267 EPSG:4326", input);
  REQUIRE(cs2cs.exit_code == 0);
  std::vector<std::pair<double, double>> expected;
  {
    std::istringstream in(cs2cs.out);
    double lat = 0, lon = 0, h = 0;
    while (in >> lat >> lon >> h) expected.emplace_back(lat, lon);
  }
  REQUIRE(expected.size() == rows.size());

  const nlohmann::json d = nlohmann::json::parse(read_file(s.dir / "a.geojson"));
  const nlohmann::json& about = d["inertc"];
  CHECK(about["crs"] == "EPSG:4326");
  CHECK(about["source_crs"] == "EPSG:4267");
  CHECK(has(about["transformation"].get<std::string>(), "NAD27 to WGS 84"));
  CHECK_FALSE(has(about["transformation"].get<std::string>(), "axis order"));
  // Offline, NAD 27 -> WGS 84 is one of EPSG's Helmert shifts, stated to some metres.
  REQUIRE(about["transformation_accuracy_m"].is_number());
  CHECK(about["transformation_accuracy_m"].get<double>() > 0.0);
  CHECK(has(about["datum_note"].get<std::string>(), "carried from"));
  std::size_t checked = 0;
  for (const auto& f : d["features"]) {
    if (f["properties"]["feature"] != "station") continue;
    const int ssn = f["properties"]["ssn"];
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k].ssn != ssn) continue;
      const double lon = f["geometry"]["coordinates"][0];
      const double lat = f["geometry"]["coordinates"][1];
      INFO("station " << ssn);
      CHECK(metres(lat, lon, expected[k].first, expected[k].second) < 1.0);
      // And the shift is the tens of metres of the datums, not nothing (73 m at 1001).
      const double shift = metres(lat, lon, rows[k].latitude, rows[k].longitude);
      CHECK(shift > 40.0);
      CHECK(shift < 120.0);
      ++checked;
    }
  }
  CHECK(checked == rows.size());

  // The KML's station 1001 is where the GeoJSON's is, and says how it got there.
  const std::string kml = read_file(s.dir / "a.kml");
  CHECK(has(kml, "carried from NORTH AMERICAN DATUM-27 CLARKE 1866 (EPSG:4267) to WGS 84"));
  const auto at = kml.find("<name>1001</name>");
  REQUIRE(at != std::string::npos);
  const auto c = kml.find("<coordinates>", kml.find("<Point>", at)) + 13;
  double lon = 0, lat = 0;
  char comma = 0;
  std::istringstream(kml.substr(c, 40)) >> lon >> comma >> lat;
  CHECK(metres(lat, lon, expected[0].first, expected[0].second) < 1.0);
}

TEST_CASE("Map datum: a datum the maps cannot place is a deck error before the adjustment",
          "[map_datum]") {
  const Scratch s;
  std::string deck = read_file(fs::path(INERTC_DATA_DIR) / "arizona.dat");
  const auto at = deck.find("NORTH AMERICAN DATUM-27 CLARKE 1866");
  REQUIRE(at != std::string::npos);
  deck.replace(at, 35, "TOKYO DATUM ON THE CLARKE ELLIPSOID");
  std::ofstream(s.dir / "tokyo.dat") << deck;
  const auto run = run_process(inertc::test::kInertcCommand + " --geojson " +
                               s.q(s.dir / "t.geojson") + " " + s.q(s.dir / "tokyo.dat"));
  CHECK(run.exit_code == 2);
  CHECK(has(run.err, "TOKYO DATUM"));
  CHECK(has(run.err, "columns 11-50"));
  CHECK(run.out.empty());
  CHECK_FALSE(fs::exists(s.dir / "t.geojson"));
  // The listing alone needs no datum of EPSG's.
  CHECK(run_process(inertc::test::kInertcCommand + " " + s.q(s.dir / "tokyo.dat")).exit_code == 0);
}

TEST_CASE("Map datum: one GeoJSON layer per feature kind, ellipses counter-clockwise",
          "[map_datum][geojson][kml]") {
  const Scratch s;
  const auto run =
      run_process(inertc::test::kInertcCommand + " --geojson " + s.q(s.dir / "n.geojson") +
                  " --kml " + s.q(s.dir / "n.kml") + " '" INERTC_DATA_DIR "/arizona.dat'");
  REQUIRE(run.exit_code == 0);
  const std::pair<const char*, const char*> layers[] = {{"stations", "Point"},
                                                        {"ellipses", "Polygon"},
                                                        {"legs", "LineString"},
                                                        {"lines", "LineString"}};
  for (const auto& [layer, geometry] : layers) {
    INFO(layer);
    const nlohmann::json d =
        nlohmann::json::parse(read_file(s.dir / (std::string("n-") + layer + ".geojson")));
    REQUIRE(d["features"].size() > 0);
    for (const auto& f : d["features"]) CHECK(f["geometry"]["type"] == geometry);
  }
  const nlohmann::json ellipses = nlohmann::json::parse(read_file(s.dir / "n-ellipses.geojson"));
  CHECK(ellipses["features"].size() == 24);
  for (const auto& f : ellipses["features"]) {
    std::vector<std::pair<double, double>> ring;
    for (const auto& p : f["geometry"]["coordinates"][0])
      ring.emplace_back(p[0].get<double>(), p[1].get<double>());
    INFO(f["id"]);
    CHECK(ring.front() == ring.back());
    CHECK(signed_area(ring) > 0.0);  // RFC 7946 3.1.6: exterior rings counter-clockwise
  }
  // The KML's rings too: every <LinearRing> counter-clockwise.
  const std::string kml = read_file(s.dir / "n.kml");
  std::size_t rings = 0;
  for (auto at = kml.find("<LinearRing><coordinates>"); at != std::string::npos;
       at = kml.find("<LinearRing><coordinates>", at + 1)) {
    const auto begin = at + 25;
    std::istringstream in(kml.substr(begin, kml.find('<', begin) - begin));
    std::vector<std::pair<double, double>> ring;
    double lon = 0, lat = 0;
    char comma = 0;
    while (in >> lon >> comma >> lat) ring.emplace_back(lon, lat);
    CHECK(signed_area(ring) > 0.0);
    ++rings;
  }
  CHECK(rings == 24);
}

TEST_CASE("Map datum: --crs UTM coordinates, convergence and scale are GeographicLib's",
          "[map_datum][crs]") {
  // NAD 27 / UTM zone 11N (EPSG:26711) is on the deck's own datum: no datum shift, so PROJ's
  // projection must agree with GeographicLib's transverse Mercator (Karney 2011) on Clarke 1866,
  // k0 = 0.9996, central meridian 117 W, false easting 500 km, to far below a millimetre.
  const double d = std::numbers::pi / 180.0;
  const std::vector<inertc::GeographicPosition> positions{
      {32.6687212 * d, -114.4083188 * d}, {32.9 * d, -116.2 * d}, {33.1 * d, -117.9 * d}};
  const inertc::ProjectedCoordinates p = inertc::project(4267, "EPSG:26711", positions);
  CHECK(p.name == "NAD27 / UTM zone 11N");
  CHECK(p.unit == "metre");
  REQUIRE(p.positions.size() == positions.size());
  const GeographicLib::TransverseMercator tm(6378206.4, 1.0 / 294.978698214, 0.9996);
  for (std::size_t k = 0; k < positions.size(); ++k) {
    double x = 0, y = 0, gamma = 0, scale = 0;
    tm.Forward(-117.0, positions[k].latitude / d, positions[k].longitude / d, x, y, gamma, scale);
    INFO("position " << k);
    CHECK(p.positions[k].easting == Approx(500000.0 + x).margin(1e-4));
    CHECK(p.positions[k].northing == Approx(y).margin(1e-4));
    CHECK(p.positions[k].convergence_deg == Approx(gamma).margin(1e-8));
    CHECK(p.positions[k].scale_factor == Approx(scale).epsilon(1e-9));
  }
  // East of the central meridian grid north lies east of true north, and the scale exceeds
  // k0 away from it: the signs are the surveyor's.
  CHECK(p.positions[0].convergence_deg > 0.0);
  CHECK(p.positions[2].convergence_deg < 0.0);
  CHECK(p.positions[0].scale_factor > 0.9996);
  CHECK_THROWS_AS(inertc::project(4267, "EPSG:4326", positions), inertc::MapDatumError);
  CHECK_THROWS_AS(inertc::project(4267, "EPSG:999999", positions), inertc::MapDatumError);
}

TEST_CASE("Map datum: --crs adds the projected positions to the listing and the JSON",
          "[map_datum][crs]") {
  const Scratch s;
  const auto run = run_process("SOURCE_DATE_EPOCH=0 " + inertc::test::kInertcCommand +
                               " --crs EPSG:26912 --json " + s.q(s.dir / "a.json") + " '" +
                               INERTC_DATA_DIR "/arizona.dat'");
  REQUIRE(run.exit_code == 0);
  CHECK(has(run.out, "ADJUSTED POSITIONS IN EPSG:26912 (NAD83 / UTM zone 12N), metre, BY PROJ"));
  const nlohmann::json j = nlohmann::json::parse(read_file(s.dir / "a.json"));
  const nlohmann::json& p = j["adjustments"][0]["projected_coordinates"];
  CHECK(p["crs"] == "EPSG:26912");
  // Offline PROJ goes NAD 27 -> WGS 84 -> NAD 83 (no NADCON grid), and says so.
  CHECK(has(p["operation"].get<std::string>(), "NAD27 to WGS 84"));
  CHECK(has(p["operation"].get<std::string>(), "UTM zone 12N"));
  REQUIRE(p["stations"].size() == 24);
  // Station 1001 (32 40 07.4 N, 114 24 29.9 W) is 3.4 degrees west of zone 12's meridian (111 W):
  // `cs2cs EPSG:4267 EPSG:26912` puts its *80* position at E 180272.5 m, N 3619708.1 m.
  CHECK(p["stations"][0]["ssn"] == 1001);
  CHECK(p["stations"][0]["easting"].get<double>() == Approx(180272.5).margin(1.0));
  CHECK(p["stations"][0]["northing"].get<double>() == Approx(3619708.1).margin(1.0));
  CHECK(p["stations"][0]["convergence_deg"].get<double>() < 0.0);
  const auto bad = run_process(inertc::test::kInertcCommand + " --crs EPSG:4326 '" +
                               INERTC_DATA_DIR "/arizona.dat'");
  CHECK(bad.exit_code == 2);
  CHECK(has(bad.err, "--crs EPSG:4326: expected a projected CRS"));
  CHECK(bad.out.empty());
}

TEST_CASE("Map datum: ogr2ogr converts each GeoJSON layer to a Shapefile", "[map_datum][gdal]") {
  // GDAL is not among the packages the tests need (cmake/debian-packages.txt): where its
  // ogr2ogr is installed, each layer must convert whole; elsewhere this says it did not run.
  if (run_process("command -v ogr2ogr").exit_code != 0) {
    WARN("ogr2ogr not installed (Debian gdal-bin): the Shapefile conversion was not tried");
    return;
  }
  const Scratch s;
  REQUIRE(run_process(inertc::test::kInertcCommand + " --geojson " + s.q(s.dir / "g.geojson") +
                      " '" INERTC_DATA_DIR "/arizona.dat'")
              .exit_code == 0);
  const std::pair<const char*, int> layers[] = {
      {"stations", 24}, {"ellipses", 24}, {"legs", 36}, {"lines", 0}};
  for (const auto& [layer, count] : layers) {
    INFO(layer);
    const fs::path shp = s.dir / (std::string(layer) + ".shp");
    const auto r = run_process("ogr2ogr -f 'ESRI Shapefile' " + s.q(shp) + " " +
                               s.q(s.dir / (std::string("g-") + layer + ".geojson")));
    CHECK(r.exit_code == 0);
    const auto info = run_process("ogrinfo -so -al " + s.q(shp));
    if (count > 0) CHECK(has(info.out, "Feature Count: " + std::to_string(count)));
    CHECK(has(info.out, "WGS 84"));
  }
}
