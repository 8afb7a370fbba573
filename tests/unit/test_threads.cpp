// One thread setting for every pool: OMP_NUM_THREADS, else the processors of the CPU affinity.
#include <sched.h>

#include <catch2/catch.hpp>
#include <thread>

#include "inertc/solve/threads.hpp"

using inertc::available_threads;

TEST_CASE("available_threads follows OMP_NUM_THREADS, else the processors given", "[threads]") {
  CHECK(available_threads("3", 2) == 3);
  CHECK(available_threads("2,1", 8) == 2);  // a list per nesting level: the outer team's
  CHECK(available_threads(" 4", 8) == 4);
  CHECK(available_threads(nullptr, 2) == 2);
  CHECK(available_threads("", 2) == 2);
  CHECK(available_threads("0", 2) == 2);  // not a team size: OpenMP ignores it too
  CHECK(available_threads("two", 2) == 2);
  CHECK(available_threads("-1", 2) == 2);
  CHECK(available_threads(nullptr, 0) == 1);
}

TEST_CASE("available_threads reads this process's setting and affinity", "[threads]") {
  // CTest runs every test with OMP_NUM_THREADS=1 (tests/CMakeLists.txt).
  const char* set = std::getenv("OMP_NUM_THREADS");
  if (set && std::string(set) == "1") CHECK(available_threads() == 1);
  cpu_set_t mask;
  CPU_ZERO(&mask);
  REQUIRE(sched_getaffinity(0, sizeof mask, &mask) == 0);
  const auto processors = static_cast<unsigned>(CPU_COUNT(&mask));
  CHECK(processors <= std::max(1u, std::thread::hardware_concurrency()));
  CHECK(available_threads(nullptr, processors) == processors);
}
