// The listings of the shipped Arizona decks, and the JSON of the study deck, against golden
// files made with SOURCE_DATE_EPOCH=0 (tests/regression/golden/README.md says how to remake
// them). Words must match; decimal numbers may differ in their last printed digit, so that
// another compiler's rounding noise does not fail the test while any change of layout, wording
// or result does. In the JSON, keys, their order, types, strings and integers must match, and
// numbers agree to 1e-9 relative (the JSON has every digit, the noise included).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/numeric_text.hpp"
#include "support/run_in_process.hpp"

using inertc::test::first_difference;
using inertc::test::json_request;
using inertc::test::printed_number;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;

namespace {

using inertc::test::kExe;

std::string shipped_deck(const std::string& name) {
  return read_file(std::string(INERTC_DATA_DIR) + "/" + name);
}

std::string golden(const std::string& name) {
  return read_file(std::string(INERTC_SOURCE_DIR) + "/tests/regression/golden/" + name);
}

std::string deck_path(const std::string& name) {
  std::string quoted = "'";  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on +
  quoted += INERTC_DATA_DIR;
  quoted += "/";
  quoted += name;
  quoted += "'";
  return quoted;
}

// The first place where two JSON values differ beyond rounding noise, as a JSON pointer and
// both values; empty when they agree.
std::string json_difference(const nlohmann::ordered_json& expected,
                            const nlohmann::ordered_json& actual, const std::string& where = "") {
  const auto both = [&] {
    return where + ": expected " + expected.dump() + ", found " + actual.dump();
  };
  if (expected.is_number_float() || actual.is_number_float()) {
    if (!expected.is_number() || !actual.is_number()) return both();
    const double e = expected.get<double>(), a = actual.get<double>();
    return std::abs(e - a) <= 1e-9 * std::max(std::abs(e), 1e-3) ? "" : both();
  }
  if (expected.type() != actual.type()) return both();
  if (expected.is_object()) {
    auto a = actual.begin();
    for (auto e = expected.begin(); e != expected.end(); ++e, ++a) {
      if (a == actual.end() || a.key() != e.key())
        return where + ": expected key \"" + e.key() + "\", found " +
               (a == actual.end() ? std::string("none") : "\"" + a.key() + "\"");
      if (std::string d = json_difference(e.value(), a.value(), where + "/" + e.key()); !d.empty())
        return d;
    }
    return a == actual.end() ? "" : where + ": unexpected key \"" + a.key() + "\"";
  }
  if (expected.is_array()) {
    if (expected.size() != actual.size())
      return where + ": expected " + std::to_string(expected.size()) + " elements, found " +
             std::to_string(actual.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
      if (std::string d = json_difference(expected[i], actual[i], where + "/" + std::to_string(i));
          !d.empty())
        return d;
    return "";
  }
  return expected == actual ? "" : both();
}

}  // namespace

TEST_CASE("The comparison tolerates last-digit noise, nothing more", "[golden]") {
  CHECK(printed_number("1001") == std::nullopt);  // integers compare as words
  CHECK(printed_number("0.1.0") == std::nullopt);
  REQUIRE(printed_number("-0.0395"));
  CHECK(printed_number("-0.0395")->unit == Approx(1e-4));
  CHECK(printed_number("5.569335E-05")->unit == Approx(1e-11));
  CHECK(printed_number("1E-03")->unit == Approx(1e-3));
  CHECK(first_difference("  A 0.0395 m\n", "  A 0.0396 m\n").empty());
  CHECK(first_difference("  A 0.0395 m\n", "  A 0.0394 m\n").empty());
  CHECK_FALSE(first_difference("  A 0.0395 m\n", "  A 0.0398 m\n").empty());
  CHECK_FALSE(first_difference("  A 1001 m\n", "  A 1002 m\n").empty());
  // Ratios 1:N: two units and a part in a million.
  CHECK(first_difference("  R 1:4807780541\n", "  R 1:4807780542\n").empty());
  CHECK(first_difference("  R 1:4807780541\n", "  R 1:4807783541\n").empty());
  CHECK_FALSE(first_difference("  R 1:4807780541\n", "  R 1:4807880541\n").empty());
  CHECK_FALSE(first_difference("  R 1:10070\n", "  R 1:10073\n").empty());
  CHECK(first_difference("  R 1:10070\n", "  R 1:10072\n").empty());
  CHECK_FALSE(first_difference("  A 0.0395 m\n", "  B 0.0395 m\n").empty());
  CHECK_FALSE(first_difference("  A 0.0395 m\n", "   A 0.0395 m\n").empty());  // alignment
  CHECK_FALSE(first_difference("A\nB\n", "A\n").empty());
  CHECK(first_difference("x 1.234567E-12\n", "x 1.234568E-12\n").empty());
  CHECK_FALSE(first_difference("x 1.234567E-12\n", "x 1.234567E-13\n").empty());
}

TEST_CASE("The Arizona listings match their golden files", "[golden]") {
  for (const char* name : {"arizona", "arizona-calibration", "arizona-study"}) {
    INFO(name);
    const auto r = run_in_process(shipped_deck(std::string(name) + ".dat"));
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(first_difference(golden(std::string(name) + ".lst"), r.out) == "");
  }
}

TEST_CASE("The JSON comparison tolerates rounding noise, nothing more", "[golden][json]") {
  using J = nlohmann::ordered_json;
  CHECK(json_difference(J::parse(R"({"a":1.0,"b":[1,"x"]})"),
                        J::parse(R"({"a":1.0000000000001,"b":[1,"x"]})")) == "");
  CHECK(json_difference(J::parse(R"({"a":1.0})"), J::parse(R"({"a":1.00001})")) != "");
  CHECK(json_difference(J::parse(R"({"a":1,"b":2})"), J::parse(R"({"b":2,"a":1})")) != "");
  CHECK(json_difference(J::parse(R"({"a":1})"), J::parse(R"({"a":1,"c":null})")) != "");
  CHECK(json_difference(J::parse(R"({"a":[1,2]})"), J::parse(R"({"a":[1]})")) != "");
  CHECK(json_difference(J::parse(R"({"a":"x"})"), J::parse(R"({"a":"y"})")) != "");
  CHECK(json_difference(J::parse(R"({"a":null})"), J::parse(R"({"a":0.0})")) != "");
}

TEST_CASE("The study deck's JSON matches its golden file", "[golden][json]") {
  namespace fs = std::filesystem;
  const fs::path file =
      fs::temp_directory_path() / ("inertc-golden-json-" + std::to_string(::getpid()) + ".json");
  const auto r = run_in_process(shipped_deck("arizona-study.dat"), json_request(file.string()));
  CHECK(r.exit_code == 0);
  const auto expected = nlohmann::ordered_json::parse(golden("arizona-study.json"));
  const auto actual = nlohmann::ordered_json::parse(read_file(file));
  fs::remove(file);
  CHECK(json_difference(expected, actual) == "");
}

TEST_CASE("Two runs of one deck give the same listing and JSON, byte for byte", "[golden][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("inertc-golden-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  const std::string c = (dir / "c.json").string();
  const std::string deck = shipped_deck("arizona.dat");
  const auto first = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --json '" + a + "'", deck);
  const auto second = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --json '" + b + "' " +
                                  deck_path("arizona.dat"));
  CHECK(first.exit_code == 0);
  CHECK(second.exit_code == 0);
  CHECK(first.out == second.out);
  CHECK(read_file(a) == read_file(b));
  // The other tests run decks in process (run_in_process.hpp): what they see is what the
  // executable writes, byte for byte.
  const auto third = run_in_process(deck, json_request(c));
  CHECK(third.exit_code == 0);
  CHECK(third.out == first.out);
  CHECK(third.err == first.err);
  CHECK(read_file(c) == read_file(a));
  fs::remove_all(dir);
}

TEST_CASE("The README's listing excerpt is a part of the Arizona listing", "[golden]") {
  const std::string readme = read_file(std::string(INERTC_SOURCE_DIR) + "/README.md");
  const auto open = readme.find("```text\n");
  REQUIRE(open != std::string::npos);
  const auto close = readme.find("```\n", open + 8);
  REQUIRE(close != std::string::npos);
  const auto r = run_in_process(shipped_deck("arizona.dat"));
  const std::vector<std::string> listing = inertc::test::lines_of(r.out);
  int checked = 0;
  for (const std::string& line :
       inertc::test::lines_of(readme.substr(open + 8, close - open - 8))) {
    if (line == "...") continue;  // the excerpt's elision
    INFO(line);
    CHECK(std::find(listing.begin(), listing.end(), line) != listing.end());
    ++checked;
  }
  CHECK(checked > 10);
}
