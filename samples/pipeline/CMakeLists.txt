# A sample asset pipeline: packs its textures as build steps with areal_add_textures().
#
#   cmake -S samples/pipeline -B build/pipeline -G Ninja -DCMAKE_PREFIX_PATH=/opt/areal
#   cmake --build build/pipeline          # packs every texture, in parallel
#   cmake --build build/pipeline          # "ninja: no work to do."
#   touch samples/pipeline/textures/checker.png
#   cmake --build build/pipeline          # repacks checker.png only
#
# 3.20: depfiles of custom commands are rewritten for Ninja (policy CMP0116) and honoured by
# the Makefile generators.
cmake_minimum_required(VERSION 3.20)
project(areal_pipeline_sample LANGUAGES NONE)

find_package(areal CONFIG REQUIRED)

areal_add_textures(TARGET textures ALL
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/packed"
  SOURCES
    textures/checker.png
    textures/sprite_rgba.png
    textures/gradient16.tif
  OPTIONS --colorspace auto)

get_target_property(packed textures AREAL_TEXTURES)
message(STATUS "textures: ${packed}")
