#pragma once
/// \file threads.hpp
/// How many threads a pool of inertc's own may start (the study, the allocation search and its
/// shards, the snooping's tests): the setting OpenMP's own teams follow, so that one setting
/// governs every pool. In the solve stage, the first whose work runs on threads.

namespace inertc {

/// The first number of OMP_NUM_THREADS when it is a whole number > 0, else the processors this
/// process may run on (sched_getaffinity: under `taskset -c 0,1` or a Slurm
/// `--cpus-per-task=2`, 2, where std::thread::hardware_concurrency() says the whole node's).
/// At least 1.
[[nodiscard]] unsigned available_threads();

/// The same from the given OMP_NUM_THREADS text (null: unset) and processor count, for tests.
[[nodiscard]] unsigned available_threads(const char* omp_num_threads, unsigned processors);

}  // namespace inertc
