# Installs the build into a fresh prefix, then configures, builds and runs tests/build/consumer
# (a C and a C++ program that find_package(areal CONFIG REQUIRED) and link areal::areal) against
# it: what an embedder does with the installed package.
#
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=tests/build/consumer -DWORK_DIR=... -DCONFIG=Release
#         -DC_COMPILER=... -DCXX_COMPILER=... [-DEXTRA_FLAGS=...] -P consumer_test.cmake
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR C_COMPILER CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: ${what} failed (exit ${rc}):\n${out}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# Everything the build installs goes in; the consumer then uses only the runtime's package.
run("install into ${prefix}" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  --config "${CONFIG}")

# The exported targets must not mention any third-party package: an embedder's
# find_package(areal) would otherwise need OpenImageIO, TBB, ... installed too.
file(GLOB_RECURSE target_files "${prefix}/*/arealTargets*.cmake")
if(NOT target_files)
  message(FATAL_ERROR "consumer test: no arealTargets*.cmake under ${prefix}")
endif()
foreach(f IN LISTS target_files)
  file(STRINGS "${f}" deps REGEX "INTERFACE_LINK_LIBRARIES")
  foreach(d IN LISTS deps)
    # 'INTERFACE_LINK_LIBRARIES "\$<LINK_ONLY:Threads::Threads>;m"' -> the items. A static
    # archive may list what the C++ runtime itself needs (threads, libm); nothing else.
    string(REGEX REPLACE ".*INTERFACE_LINK_LIBRARIES[ ]*" "" value "${d}")
    string(REGEX REPLACE "[\"\\]|\\$<LINK_ONLY:|>" "" value "${value}")
    foreach(item IN LISTS value)
      if(NOT item STREQUAL "" AND NOT item MATCHES "^(Threads::Threads|-pthread|-lpthread|m|-lm)$")
        message(FATAL_ERROR "consumer test: ${f} exports link dependency '${item}': ${d}")
      endif()
    endforeach()
  endforeach()
endforeach()

