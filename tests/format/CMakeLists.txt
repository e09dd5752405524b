# Format reader/writer tests: they depend on the format code only (not the runtime library).
add_executable(format_test
  crc32_test.cpp
  writer_test.cpp
  reader_test.cpp
  tree_rules_test.cpp
  fuzz_test.cpp
  fixture_compat_test.cpp
  temporary_files_test.cpp
  builder_test.cpp)
# fixture_compat_test includes the runtime tests' fixture, which names the runtime's public
# types (header only: the runtime library is not linked).
target_include_directories(format_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(format_test PRIVATE areal_format_writer GTest::gtest_main areal_warnings)
gtest_discover_tests(format_test DISCOVERY_TIMEOUT 60)
