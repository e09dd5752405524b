# areal-view: the Embree ray tracer that previews anti-aliased results (docs/VIEWER.md).
#
#   areal_view_camera  camera, corner-ray grid, footprint quads and their measures; standard
#                      library only, so the benchmarks share it (include <areal/view/...>)
#   areal_view_core    everything else the viewer does, linked by areal-view and the tests
#   areal-view         the command line
find_package(embree 3 CONFIG REQUIRED)   # target: embree (headers embree3/rtcore.h)
find_package(glfw3 3.3 CONFIG REQUIRED)  # target: glfw
find_package(draco CONFIG REQUIRED)      # target: draco::draco
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(OpenGL REQUIRED)

add_library(areal_view_camera STATIC src/camera.cpp src/footprint.cpp)
target_include_directories(areal_view_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(areal_view_camera PRIVATE areal_warnings)
add_library(areal::view_camera ALIAS areal_view_camera)

add_library(areal_view_core STATIC
  src/bitmap_font.cpp
  src/cells.cpp
  src/exact_pieces.cpp
  src/heatmap.cpp
  src/image_io.cpp
  src/mesh.cpp
  src/orbit.cpp
  src/primitives.cpp
  src/progress_bar.cpp
  src/render.cpp
  src/scene_file.cpp
  src/session.cpp
  src/textures.cpp
  src/tracer.cpp
  src/transform.cpp
  src/view_bench.cpp
  src/viewer_window.cpp)
target_include_directories(areal_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(areal_view_core
  PUBLIC areal_view_camera areal::areal areal_packer
  PRIVATE embree glfw OpenGL::GL draco::draco nlohmann_json::nlohmann_json
          OpenImageIO::OpenImageIO TBB::tbb Threads::Threads areal_warnings)

add_executable(areal-view src/main.cpp src/cli.cpp)
target_link_libraries(areal-view PRIVATE areal_view_core embree glfw draco::draco areal_warnings)
areal_install_tool(areal-view)  # cmake/AREALInstall.cmake: $ORIGIN run path to libareal
