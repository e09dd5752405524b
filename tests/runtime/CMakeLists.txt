# Runtime tests: rectangle integrals against brute force, wrap modes, opening and bad input,
# the C API, concurrency. Textures are built in memory by tests/support's fixture (through
# the format writer), so these tests need neither the packer nor OpenImageIO. wrap_axis.cpp
# (no dependencies) is compiled in too, so its unit test can reach what libareal hides.
add_executable(runtime_test
  rect_integral_test.cpp
  wrap_test.cpp
  wrap_axis_test.cpp
  open_test.cpp
  c_api_test.cpp
  concurrency_test.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/wrap_axis.cpp)
target_include_directories(runtime_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/runtime/src)
find_package(Threads REQUIRED)
target_link_libraries(runtime_test PRIVATE areal::areal areal_format_writer GTest::gtest_main
  Threads::Threads areal_warnings)
gtest_discover_tests(runtime_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime)
