# The SVG front end (svg.hpp): compiled into areal_packer, included from
# packer/CMakeLists.txt. XML through Debian's pugixml.
target_sources(areal_packer PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/arc.cpp
  ${CMAKE_CURRENT_LIST_DIR}/colour_parse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dash.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flatten.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gradient.cpp
  ${CMAKE_CURRENT_LIST_DIR}/length.cpp
  ${CMAKE_CURRENT_LIST_DIR}/number_scan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_data.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ring_clip.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_paint.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stroke.cpp
  ${CMAKE_CURRENT_LIST_DIR}/style.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svg_parse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transform_parse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/viewport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/xml_document.cpp)
target_link_libraries(areal_packer PRIVATE pugixml::pugixml)
