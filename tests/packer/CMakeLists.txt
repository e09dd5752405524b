# Packer tests: the library (pack, info, render) called directly, and the areal-pack CLI run as
# a child process (exit codes, one-line errors). Test images are written with OpenImageIO into
# a temporary directory.
add_executable(packer_test
  colour_test.cpp
  pack_test.cpp
  alpha_test.cpp
  inspect_test.cpp
  atomic_test.cpp
  render_test.cpp
  faults_test.cpp
  cli_test.cpp
  depth_test.cpp
  format_version_test.cpp)
target_link_libraries(packer_test PRIVATE areal_packer areal_packer_render areal_format_writer
  OpenImageIO::OpenImageIO GTest::gtest_main areal_warnings)
target_compile_definitions(packer_test PRIVATE AREAL_PACK_EXE="$<TARGET_FILE:areal-pack>")
# faults_test checks the packer's internal stderr filter directly.
target_include_directories(packer_test PRIVATE ${PROJECT_SOURCE_DIR}/packer/src)
add_dependencies(packer_test areal-pack)
# The environment reaches the areal-pack child processes of the CLI tests too. Full unwinding
# (fast_unwind_on_malloc=0) is what lets the suppression see the OpenImageIO frame.
gtest_discover_tests(packer_test DISCOVERY_TIMEOUT 60 PROPERTIES
  ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0:fast_unwind_on_malloc=0")
