# inertc_check_unique_test_names(FILES...): stops the configuration when two Catch2 test cases,
# in any of FILES, have the same name. catch_discover_tests gives both executables' tests to one
# CTest, which keeps one test of a name and merges the labels, so the second test would never
# run alone and `ctest -L unit` would also run a regression test. Names are read as Catch2 reads
# them: the string literals after TEST_CASE(, adjacent literals joined, over any line breaks.
# The text is walked with string(FIND) rather than a list of matches because names may hold
# the characters ';' and '[' that CMake's lists would split or join on.
function(inertc_check_unique_test_names)
  set(duplicates "")
  foreach(file IN LISTS ARGN)
    file(READ "${file}" text)
    file(RELATIVE_PATH shown "${PROJECT_SOURCE_DIR}" "${file}")
    while(TRUE)
      string(FIND "${text}" "TEST_CASE(" at)
      if(at EQUAL -1)
        break()
      endif()
      math(EXPR after "${at} + 10")
      string(SUBSTRING "${text}" ${after} -1 text)
      string(REGEX MATCH "^[ \t\r\n]*(\"[^\"\n]*\"[ \t\r\n]*)+" literals "${text}")
      if(literals STREQUAL "")
        continue()  # a macro's definition or a mention in a comment, not a test case
      endif()
      string(REGEX REPLACE "\"[ \t\r\n]*\"" "" name "${literals}")
      string(STRIP "${name}" name)
      string(REGEX REPLACE "^\"|\"$" "" name "${name}")
      string(SHA1 key "${name}")
      if(DEFINED seen_${key})
        string(APPEND duplicates "\n  \"${name}\": ${seen_${key}} and ${shown}")
      else()
        set(seen_${key} "${shown}")
      endif()
    endwhile()
  endforeach()
  if(NOT duplicates STREQUAL "")
    message(FATAL_ERROR "Two test cases have the same name, which CTest would merge into one "
                        "test; rename one of each:${duplicates}")
  endif()
endfunction()
