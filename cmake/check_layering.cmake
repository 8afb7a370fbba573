# cmake -DSOURCE_DIR=<tree> -DSTAGES_FILE=<file> [-DREADME=<README.md>] -P check_layering.cmake
#
# Fails when a file of one stage includes a header of a later stage: the direction of the data
# flow that src/CMakeLists.txt gives its libraries. A stage is a pair of folders,
# include/inertc/<stage>/ and src/<stage>/; STAGES_FILE sets INERTC_STAGES (in the order of the
# flow), as src/CMakeLists.txt writes it, and the files of each stage are read from its folders.
# A file in the folders of stage X may include "inertc/<Y>/<name>.hpp" only for Y = X or a stage
# before X. The main files src/<main>.cpp (INERTC_MAINS) are checked at the stage of the library
# they link (INERTC_MAIN_<main>). Each violation is printed as "<file> includes
# inertc/<later>/<name>.hpp of stage <later>, after its own stage <stage>".
#
# -DLIGHT_STAGES=<stage;...>: no header of those stages reaches Eigen or CHOLMOD (<Eigen/...>,
# <cholmod.h>, <suitesparse/...>), directly or through the "inertc/..." headers it includes,
# followed transitively: their types are taken by reference (forward declarations) or copied
# into plain rows, so that a source of the stage that needs no matrix parses none. Each
# violation is printed as "<header> reaches <Eigen/Core>: <header> -> ... -> <Eigen/Core>".
cmake_minimum_required(VERSION 3.25)
include("${STAGES_FILE}")

set(index 0)
foreach(stage ${INERTC_STAGES})
  set(rank_of_stage_${stage} ${index})
  math(EXPR index "${index} + 1")
endforeach()

set(violations 0)
function(check_file file stage)
  file(STRINGS "${SOURCE_DIR}/${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]inertc/")
  foreach(line ${lines})
    if(line MATCHES "inertc/([a-z_0-9]+)/([a-z_0-9]+)\\.hpp")
      set(included ${CMAKE_MATCH_1})
      set(header "inertc/${CMAKE_MATCH_1}/${CMAKE_MATCH_2}.hpp")
      if(NOT DEFINED rank_of_stage_${included})
        message("${file} includes ${header}, whose folder is no stage")
        math(EXPR violations "${violations} + 1")
      elseif(rank_of_stage_${included} GREATER rank_of_stage_${stage})
        message("${file} includes ${header} of stage ${included}, after its own stage ${stage}")
        math(EXPR violations "${violations} + 1")
      endif()
    else()
      string(STRIP "${line}" line)
      message("${file}: '${line}' names no stage's folder (\"inertc/<stage>/<name>.hpp\")")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
  set(violations ${violations} PARENT_SCOPE)
endfunction()

foreach(stage ${INERTC_STAGES})
  file(GLOB files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/include/inertc/${stage}/*.hpp"
       "${SOURCE_DIR}/src/${stage}/*.cpp")
  set(headers_of_${stage})
  foreach(file ${files})
    check_file("${file}" ${stage})
    if(file MATCHES "^include/inertc/[a-z_0-9]+/([a-z_0-9]+)\\.hpp$")
      list(APPEND headers_of_${stage} ${CMAKE_MATCH_1})
    endif()
  endforeach()
endforeach()
foreach(main ${INERTC_MAINS})
  if(EXISTS "${SOURCE_DIR}/src/${main}.cpp")
    check_file("src/${main}.cpp" ${INERTC_MAIN_${main}})
  endif()
endforeach()

# README.md's table "The code, in the order the data flows" (when README is given): a row per
# library `inertc_<stage>` whose folder column is `<stage>/`, and every header of the folder
# named in the rows of its library.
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
    if(row MATCHES "^\\| `inertc_([a-z]+)` *\\| *`([a-z]+)/`")
      set(library ${CMAKE_MATCH_1})
      if(NOT CMAKE_MATCH_2 STREQUAL library)
        message("README.md's table of the code gives inertc_${library} the folder "
                "${CMAKE_MATCH_2}/, not ${library}/")
        math(EXPR violations "${violations} + 1")
      endif()
    elseif(row MATCHES "^\\| `inertc_([a-z]+)`")
      set(library ${CMAKE_MATCH_1})
      message("README.md's table of the code names no folder (`${library}/`) for inertc_${library}")
      math(EXPR violations "${violations} + 1")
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
    foreach(name ${headers_of_${stage}})
      if(NOT stage IN_LIST listed_under_${name})
        message("README.md's table of the code does not name ${name}.hpp in the row of its "
                "library inertc_${stage} (folder ${stage}/)")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
endif()

foreach(stage ${LIGHT_STAGES})
  file(GLOB light RELATIVE "${SOURCE_DIR}/include" "${SOURCE_DIR}/include/inertc/${stage}/*.hpp")
  foreach(start ${light})
    set(queue ${start})
    set(seen ${start})
    set(chain_${start} "${start}")
    while(queue)
      list(POP_FRONT queue header)
      file(STRINGS "${SOURCE_DIR}/include/${header}" lines
           REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
      foreach(line ${lines})
        if(line MATCHES "[\"<]((Eigen|suitesparse)/[^\">]*|cholmod[^\">]*)[\">]")
          message("include/${start} reaches <${CMAKE_MATCH_1}>: ${chain_${header}} -> "
                  "<${CMAKE_MATCH_1}>")
          math(EXPR violations "${violations} + 1")
          set(queue "")
          break()
        elseif(line MATCHES "\"(inertc/[^\"]+)\"")
          set(next ${CMAKE_MATCH_1})
          # A header the build generates (version.hpp) is not in the tree, and includes none.
          if(NOT next IN_LIST seen AND EXISTS "${SOURCE_DIR}/include/${next}")
            list(APPEND seen ${next})
            list(APPEND queue ${next})
            set(chain_${next} "${chain_${header}} -> ${next}")
          endif()
        endif()
      endforeach()
    endwhile()
  endforeach()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) against the data flow, README rows out of "
                      "step with the stages' folders, or light headers that reach Eigen or "
                      "CHOLMOD")
endif()
list(JOIN INERTC_STAGES " -> " flow)
message("every include follows the data flow: ${flow}")
