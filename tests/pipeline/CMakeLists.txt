# Issue 12: areal-pack in asset pipelines.
#   batch_test                 the batch library, META, --update, depfiles, progress text
#   pipeline.cli               areal-pack pack with several inputs, a manifest, --update,
#                              --depfile, --progress, through the real executable
#   pipeline.sample_project    samples/pipeline against a fresh install prefix: build, no-op
#                              rebuild, one texture touched -> one step reruns
add_executable(batch_test batch_test.cpp)
target_link_libraries(batch_test PRIVATE areal_packer areal_packer_render areal_format_writer
  OpenImageIO::OpenImageIO GTest::gtest_main areal_warnings)
gtest_discover_tests(batch_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pipeline)

add_test(NAME pipeline.cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:areal-pack>
          ${CMAKE_CURRENT_BINARY_DIR}/cli_work ${PROJECT_SOURCE_DIR}/samples)
set_tests_properties(pipeline.cli PROPERTIES LABELS pipeline TIMEOUT 120)

find_program(AREAL_NINJA NAMES ninja ninja-build)
if(AREAL_NINJA)
  add_test(NAME pipeline.sample_project
    COMMAND ${CMAKE_COMMAND}
            -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/samples/pipeline
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sample_work
            -DCONFIG=$<CONFIG>
            -DNINJA=${AREAL_NINJA}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_test.cmake)
  set_tests_properties(pipeline.sample_project PROPERTIES LABELS pipeline TIMEOUT 120)
else()
  message(STATUS "ninja not found: pipeline.sample_project is skipped")
endif()
