# Viewer tests: geometry against closed forms, scene-file errors, every render mode against
# independent references (supersampling, the exact mode, closed forms), golden frames of the
# sample scenes, and the real window under Xvfb.
add_executable(viewer_test
  geometry_test.cpp
  scene_file_test.cpp
  render_test.cpp)
target_include_directories(viewer_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(viewer_test PRIVATE areal_view_core areal_format_writer GTest::gtest_main
  areal_warnings)
gtest_discover_tests(viewer_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer)
target_compile_definitions(viewer_test PRIVATE AREAL_VIEW_SAMPLES="${PROJECT_SOURCE_DIR}/samples/scenes")
