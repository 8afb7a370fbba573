# The libFuzzer target (configured by the `fuzz` preset, INERTC_FUZZ=ON, clang): see smoke.sh
# for the CI smoke run and README.md ("Hardening") for a longer campaign.
add_executable(inertc_fuzz_deck fuzz_deck.cpp)
target_link_libraries(inertc_fuzz_deck PRIVATE inertc_program inertc_warnings)
target_link_options(inertc_fuzz_deck PRIVATE -fsanitize=fuzzer)
# At the top of the build directory, where smoke.sh and the README's campaign look for it.
set_target_properties(inertc_fuzz_deck PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
