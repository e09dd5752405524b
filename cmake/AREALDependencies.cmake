# Third-party packages for the tools, all from Debian 12's own archive
# (scripts/install-deps.sh installs them). The runtime library uses none of them.
find_package(Threads REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO exports /usr/include/opencv4 in its interface include dirs
# although OpenCV is not a dependency; CMake then refuses to generate. Drop that entry.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(pugixml CONFIG REQUIRED)  # the SVG front end's XML parser (libpugixml-dev)
# areal-pack pack: SHA-256 build keys for --update (libssl-dev), JSON manifests.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(nlohmann_json CONFIG REQUIRED)
# The vector packer's exact geometry (libcgal-dev, header-only, with GMP/MPFR).
find_package(CGAL CONFIG REQUIRED)
