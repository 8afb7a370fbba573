// Numerical edges are reasoned messages or results, never a crash or an internal error.
// A deck whose observations fit exactly (V'PV = 0): the tutorial with every reading equal to
// its station's `*80*` position, so that each observed difference is the difference of the
// positions and every parameter of eq. 3.2 is 0. Its adjustment is fine (the chi-square test
// takes V'PV = 0); an allocation search, whose F-tests divide by the finest scheme's V'PV, says
// why it cannot run (exit 1) instead of aborting (SIGABRT from a worker thread) or reporting an
// internal error. Through the executable, so that a crash is an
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
using inertc::test::is_record;
using inertc::test::joined;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_process;

namespace {

namespace fs = std::filesystem;
const std::string& kExe = inertc::test::kInertcCommand;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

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
          "[exact-fit]") {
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
