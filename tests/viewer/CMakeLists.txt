# Viewer tests: geometry against closed forms, scene-file errors, every render mode against
# independent references (supersampling, the exact mode, closed forms), golden frames of the
# sample scenes, and the real window under Xvfb.
add_executable(viewer_test
  geometry_test.cpp
  scene_file_test.cpp
  render_test.cpp
  refused_test.cpp
  horizon_test.cpp
  heatmap_test.cpp)
target_include_directories(viewer_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(viewer_test PRIVATE areal_view_core areal_format_writer GTest::gtest_main TBB::tbb
  areal_warnings)
gtest_discover_tests(viewer_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer)
target_compile_definitions(viewer_test PRIVATE AREAL_VIEW_SAMPLES="${PROJECT_SOURCE_DIR}/samples/scenes")

# Golden frames of the sample scenes, and the window under Xvfb (skipped without xvfb-run;
# its input test also without xdotool).
set(VIEWER_SCENES plane_checker plane_checker_vector plane_lines plane_vector cylinder_text
  sphere_photo torus_mesh quad_vector poster_far)
foreach(scene ${VIEWER_SCENES})
  add_test(NAME viewer_golden_${scene}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh $<TARGET_FILE:areal-view>
      ${PROJECT_SOURCE_DIR}/samples/scenes/${scene}.json
      ${CMAKE_CURRENT_SOURCE_DIR}/golden/${scene}.png ${CMAKE_CURRENT_BINARY_DIR}/golden_out)
  set_tests_properties(viewer_golden_${scene} PROPERTIES LABELS viewer TIMEOUT 120)
endforeach()
# --pack-full-depth reaches the packer: the on-the-fly texture reports full depth.
add_test(NAME viewer_pack_full_depth
  COMMAND $<TARGET_FILE:areal-view> ${PROJECT_SOURCE_DIR}/samples/scenes/quad_vector.json
    --size 16x12 --pack-full-depth -o ${CMAKE_CURRENT_BINARY_DIR}/full_depth.png)
set_tests_properties(viewer_pack_full_depth PROPERTIES LABELS viewer TIMEOUT 60
  PASS_REGULAR_EXPRESSION "on the fly: [0-9]+ bytes, full depth")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME viewer_window_xvfb
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:areal-view>
      ${PROJECT_SOURCE_DIR}/samples/scenes/sphere_photo.json ${CMAKE_CURRENT_BINARY_DIR}/window_out)
  # RESOURCE_LOCK: xvfb-run -a picks the first free display by its lock file, and two runs
  # starting together can pick the same one.
  set_tests_properties(viewer_window_xvfb PROPERTIES LABELS viewer TIMEOUT 120
    RESOURCE_LOCK xvfb)
  # Keys and mouse as real X events (xdotool): mode keys, orbit drag, reset, quit.
  find_program(XDOTOOL xdotool)
  if(XDOTOOL)
    add_test(NAME viewer_window_input_xvfb
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window_input_test.sh $<TARGET_FILE:areal-view>
        ${PROJECT_SOURCE_DIR}/samples/scenes/sphere_photo.json
        ${CMAKE_CURRENT_BINARY_DIR}/window_input_out)
    set_tests_properties(viewer_window_input_xvfb PROPERTIES LABELS viewer TIMEOUT 300
      RESOURCE_LOCK xvfb)
  endif()
endif()
