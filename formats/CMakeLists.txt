# The format: the one thing packer and runtime share (SPEC.md is the contract).
# areal_format_reader is dependency-free and compiled into the runtime library;
# areal_format_writer is for the packer and tests.
add_library(areal_format_reader OBJECT src/crc32.cpp src/reader.cpp src/vgeo_reader.cpp src/rblk_reader.cpp src/meta_reader.cpp)
target_include_directories(areal_format_reader PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
set_target_properties(areal_format_reader PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(areal_format_reader PRIVATE areal_warnings)

add_library(areal_format_writer STATIC src/writer.cpp src/temporary_files.cpp src/builder.cpp
  src/meta_writer.cpp)
target_include_directories(areal_format_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(areal_format_writer PUBLIC areal_format_reader PRIVATE areal_warnings)
add_library(areal::format_writer ALIAS areal_format_writer)
# The writer checksums large sections on several std::threads.
find_package(Threads REQUIRED)
target_link_libraries(areal_format_writer PRIVATE Threads::Threads)
