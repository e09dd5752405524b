# The blocked raster payload (SPEC.md 3.6): the runtime view against an exact integer
# reference and the 64-bit table, the builder, the section's validation. The runtime's
# internal classes are compiled in directly (libareal hides them); the builder comes from
# the packer library, so these tests need the tools.
if(TARGET areal_packer)
  add_executable(raster_blocked_test
    raster_blocked_test.cpp
    rblk_reader_test.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/raster_blocked.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/raster_sat.cpp)
  target_include_directories(raster_blocked_test PRIVATE
    ${PROJECT_SOURCE_DIR}/runtime/src ${PROJECT_SOURCE_DIR}/runtime/include
    ${PROJECT_SOURCE_DIR}/packer/src ${PROJECT_SOURCE_DIR}/formats/include)
  target_link_libraries(raster_blocked_test PRIVATE areal_packer TBB::tbb GTest::gtest_main
    areal_warnings)
  gtest_discover_tests(raster_blocked_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS raster)

  # The public API on files packed both ways (needs the packer and OpenImageIO).
  add_executable(raster_blocked_api_test blocked_api_test.cpp)
  target_compile_definitions(raster_blocked_api_test PRIVATE
    AREAL_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
  target_include_directories(raster_blocked_api_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(raster_blocked_api_test PRIVATE areal::areal areal_packer
    OpenImageIO::OpenImageIO GTest::gtest_main areal_warnings)
  gtest_discover_tests(raster_blocked_api_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS raster)
endif()
