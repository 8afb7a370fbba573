// inertc adjusting a deck, as a user meets it: the listing of the Arizona deck, the exit-1
// paths (datum defect, no convergence), and --json against the listing and against
// properties that hold whatever the numbers (redundancies sum to DF, the chi-square interval
// is Boost's quantiles, held stations keep their coordinates).
#include <fmt/format.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/quality/left_out_readings.hpp"
#include "inertc/quality/testing_theory.hpp"
#include "support/deck_edits.hpp"
#include "support/json_run.hpp"
#include "support/numeric_text.hpp"
#include "support/run_in_process.hpp"
#include "support/truth_decks.hpp"

using inertc::test::json_request;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;
using inertc::test::split_words;
using inertc::test::with_options;
using inertc::test::without_records;

namespace {

using inertc::test::kExe;

/// The listing's lines between the heading of section `from` and that of section `to`.
std::vector<std::string> section_lines(const std::string& listing, const std::string& from,
                                       const std::string& to) {
  std::vector<std::string> lines;
  bool inside = false;
  for (const std::string& line : lines_of(listing)) {
    if (line.rfind(from, 0) == 0) inside = true;
    if (line.rfind(to, 0) == 0) break;
    if (inside) lines.push_back(line);
  }
  return lines;
}

/// Degrees from the words "32 40 42.73314 N" (or E/W) of a listing line.
double degrees_from(const std::vector<std::string>& w, std::size_t at) {
  const double value = std::stod(w[at]) + std::stod(w[at + 1]) / 60 + std::stod(w[at + 2]) / 3600;
  return (w[at + 3] == "S" || w[at + 3] == "W") ? -value : value;
}

nlohmann::json run_json(const std::string& deck, std::string& listing) {
  namespace fs = std::filesystem;
  const fs::path file =
      fs::temp_directory_path() / ("inertc-cli-json-" + std::to_string(::getpid()) + ".json");
  const auto r = run_in_process(deck, json_request(file.string()));
  REQUIRE(r.exit_code == 0);
  listing = r.out;
  nlohmann::json j = nlohmann::json::parse(read_file(file));
  fs::remove(file);
  return j;
}

}  // namespace

TEST_CASE("inertc adjusts the Arizona deck: sections 1, 2, 4-8 and 16, exit 0", "[cli]") {
  const auto r = run_in_process(inertc::test::arizona_text());
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  for (const char* text : {" 1. DECK SUMMARY", " 2. PARAMETER ALLOCATION", " 4. ITERATIONS",
                           " 5. STATISTICS", " 6. ADJUSTED POSITIONS", " 7. SYSTEM PARAMETERS",
                           " 8. RESIDUALS", "16. END", "ADJUSTMENT CONVERGED",
                           "ADJUSTMENTS RUN                                    1", "END OF INERTC"})
    CHECK(r.out.find(text) != std::string::npos);
  // Counted from the deck (data/README.md, thesis Table 2): 24 stations, 5 held; scheme DCA
  // on 36 legs, 18 runs and 3 days (of 2 directions) gives S1 9, S2 18, S3 36 ... 198 in all.
  for (const char* text : {"STATION COORDINATES                                     72",
                           "SYSTEM PARAMETERS                                      198",
                           "HELD-COORDINATE OBSERVATIONS (*FX*)                     15"})
    CHECK(r.out.find(text) != std::string::npos);
  for (const std::string& line : lines_of(r.out))
    CHECK(line.size() <= (line.rfind('\f', 0) == 0 ? 133U : 132U));
}

TEST_CASE("No held station: the datum defect named on stderr, nothing on stdout, exit 1", "[cli]") {
  const auto r = run_in_process(without_records(inertc::test::arizona_text(), "*FX*"));
  CHECK(r.exit_code == 1);
  CHECK(r.out.empty());
  CHECK(r.err.find("no held station") != std::string::npos);
  CHECK(r.err.find("all 24 stations are undetermined (datum defect)") != std::string::npos);
}

TEST_CASE("An adjustment stopped by MAXITER prints its listing and why, and exits 1", "[cli]") {
  // One Gauss-Newton step cannot converge: the preliminary elevations are whole metres off.
  const auto r = run_in_process(with_options(inertc::test::arizona_text(), "MAXITER=1"));
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("ADJUSTMENT NOT CONVERGED: the adjustment did not converge in 1 iterations") !=
        std::string::npos);
  CHECK(r.out.find("END OF INERTC") != std::string::npos);
  CHECK(r.err.find("did not converge") != std::string::npos);
}

