# Format reader/writer tests: they depend on the format code only (not the runtime).
add_executable(format_test
  crc32_test.cpp
  writer_test.cpp
  reader_test.cpp
  tree_rules_test.cpp
  fuzz_test.cpp)
target_link_libraries(format_test PRIVATE areal_format_writer GTest::gtest_main areal_warnings)
gtest_discover_tests(format_test DISCOVERY_TIMEOUT 60)
