// data/arizona.dat with `*OP*CONFIDENCE=0.99` (and ELLIPSES=APOSTERIORI): the listing's
// sections 6 and 9 and its summary, the JSON and the GeoJSON state the level in force and
// agree on every ellipse; the FGCC classes and the FGDC accuracies, fixed at their own
// definitions, do not move with it.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_in_process.hpp"
#include "support/truth_decks.hpp"

using inertc::test::arizona_text;
using inertc::test::read_file;
using inertc::test::run_in_process;

namespace {

struct Outputs {
  std::string listing;
  nlohmann::json json;
  nlohmann::json geojson;
};

// The deck with an *OP* card after its *13* record, as a deck writer would put it.
std::string with_options(const std::string& options) {
  const std::string& deck = arizona_text();
  const auto at = deck.find("*13*");
  const auto next = deck.find('\n', at) + 1;
  return deck.substr(0, next) + "      *OP*" + options + "\n" + deck.substr(next);
}

Outputs confidence_run(const std::string& deck, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto json = dir / ("inertc-confidence-" + name + ".json");
  const auto geojson = dir / ("inertc-confidence-" + name + ".geojson");
  inertc::AdjustmentRequest request;
  request.json_path = json.string();
  request.exports.geojson_path = geojson.string();
  const auto r = run_in_process(deck, request);
  REQUIRE(r.exit_code == 0);
  Outputs o{r.out, nlohmann::json::parse(read_file(json)),
            nlohmann::json::parse(read_file(geojson))};
  std::filesystem::remove(json);
  std::filesystem::remove(geojson);
  return o;
}

// The listing's line of station `ssn` in section 6's ellipse table ("   {:>6}  NAME ...").
std::string ellipse_row(const std::string& listing, int ssn) {
  const auto table = listing.find(" ERROR ELLIPSES: STANDARD (1 SIGMA)");
  REQUIRE(table != std::string::npos);
  const std::string key = fmt::format("\n   {:>6}  ", ssn);
  const auto at = listing.find(key, table);
  REQUIRE(at != std::string::npos);
  return listing.substr(at + 1, listing.find('\n', at + 1) - at - 1);
}

}  // namespace

TEST_CASE("CONFIDENCE=0.99: the listing, the JSON and the GeoJSON agree at 99 %",
          "[confidence][listing]") {
  const Outputs base = confidence_run(arizona_text(), "default");
  const Outputs o = confidence_run(with_options("CONFIDENCE=0.99"), "99");
  const double chi = std::sqrt(-2.0 * std::log(0.01));

  // The listing states the level in force: section 1, section 6, section 9, the summary.
  CHECK_THAT(o.listing, Catch::Contains("   CONFIDENCE 0.99"));
  CHECK_THAT(o.listing,
             Catch::Contains(" ERROR ELLIPSES: STANDARD (1 SIGMA) AND 99 % CONFIDENCE,"));
  CHECK_THAT(o.listing, Catch::Contains(" VERTICAL: SD AND HALF-WIDTH OF THE 99 % INTERVAL. "
                                        "A-PRIORI VARIANCE OF UNIT WEIGHT;"));
  CHECK_THAT(o.listing, Catch::Contains(" 99 % FACTORS 3.0349 (CHI-SQUARE, 2 DF) AND 2.5758 "
                                        "(NORMAL)"));
  CHECK_THAT(o.listing, Catch::Contains("  99% MAJOR  99% MINOR     SD UP    99% UP"));
  CHECK_THAT(o.listing,
             Catch::Contains(" AT 99 % CONFIDENCE WITH THE A-PRIORI VARIANCE OF UNIT WEIGHT"));
  CHECK_THAT(o.listing, Catch::Contains("   LARGEST 99 % ELLIPSE                 STATION "));
  CHECK(o.listing.find("95% MAJOR") == std::string::npos);
  CHECK(o.listing.find("LARGEST 95 %") == std::string::npos);

  const nlohmann::json& a = o.json["adjustments"][0];
  CHECK(o.json["format_version"] == "1.3");
  CHECK(a["ellipses"]["confidence"] == 0.99);
  CHECK(a["ellipses"]["variance"] == "a_priori");
  CHECK(a["ellipses"]["ellipse_factor"].get<double>() == Approx(chi).epsilon(1e-12));
  CHECK(o.json["deck"]["options"]["confidence"] == 0.99);
  const nlohmann::json& b = base.json["adjustments"][0];
  CHECK(b["ellipses"]["confidence"] == 0.95);

  // Every station: JSON at 99 % = 1 sigma x the chi-square factor; the 95 % members as the
  // default run's; the listing's row prints the JSON's numbers; the GeoJSON's ellipse feature
  // the same semi-axes at probability 0.99.
  std::map<int, nlohmann::json> drawn;
  for (const nlohmann::json& f : o.geojson["features"])
    if (f["properties"]["feature"] == "ellipse") drawn[f["properties"]["ssn"].get<int>()] = f;
  CHECK(o.geojson["inertc"]["ellipse_probability"] == 0.99);
  REQUIRE(a["error_ellipses"].size() == b["error_ellipses"].size());
  for (std::size_t k = 0; k < a["error_ellipses"].size(); ++k) {
    const nlohmann::json& e = a["error_ellipses"][k];
    const int ssn = e["ssn"].get<int>();
    INFO("station " << ssn);
    const double major = e["confidence_semi_major_m"].get<double>();
    CHECK(major == Approx(e["semi_major_m"].get<double>() * chi).epsilon(1e-12));
    CHECK(e["semi_major_95_m"].get<double>() ==
          Approx(b["error_ellipses"][k]["semi_major_95_m"].get<double>()).epsilon(1e-12));
    CHECK(e["confidence_up_m"].get<double>() ==
          Approx(e["sd_up_m"].get<double>() * 2.5758293035489004).epsilon(1e-12));
    const std::string row = ellipse_row(o.listing, ssn);
    CHECK_THAT(row, Catch::Contains(fmt::format(" {:.4f} ", major)));
    CHECK_THAT(row, Catch::EndsWith(fmt::format(" {:.4f}", e["confidence_up_m"].get<double>())));
    REQUIRE(drawn.count(ssn) == 1);
    const nlohmann::json& p = drawn[ssn]["properties"];
    CHECK(p["probability"] == 0.99);
    CHECK(p["variance"] == "a_priori");
    CHECK(p["semi_major_m"].get<double>() == Approx(major).epsilon(1e-12));
  }
  const auto& relative = a["relative_ellipses"];
  REQUIRE(relative.size() > 0);
  for (const nlohmann::json& r : relative)
    CHECK(r["confidence_semi_minor_m"].get<double>() ==
          Approx(r["semi_minor_m"].get<double>() * chi).epsilon(1e-12));

  // Fixed by their own definitions: the FGCC class (1 sigma ratios, section 9) and the FGDC
  // accuracies (95 % by the standard).
  CHECK(a["fgcc_class"] == b["fgcc_class"]);
  CHECK(a["fgdc_accuracy"] == b["fgdc_accuracy"]);
  CHECK(a["length_relative_accuracies"] == b["length_relative_accuracies"]);
}

