// The tutorial course flown near the North Pole: simulated there (SimulationOptions::origin
// keeps its size and shape in metres, so the meridians converge across it), adjusted, and
// compared with the truth the simulator drew. Moving a network in latitude changes its
// geometry (radii of curvature, the convergence of the meridians), so V'PV is not expected to
// be the unmoved one's; what must hold at any latitude is that the adjusted positions lie
// within their standard deviations of the truth, that nothing is NaN, that longitudes stay in
// (-180, 180], and that the JSON, GeoJSON and KML are valid there.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/angle.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/simulator/simulator.hpp"
#include "support/deck_edits.hpp"
#include "support/run_in_process.hpp"
#include "support/truth_decks.hpp"
#include "support/xml_document.hpp"

namespace {

inertc::Simulation tutorial_at(double latitude_deg, double longitude_deg, std::uint64_t seed) {
  inertc::SimulationOptions options;
  options.course = "tutorial";
  options.truth_scheme = *inertc::SchemeCode::parse("BBB");
  options.truth_scheme_text = "BBB";
  options.deck_scheme = "BBB";
  options.seed = seed;
  options.origin = std::array<double, 2>{latitude_deg * inertc::kRadiansPerDegree,
                                         longitude_deg * inertc::kRadiansPerDegree};
  return inertc::simulate(options);
}

/// (adjusted - true) / sd of the coordinates of every station the deck does not hold, the
/// longitude's difference the short way round.
std::vector<double> ratios_to_truth(const inertc::Deck& deck, const inertc::AdjustmentResult& r,
                                    const inertc::Truth& truth) {
  std::vector<double> ratios;
  for (const inertc::Station& t : truth.stations) {
    if (inertc::test::is_held(deck, t.ssn)) continue;
    const std::size_t s = *deck.network.find_station(t.ssn);
    const double truth_values[3] = {t.latitude, t.longitude, t.elevation};
    for (int c = 0; c < 3; ++c) {
      const int k = r.unknowns.station(s, static_cast<inertc::Component>(c));
      const double value = r.values[k];
      const double d =
          c == 1 ? inertc::longitude_difference(value, truth_values[c]) : value - truth_values[c];
      ratios.push_back(d / r.standard_deviations[k]);
    }
  }
  return ratios;
}

}  // namespace

TEST_CASE("The tutorial course simulated near the North Pole adjusts to its truth",
          "[high-latitude]") {
  // 60 N as a control; 85 and 88 N, where the course's 29 km east-west span several degrees
  // of longitude; 88 N at 180 degrees, across the antimeridian as well; and its first station
  // at 89.7 N, its northernmost (28 km north of it) 5 km from the pole, where its 29 km span
  // some 50 degrees of longitude.
  struct Place {
    double latitude, longitude;
  };
  inertc::test::RatioSummary all;
  for (const Place place :
       {Place{60, 10}, Place{85, 10}, Place{88, 10}, Place{88, 179.5}, Place{89.7, -90}}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO("at " << place.latitude << " N " << place.longitude << " E, seed " << seed);
      const inertc::Simulation sim = tutorial_at(place.latitude, place.longitude, seed);
      const inertc::AdjustmentResult r = inertc::adjust(sim.deck);
      REQUIRE(r.converged);
      REQUIRE(std::isfinite(r.vtpv));
      REQUIRE(r.variance_of_unit_weight);
      // The variance of unit weight of an ideal simulation: chi-square / DF, within 5 sigma.
      const double df = static_cast<double>(r.observation_count() - r.unknown_count());
      CHECK(std::abs(*r.variance_of_unit_weight - 1.0) < 5.0 * std::sqrt(2.0 / df));
      for (const double v : r.values) CHECK(std::isfinite(v));
      const std::vector<double> ratios = ratios_to_truth(sim.deck, r, sim.truth);
      REQUIRE(!ratios.empty());
      for (const double q : ratios) CHECK(std::abs(q) < 4.5);
      all.add(ratios);
    }
  }
  // Over all the decks the ratios are standard normal: their RMS near 1.
  INFO("RMS " << all.rms() << " of " << all.count << " ratios, largest " << all.largest);
  CHECK(all.rms() > 0.7);
  CHECK(all.rms() < 1.3);
}

TEST_CASE("A course moved past the pole is refused by the simulator", "[high-latitude]") {
  // The tutorial's northernmost station is 0.2536 degrees (28 km) north of its first: from
  // 89.8 N it would be past 90 N, which a latitude cannot hold.
  CHECK_THROWS_WITH(tutorial_at(89.8, 0.0, 1), Catch::Contains("station 2005 at or past a pole"));
}