namespace {

// The summary page: from its heading to the heading of section 1.
std::string summary_page(const std::string& listing) {
  const auto from = listing.find("WHAT IS WRONG WITH THIS SURVEY");
  const auto to = listing.find(" 1. DECK SUMMARY");
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  return listing.substr(from, to - from);
}

}  // namespace

TEST_CASE("A summary of an adjustment that did not converge gives no accuracy and no test",
          "[cli]") {
  // The solution not reached has no accuracy: the rows of the minimum LRAs, the FGCC class
  // and the largest ellipse (which a converged Arizona prints, the control) are not given.
  const std::string converged = summary_page(run_in_process(inertc::test::arizona_text()).out);
  CHECK(converged.find("MINIMUM LRA, PROPAGATED") != std::string::npos);
  CHECK(converged.find("LARGEST 95 % ELLIPSE") != std::string::npos);
  CHECK(converged.find("LIKELY CAUSE") == std::string::npos);

  const auto r = run_in_process(with_options(inertc::test::arizona_text(), "MAXITER=1"));
  REQUIRE(r.exit_code == 1);
  const std::string page = summary_page(r.out);
  CHECK(page.find("MINIMUM LRA") == std::string::npos);
  CHECK(page.find("LARGEST 95 % ELLIPSE") == std::string::npos);
  CHECK(page.find("CLASS") == std::string::npos);
  CHECK(page.find("NOT A TEST: THE ADJUSTMENT DID NOT CONVERGE") != std::string::npos);
  CHECK(page.find("(NOT A SOLUTION)") != std::string::npos);
  CHECK(page.find("ACCEPTED") == std::string::npos);
  // Arizona has no far reading: the cause names none, and points to the corrections.
  CHECK(page.find("LIKELY CAUSE: NO READING LIES FARTHER THAN FARREADING = 50 M") !=
        std::string::npos);
  CHECK(r.err.find("likely cause: no reading lies farther than FARREADING = 50 m") !=
        std::string::npos);
}

TEST_CASE("A wrong station number that breaks the adjustment is left out and named first",
          "[cli]") {
  // Line 40 of data/arizona.dat reads station 1005; typed 1006, the reading lies 6.2 km from
  // its station (NAVI 1960), and the Gauss-Newton iteration of the deck as read does not
  // converge. Left out, the deck converges; tested back in, line 40 is the first suspect.
  std::vector<std::string> lines = lines_of(inertc::test::arizona_text());
  REQUIRE(lines.at(39).substr(10, 4) == "1005");
  lines[39].replace(10, 4, "1006");
  std::string deck;
  for (const std::string& line : lines) deck += line + "\n";
  const inertc::test::JsonRun r = inertc::test::run_with_json(deck, "typo");
  REQUIRE(r.status == 0);
  const std::string page = summary_page(r.listing);
  CHECK(page.find("THE DECK AS READ DID NOT CONVERGE (10 ITERATIONS); WITHOUT LINE 40 (A FAR "
                  "READING) IT CONVERGED IN ") != std::string::npos);
  CHECK(page.find("LINE 40 LEFT OUT: TESTED BACK IN, REJECTED: T(Q=3) ") != std::string::npos);
  CHECK(page.find("ROUND 1: LINE 40 (SEQ 390), STATION 1006 IN LEG 1: ABOUT 6") !=
        std::string::npos);
  CHECK(page.find("A FAR READING, LEFT OUT: CHECK ITS STATION NUMBER, CORRECT OR REMOVE LINE 40") !=
        std::string::npos);
  CHECK(page.find("MINIMUM LRA") != std::string::npos);  // a solution, with its accuracies
  CHECK(r.errors.find("the deck as read did not converge; adjusted without deck line 40") !=
        std::string::npos);
  const nlohmann::json& suspects = r.json["adjustments"][0]["blunder_detection"]["suspects"];
  REQUIRE(suspects.size() >= 1);
  CHECK(suspects[0]["deck_line"] == 40);
  CHECK(suspects[0]["round"] == 1);
  CHECK(suspects[0]["left_out"] == true);
  // The estimated blunder is the offset of station 1006 from 1005, less the leg's error there:
  // from the *80* cards of the two, about 6.2 km.
  const double north = suspects[0]["blunder_north_m"], east = suspects[0]["blunder_east_m"];
  CHECK(std::hypot(north, east) == Approx(6204).margin(10));

  // The adjustment printed is the deck without that card, read and adjusted as a deck: the
  // same variance of unit weight and DF.
  std::string without;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (k != 39) without += lines[k] + "\n";
  const auto clean = run_in_process(without);
  REQUIRE(clean.exit_code == 0);
  const auto figures = [](const std::string& summary) {
    const auto at = summary.find("   VARIANCE OF UNIT WEIGHT");
    REQUIRE(at != std::string::npos);
    const std::vector<std::string> words = split_words(summary.substr(at, 60));
    REQUIRE(words.size() >= 8);
    return words[4] + " " + words[7];  // "0.975015 1077"
  };
  CHECK(figures(page) == figures(summary_page(clean.out)));
}

