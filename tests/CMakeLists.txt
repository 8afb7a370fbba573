# The tests' packages are cmake/debian-packages-test.txt, installed by the quick start's second
# command: without them the programs are still configured and built (the first command).
find_package(Catch2 2.13 QUIET)
# libxml2 reads the KML export back as strict XML (tests only; inertc writes it without it).
find_package(LibXml2 QUIET)
if(NOT Catch2_FOUND OR NOT LibXml2_FOUND)
  message(STATUS "Catch2 or libxml2 not found: the tests are not built "
                 "(install the packages of cmake/debian-packages-test.txt, then configure again)")
  return()
endif()
include(Catch)

# Where the tests find the shipped decks and the test data, and the executables they run.
set(INERTC_TEST_DEFINITIONS
  INERTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INERTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  INERTC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  INERTC_EXE="$<TARGET_FILE:inertc>"
  INERTC_SIM_EXE="$<TARGET_FILE:inertc-sim>")

# The test programs' precompiled header (INERTC_PCH): what most of their sources include, through
# our headers or directly. The regression program reuses the unit program's, as both are
# compiled alike (the regression program's libxml2 is not in it).
if(INERTC_PCH)
  set(INERTC_TEST_PCH <catch2/catch.hpp> <Eigen/Core> <Eigen/SparseCore> <GeographicLib/Geodesic.hpp>
      <nlohmann/json.hpp> <algorithm> <array> <cmath> <functional> <map> <memory> <optional>
      <sstream> <string> <string_view> <vector>)
endif()