TEST_CASE("The outputs of a network near the North Pole are valid there", "[high-latitude]") {
  const inertc::Simulation sim = tutorial_at(88.0, 179.5, 1);
  const std::string deck = inertc::deck_text(sim.deck);
  const auto dir = std::filesystem::temp_directory_path();
  const auto stem = "inertc-high-latitude-" + std::to_string(::getpid());
  inertc::AdjustmentRequest request;
  request.json_path = (dir / (stem + ".json")).string();
  request.exports.geojson_path = (dir / (stem + ".geojson")).string();
  request.exports.kml_path = (dir / (stem + ".kml")).string();
  const auto r = inertc::test::run_in_process(deck, request);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json json =
      nlohmann::json::parse(inertc::test::read_file(request.json_path), nullptr, false);
  REQUIRE(!json.is_discarded());
  for (const auto& s : json["adjustments"][0]["stations"]) {
    INFO("station " << s["ssn"]);
    REQUIRE(s["latitude_deg"].is_number());
    REQUIRE(s["longitude_deg"].is_number());
    CHECK(s["latitude_deg"].get<double>() < 90.0);
    CHECK(s["longitude_deg"].get<double>() > -180.0);
    CHECK(s["longitude_deg"].get<double>() <= 180.0);
    for (const char* key : {"sd_north_m", "sd_east_m", "sd_up_m"}) {
      REQUIRE(s[key].is_number());
      CHECK(s[key].get<double>() > 0.0);
    }
  }
  // Every GeoJSON position a finite longitude in [-180, 180] and latitude below 90, and no
  // step of a line or ring longer than a degree and a half of longitude (cut at 180).
  const nlohmann::json geojson =
      nlohmann::json::parse(inertc::test::read_file(request.exports.geojson_path), nullptr, false);
  REQUIRE(!geojson.is_discarded());
  int positions = 0;
  const auto check_path = [&](const nlohmann::json& path) {
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double lon = path[k][0].get<double>(), lat = path[k][1].get<double>();
      CHECK(std::abs(lon) <= 180.0);
      CHECK(lat < 90.0);
      CHECK(lat > 87.0);
      if (k > 0) CHECK(std::abs(lon - path[k - 1][0].get<double>()) < 10.0);
      ++positions;
    }
  };
  for (const auto& f : geojson["features"]) {
    const nlohmann::json& g = f["geometry"];
    if (g.is_null()) continue;
    const std::string type = g["type"];
    if (type == "Point") check_path(nlohmann::json::array({g["coordinates"]}));
    if (type == "LineString") check_path(g["coordinates"]);
    if (type == "MultiLineString" || type == "Polygon")
      for (const auto& part : g["coordinates"]) check_path(part);
    if (type == "MultiPolygon")
      for (const auto& polygon : g["coordinates"])
        for (const auto& ring : polygon) check_path(ring);
  }
  CHECK(positions > 100);
  const inertc::test::XmlDocument kml(inertc::test::read_file(request.exports.kml_path));
  REQUIRE(kml.doc != nullptr);
  const auto coordinates = kml.texts("//k:coordinates");
  CHECK(coordinates.size() > 20);
  for (const std::string& text : coordinates)
    for (const auto& [lon, lat] : inertc::test::kml_positions(text)) {
      CHECK(std::isfinite(lon));
      CHECK(std::abs(lon) <= 180.0);
      CHECK(lat < 90.0);
    }
  for (const std::string& path :
       {request.json_path, request.exports.geojson_path, request.exports.kml_path})
    std::filesystem::remove(path);
}

TEST_CASE("A station at the pole is refused, named, not adjusted to NaN", "[high-latitude]") {
  // The tutorial with held station 2005 and its readings at 90 N: there longitude has no
  // meaning and N cos(phi) is 0, so nothing determines the station's longitude.
  std::vector<std::string> lines = inertc::test::lines_of(
      inertc::test::read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat"));
  int moved = 0;
  for (std::string& line : lines) {
    if (line.size() < 36 || line.compare(10, 4, "2005") != 0) continue;
    if (inertc::test::is_record(line, "*80*")) {
      line.replace(44, 12, "90000000000N");  // columns 45-56
      ++moved;
    } else if (inertc::test::is_record(line, "*UP*") || inertc::test::is_record(line, "*MK*")) {
      line.replace(23, 12, "90000000000N");  // columns 24-35
      ++moved;
    }
  }
  REQUIRE(moved >= 3);
  const auto r = inertc::test::run_in_process(inertc::test::joined(lines));
  CHECK(r.exit_code == 1);
  CHECK(r.out.empty());
  CHECK(inertc::test::has(r.err, "longitude of station 2005"));
  CHECK(inertc::test::has(r.err, "is not determined by the observations"));
}
