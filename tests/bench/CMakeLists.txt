# Benchmarks: executables registered with the CTest label `bench`, which the default test run
# (ctest --preset default) excludes. Run them with: ctest --preset bench
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${BENCH_SOURCES})
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE inertc_program inertc_warnings)
  target_compile_definitions(${name} PRIVATE INERTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                             INERTC_EXE="$<TARGET_FILE:inertc>"
                             INERTC_SIM_EXE="$<TARGET_FILE:inertc-sim>")
  add_dependencies(${name} inertc inertc-sim)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS bench)
endforeach()
