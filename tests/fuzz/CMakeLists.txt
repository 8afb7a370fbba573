# The libFuzzer targets (configured by the `fuzz` preset, INERTC_FUZZ=ON, clang): see smoke.sh
# for the CI smoke run and README.md ("Hardening") for a longer campaign of each.
#   inertc_fuzz_deck    bytes as a deck: the deck reader and the whole run of `inertc DECK`
#   inertc_fuzz_tables  bytes as the tables of `inertc --compare`: prior results, shard tables
foreach(target IN ITEMS inertc_fuzz_deck inertc_fuzz_tables)
  string(REPLACE "inertc_" "" source "${target}")
  add_executable(${target} ${source}.cpp)
  target_link_libraries(${target} PRIVATE inertc_program inertc_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # At the top of the build directory, where smoke.sh and the README's campaign look for them.
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
endforeach()
