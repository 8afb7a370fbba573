// run_invocation and run_deck in process: a command line parsed and run without a process gives
// what the library gives for the same request, and a run leaves its caller's OpenMP setting as it
// found it (configure_process is main's, once; run_deck holds one solver thread for its own run).
#include <omp.h>

#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <variant>

#include "inertc/program/invocation.hpp"
#include "support/run_in_process.hpp"
#include "support/run_process.hpp"

namespace {

std::string tutorial_deck() {
  return inertc::test::read_file(std::string(INERTC_DATA_DIR) + "/tutorial.dat");
}

}  // namespace

TEST_CASE("run_invocation runs a parsed command line as run_deck runs its request",
          "[invocation]") {
  inertc::Environment env;
  env.variables.emplace("SOURCE_DATE_EPOCH", "0");
  const auto parsed = inertc::parse_command_line({"inertc", "--check", "-"}, env);
  REQUIRE(std::holds_alternative<inertc::Invocation>(parsed));
  std::istringstream in(tutorial_deck());
  std::ostringstream out, err;
  const int status = inertc::run_invocation(std::get<inertc::Invocation>(parsed), in, out, err);
  inertc::AdjustmentRequest check;
  check.check_only = true;
  const auto expected = inertc::test::run_in_process(tutorial_deck(), check);
  CHECK(status == 0);
  CHECK(out.str() == expected.out);
  CHECK(err.str() == expected.err);
}

TEST_CASE("run_deck leaves its caller's OpenMP thread setting as it was, and does not depend on it",
          "[invocation]") {
  // The study deck's V'PV moved in its 13th digit, and some 15,000 JSON lines with it, when
  // run_deck's solver ran on two OpenMP threads (README: speed, memory and threads).
  const std::string deck =
      inertc::test::read_file(std::string(INERTC_DATA_DIR) + "/arizona-study.dat");
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = inertc::test::run_in_process(deck, inertc::test::json_request("-"));
  omp_set_num_threads(2);
  const auto two = inertc::test::run_in_process(deck, inertc::test::json_request("-"));
  CHECK(omp_get_max_threads() == 2);
  omp_set_num_threads(before);
  CHECK(two.exit_code == 0);
  CHECK(two.out == one.out);  // the JSON, byte for byte
}
