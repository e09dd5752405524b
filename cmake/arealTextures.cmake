# areal_add_textures: pack textures as build steps of your own CMake project.
#
#   find_package(areal CONFIG REQUIRED)   # brings areal::areal-pack and this function
#   areal_add_textures(TARGET textures OUTPUT_DIR ${CMAKE_BINARY_DIR}/textures
#                      SOURCES bricks.png sky.exr logo.svg
#                      [OPTIONS --colorspace srgb ...]   # passed to every `areal-pack pack`
#                      [LAUNCHER rewrapper --cfg=... --]  # prepended to every command
#                      [ALL])                             # build with the default target
#
# One custom command per texture: OUTPUT_DIR/<source stem>.areal, rebuilt when its source,
# anything its depfile lists (an SVG's external references) or the areal-pack executable
# changes. With Ninja the steps run in parallel (`ninja -j N`), and each step's depfile
# (OUTPUT_DIR/<stem>.areal.d, DEPFILE) is read by Ninja and by Makefile generators (CMake
# >= 3.20). The list of outputs is on the target's AREAL_TEXTURES property.
#
# Every step is deterministic and hermetic: its output bytes depend only on the source
# file's bytes, the options and the areal-pack version (no timestamps, no paths, no thread
# count; SPEC.md 4), and it reads nothing but its declared inputs. That is what a remote
# execution service with a content-addressed cache needs (the Remote Execution API of
# Bazel, Buildbarn, BuildBuddy, BuildGrid and EngFlow, reached from Ninja through a
# launcher such as reclient's rewrapper or BuildGrid's recc with RECC_FORCE_REMOTE=1): give
# the launcher with LAUNCHER and declare areal-pack, its libraries and the source as the
# step's inputs. Compiler-only caches (ccache, sccache, distcc, icecream) do not apply to
# these steps. The commands name absolute paths (CMake's usual); a cache that keys on the
# command line should map the source and build roots (rewrapper's canonicalize_working_dir,
# recc's RECC_PROJECT_ROOT).
include_guard(GLOBAL)

function(areal_add_textures)
  cmake_parse_arguments(PARSE_ARGV 0 arg "ALL" "TARGET;OUTPUT_DIR" "SOURCES;OPTIONS;LAUNCHER")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "areal_add_textures: unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_TARGET)
    message(FATAL_ERROR "areal_add_textures: TARGET name is required")
  endif()
  if(NOT arg_OUTPUT_DIR)
    message(FATAL_ERROR "areal_add_textures(${arg_TARGET}): OUTPUT_DIR is required")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "areal_add_textures(${arg_TARGET}): SOURCES is empty")
  endif()
  if(NOT TARGET areal::areal-pack)
    message(FATAL_ERROR "areal_add_textures(${arg_TARGET}): areal::areal-pack is not "
      "available (the areal package was installed without its tools, AREAL_BUILD_TOOLS=OFF)")
  endif()
  get_filename_component(out_dir "${arg_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  file(MAKE_DIRECTORY "${out_dir}")

  set(outputs "")
  set(stems "")
  foreach(source IN LISTS arg_SOURCES)
    get_filename_component(source_path "${source}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    # The stem as areal-pack's directory mode names it (all but the last extension).
    get_filename_component(stem "${source_path}" NAME_WLE)
    if(stem IN_LIST stems)
      message(FATAL_ERROR "areal_add_textures(${arg_TARGET}): two sources have the stem "
        "'${stem}' and would both write ${out_dir}/${stem}.areal")
    endif()
    list(APPEND stems "${stem}")
    set(output "${out_dir}/${stem}.areal")
    set(depfile "${output}.d")
    add_custom_command(OUTPUT "${output}"
      COMMAND ${arg_LAUNCHER} $<TARGET_FILE:areal::areal-pack> pack "${source_path}"
              -o "${output}" --depfile "${depfile}" --quiet --progress=never ${arg_OPTIONS}
      DEPENDS "${source_path}" $<TARGET_FILE:areal::areal-pack>
      DEPFILE "${depfile}"
      COMMENT "Packing texture ${source}"
      VERBATIM)
    list(APPEND outputs "${output}")
  endforeach()

  set(all "")
  if(arg_ALL)
    set(all ALL)
  endif()
  add_custom_target(${arg_TARGET} ${all} DEPENDS ${outputs})
  set_property(TARGET ${arg_TARGET} PROPERTY AREAL_TEXTURES "${outputs}")
endfunction()
