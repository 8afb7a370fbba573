// The listings of the shipped Arizona decks against golden files made with SOURCE_DATE_EPOCH=0
// (tests/regression/golden/README.md says how to remake them). Words must match; decimal
// numbers may differ in their last printed digit, so that another compiler's rounding noise
// does not fail the test while any change of layout, wording or result does.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "support/numeric_text.hpp"
#include "support/run_process.hpp"

using inertc::test::first_difference;
using inertc::test::printed_number;
using inertc::test::read_file;
using inertc::test::run_process;

namespace {

const std::string& kExe = inertc::test::kInertcCommand;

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
  CHECK_FALSE(first_difference("  A 0.0395 m\n", "  B 0.0395 m\n").empty());
  CHECK_FALSE(first_difference("  A 0.0395 m\n", "   A 0.0395 m\n").empty());  // alignment
  CHECK_FALSE(first_difference("A\nB\n", "A\n").empty());
  CHECK(first_difference("x 1.234567E-12\n", "x 1.234568E-12\n").empty());
  CHECK_FALSE(first_difference("x 1.234567E-12\n", "x 1.234567E-13\n").empty());
}

TEST_CASE("The Arizona listings match their golden files", "[golden][cli]") {
  for (const char* name : {"arizona", "arizona-calibration"}) {
    INFO(name);
    const auto r =
        run_process("SOURCE_DATE_EPOCH=0 " + kExe + " " + deck_path(std::string(name) + ".dat"));
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(first_difference(golden(std::string(name) + ".lst"), r.out) == "");
  }
}

TEST_CASE("Two runs of one deck give the same listing and JSON, byte for byte", "[golden][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("inertc-golden-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  const std::string deck = read_file(std::string(INERTC_DATA_DIR) + "/arizona.dat");
  const auto first = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --json '" + a + "'", deck);
  const auto second = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --json '" + b + "' " +
                                  deck_path("arizona.dat"));
  CHECK(first.exit_code == 0);
  CHECK(second.exit_code == 0);
  CHECK(first.out == second.out);
  CHECK(read_file(a) == read_file(b));
  fs::remove_all(dir);
}

TEST_CASE("The README's listing excerpt is a part of the Arizona listing", "[golden]") {
  const std::string readme = read_file(std::string(INERTC_SOURCE_DIR) + "/README.md");
  const auto open = readme.find("```text\n");
  REQUIRE(open != std::string::npos);
  const auto close = readme.find("```\n", open + 8);
  REQUIRE(close != std::string::npos);
  const auto r = run_process("SOURCE_DATE_EPOCH=0 " + kExe + " " + deck_path("arizona.dat"));
  const std::vector<std::string> listing = inertc::test::split_lines(r.out);
  int checked = 0;
  for (const std::string& line :
       inertc::test::split_lines(readme.substr(open + 8, close - open - 8))) {
    if (line == "...") continue;  // the excerpt's elision
    INFO(line);
    CHECK(std::find(listing.begin(), listing.end(), line) != listing.end());
    ++checked;
  }
  CHECK(checked > 10);
}
