# libareal: the embeddable runtime. C++ standard library only.
add_library(areal
  src/status.cpp
  src/mapped_file.cpp
  src/texture.cpp
  src/raster_sat.cpp
  src/raster_blocked.cpp
  src/payload.cpp
  src/vector_payload.cpp
  src/content.cpp
  src/raster_green.cpp
  src/wrap_axis.cpp
  src/rect_integral.cpp
  src/fragment_cover.cpp
  src/quad_integral.cpp
  src/plane_polygon.cpp
  src/polygon_integral.cpp
  src/c_api.cpp
  $<TARGET_OBJECTS:areal_format_reader>)
add_library(areal::areal ALIAS areal)
target_include_directories(areal
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/formats/include)
target_compile_definitions(areal PRIVATE AREAL_BUILDING)
if(NOT BUILD_SHARED_LIBS)
  # Default: a shared library with hidden visibility; see export.h.
endif()
set_target_properties(areal PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON)
# BUILD_INTERFACE: the warning flags are for building libareal, not part of its export.
target_link_libraries(areal PRIVATE $<BUILD_INTERFACE:areal_warnings>)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS areal EXPORT arealTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/areal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT arealTargets NAMESPACE areal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/areal)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/arealConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/arealConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/areal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/arealConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/arealConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/arealConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/areal)
areal_install_pkgconfig(areal)
