# The library, as one static library per stage of the data flow (README.md, "The code, in the
# order the data flows"), and a folder per stage: a concept is include/inertc/<stage>/<name>.hpp
# and/or src/<stage>/<name>.cpp, included as "inertc/<stage>/<name>.hpp". A stage links only the
# stages before it, so what links a stage gets nothing after it (inertc-sim has no output code),
# and the test `layering` (cmake/check_layering.cmake) fails when a file includes a header of a
# later stage's folder. Third-party libraries are PUBLIC only where a stage's headers include
# them (Eigen, GeographicLib, nlohmann_json); CHOLMOD, Boost, fmt, OpenMP and LAPACK are PRIVATE
# to the stages whose sources call them.
#
# The stages, in the order of the flow:
#   deck        the deck and the survey it describes: cards, network, options, allocation, the
#               observation model's description (S1..S9) and eq. 3.2, the checks that need no
#               adjustment;
#   solve       observation and normal equations, orderings, the solver, the selected inverse,
#               the cofactors;
#   adjustment  the adjustment and what one adjustment gives: statistics, accuracy, ellipses;
#   quality     blunders at the reading (testing theory, reading tests, data snooping) and the
#               variance components;
#   study       the schemes adjusted and compared (the study, its F-tests, the preferred
#               allocation, prior results, the allocation search);
#   simulator   simulated decks: the courses, errors beyond eq. 3.2, planted blunders (sized by
#               reliability);
#   results     one run's results, computed once, survey planning among them;
#   report      outputs, pure functions of the results: listing, JSON, plots, maps, exports;
#   program     what `inertc` does: its command line parsed into a value (parse_command_line),
#               then a deck run (run_deck) or the tables compared (run_compare); main() only
#               hands over its arguments and environment.
set(INERTC_STAGES deck solve adjustment quality study simulator results report program)

# The concepts of each stage are the files of its two folders (INERTC_STAGE_<stage>). Configuring
# fails if a header or a source is outside every stage's folder, if a folder is no stage, or if
# a name is in two stages (a concept's header and source in two folders among them), so each
# concept is found in one place by its name.
set(include_root "${PROJECT_SOURCE_DIR}/include/inertc")
set(source_root "${CMAKE_CURRENT_SOURCE_DIR}")
file(GLOB stray CONFIGURE_DEPENDS "${include_root}/*.hpp")
if(stray)
  message(FATAL_ERROR "headers outside a stage's folder: ${stray} (move each to "
                      "include/inertc/<stage>/, a stage of INERTC_STAGES in src/CMakeLists.txt)")
endif()
file(GLOB stray RELATIVE "${source_root}" CONFIGURE_DEPENDS "${source_root}/*.cpp")
list(REMOVE_ITEM stray main.cpp sim_main.cpp)
if(stray)
  message(FATAL_ERROR "sources outside a stage's folder: ${stray} (move each to "
                      "src/<stage>/, a stage of INERTC_STAGES in src/CMakeLists.txt)")
endif()
foreach(root "${include_root}" "${source_root}")
  file(GLOB folders RELATIVE "${root}" LIST_DIRECTORIES true CONFIGURE_DEPENDS "${root}/*")
  foreach(folder ${folders})
    if(IS_DIRECTORY "${root}/${folder}" AND NOT folder IN_LIST INERTC_STAGES)
      message(FATAL_ERROR "${root}/${folder} is no stage: INERTC_STAGES in src/CMakeLists.txt "
                          "is ${INERTC_STAGES}")
    endif()
  endforeach()
