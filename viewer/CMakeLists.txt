# areal-view: the Embree ray tracer that previews anti-aliased results (its own issue).
# For now a placeholder that links every viewer dependency, so the build proves Debian's
# Embree 3, GLFW and Draco are found and usable.
find_package(embree 3 CONFIG REQUIRED)   # target: embree (headers embree3/rtcore.h)
find_package(glfw3 3.3 CONFIG REQUIRED)  # target: glfw
find_package(draco CONFIG REQUIRED)      # target: draco::draco

add_executable(areal-view src/main.cpp)
target_link_libraries(areal-view PRIVATE areal::areal embree glfw draco::draco areal_warnings)