set(configure_args -S "${SOURCE_DIR}" -B "${consumer_build}"
  -DCMAKE_BUILD_TYPE=${CONFIG}
  -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_PREFIX_PATH=${prefix}
  # Find this prefix's package and nothing a user registry or /usr might hold.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
  -DEXPECTED_PREFIX=${prefix})
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(EXTRA_FLAGS)
  list(APPEND configure_args "-DCMAKE_C_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
endif()
run("configure the consumer" "${CMAKE_COMMAND}" ${configure_args})
run("build the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${CONFIG}")

foreach(exe areal_consumer_c areal_consumer_cpp)
  set(path "${consumer_build}/${exe}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "consumer test: ${path} was not built")
  endif()
  run("run ${exe}" "${path}" "${WORK_DIR}")
  message(STATUS "${last_output}")
endforeach()

# --- pkg-config: the same two programs built with nothing but the installed areal.pc --------
if(PKG_CONFIG)
  file(GLOB_RECURSE pc_files "${prefix}/*/areal.pc")
  if(NOT pc_files)
    message(FATAL_ERROR "consumer test: no areal.pc installed under ${prefix}")
  endif()
  list(GET pc_files 0 pc_file)
  get_filename_component(pc_dir "${pc_file}" DIRECTORY)
  # Only this prefix's .pc files: PKG_CONFIG_LIBDIR replaces the system search path.
  set(pc_env "PKG_CONFIG_LIBDIR=${pc_dir}" "PKG_CONFIG_PATH=")
  file(GLOB shared_lib "${prefix}/*/libareal.so" "${prefix}/lib/*/libareal.so")
  set(pc_static "")
  if(NOT shared_lib)
    set(pc_static "--static")
  endif()
  run("pkg-config finds areal" "${CMAKE_COMMAND}" -E env ${pc_env}
    "${PKG_CONFIG}" --print-errors --exists areal)
  run("pkg-config --cflags" "${CMAKE_COMMAND}" -E env ${pc_env} "${PKG_CONFIG}" --cflags areal)
  string(STRIP "${last_output}" pc_cflags)
  run("pkg-config --libs" "${CMAKE_COMMAND}" -E env ${pc_env} "${PKG_CONFIG}" --libs ${pc_static}
    areal)
  string(STRIP "${last_output}" pc_libs)
  run("pkg-config --variable=libdir" "${CMAKE_COMMAND}" -E env ${pc_env}
    "${PKG_CONFIG}" --variable=libdir areal)
  string(STRIP "${last_output}" pc_libdir)
  # The flags must point into the tested prefix (relocatable: ${pcfiledir}), not the
  # configure-time CMAKE_INSTALL_PREFIX.
  file(REAL_PATH "${pc_libdir}" pc_libdir_real)
  file(REAL_PATH "${prefix}" prefix_real)
  string(FIND "${pc_libdir_real}/" "${prefix_real}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "consumer test: areal.pc libdir ${pc_libdir} is not under ${prefix}")
  endif()
  separate_arguments(pc_cflags UNIX_COMMAND "${pc_cflags}")
  separate_arguments(pc_libs UNIX_COMMAND "${pc_libs}")
  separate_arguments(extra UNIX_COMMAND "${EXTRA_FLAGS}")
  set(pc_build "${WORK_DIR}/pkgconfig")
  file(MAKE_DIRECTORY "${pc_build}")
  run("build the C consumer through pkg-config" "${C_COMPILER}" -std=c99 -Wall -Wextra -Werror
    ${extra} ${pc_cflags} "${SOURCE_DIR}/consumer.c" -o "${pc_build}/consumer_c" ${pc_libs}
    "-Wl,-rpath,${pc_libdir}")
  run("build the C++ consumer through pkg-config" "${CXX_COMPILER}" -std=c++17 -Wall -Wextra
    -Werror ${extra} ${pc_cflags} "${SOURCE_DIR}/consumer.cpp" -o "${pc_build}/consumer_cpp"
    ${pc_libs} "-Wl,-rpath,${pc_libdir}")
  foreach(exe consumer_c consumer_cpp)
    run("run the pkg-config ${exe}" "${pc_build}/${exe}" "${WORK_DIR}")
  endforeach()
endif()

# --- the installed tools, from a prefix moved after installation ----------------------------
# A relocated copy proves the run path is relative ($ORIGIN), and LD_LIBRARY_PATH is cleared so
# nothing but that run path can find libareal.
if(EXISTS "${prefix}/bin/areal-pack")
  if(NOT SAMPLE)
    message(FATAL_ERROR "consumer test: -DSAMPLE=image is required when areal-pack is installed")
  endif()
  set(moved "${WORK_DIR}/moved-prefix")
  file(COPY "${prefix}/" DESTINATION "${moved}")
  file(REMOVE_RECURSE "${prefix}")
  set(tool "${moved}/bin/areal-pack")
  set(clean_env "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH)
  run("installed areal-pack --version" ${clean_env} "${tool}" --version)
  if(NOT last_output MATCHES "^areal-pack [0-9]+\\.[0-9]+\\.[0-9]+")
    message(FATAL_ERROR "consumer test: unexpected --version output: ${last_output}")
  endif()
  if(LDD)
    run("ldd installed areal-pack" ${clean_env} "${LDD}" "${tool}")
    if(last_output MATCHES "libareal\\.so[^\n]*=> ([^ \n]*)")
      file(REAL_PATH "${CMAKE_MATCH_1}" resolved)
      file(REAL_PATH "${moved}" moved_real)
      string(FIND "${resolved}" "${moved_real}/" at)
      if(NOT at EQUAL 0)
        message(FATAL_ERROR "consumer test: installed areal-pack loads ${resolved}, "
          "not the library of its own prefix ${moved}")
      endif()
    endif()
  endif()
  set(t "${WORK_DIR}/tool")
  file(MAKE_DIRECTORY "${t}")
  run("installed areal-pack pack" ${clean_env} "${tool}" pack "${SAMPLE}" -o "${t}/s.areal")
  run("installed areal-pack info" ${clean_env} "${tool}" info "${t}/s.areal")
  if(NOT last_output MATCHES "kind: +raster")
    message(FATAL_ERROR "consumer test: info output lacks 'kind: raster':\n${last_output}")
  endif()
  run("installed areal-pack render" ${clean_env} "${tool}" render "${t}/s.areal"
    -o "${t}/s.png" --size 8x8)
  if(NOT EXISTS "${t}/s.png")
    message(FATAL_ERROR "consumer test: render wrote no ${t}/s.png")
  endif()
endif()
# Every other installed tool starts from the moved prefix too (its libareal through $ORIGIN).
if(EXISTS "${WORK_DIR}/moved-prefix/bin/areal-view")
  run("installed areal-view --version" "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "${WORK_DIR}/moved-prefix/bin/areal-view" --version)
endif()
