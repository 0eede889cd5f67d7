add_executable(studyrun_bench bench_main.cc analytic_bench.cc transient_bench.cc)
target_include_directories(studyrun_bench PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(studyrun_bench PRIVATE studyrun_engine benchmark::benchmark)