TEST_CASE("The JSON far_reading_trial holds what separate runs of the typo deck give",
          "[cli][json]") {
  // The typo of line 40 (station 1005 written 1006) as above; the member's numbers against
  // runs made apart from the trial: the deck as read adjusted alone, the deck without line 40
  // adjusted alone, and the left-out reading test of line 40 at that deck's solution, at the
  // Sidak level of ALPHAF = 0.05 over the readings that enter a difference.
  std::vector<std::string> lines = lines_of(inertc::test::arizona_text());
  lines[39].replace(10, 4, "1006");
  std::string deck, without;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    deck += lines[k] + "\n";
    if (k != 39) without += lines[k] + "\n";
  }
  const inertc::test::JsonRun r = inertc::test::run_with_json(deck, "trial");
  REQUIRE(r.status == 0);
  CHECK(r.json["format_version"] == "1.3");
  REQUIRE(r.json.contains("far_reading_trial"));
  const nlohmann::json& t = r.json["far_reading_trial"];

  const inertc::Deck typo = inertc::read_deck(deck);
  const inertc::AdjustmentResult as_read = inertc::adjust(typo);
  REQUIRE_FALSE(as_read.converged);
  CHECK(t["deck_as_read_converged"] == false);
  CHECK(t["iterations_as_read"] == static_cast<int>(as_read.iterations.size()));
  const inertc::AdjustmentResult alone = inertc::adjust(inertc::read_deck(without));
  REQUIRE(alone.converged);
  CHECK(t["converged_without"] == true);
  CHECK(t["iterations_without"] == static_cast<int>(alone.iterations.size()));
  CHECK(t["failure"].is_null());
  CHECK(t["adopted"] == true);
  CHECK(t["put_back_failed"].is_null());

  int tested = 0;  // readings that enter a difference: every reading of a leg of two or more
  for (const inertc::Leg& leg : typo.network.legs)
    if (leg.readings.size() >= 2) tested += static_cast<int>(leg.readings.size());
  const double alpha = 1.0 - std::pow(1.0 - 0.05, 1.0 / tested);
  const double critical =
      boost::math::quantile(boost::math::complement(boost::math::chi_squared(3), alpha));
  CHECK(t["alpha_reading"].get<double>() == Approx(alpha).epsilon(1e-9));
  REQUIRE(t["readings"].size() == 1);
  const nlohmann::json& x = t["readings"][0];
  CHECK(x["deck_line"] == 40);
  CHECK(x["sequence"] == "390");
  CHECK(x["ssn"] == 1006);
  CHECK(x["leg"] == 1);
  CHECK(x["testable"] == true);
  // The reading's test, from the solution of the deck without it (the same unknowns: leaving a
  // reading out leaves every station and parameter).
  const std::vector<inertc::ReadingRef> refs = inertc::readings_on_lines(typo, {40});
  REQUIRE(refs.size() == 1);
  const inertc::BMethodLevels levels = inertc::b_method_at_level_q(alpha, 0.80, 3);
  const inertc::ReadingTest test =
      inertc::test_left_out_reading(typo, refs[0], alone.values, levels);
  REQUIRE(test.testable);
  CHECK(x["statistic"].get<double>() == Approx(test.statistic).epsilon(1e-6));
  CHECK(x["critical_value"].get<double>() == Approx(critical).epsilon(1e-9));
  CHECK(x["statistic"].get<double>() > critical);
  CHECK(x["rejected"] == true);
  CHECK(x["kept_out"] == true);
  // The summary page quotes the same test.
  CHECK(summary_page(r.listing).find(fmt::format("REJECTED: T(Q=3) {:.3E} > {:.3f}", test.statistic,
                                                 critical)) != std::string::npos);

  // MAXITER=2 (the *OP* card makes the typo line 41): the deck without it does not converge
  // either, so nothing is tested back in and the test members are null.
  const inertc::test::JsonRun short_run =
      inertc::test::run_with_json(with_options(deck, "MAXITER=2"), "trial-short");
  CHECK(short_run.status == 1);
  const nlohmann::json& u = short_run.json["far_reading_trial"];
  const inertc::AdjustmentResult short_without =
      inertc::adjust(inertc::read_deck(with_options(without, "MAXITER=2")));
  REQUIRE_FALSE(short_without.converged);
  CHECK(u["iterations_as_read"] == 2);
  CHECK(u["converged_without"] == false);
  CHECK(u["iterations_without"] == static_cast<int>(short_without.iterations.size()));
  CHECK(u["adopted"] == false);
  CHECK(u["alpha_reading"].is_null());
  REQUIRE(u["readings"].size() == 1);
  CHECK(u["readings"][0]["deck_line"] == 41);
  for (const char* key : {"testable", "statistic", "critical_value", "rejected"})
    CHECK(u["readings"][0][key].is_null());
  CHECK(u["readings"][0]["kept_out"] == false);

  // A deck that converges as read makes no trial, and its JSON has no such member.
  const inertc::test::JsonRun clean =
      inertc::test::run_with_json(inertc::test::arizona_text(), "no-trial");
  REQUIRE(clean.status == 0);
  CHECK_FALSE(clean.json.contains("far_reading_trial"));
}

