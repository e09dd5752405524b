# samples/pipeline as a user builds it: install areal into a fresh prefix, configure a copy of
# the sample with Ninja against it, build (every texture packs), build again (Ninja: "no work
# to do"), touch one texture and build (exactly that step reruns).
#
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=samples/pipeline -DWORK_DIR=... -DNINJA=... -P pipeline_test.cmake
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR NINJA)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "pipeline_test: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
set(prefix "${WORK_DIR}/prefix")
set(source "${WORK_DIR}/source")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pipeline test: ${what} failed (exit ${rc}):\n${out}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("install into ${prefix}" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  --config "${CONFIG}")
# A copy, so touching a texture never changes the repository's files.
file(COPY "${SOURCE_DIR}/" DESTINATION "${source}")
run("configure the sample" "${CMAKE_COMMAND}" -S "${source}" -B "${build}" -G Ninja
  "-DCMAKE_MAKE_PROGRAM=${NINJA}" "-DCMAKE_PREFIX_PATH=${prefix}"
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)

set(textures checker sprite_rgba gradient16)
run("first build" "${NINJA}" -C "${build}")
string(REGEX MATCHALL "Packing texture" steps "${last_output}")
list(LENGTH steps count)
if(NOT count EQUAL 3)
  message(FATAL_ERROR "pipeline test: the first build ran ${count} packing steps, not 3:\n${last_output}")
endif()
foreach(t IN LISTS textures)
  if(NOT EXISTS "${build}/packed/${t}.areal")
    message(FATAL_ERROR "pipeline test: ${build}/packed/${t}.areal was not built")
  endif()
  file(SHA256 "${build}/packed/${t}.areal" hash_${t})
endforeach()

run("second build" "${NINJA}" -C "${build}")
if(NOT last_output MATCHES "ninja: no work to do")
  message(FATAL_ERROR "pipeline test: the second build did work:\n${last_output}")
endif()

file(TOUCH "${source}/textures/sprite_rgba.png")
run("build after touching sprite_rgba.png" "${NINJA}" -C "${build}")
string(REGEX MATCHALL "Packing texture [^\n]*" steps "${last_output}")
if(NOT steps STREQUAL "Packing texture textures/sprite_rgba.png")
  message(FATAL_ERROR "pipeline test: expected exactly the sprite_rgba.png step to rerun, "
    "got '${steps}':\n${last_output}")
endif()
if(NOT last_output MATCHES "\\[1/1\\]")
  message(FATAL_ERROR "pipeline test: expected one step ([1/1]):\n${last_output}")
endif()
# The step is deterministic: the same source bytes give the same file.
file(SHA256 "${build}/packed/sprite_rgba.areal" again)
if(NOT again STREQUAL hash_sprite_rgba)
  message(FATAL_ERROR "pipeline test: repacking an unchanged source changed its output")
endif()
run("third build" "${NINJA}" -C "${build}")
if(NOT last_output MATCHES "ninja: no work to do")
  message(FATAL_ERROR "pipeline test: the build after the rerun did work:\n${last_output}")
endif()
