// One thread setting for every pool: OMP_NUM_THREADS, else the processors of the CPU affinity.
#include <sched.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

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

namespace {

/// The threads of this process, as the kernel lists them (/proc/self/task).
std::size_t threads_running() {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) {
    (void)entry;
    ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("parallel_for runs every item once, on the threads asked for", "[threads]") {
  std::vector<std::atomic<int>> runs(103);
  std::mutex mutex;
  std::set<std::thread::id> ids;
  inertc::parallel_for(runs.size(), 4, [&](std::size_t i) {
    ++runs[i];
    const std::lock_guard lock(mutex);
    ids.insert(std::this_thread::get_id());
  });
  for (const auto& r : runs) CHECK(r == 1);
  CHECK(ids.size() == 4);
  CHECK(ids.count(std::this_thread::get_id()) == 1);  // the caller is one of them
  CHECK(inertc::pool_size(4, 3) == 3);                // no more threads than items
  CHECK(inertc::pool_size(4, 0) == 1);
}

TEST_CASE("An exception in a worker reaches the caller with its message, every thread joined",
          "[threads]") {
  // Thread t takes items t, t + 4, ...: item 37 is worker 1's, item 0 the calling thread's.
  // Each case throws in one of them while the other threads still have items to run; the
  // exception must come out of parallel_for on the calling thread (not std::terminate), and
  // once it has, no thread of the pool may still be running.
  for (const std::size_t failing : {std::size_t{37}, std::size_t{0}}) {
    INFO("item " << failing << " throws");
    const std::size_t before = threads_running();
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> inside{0};
    std::atomic<int> finished{0};
    std::thread::id thrower;
    bool caught = false;
    try {
      inertc::parallel_for(400, 4, [&](std::size_t i) {
        ++inside;
        if (i == failing) {
          thrower = std::this_thread::get_id();
          --inside;
          throw std::runtime_error("scheme " + std::to_string(i) + " failed");
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        ++finished;
        --inside;
      });
    } catch (const std::runtime_error& e) {
      caught = true;
      CHECK(std::string(e.what()) == "scheme " + std::to_string(failing) + " failed");
      CHECK(std::this_thread::get_id() == caller);
    }
    CHECK(caught);
    CHECK((thrower == caller) == (failing == 0));
    CHECK(inside == 0);  // no item still running
    const int done = finished;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(finished == done);  // and none started after the return
    CHECK(finished < 399);    // the failing thread stopped at its failure
    CHECK(threads_running() == before);
  }
}