TEST_CASE("Far readings the test back in accepts are put back", "[cli]") {
  // FARREADING=0.2 m warns of dozens of ordinary readings besides the typo of line 40 (the
  // `*OP*` card makes it line 41). All are left out; tested back in, only line 41 is
  // rejected, the others are put back: the adjustment printed is the deck without line 41.
  std::vector<std::string> lines = lines_of(inertc::test::arizona_text());
  lines[39].replace(10, 4, "1006");
  std::string typo;
  for (const std::string& line : lines) typo += line + "\n";
  const auto r = run_in_process(with_options(typo, "FARREADING=0.2"));
  REQUIRE(r.exit_code == 0);
  const std::string page = summary_page(r.out);
  CHECK(page.find("LINE 41 LEFT OUT: TESTED BACK IN, REJECTED: T(Q=3) ") != std::string::npos);
  CHECK(page.find("PUT BACK: TESTED BACK IN, NOT") != std::string::npos);
  CHECK(page.find("ROUND 1: LINE 41 (SEQ 390)") != std::string::npos);
  std::string without;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (k != 39) without += lines[k] + "\n";
  const std::string clean =
      summary_page(run_in_process(with_options(without, "FARREADING=0.2")).out);
  const auto figures = [](const std::string& summary) {
    const auto at = summary.find("   VARIANCE OF UNIT WEIGHT");
    REQUIRE(at != std::string::npos);
    const std::vector<std::string> words = split_words(summary.substr(at, 60));
    REQUIRE(words.size() >= 8);
    return words[4] + " " + words[7];
  };
  CHECK(figures(page) == figures(clean));
}

