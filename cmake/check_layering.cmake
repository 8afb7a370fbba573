# cmake -DSOURCE_DIR=<tree> -DSTAGES_FILE=<file> [-DREADME=<README.md>] -P check_layering.cmake
#
# Fails when a file of one stage includes a header of a later stage: the direction of the data
# flow that src/CMakeLists.txt gives its libraries. STAGES_FILE sets INERTC_STAGES (in the
# order of the flow) and INERTC_STAGE_<stage> (the concepts of each), as src/CMakeLists.txt
# writes them; the two main files are checked at the stage of the library they link
# (INERTC_MAIN_<file>). Each violation is printed as "<file> includes inertc/<header>.hpp of
# stage <later>, after its own stage <stage>".
cmake_minimum_required(VERSION 3.25)
include("${STAGES_FILE}")

set(index 0)
foreach(stage ${INERTC_STAGES})
  foreach(name ${INERTC_STAGE_${stage}})
    set(stage_of_${name} ${stage})
    set(rank_of_${name} ${index})
  endforeach()
  set(rank_of_stage_${stage} ${index})
  math(EXPR index "${index} + 1")
endforeach()

set(violations 0)
function(check_file file stage)
  if(NOT EXISTS "${SOURCE_DIR}/${file}")
    return()
  endif()
  file(STRINGS "${SOURCE_DIR}/${file}" lines REGEX "^#include \"inertc/[a-z_0-9]+\\.hpp\"")
  foreach(line ${lines})
    string(REGEX REPLACE "^#include \"inertc/([a-z_0-9]+)\\.hpp\".*" "\\1" header "${line}")
    if(NOT DEFINED rank_of_${header})
      message("${file} includes inertc/${header}.hpp, which is in no stage")
      math(EXPR violations "${violations} + 1")
    elseif(rank_of_${header} GREATER rank_of_stage_${stage})
      message("${file} includes inertc/${header}.hpp of stage ${stage_of_${header}}, after its "
              "own stage ${stage}")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
  set(violations ${violations} PARENT_SCOPE)
endfunction()

foreach(stage ${INERTC_STAGES})
  foreach(name ${INERTC_STAGE_${stage}})
    check_file("include/inertc/${name}.hpp" ${stage})
    check_file("src/${name}.cpp" ${stage})
  endforeach()
endforeach()
foreach(main ${INERTC_MAINS})
  check_file("src/${main}.cpp" ${INERTC_MAIN_${main}})
endforeach()

# README.md's table "The code, in the order the data flows" (when README is given): every
# header named in the rows of the library that holds it.
if(DEFINED README)
  file(READ "${README}" text)
  string(FIND "${text}" "## The code, in the order the data flows" begin)
  string(SUBSTRING "${text}" ${begin} -1 text)
  string(FIND "${text}" "\n## " end)
  string(SUBSTRING "${text}" 0 ${end} text)
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  list(FILTER lines INCLUDE REGEX "^\\| (`inertc_[a-z]+`)? *\\|")
  set(rows ${lines})
  set(library "")
  foreach(row ${rows})
    if(row MATCHES "^\\| `inertc_([a-z]+)`")
      set(library ${CMAKE_MATCH_1})
    endif()
    string(REGEX MATCHALL "`[a-z_0-9]+\\.(hpp|cpp)`" files "${row}")
    foreach(file ${files})
      string(REGEX REPLACE "`([a-z_0-9]+)\\..*" "\\1" name "${file}")
      list(APPEND listed_under_${name} ${library})
    endforeach()
  endforeach()
  # A header may also be mentioned in another library's row (as what that one uses); it must
  # be named at least once in its own.
  foreach(stage ${INERTC_STAGES})
    foreach(name ${INERTC_STAGE_${stage}})
      if(EXISTS "${SOURCE_DIR}/include/inertc/${name}.hpp" AND NOT stage IN_LIST listed_under_${name})
        message("README.md's table of the code does not name ${name}.hpp in the row of its "
                "library inertc_${stage}")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
endif()

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) against the data flow or README rows out of "
                      "step with src/CMakeLists.txt")
endif()
list(JOIN INERTC_STAGES " -> " flow)
message("every include follows the data flow: ${flow}")
