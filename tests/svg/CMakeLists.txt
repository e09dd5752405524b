# SVG front end tests (packer/src/svg): each grammar item, element, transform, colour and
# style rule, stroke outlines against closed-form areas, flattening against the exact
# curves, and the hostile inputs. Test SVGs are under tests/data/svg (ours, CC0).
add_executable(svg_test
  area_support.cpp
  colour_style_test.cpp
  elements_test.cpp
  flatten_test.cpp
  gradient_test.cpp
  hostile_test.cpp
  parse_basics_test.cpp
  path_data_test.cpp
  reference_raster.cpp
  rsvg_compare_test.cpp
  stroke_test.cpp
  transform_test.cpp)
target_include_directories(svg_test PRIVATE ${PROJECT_SOURCE_DIR}/packer/src/svg
  ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(svg_test PRIVATE areal_packer pugixml::pugixml OpenImageIO::OpenImageIO
  GTest::gtest_main
  areal_warnings)
target_compile_definitions(svg_test PRIVATE
  AREAL_SVG_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/svg")
gtest_discover_tests(svg_test DISCOVERY_TIMEOUT 60)
