add_executable(studyrun_bench bench_main.cc analytic_bench.cc fe_bench.cc transient_bench.cc modal_bench.cc contacts_bench.cc)
target_include_directories(studyrun_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(studyrun_bench PRIVATE studyrun::engine benchmark::benchmark)
