# Fails when a source file under DIR includes a header from a forbidden module: the layering
# rule that hal/ is a leaf (interfaces and their data types) that firmware/, platform/ and
# sim_host/ build on, never the other way round.
#   cmake -DDIR=<folder> -DFORBIDDEN=<module,module...> [-DEXPECT=<file,file...>] -P check_includes.cmake
# With EXPECT the check is inverted, to prove it can fail: it succeeds only when it finds
# forbidden includes in exactly the files EXPECT names (file names, no folder).

cmake_minimum_required(VERSION 3.20)  # IN_LIST in a -P script

if(NOT DIR OR NOT FORBIDDEN)
  message(FATAL_ERROR "usage: cmake -DDIR=<folder> -DFORBIDDEN=<module,...> [-DEXPECT=...] -P check_includes.cmake")
endif()
if(NOT IS_DIRECTORY "${DIR}")
  message(FATAL_ERROR "check_includes: '${DIR}' is not a directory")
endif()

string(REPLACE "," "|" forbidden_alt "${FORBIDDEN}")
# `#include "firmware/..."` or `#include <firmware/...>`, any spacing after '#'.
set(pattern "^[ \t]*#[ \t]*include[ \t]*[\"<](${forbidden_alt})/")

file(GLOB_RECURSE sources "${DIR}/*.hpp" "${DIR}/*.cpp" "${DIR}/*.h" "${DIR}/*.cc" "${DIR}/*.ipp")
if(NOT sources)
  message(FATAL_ERROR "check_includes: no source files under ${DIR}")
endif()

set(found "")
set(offenders "")
foreach(src IN LISTS sources)
  file(STRINGS "${src}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "${pattern}")
      file(RELATIVE_PATH rel "${DIR}" "${src}")
      list(APPEND found "${rel}: ${line}")
      get_filename_component(name "${src}" NAME)
      list(APPEND offenders "${name}")
    endif()
  endforeach()
endforeach()
list(LENGTH sources count)

if(NOT DEFINED EXPECT)
  if(found)
    list(JOIN found "\n  " shown)
    message(FATAL_ERROR "check_includes: files under ${DIR} include ${FORBIDDEN}:\n  ${shown}")
  endif()
  message(STATUS "check_includes: ${count} files under ${DIR}, none includes ${FORBIDDEN}")
  return()
endif()

string(REPLACE "," ";" expected "${EXPECT}")
if(NOT found)
  message(FATAL_ERROR "check_includes: expected forbidden includes in ${DIR}, found none")
endif()
foreach(e IN LISTS expected)
  if(NOT e IN_LIST offenders)
    list(JOIN found "\n  " shown)
    message(FATAL_ERROR "check_includes: '${e}' not flagged; found:\n  ${shown}")
  endif()
endforeach()
list(REMOVE_DUPLICATES offenders)
foreach(o IN LISTS offenders)
  if(NOT o IN_LIST expected)
    message(FATAL_ERROR "check_includes: '${o}' flagged but not expected")
  endif()
endforeach()
message(STATUS "check_includes: fixture flagged as expected (${offenders})")
