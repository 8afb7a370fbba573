// The quality-control results in the listing and the JSON of whole runs (run_deck, as the
// executable makes them): the summary page first, the warnings of a mistyped station number
// and of an unobserved station, the JSON members scripts rely on. Values are checked against
// the card text and against the program's own definitions of the members (e.g. the ellipse
// of a station's JSON covariance), not copied from an earlier run.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/deck_writer.hpp"
#include "inertc/program/program.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/report/geojson_writer.hpp"
#include "inertc/results/run_results.hpp"
#include "support/deck_edits.hpp"
#include "support/json_run.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

using QualityRun = inertc::test::JsonRun;

QualityRun quality_run(const std::string& text, const std::string& name) {
  return inertc::test::run_with_json(text, "quality-" + name);
}

int line_of(const std::string& text, const std::string& prefix) {
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(prefix, 0) == 0) return static_cast<int>(i + 1);
  return 0;
}

}  // namespace

TEST_CASE("The listing opens with the summary page", "[quality][listing]") {
  const QualityRun r = quality_run(arizona_text(), "summary");
  REQUIRE(r.status == 0);
  const std::size_t summary = r.listing.find(" 0. SUMMARY");
  const std::size_t deck = r.listing.find(" 1. DECK SUMMARY");
  REQUIRE(summary != std::string::npos);
  REQUIRE(deck != std::string::npos);
  CHECK(summary < deck);
  // The summary is a page of its own: a form feed before section 1.
  CHECK(r.listing.find('\f', summary) < deck);
  const std::string page = r.listing.substr(summary, deck - summary);
  CHECK_THAT(page, Catch::Contains("CHI-SQUARE, ONE-SIDED"));
  CHECK_THAT(page, Catch::Contains("CHI-SQUARE, TWO-SIDED"));
  CHECK_THAT(page, Catch::Contains("MINIMUM LRA, PROPAGATED, A-POSTERIORI"));
  CHECK_THAT(page, Catch::Contains("LARGEST 95 % ELLIPSE"));
  CHECK_THAT(page, Catch::Contains("WARNINGS                             NONE"));
  CHECK_THAT(r.listing, Catch::Contains("CHECKS BEFORE THE ADJUSTMENT"));
  CHECK_THAT(r.listing, Catch::Contains("ERROR ELLIPSES: STANDARD (1 SIGMA) AND 95 %"));
  CHECK_THAT(r.listing, Catch::Contains("RELATIVE ERROR ELLIPSES"));
}

TEST_CASE("JSON error ellipses are those of the JSON covariance", "[quality][json]") {
  const QualityRun r = quality_run(arizona_text(), "ellipses");
  REQUIRE(r.status == 0);
  const nlohmann::json& a = r.json.at("adjustments").at(0);
  const nlohmann::json& stations = a.at("stations");
  const nlohmann::json& ellipses = a.at("error_ellipses");
  REQUIRE(ellipses.size() == stations.size());
  for (std::size_t k = 0; k < ellipses.size(); ++k) {
    const nlohmann::json& e = ellipses[k];
    CHECK(e.at("ssn") == stations[k].at("ssn"));
    Eigen::Matrix3d c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c(i, j) = e.at("covariance_neu_m2")[i][j].get<double>();
    // The diagonal is the square of the stations' standard deviations.
    CHECK(std::sqrt(c(0, 0)) == Approx(stations[k].at("sd_north_m").get<double>()).epsilon(1e-9));
    CHECK(std::sqrt(c(1, 1)) == Approx(stations[k].at("sd_east_m").get<double>()).epsilon(1e-9));
    CHECK(std::sqrt(c(2, 2)) == Approx(stations[k].at("sd_up_m").get<double>()).epsilon(1e-9));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(c.topLeftCorner<2, 2>());
    CHECK(e.at("semi_major_m").get<double>() ==
          Approx(std::sqrt(solver.eigenvalues()(1))).epsilon(1e-9));
    CHECK(e.at("semi_minor_m").get<double>() ==
          Approx(std::sqrt(solver.eigenvalues()(0))).epsilon(1e-9));
    const double azimuth = e.at("azimuth_deg").get<double>();
    CHECK(azimuth >= 0.0);
    CHECK(azimuth < 180.0);
  }
  CHECK(a.at("relative_ellipses").size() == a.at("length_relative_accuracies").size());
  CHECK(a.at("closures").size() == 36);
  CHECK(a.at("chi_square").contains("one_sided_accepted"));
  CHECK(r.json.at("warnings").empty());
}

