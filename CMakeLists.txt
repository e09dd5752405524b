cmake_minimum_required(VERSION 3.25)
project(areal VERSION 0.1.0 DESCRIPTION "Exact area-integral texture filtering" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AREAL_BUILD_TOOLS "Build the packer and the viewer (needs OpenImageIO, Embree, GLFW...)" ON)
option(AREAL_BUILD_TESTS "Build the test suite" ON)
option(AREAL_BUILD_BENCH "Build the benchmarks" ON)
option(AREAL_WERROR "Treat warnings in project code as errors" OFF)
option(AREAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AREAL_SHARED "Build libareal as a shared library (OFF: a static archive)" ON)
option(AREAL_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; see scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)  # CMAKE_INSTALL_LIBDIR etc. for every directory's install rules
include(AREALWarnings)
include(AREALInstall)  # relocatable tool run path, pkg-config file

if(AREAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(AREAL_FUZZ)
  # Coverage instrumentation and sanitizers for everything the harnesses call.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(formats)
# Only the runtime follows AREAL_SHARED: internal libraries (format writer, packer, test
# support) keep the types their own CMakeLists give them.
block(SCOPE_FOR VARIABLES)
  set(BUILD_SHARED_LIBS ${AREAL_SHARED})
  add_subdirectory(runtime)
endblock()

if(AREAL_BUILD_TOOLS)
  include(AREALDependencies)
  add_subdirectory(packer)
  add_subdirectory(viewer)
endif()

if(AREAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AREAL_BUILD_BENCH AND AREAL_BUILD_TOOLS)
  add_subdirectory(bench)
endif()
