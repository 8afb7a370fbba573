// parse_command_line (invocation.hpp) on argument lists and environments, in process: what each
// option of `inertc --help` puts in the invocation, the values the README's option table gives
// (its defaults among them), and the usage errors it names (exit 64). The executable's own
// behaviour, the same texts on its streams, is tests/regression/test_cli*.cpp's.
#include <catch2/catch.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "inertc/deck/version.hpp"
#include "inertc/program/invocation.hpp"

namespace {

using inertc::Environment;
using inertc::Invocation;
using inertc::RunMode;
using inertc::UsageOutcome;

// A shell's environment without any of the variables inertc reads, at noon of 2 January 1970.
Environment quiet_environment() {
  Environment env;
  env.now_utc_seconds = 129600;
  return env;
}

std::variant<Invocation, UsageOutcome> parse(std::vector<std::string> args,
                                             const Environment& env = quiet_environment()) {
  args.insert(args.begin(), "inertc");
  return inertc::parse_command_line(args, env);
}

Invocation run_of(const std::vector<std::string>& args,
                  const Environment& env = quiet_environment()) {
  auto parsed = parse(args, env);
  if (const auto* outcome = std::get_if<UsageOutcome>(&parsed))
    FAIL("a usage outcome, exit " << outcome->exit_status << ": " << outcome->err);
  return std::get<Invocation>(std::move(parsed));
}

UsageOutcome usage_of(const std::vector<std::string>& args,
                      const Environment& env = quiet_environment()) {
  auto parsed = parse(args, env);
  if (!std::holds_alternative<UsageOutcome>(parsed)) FAIL("parsed as a run");
  return std::get<UsageOutcome>(std::move(parsed));
}

const std::string kHint = "\nRun 'inertc --help' for the options.\n";

// A usage error: exit 64, nothing for standard output, a message that starts with the program's
// name and names `option`.
void require_usage_error(const std::vector<std::string>& args, const std::string& option,
                         const Environment& env = quiet_environment()) {
  INFO("inertc " << [&] {
    std::string line;
    for (const auto& a : args) line += a + ' ';
    return line;
  }());
  const UsageOutcome outcome = usage_of(args, env);
  CHECK(outcome.exit_status == 64);
  CHECK(outcome.out.empty());
  CHECK(outcome.err.rfind("inertc: ", 0) == 0);
  CHECK(outcome.err.find(option) != std::string::npos);
  CHECK(outcome.err.back() == '\n');
}

// The options `inertc --help` lists, each by its long name (the first on its line).
std::set<std::string> options_of_help() {
  const UsageOutcome help = usage_of({"--help"});
  std::set<std::string> options;
  const std::regex option_line(R"(^\s+(?:-[a-zA-Z],)?(--[a-z-]+))");
  std::istringstream lines(help.out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, option_line)) options.insert(match[1]);
  }
  return options;
}

}  // namespace