TEST_CASE("A mistyped station number is a warning in the listing and the JSON", "[quality][json]") {
  std::vector<std::string> lines = lines_of(arizona_text());
  const int line = line_of(arizona_text(), "   460*MK*1012");
  REQUIRE(line > 0);
  lines[static_cast<std::size_t>(line - 1)].replace(10, 4, "1021");
  const QualityRun r = quality_run(joined(lines), "typo");
  REQUIRE(r.status == 0);
  const nlohmann::json& warnings = r.json.at("warnings");
  REQUIRE(warnings.size() == 2);
  for (const nlohmann::json& w : warnings) {
    CHECK(w.at("deck_line") == line);
    CHECK(w.at("sequence") == "460");
    CHECK(w.at("ssn") == 1021);
  }
  CHECK(warnings[0].at("kind") == "new_station_one_leg");
  CHECK(warnings[1].at("kind") == "new_station_near_station");
  const std::string where = "deck line " + std::to_string(line) + ", sequence 460";
  CHECK_THAT(r.listing, Catch::Contains(where + ": new station 1021 lies"));
  CHECK_THAT(r.listing, Catch::Contains("WARNINGS                             2"));
}

TEST_CASE("An *80* station no leg reads is listed, not fatal", "[quality][json]") {
  std::vector<std::string> lines = lines_of(arizona_text());
  const int after = line_of(arizona_text(), "   260*80*2012");
  lines.insert(lines.begin() + after,
               "   265*80*3000LONELY MARK 1981              33000000000N114000000000W   300.AZ");
  const QualityRun r = quality_run(joined(lines), "unobserved");
  CHECK(r.errors.empty());
  REQUIRE(r.status == 0);
  CHECK(r.json.at("unobserved_stations") == nlohmann::json::array({3000}));
  REQUIRE(r.json.at("warnings").size() == 1);
  CHECK(r.json.at("warnings")[0].at("kind") == "unobserved_station");
  CHECK(r.json.at("warnings")[0].at("deck_line") == after + 1);
  CHECK(r.json.at("warnings")[0].at("sequence") == "265");
  CHECK_THAT(r.listing, Catch::Contains("UNOBSERVED STATIONS, LEFT OUT OF THE ADJUSTMENT: 3000"));
  // The adjustment is that of the shipped deck: 24 stations, the same V'PV.
  const QualityRun shipped = quality_run(arizona_text(), "shipped");
  CHECK(r.json.at("adjustments")[0].at("stations").size() == 24);
  CHECK(r.json.at("adjustments")[0].at("vtpv").get<double>() ==
        Approx(shipped.json.at("adjustments")[0].at("vtpv").get<double>()).epsilon(1e-12));
}

TEST_CASE("The maps carry the warnings of the station they name", "[quality][geojson][kml]") {
  std::vector<std::string> lines = lines_of(arizona_text());
  const int line = line_of(arizona_text(), "   460*MK*1012");
  REQUIRE(line > 0);
  lines[static_cast<std::size_t>(line - 1)].replace(10, 4, "1021");
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  AdjustmentRequest request;
  request.exports.geojson_path = (dir / "inertc-quality-typo.geojson").string();
  request.exports.kml_path = (dir / "inertc-quality-typo.kml").string();
  std::ostringstream out, err;
  REQUIRE(run_deck(joined(lines), request, RunTime{0, true}, out, err) == 0);
  const nlohmann::json geojson = nlohmann::json::parse(read_file(request.exports.geojson_path));
  const std::string kml = read_file(request.exports.kml_path);
  std::filesystem::remove(request.exports.geojson_path);
  std::filesystem::remove(request.exports.kml_path);
  const std::string where = "deck line " + std::to_string(line) + ", sequence 460";
  int stations = 0;
  for (const nlohmann::json& f : geojson.at("features")) {
    const nlohmann::json& p = f.at("properties");
    if (p.at("feature") != "station") continue;
    ++stations;
    if (p.at("ssn") == 1021) {
      // The two warnings of the typo (one leg only; near station 1012), both at its card.
      CHECK(p.at("warning_count") == 2);
      const std::string text = p.at("warnings").get<std::string>();
      const std::size_t first = text.find(where);
      REQUIRE(first != std::string::npos);
      CHECK(text.find(where, first + 1) != std::string::npos);
    } else {
      CHECK(p.at("warning_count") == 0);
      CHECK(p.at("warnings") == "");
    }
  }
  CHECK(stations == 25);  // the 24 of the deck and the mistyped new point
  const std::size_t placemark = kml.find("<Placemark><name>1021</name>");
  REQUIRE(placemark != std::string::npos);
  const std::size_t warnings = kml.find("<Data name=\"warnings\"><value>", placemark);
  REQUIRE(warnings != std::string::npos);
  CHECK(kml.substr(warnings, 200).find(where) != std::string::npos);
}

