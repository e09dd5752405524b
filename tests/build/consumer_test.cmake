# Installs the build into a fresh prefix, then configures, builds and runs tests/build/consumer
# (a C and a C++ program that find_package(areal CONFIG REQUIRED) and link areal::areal) against
# it: what an embedder does with the installed package.
#
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=tests/build/consumer -DWORK_DIR=... -DCONFIG=Release
#         -DC_COMPILER=... -DCXX_COMPILER=... [-DEXTRA_FLAGS=...] -P consumer_test.cmake
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR C_COMPILER CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: ${what} failed (exit ${rc}):\n${out}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# Everything the build installs goes in; the consumer then uses only the runtime's package.
run("install into ${prefix}" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  --config "${CONFIG}")

# The exported targets must not mention any third-party package: an embedder's
# find_package(areal) would otherwise need OpenImageIO, TBB, ... installed too.
file(GLOB_RECURSE target_files "${prefix}/*/arealTargets*.cmake")
if(NOT target_files)
  message(FATAL_ERROR "consumer test: no arealTargets*.cmake under ${prefix}")
endif()
foreach(f IN LISTS target_files)
  file(STRINGS "${f}" deps REGEX "INTERFACE_LINK_LIBRARIES")
  foreach(d IN LISTS deps)
    # 'INTERFACE_LINK_LIBRARIES "\$<LINK_ONLY:Threads::Threads>;m"' -> the items. A static
    # archive may list what the C++ runtime itself needs (threads, libm); nothing else.
    string(REGEX REPLACE ".*INTERFACE_LINK_LIBRARIES[ ]*" "" value "${d}")
    string(REGEX REPLACE "[\"\\]|\\$<LINK_ONLY:|>" "" value "${value}")
    foreach(item IN LISTS value)
      if(NOT item STREQUAL "" AND NOT item MATCHES "^(Threads::Threads|-pthread|-lpthread|m|-lm)$")
        message(FATAL_ERROR "consumer test: ${f} exports link dependency '${item}': ${d}")
      endif()
    endforeach()
  endforeach()
endforeach()

set(configure_args -S "${SOURCE_DIR}" -B "${consumer_build}"
  -DCMAKE_BUILD_TYPE=${CONFIG}
  -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_PREFIX_PATH=${prefix}
  # Find this prefix's package and nothing a user registry or /usr might hold.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
  -DEXPECTED_PREFIX=${prefix})
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(EXTRA_FLAGS)
  list(APPEND configure_args "-DCMAKE_C_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
endif()
run("configure the consumer" "${CMAKE_COMMAND}" ${configure_args})
run("build the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${CONFIG}")

foreach(exe areal_consumer_c areal_consumer_cpp)
  set(path "${consumer_build}/${exe}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "consumer test: ${path} was not built")
  endif()
  run("run ${exe}" "${path}" "${WORK_DIR}")
  message(STATUS "${last_output}")
endforeach()