TEST_CASE("ELLIPSES=APOSTERIORI: sigma0 hat and the F and t factors, in every output",
          "[confidence][listing]") {
  const Outputs base = confidence_run(arizona_text(), "default-post");
  const Outputs o = confidence_run(with_options("CONFIDENCE=0.99 ELLIPSES=APOSTERIORI"), "99-post");
  const nlohmann::json& a = o.json["adjustments"][0];
  const nlohmann::json& b = base.json["adjustments"][0];
  const int df = a["degrees_of_freedom"].get<int>();
  const double variance = a["vtpv"].get<double>() / df;
  CHECK(a["ellipses"]["variance"] == "a_posteriori");
  CHECK(a["ellipses"]["degrees_of_freedom"] == df);
  CHECK(a["ellipses"]["variance_of_unit_weight"].get<double>() == Approx(variance).epsilon(1e-12));
  CHECK_THAT(o.listing, Catch::Contains(fmt::format(
                            " VERTICAL: SD AND HALF-WIDTH OF THE 99 % INTERVAL. A-POSTERIORI "
                            "VARIANCE OF UNIT WEIGHT {:.4f} (ELLIPSES=APOSTERIORI, DF {}):",
                            variance, df)));
  CHECK_THAT(o.listing,
             Catch::Contains(fmt::format(" 99 % FACTORS {:.4f} (2 F(2, {}), SQUARE "
                                         "ROOT)",
                                         a["ellipses"]["ellipse_factor"].get<double>(), df)));
  CHECK_THAT(o.listing, Catch::Contains("   LARGEST 99 % A-POSTERIORI ELLIPSE    STATION "));
  CHECK_THAT(o.listing, Catch::Contains("   ELLIPSES   APOSTERIORI"));
  const double ratio = std::sqrt(variance / a["a_priori_variance"].get<double>());
  for (std::size_t k = 0; k < a["error_ellipses"].size(); ++k) {
    const nlohmann::json& e = a["error_ellipses"][k];
    INFO("station " << e["ssn"]);
    CHECK(e["semi_major_m"].get<double>() ==
          Approx(b["error_ellipses"][k]["semi_major_m"].get<double>() * ratio).epsilon(1e-9));
    CHECK(e["confidence_semi_major_m"].get<double>() ==
          Approx(e["semi_major_m"].get<double>() * a["ellipses"]["ellipse_factor"].get<double>())
              .epsilon(1e-12));
  }
  for (const nlohmann::json& f : o.geojson["features"])
    if (f["properties"]["feature"] == "ellipse")
      CHECK(f["properties"]["variance"] == "a_posteriori");
  // The FGDC accuracies stay on the a-priori covariance at 95 %, as the standard defines them.
  const auto& fo = a["fgdc_accuracy"]["stations"];
  const auto& fb = b["fgdc_accuracy"]["stations"];
  REQUIRE(fo.size() == fb.size());
  for (std::size_t k = 0; k < fo.size(); ++k)
    CHECK(fo[k]["network_cm"].get<double>() ==
          Approx(fb[k]["network_cm"].get<double>()).epsilon(1e-9));
  CHECK(a["fgcc_class"] == b["fgcc_class"]);
}
