#include <catch2/catch.hpp>

#include "inertc/deck/version.hpp"
#include "support/run_process.hpp"

using inertc::test::run_process;

TEST_CASE("Both executables exist and answer --version", "[cli]") {
  for (const std::string exe : {INERTC_EXE, INERTC_SIM_EXE}) {
    const auto r = run_process("'" + exe + "' --version");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find(INERTC_VERSION) != std::string::npos);
  }
}
