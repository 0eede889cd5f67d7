cmake_minimum_required(VERSION 3.20)
project(studyrun VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(STUDYRUN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STUDYRUN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Boost 1.70 REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports a false -Wmaybe-uninitialized inside std::variant copies
# (GCC bug 105562 and kin); every other warning stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

# The engine version and git revision are recorded with every run (provenance).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE STUDYRUN_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT STUDYRUN_GIT_REVISION)
  set(STUDYRUN_GIT_REVISION "unknown")
endif()

# schemas/results.sql is the single source of the database schema: embed it.
file(READ ${CMAKE_SOURCE_DIR}/schemas/results.sql STUDYRUN_RESULTS_SQL)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/schemas/results.sql)
configure_file(engine/version.cc.in ${CMAKE_BINARY_DIR}/generated/version.cc @ONLY)
configure_file(engine/store/schema_sql.cc.in ${CMAKE_BINARY_DIR}/generated/schema_sql.cc @ONLY)

file(GLOB STUDYRUN_ENGINE_SOURCES CONFIGURE_DEPENDS
  engine/model/*.cc engine/analytic/*.cc engine/transient/*.cc
  engine/study/*.cc engine/store/*.cc)
add_library(studyrun_engine STATIC ${STUDYRUN_ENGINE_SOURCES}
  ${CMAKE_BINARY_DIR}/generated/version.cc ${CMAKE_BINARY_DIR}/generated/schema_sql.cc)
target_include_directories(studyrun_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(studyrun_engine PUBLIC Eigen3::Eigen fmt::fmt SQLite::SQLite3 yaml-cpp
  OpenMP::OpenMP_CXX Boost::headers Threads::Threads)
target_compile_definitions(studyrun_engine PUBLIC EIGEN_MPL2_ONLY)

file(GLOB STUDYRUN_CLI_SOURCES CONFIGURE_DEPENDS engine/cli/*.cc)
add_executable(studyrun ${STUDYRUN_CLI_SOURCES})
target_link_libraries(studyrun PRIVATE studyrun_engine CLI11::CLI11)

if(STUDYRUN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STUDYRUN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
