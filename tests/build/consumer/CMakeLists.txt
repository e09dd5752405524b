# A user's project: finds the installed areal package and links the runtime, nothing else.
# tests/build/consumer_test.cmake configures it against a fresh install prefix.
cmake_minimum_required(VERSION 3.16)
project(areal_consumer LANGUAGES C CXX)

find_package(areal CONFIG REQUIRED)
message(STATUS "areal ${areal_VERSION} from ${areal_DIR}")
if(EXPECTED_PREFIX)
  # Guard against testing some other copy of the package (/usr, a user registry).
  file(REAL_PATH "${EXPECTED_PREFIX}" expected)
  file(REAL_PATH "${areal_DIR}" found)
  string(FIND "${found}" "${expected}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "found areal in ${found}, not under the tested prefix ${expected}")
  endif()
endif()

add_executable(areal_consumer_c consumer.c)
set_target_properties(areal_consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_compile_options(areal_consumer_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(areal_consumer_c PRIVATE areal::areal)

add_executable(areal_consumer_cpp consumer.cpp)
set_target_properties(areal_consumer_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF)
target_compile_options(areal_consumer_cpp PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(areal_consumer_cpp PRIVATE areal::areal)
