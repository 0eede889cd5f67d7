find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE STUDYRUN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(studyrun_tests ${STUDYRUN_TEST_SOURCES} test_support.cc)
target_include_directories(studyrun_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(studyrun_tests PRIVATE studyrun::engine GTest::gtest GTest::gtest_main)
target_compile_definitions(studyrun_tests PRIVATE
  STUDYRUN_BINARY="$<TARGET_FILE:studyrun>"
  STUDYRUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(studyrun_tests studyrun)
gtest_discover_tests(studyrun_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The plot commands (Python 3 with Debian's matplotlib) on small databases.
add_test(NAME plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_plot.py -v)
set_tests_properties(plots PROPERTIES ENVIRONMENT "STUDYRUN_BINARY=$<TARGET_FILE:studyrun>" TIMEOUT 600)
add_test(NAME data COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_data.py -v)
set_tests_properties(data PROPERTIES ENVIRONMENT "STUDYRUN_BINARY=$<TARGET_FILE:studyrun>" TIMEOUT 300)
# scripts/calibrate-bartha reproduces studies/bartha2000-rig-calibrated.yaml (about 45 analytic runs, 3 s).
add_test(NAME calibrate_bartha COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calibration/test_calibrate_bartha.py -v)
set_tests_properties(calibrate_bartha PROPERTIES ENVIRONMENT "STUDYRUN_BINARY=$<TARGET_FILE:studyrun>" TIMEOUT 300)

# studyrun report in headless Chromium, the page loaded from its file with the
# network off (about 40 s); exit 77 = skipped: Chromium cannot start here.
add_test(NAME report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report.py)
set_tests_properties(report PROPERTIES ENVIRONMENT "STUDYRUN_BINARY=$<TARGET_FILE:studyrun>" TIMEOUT 300
                                       SKIP_RETURN_CODE 77)

add_test(NAME plots_rotordynamics COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_rotordynamics_plot.py -v)
set_tests_properties(plots_rotordynamics PROPERTIES ENVIRONMENT "STUDYRUN_BINARY=$<TARGET_FILE:studyrun>" TIMEOUT 600)

# The build's own guarantees: the layer check refuses violations, and the
# installed engine serves another CMake project.
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/layers_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/consumer_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(consumer PROPERTIES TIMEOUT 600)

# The JSON schema for editors (python3-jsonschema): valid 2020-12, accepts every shipped study.
add_test(NAME study_schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/test_study_schema.py -v)
