# Vector textures (issue 7): composition, tree, VGEO, the runtime's vector leaf, against the
# independent slab reference (vector_reference.hpp) and rsvg-convert.
add_executable(vector_test
  vector_pack_test.cpp
  vector_hard_cases_test.cpp
  vgeo_corruption_test.cpp
  vgeo_closed_forms_test.cpp
  vector_rsvg_test.cpp
  vector_large_ring_test.cpp
  vector_size_test.cpp
  vector_gradient_test.cpp
  vector_cli_test.cpp
  # The leaf's own code, for its edge_integral (no public path reaches it; libareal hides it).
  ${PROJECT_SOURCE_DIR}/runtime/src/vector_payload.cpp)
target_include_directories(vector_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(vector_test PRIVATE AREAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AREAL_PACK_EXE="$<TARGET_FILE:areal-pack>")
add_dependencies(vector_test areal-pack)
target_link_libraries(vector_test PRIVATE areal_packer areal::areal areal_format_writer
  OpenImageIO::OpenImageIO GTest::gtest_main areal_warnings)
gtest_discover_tests(vector_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vector)
