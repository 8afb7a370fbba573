// ESTIMATOR= in whole runs (run_deck, as the executable makes them): data/arizona.dat with one
// blunder planted by editing a card's text, adjusted with ESTIMATOR=DANISH, down-weights that
// reading below 0.1 and no other, prints section 13A after section 13, leaves the printed
// positions (section 6) those of least squares, and writes a JSON `robust` member with the
// listing's numbers. The schema validation of that member is json_schema_outputs'
// (tests/schema/test_json_outputs.sh makes the same deck).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "inertc/program/program.hpp"
#include "support/deck_edits.hpp"
#include "support/json_run.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

using RobustRun = inertc::test::JsonRun;

RobustRun robust_run(const std::string& text, const std::string& name) {
  return inertc::test::run_with_json(text, "robust-" + name);
}

// The card with sequence `sequence` (columns 1-6) with `metres` added to its elevation
// (columns 49-57 of a `*MK*` / `*UP*` card, printed with three decimals).
std::string with_elevation_blunder(const std::string& text, const std::string& sequence,
                                   double metres) {
  std::vector<std::string> lines = lines_of(text);
  int edited = 0;
  for (std::string& line : lines) {
    if (line.rfind(sequence, 0) != 0) continue;
    const double elevation = std::stod(line.substr(48, 9));
    char field[16];
    std::snprintf(field, sizeof field, "%9.3f", elevation + metres);
    line.replace(48, 9, field);
    ++edited;
  }
  REQUIRE(edited == 1);
  return joined(lines);
}

int line_starting(const std::string& text, const std::string& prefix) {
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(prefix, 0) == 0) return static_cast<int>(i + 1);
  return 0;
}

std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t a = text.find(from);
  const std::size_t b = text.find(to, a);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  return text.substr(a, b - a);
}

// Section 6 without the page headings (form feed, heading, rule), which carry page numbers.
std::string positions_of(const std::string& listing) {
  std::string out;
  for (const std::string& line :
       lines_of(between(listing, " 6. ADJUSTED POSITIONS", " 7. SYSTEM PARAMETERS")))
    if (line.find("INERTC") == std::string::npos && line.rfind("\f", 0) != 0 &&
        line.find("=====") == std::string::npos)
      out += line + '\n';
  return out;
}

// The start of a down-weighted reading's row in section 13A, from its JSON: line, sequence,
// leg, station, weight, T(q=3).
std::string fmt_row(const nlohmann::json& r) {
  char text[96];
  std::snprintf(text, sizeof text, "   %6d %6s %5d %5d %10.6f %11.3f", r.at("deck_line").get<int>(),
                r.at("sequence").get<std::string>().c_str(), r.at("leg").get<int>(),
                r.at("ssn").get<int>(), r.at("weight").get<double>(),
                r.at("statistic").get<double>());
  return text;
}

}  // namespace

TEST_CASE("ESTIMATOR=DANISH down-weights a reading planted in the card text, positions stay",
          "[robust][listing][json]") {
  // 15 m up on the *MK* card with sequence 590 (station 1004 in leg 2): some 30 MDB.
  const std::string planted = with_elevation_blunder(arizona_text(), "   590", 15.0);
  const std::string danish_deck = with_options(planted, "ESTIMATOR=DANISH");
  const int line = line_starting(danish_deck, "   590");
  REQUIRE(line > 0);
  const RobustRun lsq = robust_run(planted, "lsq");
  const RobustRun danish = robust_run(danish_deck, "danish");
  REQUIRE(lsq.status == 0);
  REQUIRE(danish.status == 0);

  // Least squares prints no 13A and no robust member; section 16 does not list it either (it
  // is part of section 13). Section 1 lists ESTIMATOR=LSQ as a default, as every option.
  CHECK(lsq.listing.find("13A.") == std::string::npos);
  CHECK(lsq.listing.find("ESTIMATOR  LSQ") != std::string::npos);
  CHECK_FALSE(lsq.json.at("adjustments").at(0).contains("robust"));
  CHECK(lsq.json.at("format_version") == "1.3");

  // The positions printed are least squares', with or without ESTIMATOR=.
  CHECK(positions_of(danish.listing) == positions_of(lsq.listing));
  CHECK(danish.json.at("adjustments").at(0).at("stations") ==
        lsq.json.at("adjustments").at(0).at("stations"));

  const nlohmann::json& robust = danish.json.at("adjustments").at(0).at("robust");
  CHECK(robust.at("estimator") == "DANISH");
  CHECK(robust.at("converged") == true);
  CHECK(robust.at("critical_q").get<double>() ==
        danish.json.at("adjustments").at(0).at("blunder_detection").at("critical_q").get<double>());
  int below = 0;
  bool found = false;
  for (const nlohmann::json& r : robust.at("readings")) {
    if (r.at("weight").get<double>() < 0.1) ++below;
    if (r.at("deck_line") != line) continue;
    found = true;
    CHECK(r.at("weight").get<double>() < 0.1);
    CHECK(r.at("sequence") == "590");
    CHECK(r.at("ssn") == 1004);
    CHECK(r.at("blunder_up_m").get<double>() == Approx(15.0).epsilon(0.02));
    CHECK(r.at("also_suspect") == true);  // the snooping names it too
  }
  CHECK(found);
  CHECK(below == 1);

  // Section 13A comes after section 13's body and before section 14, and prints the JSON's
  // numbers: each down-weighted reading's line, weight and T(q=3), and each iteration.
  const std::string section =
      between(danish.listing, "13A. ROBUST ESTIMATION AT THE READING (ESTIMATOR=DANISH)",
              "14. RELIABILITY OF THE READINGS");
  CHECK(danish.listing.find("13. BLUNDER DETECTION") < danish.listing.find("13A. ROBUST"));
  CHECK_THAT(section, Catch::Contains("THE DANISH METHOD"));
  CHECK_THAT(section, Catch::Contains("EXP(1 - T / C**2)"));
  CHECK_THAT(danish.listing, Catch::Contains("ESTIMATOR  DANISH"));
  for (const nlohmann::json& r : robust.at("readings")) {
    const std::string row = fmt_row(r);
    INFO(row);
    CHECK(section.find(row) != std::string::npos);
  }
  for (const nlohmann::json& it : robust.at("iterations")) {
    char text[96];
    std::snprintf(text, sizeof text, "   %9d %14d %16.6f %18.6f", it.at("number").get<int>(),
                  it.at("down_weighted").get<int>(), it.at("largest_change").get<double>(),
                  it.at("vtpv").get<double>());
    CHECK(section.find(text) != std::string::npos);
  }
}

TEST_CASE("ESTIMATOR=HUBER bounds the planted reading's weight without removing it",
          "[robust][json]") {
  const std::string deck =
      with_options(with_elevation_blunder(arizona_text(), "   590", 15.0), "ESTIMATOR=HUBER");
  const RobustRun huber = robust_run(deck, "huber");
  REQUIRE(huber.status == 0);
  const nlohmann::json& robust = huber.json.at("adjustments").at(0).at("robust");
  CHECK(robust.at("estimator") == "HUBER");
  const int line = line_starting(deck, "   590");
  bool found = false;
  for (const nlohmann::json& r : robust.at("readings"))
    if (r.at("deck_line") == line) {
      found = true;
      // c / sqrt(T) of its last test.
      CHECK(r.at("weight").get<double>() == Approx(std::sqrt(robust.at("critical_q").get<double>() /
                                                             r.at("statistic").get<double>()))
                                                .epsilon(1e-9));
    }
  CHECK(found);
  CHECK_THAT(huber.listing, Catch::Contains("MIN(1, C / SQRT(T))"));
}
