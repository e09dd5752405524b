# areal_quad_micro: the quad integral's cost per footprint class (issue 3's performance work),
# the integral alone, no supersampling or OpenImageIO. A program that prints a table; not a
# test. Include from bench/CMakeLists.txt with include(micro.cmake).
add_executable(areal_quad_micro ${CMAKE_CURRENT_LIST_DIR}/quad_micro.cpp)
target_include_directories(areal_quad_micro SYSTEM PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../tests/support)
target_link_libraries(areal_quad_micro PRIVATE areal::areal areal::format_writer areal_warnings)
