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

# Every dependency is a Debian 12 package listed in cmake/debian-packages.txt.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# CHOLMOD runs OpenMP teams; the study (src/study.cpp) limits them to one thread inside its own
# worker threads, which already use every core (GCC's libgomp, no extra package).
find_package(OpenMP REQUIRED COMPONENTS CXX)
# The selected inverse (src/selected_inverse.cpp) calls BLAS-3 and LAPACK kernels itself, as
# CHOLMOD does; both resolve at run time to Debian's libblas.so.3 / liblapack.so.3, which are
# OpenBLAS when libopenblas0-openmp is installed (cmake/debian-packages.txt).
find_package(LAPACK REQUIRED)

# Warnings for our own code only (dependencies come in as SYSTEM includes).
add_library(inertc_warnings INTERFACE)
target_compile_options(inertc_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The library: everything but the two thin main() files. Sources are globbed so that a new
# concept is one header plus one source, with no build-file edit to forget.
file(GLOB INERTC_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER INERTC_CORE_SOURCES EXCLUDE REGEX "/src/(main|sim_main)\\.cpp$")
add_library(inertc_core STATIC ${INERTC_CORE_SOURCES})
target_include_directories(inertc_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_include_directories(inertc_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(inertc_core
  PUBLIC Eigen3::Eigen SuiteSparse::CHOLMOD ${GeographicLib_LIBRARIES} Boost::headers fmt::fmt
         nlohmann_json::nlohmann_json
  PRIVATE inertc_warnings OpenMP::OpenMP_CXX LAPACK::LAPACK)
target_compile_definitions(inertc_core PUBLIC INERTC_VERSION="${PROJECT_VERSION}")

add_executable(inertc src/main.cpp)
target_link_libraries(inertc PRIVATE inertc_core CLI11::CLI11 inertc_warnings)

add_executable(inertc-sim src/sim_main.cpp)
target_link_libraries(inertc-sim PRIVATE inertc_core CLI11::CLI11 inertc_warnings)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
