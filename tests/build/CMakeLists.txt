# Build-level tests: what an embedder gets from libareal.
#   build.runtime_link_deps         the shared library needs only the C/C++ runtime
#   build.link_check_rejects_oiio   ...and that check does fail on a library that needs more
#   build.runtime_exported_symbols  the C API is exported, internals are hidden
#   build.install_consumer          cmake --install, then a C and a C++ program build and run
#                                   against the installed package (find_package(areal) and
#                                   pkg-config areal.pc); the installed areal-pack runs
#                                   (pack, info, render) from a moved copy of the prefix

set(_sanitizer_flags "")
set(_sanitizer_libs "")
if(AREAL_SANITIZE)
  set(_sanitizer_flags "-fsanitize=address,undefined")
  set(_sanitizer_libs "^lib(asan|ubsan)\\.so\\.[0-9]+$")
endif()

get_target_property(_areal_type areal TYPE)
if(_areal_type STREQUAL "SHARED_LIBRARY")
  find_program(AREAL_READELF NAMES readelf REQUIRED)
  find_program(AREAL_NM NAMES nm REQUIRED)

  add_test(NAME build.runtime_link_deps
    COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:areal> -DREADELF=${AREAL_READELF}
            "-DALLOW_EXTRA=${_sanitizer_libs}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_deps.cmake)

  # The check must be able to fail: run it on OpenImageIO's library, which needs dozens of
  # libraries, and expect its failure message naming them.
  if(TARGET OpenImageIO::OpenImageIO)
    add_test(NAME build.link_check_rejects_oiio
      COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:OpenImageIO::OpenImageIO>
              -DREADELF=${AREAL_READELF} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_deps.cmake)
    set_tests_properties(build.link_check_rejects_oiio PROPERTIES LABELS build
      PASS_REGULAR_EXPRESSION "link check FAILED: [^\n]* needs [^\n]*libOpenImageIO_Util")
  endif()

  add_test(NAME build.runtime_exported_symbols
    COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:areal> -DNM=${AREAL_NM}
            -DHEADER=${PROJECT_SOURCE_DIR}/runtime/include/areal/areal.h
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exported_symbols.cmake)
else()
  message(STATUS "libareal is a ${_areal_type}: the link-dependency and symbol tests need a "
    "shared library and are skipped (the consumer test still runs)")
endif()

# pkg-config and ldd are optional: without them the pkg-config and run-path checks are skipped.
find_program(AREAL_PKG_CONFIG NAMES pkgconf pkg-config)
find_program(AREAL_LDD NAMES ldd)
add_test(NAME build.install_consumer
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
          -DCONFIG=$<CONFIG>
          -DGENERATOR=${CMAKE_GENERATOR}
          -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          "-DEXTRA_FLAGS=${_sanitizer_flags}"
          -DPKG_CONFIG=${AREAL_PKG_CONFIG} -DLDD=${AREAL_LDD}
          -DSAMPLE=${PROJECT_SOURCE_DIR}/samples/checker.png
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(build.install_consumer PROPERTIES TIMEOUT 300)

set_tests_properties(build.install_consumer PROPERTIES LABELS build)
if(TEST build.runtime_link_deps)
  set_tests_properties(build.runtime_link_deps build.runtime_exported_symbols
    PROPERTIES LABELS build)
endif()

# The viewer placeholder links Embree 3, GLFW and Draco; running it proves they load.
if(TARGET areal-view)
  add_test(NAME build.viewer_links_dependencies COMMAND areal-view --version)
  set_tests_properties(build.viewer_links_dependencies PROPERTIES LABELS build
    PASS_REGULAR_EXPRESSION "Embree 3\\.[0-9]+\\.[0-9]+\n  GLFW 3\\.[0-9]+[^\n]*\n  Draco 1\\.")
  # Without a scene it says so and exits 2 (a usage error), never 0.
  add_test(NAME build.viewer_usage_exit_status
    COMMAND sh -c "\"$0\" 2>&1 | grep 'no scene file given' && { \"$0\"; test $? -eq 2; }"
            $<TARGET_FILE:areal-view>)
  set_tests_properties(build.viewer_usage_exit_status PROPERTIES LABELS build)
endif()
