// The manual pages (docs/man) against the programs' own --help: every option a program offers
// is documented in its page, so that the installed documentation cannot fall behind.
#include <catch2/catch.hpp>
#include <regex>
#include <set>
#include <string>

#include "support/run_process.hpp"

using inertc::test::read_file;
using inertc::test::run_process;

namespace {

/// The long options (`--name`) that `--help` lists at the start of its lines.
std::set<std::string> help_options(const std::string& help) {
  std::set<std::string> options;
  const std::regex option(R"(^\s+(?:-\w,\s*)?(--[a-z][a-z0-9-]*))");
  std::size_t start = 0;
  while (start < help.size()) {
    std::size_t end = help.find('\n', start);
    if (end == std::string::npos) end = help.size();
    const std::string line = help.substr(start, end - start);
    std::smatch m;
    if (std::regex_search(line, m, option)) options.insert(m[1]);
    start = end + 1;
  }
  return options;
}

/// `--an-option` as roff writes it: every '-' escaped (`\-\-an\-option`).
std::string roff(const std::string& option) {
  std::string out;
  for (const char c : option) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

void check_page(const std::string& command, const std::string& page) {
  const auto help = run_process(command + " --help");
  REQUIRE(help.exit_code == 0);
  const std::set<std::string> options = help_options(help.out);
  CHECK(options.size() > 5);
  CHECK(options.count("--help") == 1);
  const std::string text = read_file(std::string(INERTC_SOURCE_DIR) + "/docs/man/" + page);
  for (const std::string& option : options) {
    INFO(page << " documents " << option);
    CHECK(text.find(roff(option)) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("inertc(1) documents every option of inertc --help", "[man]") {
  check_page(inertc::test::kInertcCommand, "inertc.1");
}

TEST_CASE("inertc-sim(1) documents every option of inertc-sim --help", "[man]") {
  check_page(std::string("'") + INERTC_SIM_EXE + "'", "inertc-sim.1");
}
