// parse_sim_command_line (sim_command_line.hpp) in process: what inertc-sim's options put in the
// simulation, the usage outcomes it returns instead of printing them, and the command line it
// writes back into the deck. The executable's behaviour is
// tests/regression/test_sim_arguments.cpp's.
#include <catch2/catch.hpp>
#include <string>
#include <variant>
#include <vector>

#include "inertc/deck/version.hpp"
#include "inertc/simulator/sim_command_line.hpp"

namespace {

std::variant<inertc::SimInvocation, inertc::UsageOutcome> parse_sim(std::vector<std::string> args) {
  args.insert(args.begin(), "inertc-sim");
  return inertc::parse_sim_command_line(args);
}

inertc::SimInvocation sim_run_of(const std::vector<std::string>& args) {
  auto parsed = parse_sim(args);
  if (const auto* outcome = std::get_if<inertc::UsageOutcome>(&parsed))
    FAIL("a usage outcome, exit " << outcome->exit_status << ": " << outcome->err);
  return std::get<inertc::SimInvocation>(std::move(parsed));
}

inertc::UsageOutcome sim_usage_of(const std::vector<std::string>& args) {
  auto parsed = parse_sim(args);
  if (!std::holds_alternative<inertc::UsageOutcome>(parsed)) FAIL("parsed as a simulation");
  return std::get<inertc::UsageOutcome>(std::move(parsed));
}

}  // namespace

TEST_CASE("parse_sim_command_line: the options as a simulation, and its canonical command",
          "[sim_command_line]") {
  const inertc::SimInvocation grid =
      sim_run_of({"--course", "grid", "--lines", "12", "--seed", "5", "--noise", "0.2"});
  CHECK(grid.options.course == "grid");
  CHECK(grid.options.grid_lines == 12);
  CHECK(grid.options.seed == 5);
  CHECK(grid.options.noise == 0.2);
  CHECK(grid.options.held == inertc::HeldMode::Free);
  CHECK(grid.truth_file.empty());
  // Every option explicit, the defaults among them (DCA, free), the grid's lines after them.
  CHECK(inertc::canonical_command(grid) ==
        "inertc-sim --course grid --truth-scheme DCA --noise 0.2 --seed 5 --held free --lines 12");

  const inertc::SimInvocation planted = sim_run_of(
      {"--held", "all", "--blunder", "1:1:0,0,1", "--wrong-ssn", "2:3:4040", "--truth", "t.json"});
  CHECK(planted.options.held == inertc::HeldMode::All);
  CHECK(planted.blunders.size() == 1);
  CHECK(planted.wrong_stations.size() == 1);
  CHECK(planted.plants == std::vector<std::string>{"--blunder 1:1:0,0,1", "--wrong-ssn 2:3:4040"});
  CHECK(planted.truth_file == "t.json");
}

TEST_CASE("parse_sim_command_line: help, version and usage errors as values",
          "[sim_command_line]") {
  const inertc::UsageOutcome help = sim_usage_of({"--help"});
  CHECK(help.exit_status == 0);
  CHECK(help.out.find("Usage: inertc-sim") != std::string::npos);
  CHECK(help.err.empty());
  const inertc::UsageOutcome version = sim_usage_of({"--version"});
  CHECK(version.exit_status == 0);
  CHECK(version.out == std::string("inertc-sim ") + INERTC_VERSION + "\n");

  const std::string hint = "\nRun 'inertc-sim --help' for the options.\n";
  const inertc::UsageOutcome truth = sim_usage_of({"--truth", "-"});
  CHECK(truth.exit_status == 64);
  CHECK(truth.out.empty());
  CHECK(truth.err ==
        "inertc-sim: --truth -: the deck goes to standard output; give the truth a FILE" + hint);
  const inertc::UsageOutcome seed = sim_usage_of({"--seed", "-1"});
  CHECK(seed.exit_status == 64);
  CHECK(seed.err ==
        "inertc-sim: --seed: expected a whole number from 0 to "
        "18446744073709551615, found -1" +
            hint);
  CHECK(sim_usage_of({"--seed"}).err ==
        "inertc-sim: --seed: expected UINT after it, found none" + hint);
  const inertc::UsageOutcome blunder = sim_usage_of({"--blunder", "1:1"});
  CHECK(blunder.exit_status == 64);
  CHECK(blunder.err.rfind("inertc-sim: ", 0) == 0);
}
