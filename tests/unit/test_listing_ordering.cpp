// Listing section 3 and the JSON "ordering" object (json_writer.hpp) from a report whose figures
// are given here.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "inertc/report/json_writer.hpp"
#include "inertc/report/listing_ordering.hpp"
#include "inertc/solve/ordering_report.hpp"

using namespace inertc;

namespace {

OrderingReport example() {
  OrderingReport r;
  r.method = "BANKER";
  r.unknowns = 396;
  r.nonzeros = 10491;
  r.profile_before = 76041;
  r.profile_after = 12912;
  r.bandwidth_before = 393;
  r.bandwidth_after = 348;
  r.factor_nonzeros = 20000;
  r.seconds = 0.0125;
  return r;
}

std::string section(bool print_time) {
  std::ostringstream out;
  Listing listing(out, {"TITLE", 0});
  write_ordering(listing, example(), print_time);
  return out.str();
}

}  // namespace

TEST_CASE("Section 3 prints the report's figures, the reductions and the time", "[listing]") {
  const std::string text = section(true);
  CHECK(text.find("3. REORDERING") != std::string::npos);
  CHECK(text.find("METHOD OF REORDERING                BANKER") != std::string::npos);
  CHECK(text.find("UNKNOWNS                                     396") != std::string::npos);
  // (76041 - 12912) / 76041 = 83.02 %, (393 - 348) / 393 = 11.45 %.
  CHECK(text.find("PROFILE                                    76041         12912      83.0 %") !=
        std::string::npos);
  CHECK(text.find("HALF-BANDWIDTH                               393           348      11.5 %") !=
        std::string::npos);
  CHECK(text.find("NON-ZEROS OF THE CHOLESKY FACTOR           20000") != std::string::npos);
  CHECK(text.find("0.013 s") != std::string::npos);
}

TEST_CASE("Section 3 and the JSON leave the time out of a reproducible run", "[listing]") {
  const std::string text = section(false);
  CHECK(text.find("NOT PRINTED (SOURCE_DATE_EPOCH IS SET)") != std::string::npos);
  CHECK(text.find("0.013") == std::string::npos);
  CHECK(ordering_json(example(), false).dump() ==
        R"({"method":"BANKER","unknowns":396,"nonzeros":10491,)"
        R"("profile":{"before":76041,"after":12912},)"
        R"("half_bandwidth":{"before":393,"after":348},"factor_nonzeros":20000})");
  CHECK(ordering_json(example(), true)["seconds"] == 0.0125);
}
