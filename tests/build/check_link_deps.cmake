# Checks that a shared library needs nothing beyond the C/C++ runtime: the embedder's promise
# (issue 2: "an embedder links it without pulling in OpenImageIO, CGAL or Embree").
#
#   cmake -DLIBRARY=path/libareal.so -DREADELF=readelf [-DALLOW_EXTRA=regex] -P check_link_deps.cmake
#
# Reads the dynamic section (readelf -d) and fails, naming each offender, if any NEEDED entry
# is not libstdc++, libm, libgcc_s, libc or the dynamic loader (ALLOW_EXTRA adds, for example,
# the sanitizer runtimes in an AREAL_SANITIZE build).
cmake_minimum_required(VERSION 3.25)
foreach(var LIBRARY READELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_link_deps: -D${var}=... is required")
  endif()
endforeach()
if(NOT EXISTS "${LIBRARY}")
  message(FATAL_ERROR "check_link_deps: ${LIBRARY} does not exist (build it first)")
endif()

execute_process(COMMAND "${READELF}" --file-header --dynamic --wide "${LIBRARY}"
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_link_deps: ${READELF} failed on ${LIBRARY}: ${err}")
endif()
if(NOT out MATCHES "Type:[ \t]+DYN")
  message(FATAL_ERROR "check_link_deps: ${LIBRARY} is not an ELF shared object")
endif()

string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*\\[[^]\n]+\\]" lines "${out}")
set(needed "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE ".*\\[([^]]+)\\]$" "\\1" lib "${line}")
  list(APPEND needed "${lib}")
endforeach()
if(NOT needed)
  # A C++ library always needs at least libc; an empty list means the parse went wrong,
  # and a check that cannot see anything must not pass.
  message(FATAL_ERROR "check_link_deps: found no NEEDED entries in ${LIBRARY}:\n${out}")
endif()

set(allowed "^(libstdc\\+\\+\\.so\\.[0-9]+|libm\\.so\\.[0-9]+|libgcc_s\\.so\\.[0-9]+|libc\\.so\\.[0-9]+|ld-linux[-a-z0-9_]*\\.so\\.[0-9]+)$")
set(bad "")
foreach(lib IN LISTS needed)
  if(lib MATCHES "${allowed}")
    continue()
  endif()
  if(DEFINED ALLOW_EXTRA AND NOT ALLOW_EXTRA STREQUAL "" AND lib MATCHES "${ALLOW_EXTRA}")
    continue()
  endif()
  list(APPEND bad "${lib}")
endforeach()

list(JOIN needed ", " needed_text)
if(bad)
  list(JOIN bad ", " bad_text)
  # NOTICE, not FATAL_ERROR, carries the text: CMake re-wraps error messages, and the
  # self-test matches this line whole.
  message(NOTICE "link check FAILED: ${LIBRARY} needs ${bad_text} "
    "(allowed: the C/C++ runtime only; all NEEDED: ${needed_text})")
  message(FATAL_ERROR "link check failed")
endif()
message(STATUS "link check passed: ${LIBRARY} needs only ${needed_text}")