TEST_CASE("The maps put a planted blunder's suspect reading on its station", "[quality][geojson]") {
  // 15 m north added to the third reading of the seventh leg (as the calibration test of the
  // blunder tests does): the snooping's first suspect, and the GeoJSON's, is that card.
  Deck deck = read_deck(arizona_text());
  Reading& reading = deck.network.legs[6].readings[2];
  reading.latitude += 15.0 / reading_metres_per_unit(deck, reading)[0];
  const int line = reading.line;
  const int ssn = reading.ssn;
  const RunResults results = compute_results(deck);
  const nlohmann::json geojson = geojson_document(results.network);
  bool found = false;
  for (const nlohmann::json& f : geojson.at("features")) {
    const nlohmann::json& p = f.at("properties");
    if (p.at("feature") != "station" || p.at("ssn") != ssn) continue;
    REQUIRE(p.at("suspect_count").get<int>() >= 1);
    found = true;
    CHECK(p.at("suspect_round") == 1);
    CHECK(p.at("suspect_deck_line") == line);
    CHECK(p.at("suspect_blunder_north_m").get<double>() == Approx(15.0).epsilon(0.10));
    CHECK(p.at("suspect_t_q").get<double>() > p.at("suspect_critical").get<double>());
    CHECK_THAT(p.at("suspects").get<std::string>(),
               Catch::Contains("deck line " + std::to_string(line)));
  }
  CHECK(found);
}

TEST_CASE("The summary page names the suspect readings the snooping found", "[quality][listing]") {
  // 15 m north added to the third reading of the seventh leg: the snooping's first suspect is
  // that card, with its line, sequence, station and leg, and a blunder of about 15 m north.
  Deck deck = read_deck(arizona_text());
  Reading& reading = deck.network.legs[6].readings[2];
  reading.latitude += 15.0 / reading_metres_per_unit(deck, reading)[0];
  std::ostringstream card_text;
  write_deck(deck, card_text);
  const Deck written = read_deck(card_text.str());
  const Reading& card = written.network.legs[6].readings[2];
  const auto summary_of = [](const std::string& listing) {
    const std::size_t from = listing.find(" 0. SUMMARY");
    return listing.substr(from, listing.find(" 1. DECK SUMMARY") - from);
  };

  const QualityRun r = quality_run(card_text.str(), "summary-suspects");
  REQUIRE(r.status == 0);
  const std::string page = summary_of(r.listing);
  const std::string first = "     ROUND 1: LINE " + std::to_string(card.line) + " (SEQ " +
                            card.sequence + "), STATION " + std::to_string(card.ssn) + " IN LEG " +
                            std::to_string(written.network.legs[6].number) + ": ABOUT ";
  const std::size_t at = page.find(first);
  REQUIRE(at != std::string::npos);
  // "ABOUT 15.0xx M (N 15.0xx, E ..." : the north component within 10 % of the planted 15 m.
  const std::size_t north = page.find("(N ", at);
  REQUIRE(north != std::string::npos);
  CHECK(std::stod(page.substr(north + 3)) == Approx(15.0).epsilon(0.10));
  // The count agrees with section 13's table and with the JSON.
  const std::size_t suspects =
      r.json.at("adjustments").at(0).at("blunder_detection").at("suspects").size();
  const int tested = r.json.at("adjustments")
                         .at(0)
                         .at("blunder_detection")
                         .at("level")
                         .at("readings_tested")
                         .get<int>();
  CHECK_THAT(page, Catch::Contains("SUSPECT READINGS                     " +
                                   std::to_string(suspects) + " AT FAMILY-WISE LEVEL 0.05 (" +
                                   std::to_string(tested) + " READINGS TESTED)   SECTION 13"));
  // data/arizona.dat names no suspect at the family-wise level: the planted card alone.
  CHECK(suspects == 1);
  CHECK_THAT(page, Catch::Contains("REOBSERVE OR REMOVE LINE " + std::to_string(card.line) +
                                   ", THEN ADJUST AGAIN"));

  const QualityRun off =
      quality_run(with_options(card_text.str(), "SNOOP=OFF"), "summary-snoop-off");
  REQUIRE(off.status == 0);
  CHECK_THAT(summary_of(off.listing),
             Catch::Contains("SUSPECT READINGS                     NOT SEARCHED (SNOOP=OFF)"));
}

