# The library, as one static library per stage of the data flow (README.md, "The code, in the
# order the data flows"). A stage links only the stages before it, so what links a stage gets
# nothing after it (inertc-sim has no output code), and the test `layering`
# (cmake/check_layering.cmake) fails when a file includes a header of a later stage. Third-party libraries are PUBLIC only where a stage's
# headers include them (Eigen, GeographicLib, nlohmann_json); CHOLMOD, Boost, fmt, OpenMP and
# LAPACK are PRIVATE to the stages whose sources call them.
#
# A concept is named once below: include/inertc/<name>.hpp and/or src/<name>.cpp. Configuring
# fails if a header or a source is in no stage or in two, so a new file cannot be forgotten.

# The deck and the survey it describes: cards, network, options, allocation, the observation
# model's description (S1..S9) and eq. 3.2, the checks that need no adjustment.
set(INERTC_STAGE_deck
    angle card card_layout deck deck_error deck_records deck_reader deck_writer deck_checks
    weight_span options option_ranges network ellipsoid allocation observation_model
    challstrom_model version)
# Observation and normal equations, orderings, the solver, the adjustment and everything
# computed from one adjustment or from many (statistics, accuracy, blunders, the study, the
# allocation search).
set(INERTC_STAGE_adjustment
    observation_equations normal_equations unknown_graph profile_ordering ordering
    ordering_report supernodal_layout solver selected_inverse cofactors statistics adjustment
    adjustment_report fgcc length_relative_accuracy accuracy correlations error_ellipse
    position_quality geometry_notes testing_theory reading_tests data_snooping
    variance_components study_context study_row study f_test_tables preferred_allocation
    prior_results allocation_search)
# Simulated decks: the courses, errors beyond eq. 3.2, planted blunders (sized by reliability).
set(INERTC_STAGE_simulator simulator error_model blunder_planting)
# One run's results, computed once, survey planning among them.
set(INERTC_STAGE_results run_results network_map survey_plan planner)
# Outputs, pure functions of the results: listing, JSON, plots, maps, exports.
set(INERTC_STAGE_report
    format run_time listing listing_deck listing_ordering listing_accuracy listing_quality
    listing_study listing_plan listing_adjustment quality_report search_report json_writer
    figure_data gnuplot_process plots network_figure ellipse_outline kml_writer geojson_writer
    stations_csv bluebook_writer output_file)
# What `inertc` does with a deck (run_deck, run_compare); main() only parses the command line.
set(INERTC_STAGE_program program)

set(INERTC_STAGES deck adjustment simulator results report program)

# The stages, for the test `layering` (cmake/check_layering.cmake); each main file at the
# stage of the library it links.
set(stages_file "${PROJECT_BINARY_DIR}/inertc-stages.cmake")
set(text "set(INERTC_STAGES ${INERTC_STAGES})\n")
foreach(stage ${INERTC_STAGES})
  string(APPEND text "set(INERTC_STAGE_${stage} ${INERTC_STAGE_${stage}})\n")
endforeach()
string(APPEND text "set(INERTC_MAINS main sim_main)\n"
                   "set(INERTC_MAIN_main program)\nset(INERTC_MAIN_sim_main simulator)\n")
file(CONFIGURE OUTPUT "${stages_file}" CONTENT "${text}")
set(INERTC_STAGES_FILE "${stages_file}" PARENT_SCOPE)

# Every header and every source (but the two main files) in exactly one stage.
file(GLOB headers RELATIVE "${PROJECT_SOURCE_DIR}/include/inertc" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/include/inertc/*.hpp")
file(GLOB sources RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(REMOVE_ITEM sources main.cpp sim_main.cpp)
set(concepts)
foreach(file ${headers} ${sources})
  get_filename_component(name "${file}" NAME_WE)
  list(APPEND concepts ${name})
endforeach()
list(APPEND concepts version)  # configured into the build tree (cmake/version.hpp.in)
list(REMOVE_DUPLICATES concepts)
set(placed)
foreach(stage ${INERTC_STAGES})
  foreach(name ${INERTC_STAGE_${stage}})
    if(name IN_LIST placed)
      message(FATAL_ERROR "src/CMakeLists.txt: '${name}' is in two stages")
    endif()
    if(NOT name IN_LIST concepts)
      message(FATAL_ERROR "src/CMakeLists.txt: stage ${stage} names '${name}', which is neither "
                          "include/inertc/${name}.hpp nor src/${name}.cpp")
    endif()
    list(APPEND placed ${name})
  endforeach()
endforeach()
foreach(name ${concepts})
  if(NOT name IN_LIST placed)
    message(FATAL_ERROR "'${name}' (include/inertc/${name}.hpp or src/${name}.cpp) is in no "
                        "stage: name it in one of the INERTC_STAGE_ lists of src/CMakeLists.txt")
  endif()
endforeach()

# inertc_add_stage(<stage> [AFTER <stage>...] [PUBLIC <lib>...] [PRIVATE <lib>...])
function(inertc_add_stage stage)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "AFTER;PUBLIC;PRIVATE")
  set(files)
  foreach(name ${INERTC_STAGE_${stage}})
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp")
      list(APPEND files "${name}.cpp")
    endif()
  endforeach()
  add_library(inertc_${stage} STATIC ${files})
  target_link_libraries(inertc_${stage} PUBLIC ${arg_AFTER} ${arg_PUBLIC}
                        PRIVATE inertc_warnings ${arg_PRIVATE})
endfunction()

inertc_add_stage(deck PUBLIC ${GeographicLib_LIBRARIES} PRIVATE fmt::fmt)
target_include_directories(inertc_deck PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                              "${PROJECT_BINARY_DIR}/include")
target_include_directories(inertc_deck SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
inertc_add_stage(adjustment AFTER inertc_deck PUBLIC Eigen3::Eigen
                 PRIVATE SuiteSparse::CHOLMOD Boost::headers fmt::fmt OpenMP::OpenMP_CXX
                         LAPACK::LAPACK)
inertc_add_stage(simulator AFTER inertc_adjustment PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
inertc_add_stage(results AFTER inertc_simulator PRIVATE fmt::fmt)
inertc_add_stage(report AFTER inertc_results PUBLIC nlohmann_json::nlohmann_json
                 PRIVATE fmt::fmt)
inertc_add_stage(program AFTER inertc_report PRIVATE fmt::fmt OpenMP::OpenMP_CXX)

add_executable(inertc main.cpp)
target_link_libraries(inertc PRIVATE inertc_program CLI11::CLI11 inertc_warnings)
set_target_properties(inertc PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

add_executable(inertc-sim sim_main.cpp)
target_link_libraries(inertc-sim PRIVATE inertc_simulator CLI11::CLI11 fmt::fmt inertc_warnings)
set_target_properties(inertc-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
