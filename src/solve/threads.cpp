#include "inertc/solve/threads.hpp"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <thread>
#include <vector>

#include "inertc/solve/solver.hpp"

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

unsigned affinity_processors() {
  unsigned processors = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    processors = static_cast<unsigned>(CPU_COUNT(&set));
  if (processors == 0) processors = std::thread::hardware_concurrency();
  return processors;
}

unsigned available_threads() {
  return available_threads(std::getenv("OMP_NUM_THREADS"), affinity_processors());
}

unsigned pool_size(unsigned threads, std::uint64_t work) {
  if (threads == 0) threads = available_threads();
  return static_cast<unsigned>(std::min<std::uint64_t>(threads, std::max<std::uint64_t>(work, 1)));
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn) {
  threads = pool_size(threads, n);
  std::vector<std::exception_ptr> failures(threads);
  const auto work = [&](unsigned t) {
    try {
      if (threads > 1) use_one_solver_thread();
      for (std::size_t i = t; i < n; i += threads) fn(i);
    } catch (...) {
      failures[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace inertc
