# bench: programs that measure and print tables; never part of the test run (CTest does not
# know them). Build with -DCMAKE_BUILD_TYPE=Release for numbers worth reporting.
#
#   areal_quad_bench  speed against error of the quad integral (issue 3), side by side with
#                     N x N supersampling and OpenImageIO's TextureSystem.
#
# The bench may link OpenImageIO (for the TextureSystem it compares against); the runtime
# library it measures does not.

# Its cameras, corner grids and footprint quads are the viewer's (areal_view_camera).
add_executable(areal_quad_bench quad_bench.cpp)
# The test fixture packs an in-memory image straight through the format writer, so the
# texture the bench measures is exact and independent of the packer and of image I/O.
target_include_directories(areal_quad_bench SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# --payload blocked packs the textures with the packer library (RBLK, areal-pack's default).
target_link_libraries(areal_quad_bench PRIVATE
  areal::areal areal::format_writer areal::view_camera areal_packer OpenImageIO::OpenImageIO
  areal_warnings)

# integrate_rect of the blocked raster payload beside the 64-bit table (issue 11; H6).
add_executable(areal_raster_bench raster_bench.cpp)
target_link_libraries(areal_raster_bench PRIVATE areal::areal areal_warnings)

# areal_vector_bench: the quad integral on vector art (SVG samples) beside supersampling and
# OpenImageIO, and the flat-cost check (issue 7).
add_executable(areal_vector_bench vector_bench.cpp)
target_compile_definitions(areal_vector_bench PRIVATE AREAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(areal_vector_bench PRIVATE
  areal::areal areal_packer areal_view_camera OpenImageIO::OpenImageIO areal_warnings)

# areal_quad_micro: the quad integral alone per footprint class (bench/micro.cmake).
include(micro.cmake)
