// Numerical edges are reasoned messages or results, never a crash or an internal error.
// A deck whose observations fit exactly (V'PV = 0): the tutorial with every reading equal to
// its station's `*80*` position, so that each observed difference is the difference of the
// positions and every parameter of eq. 3.2 is 0. Its adjustment is fine (the chi-square test
// takes V'PV = 0); an allocation search, whose F-tests divide by the finest scheme's V'PV, says
// why it cannot run (exit 1) instead of aborting (SIGABRT from a worker thread) or reporting an
// internal error. --compare tables whose F statistic or V'PV overflow, --alpha nan, and the
// corner ALPHA0 = BETA0 = 0.5 of the B-method. Through the executable, so that a crash is an
// exit status, not a lost test run.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/deck_edits.hpp"
#include "support/run_process.hpp"

using inertc::test::after_scheme;
using inertc::test::has;
using inertc::test::is_record;
using inertc::test::joined;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_process;

namespace {

namespace fs = std::filesystem;
using inertc::test::kExe;

/// The tutorial with each `*UP*`/`*MK*` reading (columns 24-48, elevation 49-57) equal to its
/// station's `*80*` latitude, longitude (columns 45-69) and elevation (70-76).
std::string exact_fit_tutorial() {
  std::vector<std::string> lines =
      lines_of(read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat"));
  std::map<std::string, std::pair<std::string, double>> position;  // SSN -> angles, elevation
  for (const std::string& line : lines)
    if (is_record(line, "*80*"))
      position[line.substr(10, 4)] = {line.substr(44, 25), std::stod(line.substr(69, 7))};
  int readings = 0;
  for (std::string& line : lines) {
    if (!is_record(line, "*UP*") && !is_record(line, "*MK*")) continue;
    line.resize(std::max<std::size_t>(line.size(), 80), ' ');
    const auto& [angles, elevation] = position.at(line.substr(10, 4));
    char field[16];
    std::snprintf(field, sizeof field, "%9.3f", elevation);
    line.replace(23, 25, angles);
    line.replace(48, 9, field);
    ++readings;
  }
  REQUIRE(readings > 20);
  return joined(lines);
}

struct DeckFile {
  fs::path path;
  explicit DeckFile(const std::string& text, const std::string& name) {
    path = fs::temp_directory_path() / ("inertc-exact-fit-" + name + ".dat");
    std::ofstream(path, std::ios::binary) << text;
  }
  ~DeckFile() { fs::remove(path); }
  [[nodiscard]] std::string q() const { return std::string("'") + path.string() + "'"; }
};

void fails_with_reason(const inertc::test::ProcessResult& r) {
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, "inertc: the observations fit exactly (V'PV = 0"));
  CHECK(has(r.err, "no F-test is possible"));
  CHECK_FALSE(has(r.err, "internal error"));
  CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("An exact-fit deck adjusts; its allocation search says why it cannot run",
          "[numerical]") {
  const std::string deck = exact_fit_tutorial();
  {
    // The deck itself: V'PV 0 and exit 0 (the readings are the positions).
    const DeckFile file(deck, "plain");
    const auto r = run_process(kExe + " " + file.q());
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(has(r.out, "   VTPV                                              0.000000"));
  }
  for (const std::string mode : {"EXHAUSTIVE", "SEARCH"}) {
    INFO(mode);
    const DeckFile file(after_scheme(deck, {"      *ST*" + mode}), mode);
    fails_with_reason(run_process(kExe + " " + file.q()));
  }
  const DeckFile file(deck, "shard");
  fails_with_reason(run_process(kExe + " --shard 1/1000 " + file.q()));
}

namespace {

/// `inertc --compare` on a table written to a scratch file.
inertc::test::ProcessResult compare(const std::string& table, const std::string& options = {}) {
  const DeckFile file(table, "table");
  return run_process(kExe + " --compare " + file.q() + options);
}

}  // namespace

TEST_CASE("inertc --compare: an infinite F statistic rejects, an overflowing V'PV is a table error",
          "[numerical]") {
  // F = (1e300 / 10) / (1e-300 / 10) overflows: FFF fits infinitely worse than AAA, rejected.
  const auto infinite = compare("AAA 10 1e-300 1e-301\nFFF 20 1e300 5e298\n");
  INFO(infinite.err);
  CHECK(infinite.exit_code == 0);
  CHECK_FALSE(has(infinite.err, "internal error"));
  CHECK(has(infinite.out, "FFF"));
  // DF x variance = 10 x 1e308 is above the largest double.
  const auto overflow = compare("AAA 10 1e308\nFFF 20 1e308\n");
  CHECK(overflow.exit_code == 2);
  CHECK(has(overflow.err, ": line 1, column 8: "));
  CHECK(has(overflow.err, "V'PV = DF x the variance of unit weight overflows"));
  CHECK_FALSE(has(overflow.err, "internal error"));
}

TEST_CASE("inertc --alpha nan is a usage error", "[numerical]") {
  for (const std::string value : {"nan", "NaN", "-nan"}) {
    INFO(value);
    const auto r = run_process(kExe + " --compare '" + INERTC_TEST_DATA_DIR +
                               "/appendix1.txt' --alpha " + value);
    CHECK(r.exit_code == 64);
    CHECK(has(r.err, "--alpha: expected a number from 1e-09 to 0.5, found"));
    CHECK_FALSE(has(r.err, "internal error"));
  }
}

TEST_CASE("ALPHA0=0.5 BETA0=0.5, both inside their ranges, adjust", "[numerical]") {
  const std::string deck =
      inertc::test::with_options(read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat"),
                                 "ALPHA0=0.5 BETA0=0.5 SNOOPLEVEL=READING");
  const DeckFile file(deck, "b-method");
  const auto r = run_process(kExe + " " + file.q());
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_FALSE(has(r.err, "internal error"));
  // lambda0 = (z(1 - 0.5/2) + z(0.5))^2 = 0.6744897501960817^2 (normal quantiles), the
  // B-method's per reading (the family-wise level of the default takes lambda0 from ALPHAF).
  CHECK(has(r.out, "LAMBDA0 = 0.4549"));
}

TEST_CASE("VCE on an exact-fit deck says the observations fit exactly", "[numerical]") {
  // It used to call every station's latitude and longitude undetermined: a group variance of
  // 0 made the next adjustment's weights infinite.
  for (const std::string grouping : {"COMPONENT", "DIRECTION", "RUN"}) {
    INFO(grouping);
    const DeckFile file(inertc::test::with_options(exact_fit_tutorial(), "VCE=" + grouping), "vce");
    const auto r = run_process(kExe + " " + file.q());
    CHECK(r.exit_code == 1);
    CHECK(has(r.err, "inertc: the observations fit exactly (V'PV = 0 in the group \"latitude"));
    CHECK(has(r.err, "no variance component can be estimated"));
    CHECK_FALSE(has(r.err, "is not determined by the observations"));
    CHECK(r.out.empty());
  }
}

TEST_CASE("inertc --shard with more slices than the 6^9 allocations is a usage error",
          "[numerical]") {
  const std::string deck = std::string(" '") + INERTC_DATA_DIR + "/tutorial.dat'";
  const auto r = run_process(kExe + " --shard 1/10077697" + deck);
  CHECK(r.exit_code == 64);
  CHECK(has(r.err, "--shard: expected K/N with 1 <= K <= N <= 10077696"));
  CHECK(r.out.empty());
}
