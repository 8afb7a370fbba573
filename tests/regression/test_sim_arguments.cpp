// inertc-sim validates every numeric argument before it simulates: NaN, infinities, huge and
// negative values are a usage error (exit 64) naming the option and what it expects, with no
// deck written. They used to pass CLI11's range checks (NaN fails every comparison) and fail
// later in the deck writer ("'-149325896090775808' does not fit columns 24-34", exit 1), or,
// for --seed -1, simulate with the seed 2^64 - 1 (exit 0). One case per kind of bad value.
#include <catch2/catch.hpp>
#include <string>

#include "support/run_process.hpp"

using inertc::test::has;
using inertc::test::run_process;

namespace {

void usage_error(const std::string& options, const std::string& message) {
  INFO(options);
  const auto r = run_process(std::string("'") + INERTC_SIM_EXE + "' --course tutorial " + options);
  INFO(r.err);
  CHECK(r.exit_code == 64);
  CHECK(has(r.err, message));
  CHECK_FALSE(has(r.err, "does not fit columns"));
  CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("inertc-sim --noise: NaN, infinity, huge and negative are usage errors", "[sim]") {
  const std::string expected = "--noise: expected a number of metres from 0 to 1000, found ";
  usage_error("--noise nan", expected + "nan");
  usage_error("--noise inf", expected + "inf");
  usage_error("--noise 1e300", expected + "1e+300");
  usage_error("--noise -1", expected + "-1");
}

TEST_CASE("inertc-sim --noise-components: NaN, infinity, huge and negative are usage errors",
          "[sim]") {
  const std::string expected =
      "--noise-components: expected a number of metres from 0 to 1000, found ";
  usage_error("--noise-components nan,0.1,0.1", expected + "nan");
  usage_error("--noise-components 0.1,inf,0.1", expected + "inf");
  usage_error("--noise-components 0.1,0.1,1e300", expected + "1e+300");
  usage_error("--noise-components 0.1,-0.1,0.1", expected + "-0.1");
}

TEST_CASE("inertc-sim --error KEY=VALUE: NaN, infinity, huge and negative are usage errors",
          "[sim]") {
  usage_error("--error field_horizontal=nan", "error magnitude field_horizontal out of range");
  usage_error("--error field_horizontal=inf", "expected a finite number in 'field_horizontal=inf'");
  usage_error("--error field_horizontal=1e300", "field_horizontal must be at most 1000");
  usage_error("--error field_wavelength=1e300", "field_wavelength must be at most 100000000");
  usage_error("--error field_horizontal=-1", "error magnitude field_horizontal out of range");
  usage_error("--error field_horizontal=1x", "expected KEY=NUMBER, found 'field_horizontal=1x'");
}

TEST_CASE("inertc-sim --blunder: NaN, infinity and huge metres or MDB multiples are usage errors",
          "[sim]") {
  const std::string metres = "a blunder in metres from -10000 to 10000 expected, found ";
  usage_error("--blunder random:nan,0,0", metres + "'nan'");
  usage_error("--blunder 1:1:0,inf,0", metres + "'inf'");
  usage_error("--blunder 1:1:0,0,1e300", metres + "'1e300'");
  usage_error("--blunder 1:1:0,0,-1e5", metres + "'-1e5'");
  const std::string mdb = "a multiple of the MDB from 0 to 1000 expected, found ";
  usage_error("--blunder random:nanMDB", mdb + "'nan'");
  usage_error("--blunder random:1e300MDB", mdb + "'1e300'");
  usage_error("--blunder random:-2MDB", mdb + "'-2'");
}

TEST_CASE("inertc-sim --seed: negative, NaN and huge are usage errors", "[sim]") {
  const std::string expected = "--seed: expected a whole number from 0 to 18446744073709551615";
  usage_error("--seed -1", expected + ", found -1");  // CLI11 read it as 2^64 - 1
  usage_error("--seed nan", expected + ", found nan");
  usage_error("--seed 18446744073709551616", expected);
  usage_error("--seed 1e30", expected);
}

TEST_CASE("inertc-sim still takes the largest values it documents", "[sim]") {
  const auto r = run_process(std::string("'") + INERTC_SIM_EXE +
                             "' --course tutorial --noise 1000 --seed 18446744073709551615 "
                             "--blunder 1:1:10000,-10000,0");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "--seed 18446744073709551615"));
}
