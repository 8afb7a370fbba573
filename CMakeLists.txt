cmake_minimum_required(VERSION 3.25)
project(inertc VERSION 0.1.0 DESCRIPTION "Least squares adjustment of inertial surveying system data"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" "/usr/share/cmake/geographiclib")

# Every dependency is a Debian 12 package listed in cmake/debian-packages.txt (the tests'
# additions in cmake/debian-packages-test.txt).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# PROJ places the map exports on WGS 84 and gives --crs its projected coordinates.
find_package(PROJ 9 REQUIRED CONFIG)
# CHOLMOD runs OpenMP teams; the study (src/study/study.cpp) limits them to one thread inside its
# own worker threads, as many as OMP_NUM_THREADS or the CPU affinity allow (threads.hpp; GCC's
# libgomp, no extra package).
find_package(OpenMP REQUIRED COMPONENTS CXX)
# The selected inverse (src/solve/selected_inverse.cpp) calls BLAS-3 and LAPACK kernels itself, as
# CHOLMOD does; both resolve at run time to Debian's libblas.so.3 / liblapack.so.3, which are
# OpenBLAS when libopenblas0-openmp is installed (cmake/debian-packages.txt).
find_package(LAPACK REQUIRED)

option(INERTC_CI_BUILDS "Register the CI-only tests (label ci) that build the project again" ON)
# The benchmarks (tests/bench, label `bench`): the sanitizer suite leaves them out, as its ctest
# does, so that its nested build does not compile eleven programs it never runs.
option(INERTC_BENCH "Build the benchmarks (tests/bench, CTest label bench)" ON)
# The libFuzzer targets (tests/fuzz; the `fuzz` preset): clang only. Every object is instrumented
# for coverage and built with ASan and UBSan, so that the fuzzer sees inside the library.
option(INERTC_FUZZ "Build the libFuzzer targets inertc_fuzz_deck, _tables (needs clang)" OFF)
# Precompiled headers (the third-party and standard headers most sources parse: Catch2, Eigen,
# GeographicLib, nlohmann::json) for the test programs, whose 85 sources spent half their
# compile time parsing them. Off when a compiler launcher is set: ccache does not cache a
# source compiled against a precompiled header unless told to be sloppy about it, and the
# developers' loop with ccache then checks that every source includes what it uses.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(pch_default OFF)
else()
  set(pch_default ON)
endif()
option(INERTC_PCH "Precompile the common third-party headers of the tests" ${pch_default})
# Unity builds (each target's sources compiled in batches of 8 as one translation unit) for
# the same builds: a fresh build, which CI makes three times (Release, sanitizers, fuzzers),
# then parses Eigen's, CHOLMOD's, fmt's and Catch2's headers once a batch instead of once a
# source. A fresh Release build without benchmarks on the 2-core machine: 3 min 57 s wall and
# 6 min 51 s of processor time in batches, 7 min 6 s and 12 min 14 s one source a unit. With a
# launcher (the developers' loop with ccache) every source stays a unit of its own, so that a
# change recompiles one file and each source must compile alone; -DCMAKE_UNITY_BUILD=OFF or ON
# chooses either way.
if(NOT DEFINED CMAKE_UNITY_BUILD AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(INERTC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own code only (dependencies come in as SYSTEM includes).
add_library(inertc_warnings INTERFACE)
target_compile_options(inertc_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The version, as a configured header in the build tree (include "inertc/deck/version.hpp").
configure_file(cmake/version.hpp.in "${PROJECT_BINARY_DIR}/include/inertc/deck/version.hpp" @ONLY)

# The library, one static library per stage of the data flow, and the two programs whose
# main() files only parse the command line: src/CMakeLists.txt.
add_subdirectory(src)

# Installation where Debian expects it (GNUInstallDirs): the two programs, their man pages, the
# README with the pages it links (the deck guide, its figures) under the documentation
# directory, and the shipped decks under share/inertc.
include(GNUInstallDirs)
install(TARGETS inertc inertc-sim RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES docs/man/inertc.1 docs/man/inertc-sim.1 DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
install(FILES docs/man/inertc-deck.5 DESTINATION "${CMAKE_INSTALL_MANDIR}/man5")
install(FILES README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
# The licence as Debian wants it in every package (machine-readable, with the dependencies'),
# and its full text.
install(FILES cmake/copyright DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(FILES data/DECK-FORMAT.md data/README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}/data")
install(DIRECTORY docs/ DESTINATION "${CMAKE_INSTALL_DOCDIR}/docs" FILES_MATCHING PATTERN "*.md")
install(DIRECTORY data/figures/ DESTINATION "${CMAKE_INSTALL_DOCDIR}/data/figures"
        FILES_MATCHING PATTERN "*.png")
file(GLOB INERTC_SHIPPED_DECKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/*.dat"
     "${CMAKE_CURRENT_SOURCE_DIR}/data/*.truth.json")
install(FILES ${INERTC_SHIPPED_DECKS} DESTINATION "${CMAKE_INSTALL_DATADIR}/inertc")
# The JSON contract of --json (docs/inertc.schema.json), beside the decks, for scripts to validate
# against.
install(FILES docs/inertc.schema.json DESTINATION "${CMAKE_INSTALL_DATADIR}/inertc")

# `cpack -G DEB` in the build directory makes the Debian package. Its Depends are found by
# dpkg-shlibdeps from the shared libraries the executables link (CHOLMOD, GeographicLib, fmt,
# libgomp, libstdc++, ...), so the list cannot fall behind the link line. gnuplot is run as a
# program by --plots, not linked: a recommendation.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME inertc)
set(CPACK_PACKAGE_VENDOR "inertc")
set(CPACK_PACKAGE_CONTACT "inertc maintainers <inertc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "inertc adjusts inertial surveying system data by least squares in the manner of NGS's "
       "INERTC (Challstrom 1982), from a Blue-Book-like deck to an NGS-style printed listing; "
       "inertc-sim writes simulated decks.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_PACKAGE_LICENSE "GPL-3.0-or-later")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox")
set(CPACK_STRIP_FILES ON)
include(CPack)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(INERTC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
