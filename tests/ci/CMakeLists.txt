# The CI-only tests (label `ci`): each builds the project again in a nested build under this
# build directory, or needs a whole machine, so the developers' loop (`ctest --preset default`)
# leaves them out and the README's second command (`ctest --preset ci`) runs them with the rest.
# `ctest -L fuzz`, `ctest -L sanitize` run one of them alone.
#
# A new CI step (for instance building the .deb and installing it with apt-get) goes here:
# add_test() running a script in tests/ci/, with LABELS "ci;<its own label>", a TIMEOUT, and
# SKIP_RETURN_CODE 77 for what the machine lacks (no clang, not root). The whole of
# `ctest --preset ci` must stay within 90 minutes on 2 cores from a fresh clone: the nested
# builds take about 10 (sanitizers) and 5 (fuzz) minutes there, and the suite under ASan 2-4.
# The sanitizer build leaves out the benchmarks (INERTC_BENCH=OFF in the `sanitize` preset): its
# ctest excludes them, so compiling them under ASan was only time.
# The nested builds share one lock so that they do not build at the same time on 2 cores.
# Their COST starts them first (CTest runs the costliest first when it runs tests in parallel,
# and a fresh clone has no timings of its own): they are the longest, so the other tests share
# the second slot with them instead of running before them. The fuzz smoke test first: its
# fuzzers run on one core, and the other tests take the other.

# The compiler launcher (ccache) of this build is handed on to the nested builds.
set(launcher "${CMAKE_CXX_COMPILER_LAUNCHER}")

add_test(NAME sanitizer_suite
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sanitizer-suite.sh" "${PROJECT_SOURCE_DIR}"
                 "${PROJECT_BINARY_DIR}/ci-sanitize" "${launcher}")
set_tests_properties(sanitizer_suite PROPERTIES LABELS "ci;sanitize" TIMEOUT 3600
                     RESOURCE_LOCK nested_build COST 1000)

add_test(NAME fuzz_smoke
         COMMAND bash "${PROJECT_SOURCE_DIR}/tests/fuzz/smoke.sh" "${PROJECT_SOURCE_DIR}"
                 "${PROJECT_BINARY_DIR}/ci-fuzz" "${launcher}")
set_tests_properties(fuzz_smoke PROPERTIES LABELS "ci;fuzz" TIMEOUT 1800 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK nested_build COST 2000)