TEST_CASE("EXTERNAL=BOUND prints Baarda's bounds, and they hold the exact shifts",
          "[quality][listing][json]") {
  // data/arizona.dat has far fewer testable readings than AUTO's limit, so its default is the
  // exact external reliability; EXTERNAL=BOUND gives each reading's bias-to-noise ratio times
  // the network's largest standard deviations instead, which must not be below the exact.
  const QualityRun exact =
      quality_run(with_options(arizona_text(), "EXTERNAL=AUTO"), "external-exact");
  const QualityRun bound =
      quality_run(with_options(arizona_text(), "EXTERNAL=BOUND"), "external-bound");
  REQUIRE(exact.status == 0);
  REQUIRE(bound.status == 0);
  const auto& e = exact.json.at("adjustments").at(0);
  const auto& b = bound.json.at("adjustments").at(0);
  CHECK(e.at("external_reliability").at("method") == "exact");
  CHECK(e.at("external_reliability").at("option") == "AUTO");
  const auto& scale = b.at("external_reliability");
  CHECK(scale.at("method") == "bound");
  CHECK(scale.at("option") == "BOUND");
  CHECK(scale.at("testable_readings").get<int>() < kExactExternalReadings);
  const double sd = scale.at("largest_coordinate_sd_m").get<double>();
  const double ratio = scale.at("largest_length_sd_ratio").get<double>();
  CHECK(sd > 0.0);
  // The largest standard deviation of a length over its length is section 9's minimum
  // propagated length relative accuracy (a-priori), on the same line.
  CHECK(ratio * b.at("min_ratio_propagated").get<double>() == Approx(1.0).epsilon(1e-9));
  CHECK(scale.at("largest_length_sd_line").at("from") == b.at("min_propagated_line").at("from"));
  CHECK(scale.at("largest_length_sd_line").at("to") == b.at("min_propagated_line").at("to"));
  const auto& rows_e = e.at("reliability");
  const auto& rows_b = b.at("reliability");
  REQUIRE(rows_e.size() == rows_b.size());
  int testable = 0;
  for (std::size_t i = 0; i < rows_b.size(); ++i) {
    if (!rows_b[i].at("testable").get<bool>()) continue;
    ++testable;
    const double bnr = rows_b[i].at("bias_to_noise_ratio").get<double>();
    CHECK(bnr == Approx(rows_e[i].at("bias_to_noise_ratio").get<double>()).epsilon(1e-12));
    CHECK(rows_b[i].at("external_coordinate_m").get<double>() == Approx(bnr * sd).epsilon(1e-12));
    CHECK(rows_e[i].at("external_coordinate_m").get<double>() <=
          rows_b[i].at("external_coordinate_m").get<double>() * (1 + 1e-9));
    CHECK(rows_e[i].at("external_length_ratio").get<double>() <=
          rows_b[i].at("external_length_ratio").get<double>() * (1 + 1e-9));
  }
  CHECK(testable == scale.at("testable_readings").get<int>());
  CHECK_THAT(bound.listing, Catch::Contains(" EXTERNAL RELIABILITY (EXTERNAL=BOUND): BAARDA'S "
                                            "BIAS-TO-NOISE RATIO BNR, NOT THE SHIFTS"));
  CHECK_THAT(bound.listing, Catch::Contains("   EXTERNAL   BOUND "));
  CHECK_THAT(exact.listing, Catch::Contains(" (EXTERNAL=AUTO: EXACT, ONE SOLVE PER READING, " +
                                            std::to_string(testable) +
                                            " TESTABLE READINGS, AT "
                                            "MOST " +
                                            std::to_string(kExactExternalReadings) + ")"));
  // Sections 0 to 13 are the same either way, but for the option's own line.
  const auto before_14 = [](const std::string& listing) {
    return listing.substr(0, listing.find("14. RELIABILITY OF THE READINGS"));
  };
  const auto without_option_line = [](std::string text) {
    const std::size_t at = text.find("   EXTERNAL  ");
    return text.erase(at, text.find('\n', at) - at);
  };
  CHECK(without_option_line(before_14(exact.listing)) ==
        without_option_line(before_14(bound.listing)));

  const QualityRun bad = quality_run(with_options(arizona_text(), "EXTERNAL=FAST"), "external-bad");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.errors, Catch::Contains("EXTERNAL=AUTO, EXACT or BOUND"));
}

namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("A typo to an existing station is one warning in section 1 and the JSON",
          "[quality][json][listing]") {
  // Sequence 390 reads 1005; typed as 1006, whose *80* lies 6.2 km away.
  std::vector<std::string> lines = lines_of(arizona_text());
  const int line = line_of(arizona_text(), "   390*MK*1005");
  REQUIRE(line > 0);
  lines[static_cast<std::size_t>(line - 1)].replace(10, 4, "1006");
  const QualityRun r = quality_run(joined(lines), "far");
  const nlohmann::json& warnings = r.json.at("warnings");
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].at("kind") == "far_reading");
  CHECK(warnings[0].at("deck_line") == line);
  CHECK(warnings[0].at("ssn") == 1006);
  const std::string where = "deck line " + std::to_string(line) + ", sequence 390: ";
  const std::size_t deck = r.listing.find(" 1. DECK SUMMARY");
  const std::size_t allocation = r.listing.find(" 2. PARAMETER ALLOCATION", deck);
  REQUIRE(deck != std::string::npos);
  REQUIRE(allocation != std::string::npos);
  CHECK(occurrences(r.listing.substr(deck, allocation - deck), where) == 1);
  // The summary counts it by kind and quotes it (one of the first five).
  const std::string summary = r.listing.substr(0, deck);
  CHECK_THAT(summary, Catch::Contains("WARNINGS                             1   SECTION 1"));
  CHECK_THAT(summary, Catch::Contains("FAR FROM ITS STATION (FARREADING)  1"));
  CHECK(occurrences(summary, where) == 1);
}

TEST_CASE("The summary counts many warnings by kind and quotes the first five",
          "[quality][listing]") {
  // FARREADING = 1 cm: every reading lies farther than that from its leg's trend (the noise
  // is 0.1 m), so the deck has a warning for nearly every reading.
  std::vector<std::string> lines = lines_of(arizona_text());
  lines.insert(lines.begin() + line_of(arizona_text(), "    20*13*"), "      *OP*FARREADING=0.01");
  const QualityRun r = quality_run(joined(lines), "many");
  const nlohmann::json& warnings = r.json.at("warnings");
  REQUIRE(warnings.size() > 100);
  const std::size_t deck = r.listing.find(" 1. DECK SUMMARY");
  const std::size_t allocation = r.listing.find(" 2. PARAMETER ALLOCATION", deck);
  REQUIRE(allocation != std::string::npos);
  const std::string summary = r.listing.substr(0, deck);
  const std::string section1 = r.listing.substr(deck, allocation - deck);
  const std::string count = std::to_string(warnings.size());
  CHECK_THAT(summary, Catch::Contains("WARNINGS                             " + count));
  CHECK_THAT(summary, Catch::Contains("FAR FROM ITS STATION (FARREADING)  " + count));
  CHECK_THAT(summary, Catch::Contains("AND " + std::to_string(warnings.size() - 5) +
                                      " MORE, ALL IN SECTION 1"));
  // Five messages on the summary; every one once in section 1.
  CHECK(occurrences(summary, ": the reading of station") == 5);
  for (const nlohmann::json& w : warnings) {
    const std::string where = "deck line " + std::to_string(w.at("deck_line").get<int>()) +
                              ", sequence " + w.at("sequence").get<std::string>() + ": ";
    CHECK(occurrences(section1, where) == 1);
  }
}

namespace {

// "VARIANCE OF UNIT WEIGHT              1.234567  DF = 478" of a summary page, or of the
// comparison line "...: VARIANCE OF UNIT WEIGHT 1.234567  DF = 477, ...".
std::pair<double, int> variance_and_df(const std::string& text, std::size_t from = 0) {
  const std::string key = "VARIANCE OF UNIT WEIGHT ";
  const std::size_t at = text.find(key, from);
  REQUIRE(at != std::string::npos);
  const double variance = std::stod(text.substr(text.find_first_not_of(' ', at + key.size())));
  const std::size_t df = text.find("DF = ", at);
  REQUIRE(df != std::string::npos);
  return {variance, std::stoi(text.substr(df + 5))};
}

std::string summary_page(const std::string& listing) {
  const std::size_t from = listing.find(" 0. SUMMARY");
  return listing.substr(from, listing.find(" 1. DECK SUMMARY") - from);
}

}  // namespace