TEST_CASE("The --json file holds the results of the listing", "[cli][json]") {
  std::string listing;
  const nlohmann::json j = run_json(inertc::test::arizona_text(), listing);
  CHECK(j["program"] == "inertc");
  CHECK(j["version"] == INERTC_VERSION);
  CHECK(j["deck"]["title"] == "SW ARIZONA ISS TEST COURSE MARCH 1981 (SIMULATED) FREE");
  REQUIRE(j["adjustments"].size() == 1);
  const nlohmann::json& a = j["adjustments"][0];
  for (const char* key :
       {"scheme", "converged", "iterations", "observations", "unknowns", "degrees_of_freedom",
        "vtpv", "variance_of_unit_weight", "chi_square", "stations", "parameters", "residuals"})
    CHECK(a.contains(key));
  CHECK(a["scheme"] == "DCA");
  CHECK(a["converged"] == true);
  CHECK(a["unknowns"] == 72 + 198);
  CHECK(a["degrees_of_freedom"] == a["observations"].get<int>() - a["unknowns"].get<int>());

  SECTION("the chi-square interval is the two-sided chi-square quantiles at ALPHA") {
    const nlohmann::json& c = a["chi_square"];
    const double df = a["degrees_of_freedom"];
    const boost::math::chi_squared chi(df);
    CHECK(c["alpha"] == 0.05);
    CHECK(c["lower"].get<double>() == Approx(boost::math::quantile(chi, 0.025)).epsilon(1e-12));
    CHECK(c["upper"].get<double>() == Approx(boost::math::quantile(chi, 0.975)).epsilon(1e-12));
    CHECK(c["statistic"].get<double>() == Approx(a["vtpv"].get<double>()).epsilon(1e-15));
    CHECK(a["variance_of_unit_weight"].get<double>() ==
          Approx(a["vtpv"].get<double>() / df).epsilon(1e-15));
    CHECK(c["accepted"] == (c["lower"] <= c["statistic"] && c["statistic"] <= c["upper"]));
  }

  SECTION("the redundancy numbers sum to DF, one residual per observation") {
    REQUIRE(a["residuals"].size() == a["observations"].get<std::size_t>());
    double sum = 0.0;
    for (const auto& r : a["residuals"]) sum += r["redundancy"].get<double>();
    CHECK(sum == Approx(a["degrees_of_freedom"].get<double>()).margin(1e-6));
  }

  SECTION("a held station keeps its *80* position (LANG 1960 RM 4: 32 40 07.39636 N, 104 m)") {
    const nlohmann::json& s = a["stations"][0];
    CHECK(s["ssn"] == 1001);
    CHECK(s["held"] == true);
    CHECK(s["new"] == false);
    CHECK(s["latitude_deg"].get<double>() ==
          Approx(32 + 40 / 60.0 + 7.39636 / 3600).margin(1e-9));  // 0.1 mm
    CHECK(s["longitude_deg"].get<double>() ==
          Approx(-(114 + 24 / 60.0 + 29.94778 / 3600)).margin(1e-9));
    CHECK(s["elevation_m"].get<double>() == Approx(104.0).margin(0.01));
  }

  SECTION("station 1002 and parameter S1 1 agree with the listing, sds included") {
    const nlohmann::json& s = a["stations"][1];
    REQUIRE(s["ssn"] == 1002);
    const auto positions =
        section_lines(listing, " 6. ADJUSTED POSITIONS", " 7. SYSTEM PARAMETERS");
    std::size_t row = 0;
    while (row < positions.size() && positions[row].rfind("     1002  BEACON", 0) != 0) ++row;
    REQUIRE(row + 1 < positions.size());
    const std::vector<std::string> w = split_words(positions[row]);  // 1002 BEACON 2 1971 AZ MK 2
    CHECK(degrees_from(w, 7) == Approx(s["latitude_deg"].get<double>()).margin(0.6e-5 / 3600));
    CHECK(degrees_from(w, 11) == Approx(s["longitude_deg"].get<double>()).margin(0.6e-5 / 3600));
    CHECK(std::stod(w[15]) == Approx(s["elevation_m"].get<double>()).margin(0.6e-4));
    const std::vector<std::string> v = split_words(positions[row + 1]);  // 6 values, each "m"
    REQUIRE(v.size() == 12);
    const char* keys[] = {"shift_north_m", "shift_east_m", "shift_up_m",
                          "sd_north_m",    "sd_east_m",    "sd_up_m"};
    for (int k = 0; k < 6; ++k)
      CHECK(std::stod(v[2 * k]) == Approx(s[keys[k]].get<double>()).margin(0.6e-4));

    const nlohmann::json& p = a["parameters"][0];
    CHECK(p["category"] == 1);
    CHECK(p["number"] == 1);
    // The units of eq. 3.2's terms: S1, S2, S4, S5 scale a difference of angles by an angle
    // ratio, S3 and S6 multiply t^2 (s^2) into radians, S7 and S8 turn radians into metres, S9
    // multiplies t (s) into metres.
    const char* units[] = {"1", "1", "rad/s^2", "1", "1", "rad/s^2", "m/rad", "m/rad", "m/s"};
    for (const nlohmann::json& parameter : a["parameters"])
      CHECK(parameter["unit"] == units[parameter["category"].get<int>() - 1]);
    // The largest correction's unknown as fields, beside the words that name it.
    for (const nlohmann::json& step : a["iteration_log"]) {
      const nlohmann::json& id = step["largest_unknown_id"];
      const std::string words = step["largest_unknown"];
      REQUIRE(id.is_object());
      if (id["kind"] == "coordinate") {
        CHECK(words.find(std::to_string(id["ssn"].get<int>())) != std::string::npos);
        CHECK(words.find(id["component"].get<std::string>()) != std::string::npos);
      } else {
        CHECK(id["kind"] == "parameter");
        CHECK(words.find(" parameter " + std::to_string(id["number"].get<int>())) !=
              std::string::npos);
      }
    }
    CHECK(j["format_version"] == "1.3");
    const auto parameters = section_lines(listing, " 7. SYSTEM PARAMETERS", " 8. RESIDUALS");
    std::vector<std::string> pw;
    for (const std::string& line : parameters) {
      const std::vector<std::string> words = split_words(line);
      if (pw.empty() && words.size() >= 7 && words[0] == "S1" && words[1] == "1") pw = words;
    }
    REQUIRE(pw.size() >= 7);
    CHECK(std::stod(pw[3]) == Approx(p["value"].get<double>()).epsilon(1e-6));
    CHECK(std::stod(pw[4]) == Approx(p["sd"].get<double>()).epsilon(1e-6));
    // DCA: S1 is allocated per day; the first day holds the runs of legs 1 and 2.
    CHECK(pw[6] == "1-2");
    CHECK(p["legs"] == nlohmann::json::array({1, 2}));
  }
}

