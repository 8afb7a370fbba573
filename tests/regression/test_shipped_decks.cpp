#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/version.hpp"
#include "support/run_process.hpp"

using inertc::test::read_file;
using inertc::test::run_process;

namespace {

struct Regeneration {
  std::string arguments;  ///< everything between the executable and --truth
  std::string truth;      ///< the truth file, relative to the source tree
  std::string deck;       ///< the deck file, relative to the source tree
};

/// The command lines of data/README.md's regeneration block, as a user would run them.
std::vector<Regeneration> readme_commands() {
  std::istringstream in(read_file(INERTC_DATA_DIR "/README.md"));
  const std::regex command(R"(^\./build/inertc-sim (.*) --truth (\S+) > (\S+)$)");
  std::vector<Regeneration> commands;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("<!-- regeneration") == 0) inside = true;
    if (line.find("<!-- /regeneration") == 0) inside = false;
    std::smatch m;
    if (inside && std::regex_match(line, m, command)) commands.push_back({m[1], m[2], m[3]});
  }
  return commands;
}

std::string sim(const std::string& arguments) {
  return "'" + std::string(INERTC_SIM_EXE) + "' " + arguments;
}

}  // namespace

TEST_CASE("The shipped decks regenerate byte for byte from data/README.md", "[simulator]") {
  namespace fs = std::filesystem;
  const auto commands = readme_commands();
  REQUIRE(commands.size() == 5);
  for (const auto& c : commands) {
    INFO(c.deck);
    const fs::path truth =
        fs::temp_directory_path() / ("inertc-regen-" + std::to_string(::getpid()) + ".truth.json");
    const auto r = run_process(sim(c.arguments + " --truth '" + truth.string() + "'"));
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(r.out == read_file(std::string(INERTC_SOURCE_DIR) + "/" + c.deck));
    CHECK(read_file(truth) == read_file(std::string(INERTC_SOURCE_DIR) + "/" + c.truth));
    fs::remove(truth);
  }
}

TEST_CASE("inertc-sim: same seed same deck, another seed another", "[simulator]") {
  const auto a = run_process(sim("--seed 5"));
  const auto b = run_process(sim("--seed 5"));
  const auto c = run_process(sim("--seed 6"));
  REQUIRE(a.exit_code == 0);
  CHECK(a.out == b.out);
  CHECK(a.out != c.out);
  // The deck starts with the command that regenerates it.
  CHECK(a.out.rfind("# inertc-sim --course arizona --truth-scheme DCA --noise 0.1 --seed 5 "
                    "--held free\n",
                    0) == 0);
}

TEST_CASE("inertc-sim: usage errors exit 64, --help and --version 0", "[simulator][cli]") {
  for (const std::string bad :
       {"--held some", "--course nevada", "--noise -1", "--seed x", "--scheme ABQ",
        "--truth-scheme DC", "--study ALL97", "--frobnicate", "stray"}) {
    INFO(bad);
    const auto r = run_process(sim(bad));
    CHECK(r.exit_code == 64);
    CHECK(r.out.empty());
    CHECK(!r.err.empty());
  }
  const auto help = run_process(sim("--help"));
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("--truth-scheme") != std::string::npos);
  const auto version = run_process(sim("--version"));
  CHECK(version.exit_code == 0);
  CHECK(version.out.find(INERTC_VERSION) != std::string::npos);
}

TEST_CASE("inertc-sim writes *AS* and *ST* when asked", "[simulator]") {
  const auto r = run_process(sim("--scheme BDA --study 'ALL96 FFF' --study DCADCACCA"));
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("*AS*BDA\n") != std::string::npos);
  CHECK(r.out.find("*ST*ALL96 FFF DCADCACCA\n") != std::string::npos);
  const auto plain = run_process(sim(""));
  CHECK(plain.out.find("*AS*") == std::string::npos);
  CHECK(plain.out.find("*ST*") == std::string::npos);
}

TEST_CASE("A shipped deck's comment line regenerates it", "[simulator]") {
  for (const std::string name :
       {"arizona.dat", "arizona-calibration.dat", "arizona-study.dat", "tutorial.dat"}) {
    INFO(name);
    const std::string deck = read_file(std::string(INERTC_DATA_DIR) + "/" + name);
    const std::string prefix = "# inertc-sim ";
    REQUIRE(deck.rfind(prefix, 0) == 0);
    const std::string arguments = deck.substr(prefix.size(), deck.find('\n') - prefix.size());
    const auto r = run_process(sim(arguments));
    REQUIRE(r.exit_code == 0);
    CHECK(r.out == deck);
  }
}