add_library(inertc_catch_main STATIC catch_main.cpp)
target_link_libraries(inertc_catch_main PUBLIC Catch2::Catch2)
target_include_directories(inertc_catch_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# Unit tests: one concept at a time, fast.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
file(GLOB REGRESSION_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp")
# Both executables' tests land in one CTest: a name may be used once across them.
include(UniqueTestNames)
inertc_check_unique_test_names(${UNIT_TEST_SOURCES} ${REGRESSION_TEST_SOURCES})
add_executable(inertc_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(inertc_unit_tests PRIVATE inertc_program inertc_catch_main inertc_warnings)
target_compile_definitions(inertc_unit_tests PRIVATE ${INERTC_TEST_DEFINITIONS})
add_dependencies(inertc_unit_tests inertc inertc-sim)
# One OpenMP thread per test (CHOLMOD's and OpenBLAS's teams): CTest runs a test per core, and
# libgomp's idle threads spin, so two tests of two threads each on two cores ran the suite at
# half speed. The executables choose one solver thread themselves (configure_process), and
# run_deck for its own run; the other tests call the library directly.
set(INERTC_TEST_ENVIRONMENT "OMP_NUM_THREADS=1")
if(INERTC_PCH)
  target_precompile_headers(inertc_unit_tests PRIVATE ${INERTC_TEST_PCH})
endif()
catch_discover_tests(inertc_unit_tests PROPERTIES LABELS unit ENVIRONMENT "${INERTC_TEST_ENVIRONMENT}")

# Regression tests: whole decks, the executables, shipped data and golden listings.
add_executable(inertc_regression_tests ${REGRESSION_TEST_SOURCES})
target_link_libraries(inertc_regression_tests PRIVATE inertc_program inertc_catch_main inertc_warnings
                                                      LibXml2::LibXml2)
target_compile_definitions(inertc_regression_tests PRIVATE ${INERTC_TEST_DEFINITIONS})
add_dependencies(inertc_regression_tests inertc inertc-sim)
if(INERTC_PCH)
  target_precompile_headers(inertc_regression_tests REUSE_FROM inertc_unit_tests)
endif()
catch_discover_tests(inertc_regression_tests PROPERTIES LABELS regression
                     ENVIRONMENT "${INERTC_TEST_ENVIRONMENT}")

# Comments and documentation cite only what the repository holds (docs/, data/DECK-FORMAT.md,
# the thesis by its sections): no path outside it, no tracker's issue numbers. The patterns are
# bracketed so that this file does not match them itself.
add_test(NAME sources_cite_only_the_repository
         COMMAND sh -c "! grep -rnE 'shared[/]|DEVELOPERS[.]md|issue [0-9]' src include tests docs"
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(sources_cite_only_the_repository PROPERTIES LABELS regression)

# No file includes a header of a later stage's folder (src/CMakeLists.txt), and the README's
# table of the code names every header under its own library and folder. The probe is a
# two-stage tree whose first stage's folder includes the second's header: the check must name it.
# The report stage's headers are light: none reaches Eigen or CHOLMOD through its includes.
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DSTAGES_FILE=${INERTC_STAGES_FILE} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DLIGHT_STAGES=report -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering PROPERTIES LABELS regression)
set(probe "${CMAKE_CURRENT_BINARY_DIR}/layering-probe")
file(CONFIGURE OUTPUT "${probe}/src/one/first.cpp" CONTENT "#include \"inertc/two/second.hpp\"\n")
file(CONFIGURE OUTPUT "${probe}/include/inertc/two/second.hpp" CONTENT "#pragma once\n")
file(CONFIGURE OUTPUT "${probe}/stages.cmake" CONTENT "set(INERTC_STAGES one two)\n")
add_test(NAME layering_names_an_include_against_the_flow
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${probe} -DSTAGES_FILE=${probe}/stages.cmake
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_names_an_include_against_the_flow PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION
  "src/one/first.cpp includes inertc/two/second.hpp of stage two, after its own stage one")
# A light stage's header that reaches Eigen through an earlier stage's header: the check must
# name the header and the chain.
set(probe "${CMAKE_CURRENT_BINARY_DIR}/light-probe")
file(CONFIGURE OUTPUT "${probe}/include/inertc/one/heavy.hpp"
     CONTENT "#pragma once\n#include <vector>\n#include <Eigen/Core>\n")
file(CONFIGURE OUTPUT "${probe}/include/inertc/two/light.hpp"
     CONTENT "#pragma once\n#include \"inertc/one/heavy.hpp\"\n")
file(CONFIGURE OUTPUT "${probe}/stages.cmake" CONTENT "set(INERTC_STAGES one two)\n")
add_test(NAME layering_names_a_light_header_that_reaches_eigen
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${probe} -DSTAGES_FILE=${probe}/stages.cmake
                 -DLIGHT_STAGES=two -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_names_a_light_header_that_reaches_eigen PROPERTIES
  LABELS regression PASS_REGULAR_EXPRESSION
  "include/inertc/two/light.hpp reaches <Eigen/Core>: inertc/two/light.hpp -> inertc/one/heavy.hpp -> <Eigen/Core>")

# The JSON contract: every JSON document of the shipped decks against docs/inertc.schema.json,
# with Debian's python3-jsonschema (cmake/debian-packages-test.txt), run by Debian's python3.
find_program(INERTC_DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME json_schema_outputs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/schema/test_json_outputs.sh" "$<TARGET_FILE:inertc>"
                 "${PROJECT_SOURCE_DIR}" "${INERTC_DEBIAN_PYTHON3}")
set_tests_properties(json_schema_outputs PROPERTIES LABELS regression ENVIRONMENT "OMP_NUM_THREADS=1")

# The thread count does not change the results: listings and JSON at 1 and 2 threads.
add_test(NAME thread_count_golden
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/regression/thread_count_golden.sh"
                 "$<TARGET_FILE:inertc>" "$<TARGET_FILE:inertc-sim>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(thread_count_golden PROPERTIES LABELS regression TIMEOUT 900)

# The HTML page of `inertc --html` in a real browser, headless Chromium, and read by html5lib
# (Debian chromium and python3-html5lib, test dependencies; skipped with a message without them).
# Debian's own python3, which has python3-html5lib, before any other on PATH.
find_program(INERTC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT INERTC_SYSTEM_PYTHON)
  set(INERTC_SYSTEM_PYTHON python3)
endif()
add_test(NAME html_page_in_chromium
         COMMAND ${INERTC_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/browser/check_html_page.py"
                 "$<TARGET_FILE:inertc>" "$<TARGET_FILE:inertc-sim>" "${PROJECT_SOURCE_DIR}/data"
                 "${CMAKE_CURRENT_BINARY_DIR}/html-page")
set_tests_properties(html_page_in_chromium PROPERTIES LABELS "regression;browser"
                     SKIP_RETURN_CODE 77 TIMEOUT 1500)
# The same page printed by Chromium, on letter (--print-to-pdf) and on A4, and read back by
# poppler's pdftotext (Debian poppler-utils, a test dependency): no table row cut between two
# pages, no cell past the paper's edge, every carried-over table's heading repeated.
add_test(NAME html_page_printed_whole
         COMMAND ${INERTC_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/browser/check_html_print.py"
                 "$<TARGET_FILE:inertc>" "${PROJECT_SOURCE_DIR}/data"
                 "${CMAKE_CURRENT_BINARY_DIR}/html-print")
set_tests_properties(html_page_printed_whole PROPERTIES LABELS "regression;browser"
                     SKIP_RETURN_CODE 77 TIMEOUT 1800)
# The same check on a page broken on purpose (one row made taller than a page, printed on
# letter): it passes only when the check of cut rows fails and names that row.
add_test(NAME html_print_check_sees_a_cut_row
         COMMAND ${INERTC_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/browser/check_html_print.py"
                 --probe-cut "$<TARGET_FILE:inertc>" "${PROJECT_SOURCE_DIR}/data"
                 "${CMAKE_CURRENT_BINARY_DIR}/html-print-probe")
set_tests_properties(html_print_check_sees_a_cut_row PROPERTIES LABELS "regression;browser"
                     SKIP_RETURN_CODE 77 TIMEOUT 1800)

# Benchmarks (label bench, excluded from the default test run).
if(INERTC_BENCH)
  add_subdirectory(bench)
endif()

# The installed program: cmake --install into a prefix and the Debian package (cpack -G DEB),
# each running the shipped deck and printing its man page (tests/package/test_install.sh says
# when the package is installed for real). The release build is the one that is packaged.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME package_install
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/package/test_install.sh" "${PROJECT_BINARY_DIR}")
  set_tests_properties(package_install PROPERTIES LABELS package TIMEOUT 600)
endif()

# The CI-only tests (label ci): the sanitizer suite and the fuzz smoke test, nested builds.
if(INERTC_CI_BUILDS)
  add_subdirectory(ci)
endif()
