#pragma once
/// \file threads.hpp
/// How many threads a pool of inertc's own may start (the study, the allocation search and its
/// shards, the snooping's tests): the setting OpenMP's own teams follow, so that one setting
/// governs every pool. In the solve stage, the first whose work runs on threads.

#include <cstddef>
#include <cstdint>
#include <functional>

namespace inertc {

/// The processors this process may run on (sched_getaffinity: under `taskset -c 0,1` or a
/// Slurm `--cpus-per-task=2`, 2, where std::thread::hardware_concurrency() says the whole
/// node's); std::thread::hardware_concurrency() when the affinity cannot be read; 0 when
/// neither is known.
[[nodiscard]] unsigned affinity_processors();

/// The first number of OMP_NUM_THREADS when it is a whole number > 0, else
/// affinity_processors(); at least 1. The default of a pool asked for 0 threads: a library
/// caller's. inertc itself resolves its count once, from --threads or this (parse_command_line),
/// and hands it down to every pool.
[[nodiscard]] unsigned available_threads();

/// The same from the given OMP_NUM_THREADS text (null: unset) and processor count, for tests.
[[nodiscard]] unsigned available_threads(const char* omp_num_threads, unsigned processors);

/// The threads a pool asked for `threads` (0: available_threads()) starts for `work` items:
/// no more than the items, at least 1.
[[nodiscard]] unsigned pool_size(unsigned threads, std::uint64_t work);

/// fn(i) for every i in [0, n), on pool_size(threads, n) threads, the calling thread one of
/// them; thread t takes items t, t + threads, ... in turn, so which thread takes an item does
/// not depend on the scheduling. With more than one thread, each uses one solver thread
/// (CHOLMOD's OpenMP teams would compete with the workers for the same cores). An exception
/// may not leave a thread (std::terminate): each thread stops at its first and keeps it, every
/// thread is joined, and the first kept (in thread order) is rethrown on the calling thread.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn);

}  // namespace inertc