endforeach()
set(placed)
foreach(stage ${INERTC_STAGES})
  file(GLOB headers RELATIVE "${include_root}/${stage}" CONFIGURE_DEPENDS
       "${include_root}/${stage}/*.hpp")
  file(GLOB sources RELATIVE "${source_root}/${stage}" CONFIGURE_DEPENDS
       "${source_root}/${stage}/*.cpp")
  set(INERTC_STAGE_${stage})
  foreach(file ${headers} ${sources})
    get_filename_component(name "${file}" NAME_WE)
    list(APPEND INERTC_STAGE_${stage} ${name})
  endforeach()
  if(stage STREQUAL "deck")
    list(APPEND INERTC_STAGE_deck version)  # configured into the build tree (cmake/version.hpp.in)
  endif()
  list(REMOVE_DUPLICATES INERTC_STAGE_${stage})
  list(SORT INERTC_STAGE_${stage})
  foreach(name ${INERTC_STAGE_${stage}})
    if(name IN_LIST placed)
      message(FATAL_ERROR "'${name}' is in two stages (include/inertc/*/${name}.hpp, "
                          "src/*/${name}.cpp): a concept's files belong in one stage's folders")
    endif()
    list(APPEND placed ${name})
  endforeach()
  set(INERTC_STAGE_${stage}_SOURCES ${sources})
endforeach()

# The stages, for the test `layering` (cmake/check_layering.cmake), which reads the folders
# itself; each main file at the stage of the library it links.
set(stages_file "${PROJECT_BINARY_DIR}/inertc-stages.cmake")
set(text "set(INERTC_STAGES ${INERTC_STAGES})\n")
foreach(stage ${INERTC_STAGES})
  string(APPEND text "set(INERTC_STAGE_${stage} ${INERTC_STAGE_${stage}})\n")
endforeach()
string(APPEND text "set(INERTC_MAINS main sim_main)\n"
                   "set(INERTC_MAIN_main program)\nset(INERTC_MAIN_sim_main simulator)\n")
file(CONFIGURE OUTPUT "${stages_file}" CONTENT "${text}")
set(INERTC_STAGES_FILE "${stages_file}" PARENT_SCOPE)

# inertc_add_stage(<stage> [AFTER <stage>...] [PUBLIC <lib>...] [PRIVATE <lib>...])
function(inertc_add_stage stage)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "AFTER;PUBLIC;PRIVATE")
  set(files)
  foreach(file ${INERTC_STAGE_${stage}_SOURCES})
    list(APPEND files "${stage}/${file}")
  endforeach()
  add_library(inertc_${stage} STATIC ${files})
  target_link_libraries(inertc_${stage} PUBLIC ${arg_AFTER} ${arg_PUBLIC}
                        PRIVATE inertc_warnings ${arg_PRIVATE})
endfunction()

inertc_add_stage(deck PUBLIC ${GeographicLib_LIBRARIES} PRIVATE fmt::fmt)
target_include_directories(inertc_deck PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                              "${PROJECT_BINARY_DIR}/include")
target_include_directories(inertc_deck SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
inertc_add_stage(solve AFTER inertc_deck PUBLIC Eigen3::Eigen
                 PRIVATE SuiteSparse::CHOLMOD Boost::headers OpenMP::OpenMP_CXX LAPACK::LAPACK)
inertc_add_stage(adjustment AFTER inertc_solve PRIVATE Boost::headers fmt::fmt)
inertc_add_stage(quality AFTER inertc_adjustment PRIVATE Boost::headers fmt::fmt)
inertc_add_stage(study AFTER inertc_quality)
inertc_add_stage(simulator AFTER inertc_study PRIVATE fmt::fmt nlohmann_json::nlohmann_json
                 CLI11::CLI11)
inertc_add_stage(results AFTER inertc_simulator PRIVATE fmt::fmt PROJ::proj)
inertc_add_stage(report AFTER inertc_results PUBLIC nlohmann_json::nlohmann_json
                 PRIVATE fmt::fmt)
inertc_add_stage(program AFTER inertc_report PRIVATE fmt::fmt OpenMP::OpenMP_CXX CLI11::CLI11)

add_executable(inertc main.cpp)
target_link_libraries(inertc PRIVATE inertc_program inertc_warnings)
set_target_properties(inertc PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

add_executable(inertc-sim sim_main.cpp)
target_link_libraries(inertc-sim PRIVATE inertc_simulator inertc_warnings)
set_target_properties(inertc-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