TEST_CASE("parse_command_line: every option of --help, with the values the README gives",
          "[invocation]") {
  std::set<std::string> covered;
  const auto cover = [&covered](const std::string& option) { covered.insert(option); };

  SECTION("no arguments: the deck on standard input, adjusted, with the README's defaults") {
    const Invocation run = run_of({});
    CHECK(run.mode == RunMode::Deck);
    CHECK(run.deck_path.empty());
    CHECK_FALSE(run.request.check_only);
    CHECK(run.request.json_path.empty());
    CHECK(run.request.plots.dir.empty());
    CHECK(run.request.plots.gnuplot == "gnuplot");  // default: gnuplot (on PATH)
    CHECK_FALSE(run.request.plan.has_value());
    CHECK(run.request.shards == 0);
    CHECK(run.request.threads == 1u);  // no --threads, no OMP_NUM_THREADS, processors unknown
    CHECK_FALSE(run.progress);         // standard error is no terminal here
    CHECK(run.when.utc_seconds == 129600);
    CHECK_FALSE(run.when.reproducible);
  }
  SECTION("DECK, and - for standard input") {
    CHECK(run_of({"deck.dat"}).deck_path == "deck.dat");
    CHECK(run_of({"-"}).deck_path.empty());
  }
  cover("--check");
  CHECK(run_of({"--check", "deck.dat"}).request.check_only);
  cover("--json");
  CHECK(run_of({"--json", "out.json", "deck.dat"}).request.json_path == "out.json");
  cover("--crs");
  CHECK(run_of({"--crs", "EPSG:26912", "deck.dat"}).request.crs == "EPSG:26912");
  cover("--bluebook");
  CHECK(run_of({"--bluebook", "b.txt", "d"}).request.exports.bluebook_path == "b.txt");
  cover("--geojson");
  CHECK(run_of({"--geojson", "g.json", "d"}).request.exports.geojson_path == "g.json");
  cover("--kml");
  CHECK(run_of({"--kml", "k.kml", "d"}).request.exports.kml_path == "k.kml");
  cover("--csv");
  CHECK(run_of({"--csv", "s.csv", "d"}).request.exports.csv_path == "s.csv");
  cover("--html");
  CHECK(run_of({"--html", "p.html", "d"}).request.exports.html_path == "p.html");
  cover("--plots");
  CHECK(run_of({"--plots", "figures", "d"}).request.plots.dir == "figures");
  cover("--gnuplot");
  SECTION("--gnuplot names the program of --plots; without --plots it is a usage error") {
    CHECK(run_of({"--plots", "f", "--gnuplot", "/opt/gp", "d"}).request.plots.gnuplot == "/opt/gp");
    require_usage_error({"--gnuplot", "/opt/gp", "d"}, "--gnuplot");
  }
  cover("--compare");
  SECTION("--compare TABLE...: the tables, no deck") {
    const Invocation run = run_of({"--compare", "a.txt", "b.txt"});
    CHECK(run.mode == RunMode::Compare);
    CHECK(run.tables == std::vector<std::string>{"a.txt", "b.txt"});
    CHECK(run.alpha == 0.05);  // the README's default
    require_usage_error({"deck.dat", "--compare", "a.txt"}, "--compare");
    require_usage_error({"--compare", "a.txt", "--csv", "s.csv"}, "--csv");
    CHECK(run_of({"--compare", "a.txt", "--json", "j"}).request.json_path == "j");
  }
  cover("--alpha");
  SECTION("--alpha A: with --compare only, from 1e-9 to 0.5") {
    CHECK(run_of({"--compare", "t", "--alpha", "0.01"}).alpha == 0.01);
    CHECK(run_of({"--compare", "t", "--alpha", "1e-9"}).alpha == 1e-9);
    CHECK(run_of({"--compare", "t", "--alpha", "0.5"}).alpha == 0.5);
    require_usage_error({"--compare", "t", "--alpha", "0.6"}, "--alpha");
    require_usage_error({"--compare", "t", "--alpha", "nan"}, "--alpha");
    require_usage_error({"--alpha", "0.01", "deck.dat"}, "--alpha");
  }
  cover("--shard");
  SECTION("--shard 3/8: the third of eight slices") {
    const Invocation run = run_of({"--shard", "3/8", "deck.dat"});
    CHECK(run.request.shard == 3);
    CHECK(run.request.shards == 8);
    require_usage_error({"--shard", "3/8", "--json", "j", "deck.dat"}, "--json");
  }
  cover("--plan");
  cover("--simulate");
  cover("--errors");
  cover("--seed");
  SECTION("--plan, alone and with --simulate K, --errors, --seed") {
    const Invocation alone = run_of({"--plan", "d"});
    REQUIRE(alone.request.plan.has_value());
    CHECK(alone.request.plan->simulations == 0);
    CHECK(alone.request.plan->errors.name == "ideal");  // the default
    CHECK(alone.request.plan->seed == 1);               // the default
    const Invocation flown =
        run_of({"--plan", "--simulate", "20", "--errors", "thesis", "--seed", "7", "d"});
    REQUIRE(flown.request.plan.has_value());
    CHECK(flown.request.plan->simulations == 20);
    CHECK(flown.request.plan->errors.name == "thesis");
    CHECK(flown.request.plan->seed == 7);
    require_usage_error({"--simulate", "20", "d"}, "--plan");
    require_usage_error({"--plan", "--check", "d"}, "--check");
    require_usage_error({"--plan", "--errors", "wild", "d"}, "--errors");
  }
  cover("--threads");
  SECTION("--threads N, else OMP_NUM_THREADS, else the processors: one count for the pools") {
    Environment env = quiet_environment();
    env.processors = 7;
    CHECK(run_of({"d"}, env).request.threads == 7u);
    env.variables["OMP_NUM_THREADS"] = "5,2";  // the outer team's: the first number
    CHECK(run_of({"d"}, env).request.threads == 5u);
    CHECK(run_of({"--threads", "3", "d"}, env).request.threads == 3u);
    env.variables["OMP_NUM_THREADS"] = "many";  // not a count: the processors
    CHECK(run_of({"d"}, env).request.threads == 7u);
    require_usage_error({"--threads", "0", "d"}, "--threads");
  }
  cover("--progress");
  cover("--quiet");
  SECTION("--progress and --quiet, and the terminal's default between them") {
    Environment terminal = quiet_environment();
    terminal.standard_error_is_terminal = true;
    CHECK(run_of({"--progress", "d"}).progress);
    CHECK(run_of({"d"}, terminal).progress);
    CHECK_FALSE(run_of({"--quiet", "d"}, terminal).progress);
    const UsageOutcome both = usage_of({"--progress", "--quiet", "d"});
    CHECK(both.exit_status == 64);
    CHECK(both.err == "inertc: --progress shows the phases, --quiet hides them: give one" + kHint);
  }
  cover("--help");
  SECTION("--help: the options and the exit statuses on standard output, exit 0") {
    const UsageOutcome help = usage_of({"--help"});
    CHECK(help.exit_status == 0);
    CHECK(help.err.empty());
    CHECK(help.out.find("Usage: inertc") != std::string::npos);
    CHECK(help.out.find("Exit status: 0 success") != std::string::npos);
  }
  cover("--version");
  SECTION("--version: inertc and its version, exit 0") {
    const UsageOutcome version = usage_of({"--version"});
    CHECK(version.exit_status == 0);
    CHECK(version.out == std::string("inertc ") + INERTC_VERSION + "\n");
    CHECK(version.err.empty());
  }
  SECTION("an unknown option is named with the nearest known one") {
    const UsageOutcome outcome = usage_of({"--jsno", "x", "d"});
    CHECK(outcome.exit_status == 64);
    CHECK(outcome.err.find("--jsno") != std::string::npos);
    CHECK(outcome.err.find("--json") != std::string::npos);
  }
  SECTION("two outputs on standard output") {
    require_usage_error({"--json", "-", "--csv", "-", "d"}, "--csv -");
  }

  // Every option the help lists is one of those above.
  const std::set<std::string> listed = options_of_help();
  CHECK(listed.size() == 22);  // the rows of the README's option table
  for (const std::string& option : listed) {
    INFO(option);
    CHECK(covered.count(option) == 1);
  }
}

