# Checks libareal's dynamic symbol table:
# - every function the C header declares with AREAL_API is exported;
# - none of libareal's own symbols is left undefined (a shared library links without them,
#   and only an embedder's link would find out);
# - nothing internal (areal::detail, areal::format) is exported: the library is built with
#   hidden visibility, so an embedder sees the API and not, say, the format reader's crc32
#   that could clash with theirs.
#
#   cmake -DLIBRARY=libareal.so -DNM=nm -DHEADER=areal.h -P check_exported_symbols.cmake
cmake_minimum_required(VERSION 3.25)
foreach(var LIBRARY NM HEADER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_exported_symbols: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND "${NM}" --dynamic --defined-only --demangle "${LIBRARY}"
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_exported_symbols: ${NM} failed on ${LIBRARY}: ${err}")
endif()
# "0000000000012340 T areal_open_file" -> the name after the type letter.
string(REGEX MATCHALL "[0-9a-f]+ [A-Za-z] [^\n]+" lines "${out}")
set(exported "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^[0-9a-f]+ [A-Za-z] " "" name "${line}")
  list(APPEND exported "${name}")
endforeach()

# Its own symbols that it uses but nothing defines.
execute_process(COMMAND "${NM}" --dynamic --undefined-only --demangle "${LIBRARY}"
  OUTPUT_VARIABLE undefined_out RESULT_VARIABLE rc)
string(REGEX MATCHALL "U [^\n]+" undefined_lines "${undefined_out}")
set(unresolved "")
foreach(line IN LISTS undefined_lines)
  string(REGEX REPLACE "^U " "" name "${line}")
  if(name MATCHES "^areal_" OR name MATCHES "areal::")
    list(APPEND unresolved "${name}")
  endif()
endforeach()

# The C API: every "AREAL_API <type> name(" in the header.
file(READ "${HEADER}" header)
string(REGEX MATCHALL "AREAL_API[^;(]*[ *](areal_[a-z0-9_]+)[ \t]*\\(" decls "${header}")
set(missing "")
set(api_count 0)
foreach(decl IN LISTS decls)
  string(REGEX REPLACE ".*[ *](areal_[a-z0-9_]+)[ \t]*\\($" "\\1" fn "${decl}")
  math(EXPR api_count "${api_count} + 1")
  list(FIND exported "${fn}" at)
  if(at EQUAL -1)
    list(APPEND missing "${fn}")
  endif()
endforeach()
if(api_count LESS 5)
  message(FATAL_ERROR "check_exported_symbols: parsed only ${api_count} AREAL_API functions "
    "from ${HEADER}; the header's layout changed and this check must follow it")
endif()

set(leaked "")
foreach(name IN LISTS exported)
  if(name MATCHES "areal::(detail|format)::" OR name MATCHES "^areal::[a-z_0-9]+::")
    if(NOT name MATCHES "^(typeinfo|vtable|std::)")
      list(APPEND leaked "${name}")
    endif()
  endif()
endforeach()

if(missing OR leaked OR unresolved)
  set(report "symbol check FAILED for ${LIBRARY}:")
  foreach(kind missing leaked unresolved)
    if(${kind})
      if(kind STREQUAL "missing")
        string(APPEND report "\n  C API functions not exported:")
      elseif(kind STREQUAL "leaked")
        string(APPEND report "\n  internal symbols exported:")
      else()
        string(APPEND report "\n  own symbols used but defined nowhere (undefined references):")
      endif()
      foreach(name IN LISTS ${kind})
        string(APPEND report "\n    ${name}")
      endforeach()
    endif()
  endforeach()
  message(NOTICE "${report}")
  message(FATAL_ERROR "symbol check failed")
endif()
list(LENGTH exported n)
message(STATUS "symbol check passed: all ${api_count} C API functions exported, no internal "
  "symbols among the ${n} exported, no undefined references of its own")