TEST_CASE("A 100 m blunder in one elevation: converged, rejected, the largest |V/SDV| at it",
          "[cli]") {
  // Deck line 38 is leg 1's reading at station 1003 (elevation 88.241 m): make it 188.241 m.
  std::vector<std::string> lines = lines_of(inertc::test::arizona_text());
  REQUIRE(lines.at(37).substr(0, 10) == "   370*MK*");
  REQUIRE(lines[37].substr(48, 9) == "   88.241");
  lines[37].replace(48, 9, "  188.241");
  std::string deck;
  for (const std::string& line : lines) deck += line + "\n";
  const auto r = run_in_process(deck);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("ADJUSTMENT CONVERGED") != std::string::npos);
  CHECK(r.out.find("REJECTED: THE VARIANCE OF UNIT WEIGHT IS TOO LARGE") != std::string::npos);
  const auto largest = section_lines(r.out, " THE 10 LARGEST |V/SDV|", "16. END");
  REQUIRE(largest.size() > 3);
  const std::vector<std::string> w = split_words(largest[3]);  // after the two heading lines
  REQUIRE(w.size() == 14);  // observed and computed carry their unit "m"
  CHECK(w[1] == "1");       // leg 1
  CHECK((w[3] == "1003" || w[2] == "1003"));
  CHECK(w[4] == "ELEVATION");
  CHECK((w[13] == "38" || w[13] == "39"));  // the reading itself, or the one after it
  CHECK(std::abs(std::stod(w[11])) > 100);  // V/SDV: the blunder stands out
}

TEST_CASE("A run stopped by MAXITER still writes its JSON, converged false", "[cli][json]") {
  // The executable itself: its exit 1 and its --json file, end to end.
  namespace fs = std::filesystem;
  const fs::path file =
      fs::temp_directory_path() / ("inertc-cli-maxiter-" + std::to_string(::getpid()) + ".json");
  const auto r = run_process(kExe + " --json '" + file.string() + "'",
                             with_options(inertc::test::arizona_text(), "MAXITER=1"));
  CHECK(r.exit_code == 1);
  const nlohmann::json j = nlohmann::json::parse(read_file(file));
  fs::remove(file);
  CHECK(j["adjustments"][0]["converged"] == false);
  CHECK(j["adjustments"][0]["iterations"] == 1);
}
