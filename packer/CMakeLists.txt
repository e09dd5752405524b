# packer: the packing library (areal_packer: pack + info, no runtime dependency), the render
# path (areal_packer_render: links the runtime) and the areal-pack CLI on top of both.
add_library(areal_packer STATIC
  src/colour.cpp
  src/pack.cpp
  src/raster_source.cpp
  src/raster_table.cpp
  src/raster_blocked_build.cpp
  src/raster_blocked_build_pack.cpp
  src/raster_depth.cpp
  src/memory_budget.cpp
  src/stderr_filter.cpp
  src/inspect.cpp
  src/vector_size.cpp)
target_include_directories(areal_packer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(areal_packer PRIVATE AREAL_PACKER_VERSION="${PROJECT_VERSION}")
target_link_libraries(areal_packer
  PUBLIC areal_format_writer
  PRIVATE OpenImageIO::OpenImageIO TBB::tbb areal_warnings)
add_library(areal::packer ALIAS areal_packer)
include(${CMAKE_CURRENT_SOURCE_DIR}/src/svg/sources.cmake)  # the SVG front end (svg.hpp)

add_library(areal_packer_render STATIC src/render.cpp)
target_link_libraries(areal_packer_render
  PUBLIC areal_packer areal::areal
  PRIVATE OpenImageIO::OpenImageIO TBB::tbb areal_warnings)

add_executable(areal-pack src/main.cpp)
target_link_libraries(areal-pack PRIVATE areal_packer areal_packer_render CLI11::CLI11
  areal_warnings)
areal_install_tool(areal-pack)  # cmake/AREALInstall.cmake: $ORIGIN run path

# Many textures per run, META contents for --update, progress (issue 12; H5).
target_sources(areal_packer PRIVATE src/metadata.cpp src/batch.cpp src/progress.cpp)
target_link_libraries(areal_packer PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)
target_sources(areal-pack PRIVATE src/pack_command.cpp)

# Vector art (issue 7; H3b): composition with CGAL, the tree, VGEO. CGAL stays in these files.
target_sources(areal_packer PRIVATE src/vector/compose.cpp src/vector/gradient_cut.cpp
  src/vector/vector_tree.cpp
  src/vector/vgeo_write.cpp src/vector/vector_pack.cpp src/vector/vector_pack_svg.cpp
  src/vector/svg_bridge.cpp)
target_link_libraries(areal_packer PRIVATE CGAL::CGAL)
