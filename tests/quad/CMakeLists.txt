# Quad integral tests (issue 3): the article's fragment cover, the exact mode, the hard cases
# and the accuracy properties. Textures are built in memory by tests/support's fixture.
# fragment_cover.cpp (pure geometry, no dependencies) is compiled in as well, so its unit
# tests can reach the internals that libareal keeps hidden.
add_executable(quad_test
  fragment_cover_test.cpp
  quad_cases_test.cpp
  quad_accuracy_test.cpp
  quad_paths_test.cpp
  quad_switch_test.cpp
  quad_hostile_test.cpp
  content_kinds_test.cpp
  walk_approx_test.cpp
  balanced_cover_test.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/fragment_cover.cpp
  # The walk and its payloads, for walk_approx_test (libareal hides them).
  ${PROJECT_SOURCE_DIR}/runtime/src/content.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/payload.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/raster_green.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/raster_sat.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/raster_blocked.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/vector_payload.cpp
  $<TARGET_OBJECTS:areal_format_reader>)
target_include_directories(quad_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/runtime/src)
find_package(Threads REQUIRED)
target_link_libraries(quad_test PRIVATE areal::areal areal_format_writer GTest::gtest_main
  Threads::Threads areal_warnings)
gtest_discover_tests(quad_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS quad)

# Quads and polygons on textures the packer made: vector content (vector_art.hpp: clamp's
# edge profile against the ordinary walks on a squeezed region, the cover with the walk's
# approximation against the exact mode), polygons along node lines on vector and raster
# trees, long vertical edges on raster files (the exact walks' rectangle shortcut), and the
# blocked raster payload against the 64-bit table (the raster fast paths on RBLK). packed_in_memory.hpp holds the packed bytes.
add_executable(packed_quad_test clamp_profile_test.cpp vector_cover_test.cpp
  polygon_on_node_lines_test.cpp vertical_edges_test.cpp
  blocked_quad_test.cpp)
target_compile_definitions(packed_quad_test PRIVATE
  AREAL_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_include_directories(packed_quad_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(packed_quad_test PRIVATE areal_packer areal::areal GTest::gtest_main
  areal_warnings)
gtest_discover_tests(packed_quad_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS quad)
