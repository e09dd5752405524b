# Fuzz harnesses (docs/FAULTS.md, "Fuzzing"). Each harness is built in two ways:
# - always, with the project's compiler, linked with replay_main.cpp: CTest replays the
#   committed corpus plus deterministic mutations (a second or two each), so the harnesses
#   and their seeds never rot, whatever compiler CI uses;
# - with AREAL_FUZZ=ON (clang only; scripts/fuzz.sh configures build/fuzz), as libFuzzer
#   binaries (-fsanitize=fuzzer,address,undefined; the top-level CMakeLists instruments the
#   libraries they test), each with a -runs=2000 smoke test.
# The SVG parser's harness goes here too once packer/src/svg lands: one more
# areal_fuzz_harness(svg ...) line with a corpus/svg directory of small .svg seeds.
set(CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# integrate_polygon is new in the runtime's API; the query harness uses it when present.
file(STRINGS ${PROJECT_SOURCE_DIR}/runtime/include/areal/areal.hpp _polygon REGEX "integrate_polygon\\(")
set(POLYGON_DEFINE)
if(_polygon)
  set(POLYGON_DEFINE AREAL_FUZZ_HAVE_POLYGON)
endif()

# MUTATIONS: deterministic mutations the replay adds to the corpus (sized to about a second).
function(areal_fuzz_harness name)
  cmake_parse_arguments(F "" "CORPUS;MUTATIONS" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_executable(fuzz_${name}_replay ${F_SOURCES} replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${F_LIBS} areal_warnings)
  target_compile_definitions(fuzz_${name}_replay PRIVATE ${F_DEFINES})
  add_test(NAME fuzz_replay_${name}
           COMMAND fuzz_${name}_replay ${CORPUS}/${F_CORPUS} --mutations ${F_MUTATIONS})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 60)
  if(AREAL_FUZZ)
    add_executable(fuzz_${name} ${F_SOURCES})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS} areal_warnings)
    target_compile_definitions(fuzz_${name} PRIVATE ${F_DEFINES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch directory in the build tree, never into the committed seeds.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work_${name})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz_smoke_${name}
             COMMAND fuzz_${name} -runs=2000 -seed=1 -rss_limit_mb=2048
                     -artifact_prefix=${work}/ ${work} ${CORPUS}/${F_CORPUS})
    # OpenImageIO 2.4's PNG reader leaks a string when libpng longjmps (tests/packer/lsan.supp).
    # A UBSan report fails the test (the build does not pass -fno-sanitize-recover).
    set_tests_properties(fuzz_smoke_${name} PROPERTIES TIMEOUT 120 ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/packer/lsan.supp:fast_unwind_on_malloc=0;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  endif()
endfunction()

areal_fuzz_harness(reader CORPUS reader MUTATIONS 200000 SOURCES fuzz_reader.cpp
                   LIBS areal::areal areal_format_writer)
areal_fuzz_harness(reader_fixcrc CORPUS reader MUTATIONS 100000 SOURCES fuzz_reader.cpp
                   LIBS areal::areal areal_format_writer DEFINES AREAL_FUZZ_FIX_CHECKSUMS)
# The query replay's mutations found runtime faults recorded in regressions/query (issue 9,
# runtime side: a subnormal-slope cover, a clamp rectangle whose band weight overflows; both
# fixed); the regressions run in every test pass through both query harnesses, with 2,000
# mutations through the full one (~0.9 s natively; 20,000 took 8 s) and 20,000 through
# query_small (~0.6 s).
areal_fuzz_harness(query CORPUS query MUTATIONS 0 SOURCES fuzz_query.cpp
                   LIBS areal::areal areal_format_writer DEFINES ${POLYGON_DEFINE})
add_test(NAME fuzz_replay_query_mutations
         COMMAND fuzz_query_replay ${CORPUS}/query --mutations 2000)
add_test(NAME fuzz_regressions_query
         COMMAND fuzz_query_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/query)
# The same queries with every call's work bounded to about 2^10 fragments or crossings (fast
# enough under the sanitizers for long runs: docs/FAULTS.md); the same seeds and regressions.
areal_fuzz_harness(query_small CORPUS query MUTATIONS 20000 SOURCES fuzz_query.cpp
                   LIBS areal::areal areal_format_writer
                   DEFINES ${POLYGON_DEFINE} AREAL_FUZZ_QUERY_SMALL)
add_test(NAME fuzz_regressions_query_small
         COMMAND fuzz_query_small_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/query)
if(AREAL_BUILD_TOOLS)
  # Each input is a temporary file through OpenImageIO: about 4 ms.
  areal_fuzz_harness(import CORPUS import MUTATIONS 500 SOURCES fuzz_import.cpp
                     LIBS areal_packer areal::areal)
  areal_fuzz_harness(svg CORPUS svg SOURCES svg_parse_fuzz.cpp LIBS areal_packer)  # H3a
  # Regenerates the committed seeds (scripts/fuzz.sh --seeds); not run by the tests.
  add_executable(fuzz_make_seeds make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE areal_format_writer OpenImageIO::OpenImageIO
    areal_warnings)
endif()
