# An INTERFACE target carrying the project's warning flags (pbrt-v4's pbrt_warnings): only
# project targets link it, so third-party headers (included as SYSTEM) stay quiet.
add_library(areal_warnings INTERFACE)
target_compile_options(areal_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${AREAL_WERROR}>:-Werror>)