TEST_CASE("The summary sets the adjustment without the suspects beside the one with them",
          "[quality][listing]") {
  // 15 m north in the third reading of the seventh leg, as above: one suspect. The second
  // method is the adjustment of the deck whose card text lacks that reading's card.
  Deck deck = read_deck(arizona_text());
  Reading& reading = deck.network.legs[6].readings[2];
  reading.latitude += 15.0 / reading_metres_per_unit(deck, reading)[0];
  std::ostringstream card_text;
  write_deck(deck, card_text);
  const int line = read_deck(card_text.str()).network.legs[6].readings[2].line;
  std::vector<std::string> cards = lines_of(card_text.str());
  cards.erase(cards.begin() + (line - 1));
  const QualityRun without = quality_run(joined(cards), "summary-without-card");
  REQUIRE(without.status == 0);
  const auto [variance_without, df_without] = variance_and_df(summary_page(without.listing));
  const QualityRun all =
      quality_run(with_options(card_text.str(), "SNOOP=OFF"), "summary-all-readings");
  REQUIRE(all.status == 0);
  const auto [variance_all, df_all] = variance_and_df(summary_page(all.listing));
  CHECK(df_all == df_without + 3);  // one reading: three differences fewer
  CHECK(variance_all > 10.0 * variance_without);

  SECTION("SNOOP=REPORT: the figures are of all readings, the line below of the deck without") {
    const QualityRun r = quality_run(card_text.str(), "summary-report");
    REQUIRE(r.status == 0);
    const std::string page = summary_page(r.listing);
    const auto [variance, df] = variance_and_df(page);
    CHECK(variance == Approx(variance_all).epsilon(1e-6));
    CHECK(df == df_all);
    const std::size_t at = page.find("     WITHOUT THE 1 SUSPECT: ");
    REQUIRE(at != std::string::npos);
    const auto [other_variance, other_df] = variance_and_df(page, at);
    CHECK(other_variance == Approx(variance_without).epsilon(1e-6));
    CHECK(other_df == df_without);
    CHECK_THAT(page.substr(at, page.find('\n', at) - at),
               Catch::Contains("CHI-SQUARE (TWO-SIDED) ACCEPTED   SECTION 13"));
  }
  SECTION("SNOOP=REMOVE: the figures are of the deck without, the line below of all readings") {
    const QualityRun r =
        quality_run(with_options(card_text.str(), "SNOOP=REMOVE"), "summary-remove");
    REQUIRE(r.status == 0);
    const std::string page = summary_page(r.listing);
    const auto [variance, df] = variance_and_df(page);
    CHECK(variance == Approx(variance_without).epsilon(1e-6));
    CHECK(df == df_without);
    const std::size_t at = page.find("     WITH ALL READINGS (THE SUSPECTS' TOO): ");
    REQUIRE(at != std::string::npos);
    const auto [other_variance, other_df] = variance_and_df(page, at);
    CHECK(other_variance == Approx(variance_all).epsilon(1e-6));
    CHECK(other_df == df_all);
    CHECK_THAT(page.substr(at, page.find('\n', at) - at), Catch::Contains("REJECTED"));
  }
}

TEST_CASE("After VCE= the summary calls the chi-square no test, and it is about DF",
          "[quality][listing]") {
  const QualityRun r = quality_run(with_options(arizona_text(), "VCE=COMPONENT"), "summary-vce");
  REQUIRE(r.status == 0);
  const std::string page = summary_page(r.listing);
  CHECK(page.find("CHI-SQUARE, ONE-SIDED") == std::string::npos);
  const std::string key = "CHI-SQUARE                           NOT A TEST AFTER VCE= (";
  const std::size_t at = page.find(key);
  REQUIRE(at != std::string::npos);
  const double statistic = std::stod(page.substr(at + key.size()));
  const int df = variance_and_df(page).second;
  const nlohmann::json& chi = r.json.at("adjustments").at(0).at("chi_square");
  CHECK(statistic == Approx(chi.at("statistic").get<double>()).margin(5e-4));
  // Förstner's estimates make each group's V'PV its redundancy: the sum is DF but for the
  // held coordinates, which keep their a-priori weights.
  CHECK(statistic == Approx(static_cast<double>(df)).epsilon(0.05));
}