TEST_CASE("parse_command_line: --shard K/N, and each malformed K/N named as found",
          "[invocation]") {
  // 6^9 = 10,077,696 allocations: N may be as large, not larger.
  const std::string expected =
      "inertc: --shard: expected K/N with 1 <= K <= N <= 10077696 (6^9, the allocations "
      "screened), found ";
  for (const std::string bad :
       {"0/8", "9/8", "3/0", "3/x", "3", "/8", "3/8/2", "-1/8", "3/8x", "1/10077697", ""}) {
    INFO("--shard '" << bad << "'");
    const UsageOutcome outcome = usage_of({"--shard", bad, "deck.dat"});
    CHECK(outcome.exit_status == 64);
    CHECK(outcome.out.empty());
    CHECK(outcome.err == expected + "\"" + bad + "\"\n");
  }
  SECTION("missing: the option without its value, named by what --help shows") {
    const UsageOutcome outcome = usage_of({"deck.dat", "--shard"});
    CHECK(outcome.exit_status == 64);
    CHECK(outcome.err == "inertc: --shard: expected K/N after it, found none" + kHint);
    CHECK(usage_of({"--json"}).err == "inertc: --json: expected FILE after it, found none" + kHint);
  }
  SECTION("parse_shard, the pure part") {
    CHECK(inertc::parse_shard("3/8") == std::pair{3, 8});
    CHECK(inertc::parse_shard("1/1") == std::pair{1, 1});
    CHECK(inertc::parse_shard("10077696/10077696") == std::pair{10077696, 10077696});
    CHECK_THROWS_AS(inertc::parse_shard("8/3"), std::invalid_argument);
  }
}

