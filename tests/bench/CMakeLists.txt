# Benchmarks: executables registered with the CTest label `bench`, which the default test run
# (ctest --preset default) excludes. Run them with: ctest --preset bench
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${BENCH_SOURCES})
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE inertc_program inertc_warnings)
  # The tests' support headers (tests/support), which benchmarks share with the tests.
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE INERTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                             INERTC_EXE="$<TARGET_FILE:inertc>"
                             INERTC_SIM_EXE="$<TARGET_FILE:inertc-sim>")
  add_dependencies(${name} inertc inertc-sim)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS bench)
endforeach()
# bench_scale runs bench_factor for each grid's floor; its default list reaches 316 x 316, whose
# run alone takes many minutes on two cores.
target_compile_definitions(bench_scale PRIVATE BENCH_FACTOR_EXE="$<TARGET_FILE:bench_factor>")
add_dependencies(bench_scale bench_factor)
set_tests_properties(bench_scale PROPERTIES TIMEOUT 7200)

# The HTML page of a 40 x 40 grid rendered by headless Chromium (skipped without it).
find_program(INERTC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT INERTC_SYSTEM_PYTHON)
  set(INERTC_SYSTEM_PYTHON python3)
endif()
add_test(NAME bench_html_grid
         COMMAND ${INERTC_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/bench_html_grid.py"
                 "$<TARGET_FILE:inertc>" "$<TARGET_FILE:inertc-sim>"
                 "${CMAKE_CURRENT_BINARY_DIR}/html-grid" 40)
set_tests_properties(bench_html_grid PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 1800)

# inertc against GNU Gama's gama-local on a parameter-free 70 x 70 grid (README, "Speed, memory
# and threads"): skipped unless GAMA_LOCAL names the executable or gama-local is on PATH.
add_test(NAME bench_gama
         COMMAND ${INERTC_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/bench_gama.py"
                 "$<TARGET_FILE:inertc>" "$<TARGET_FILE:inertc-sim>"
                 "${CMAKE_CURRENT_BINARY_DIR}/gama" 70 3)
set_tests_properties(bench_gama PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 3600)
