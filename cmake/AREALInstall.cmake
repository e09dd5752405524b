# Install layout shared by the tools and the library: a relocatable run path for installed
# executables and a relocatable pkg-config file. Included from the top-level CMakeLists.txt.
#
# Run path, not static linking: the tools link libareal (the runtime) and the system's
# OpenImageIO/TBB shared libraries anyway, so a static areal-pack would still need a loader
# search; $ORIGIN keeps one copy of libareal per prefix (the one embedders also link) and
# works from any prefix, including one moved after installation (`cp -r`, a tarball, a
# container layer). System libraries are still found through the default search.

include(GNUInstallDirs)

# bin/ -> lib/ (or lib/x86_64-linux-gnu/ ...), relative, so the prefix can move.
file(RELATIVE_PATH _areal_bin_to_lib "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set(AREAL_TOOL_INSTALL_RPATH "$ORIGIN/${_areal_bin_to_lib}")

# areal_install_tool(<target>): installs an executable into bin/ with a run path that finds
# the prefix's own libareal whatever the prefix is.
function(areal_install_tool target)
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${AREAL_TOOL_INSTALL_RPATH}")
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# areal_install_pkgconfig(<library target>): writes and installs lib/pkgconfig/areal.pc.
# Paths are relative to the .pc file itself (${pcfiledir}, which pkg-config and pkgconf both
# define), so `cmake --install --prefix P` and a moved prefix both give correct flags.
function(areal_install_pkgconfig target)
  set(pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  file(RELATIVE_PATH pc_to_prefix "${CMAKE_INSTALL_PREFIX}/${pc_dir}" "${CMAKE_INSTALL_PREFIX}")
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
  set(AREAL_PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
  set(AREAL_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(AREAL_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  # A static libareal needs the C++ runtime when a C program links it; a shared one
  # carries its own DT_NEEDED entries.
  set(AREAL_PC_LIBS_PRIVATE "-lstdc++ -lm -pthread")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/areal.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/areal.pc"
    @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/areal.pc" DESTINATION "${pc_dir}")
endfunction()

# areal_add_textures() beside the package configuration (find_package(areal) includes it).
install(FILES "${PROJECT_SOURCE_DIR}/cmake/arealTextures.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/areal")