TEST_CASE("parse_command_line: what the environment adds", "[invocation]") {
  SECTION("PATH and INERTC_GNUPLOT: where --plots finds its gnuplot") {
    Environment env = quiet_environment();
    env.variables["PATH"] = "/opt/bin:/usr/bin";
    env.variables["INERTC_GNUPLOT"] = "gnuplot5";
    const Invocation run = run_of({"--plots", "f", "d"}, env);
    CHECK(run.request.plots.search_path == "/opt/bin:/usr/bin");
    CHECK(run.request.plots.gnuplot == "gnuplot5");
    // --gnuplot over $INERTC_GNUPLOT
    CHECK(run_of({"--plots", "f", "--gnuplot", "gp", "d"}, env).request.plots.gnuplot == "gp");
  }
  SECTION("INERTC_GNUPLOT_TIMEOUT: seconds > 0 up to 1e6, an error only with --plots") {
    Environment env = quiet_environment();
    env.variables["INERTC_GNUPLOT_TIMEOUT"] = "30";
    CHECK(run_of({"--plots", "f", "d"}, env).request.plots.timeout_seconds == 30.0);
    for (const std::string bad : {"soon", "0", "-5", "2e6", "30s"}) {
      INFO("INERTC_GNUPLOT_TIMEOUT=" << bad);
      env.variables["INERTC_GNUPLOT_TIMEOUT"] = bad;
      CHECK_NOTHROW(run_of({"d"}, env));
      const UsageOutcome outcome = usage_of({"--plots", "f", "d"}, env);
      CHECK(outcome.exit_status == 64);
      CHECK(outcome.err.rfind("inertc: INERTC_GNUPLOT_TIMEOUT: ", 0) == 0);
      CHECK(outcome.err.find("found \"" + bad + "\"") != std::string::npos);
    }
  }
  SECTION("SOURCE_DATE_EPOCH: the page headings' time, and a reproducible run") {
    Environment env = quiet_environment();
    env.variables["SOURCE_DATE_EPOCH"] = "0";
    const Invocation epoch = run_of({"d"}, env);
    CHECK(epoch.when.utc_seconds == 0);
    CHECK(epoch.when.reproducible);
    env.variables["SOURCE_DATE_EPOCH"] = "1700000000";
    CHECK(run_of({"d"}, env).when.utc_seconds == 1700000000);
    for (const std::string bad : {"-1", "yesterday", "", "12 "}) {
      INFO("SOURCE_DATE_EPOCH='" << bad << "'");
      env.variables["SOURCE_DATE_EPOCH"] = bad;
      const UsageOutcome outcome = usage_of({"d"}, env);
      CHECK(outcome.exit_status == 64);
      CHECK(outcome.err ==
            "inertc: SOURCE_DATE_EPOCH must be a non-negative integer number of seconds, found "
            "\"" +
                bad + "\"\n");
    }
  }
}
