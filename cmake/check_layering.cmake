# cmake -DSOURCE_DIR=<tree> -DSTAGES_FILE=<file> -P check_layering.cmake
#
# Fails when a file of one stage includes a header of a later stage: the direction of the data
# flow that src/CMakeLists.txt gives its libraries. STAGES_FILE sets INERTC_STAGES (in the
# order of the flow) and INERTC_STAGE_<stage> (the concepts of each), as src/CMakeLists.txt
# writes them; the two main files are checked at the stage of the library they link
# (INERTC_MAIN_<file>). Each violation is printed as "<file> includes inertc/<header>.hpp of
# stage <later>, after its own stage <stage>".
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

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) against the data flow (src/CMakeLists.txt)")
endif()
list(JOIN INERTC_STAGES " -> " flow)
message("every include follows the data flow: ${flow}")
