#include "inertc/solve/threads.hpp"

#include <sched.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace inertc {

unsigned available_threads(const char* omp_num_threads, unsigned processors) {
  if (omp_num_threads) {
    // OpenMP 5.1, 6.2: a comma list, one number per nesting level; the first is the outer team.
    const char* end = omp_num_threads + std::strlen(omp_num_threads);
    const char* first = omp_num_threads;
    while (first != end && *first == ' ') ++first;
    unsigned value = 0;
    const auto [stop, error] = std::from_chars(first, end, value);
    if (error == std::errc{} && value > 0 && (stop == end || *stop == ',' || *stop == ' '))
      return value;
  }
  return processors > 0 ? processors : 1;
}

unsigned available_threads() {
  unsigned processors = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    processors = static_cast<unsigned>(CPU_COUNT(&set));
  if (processors == 0) processors = std::thread::hardware_concurrency();
  return available_threads(std::getenv("OMP_NUM_THREADS"), processors);
}

}  // namespace inertc
