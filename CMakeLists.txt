cmake_minimum_required(VERSION 3.20)
project(studyrun VERSION 0.1.0 LANGUAGES CXX)

# Every path below is relative to this project, so that another project can
# add_subdirectory(studyrun) as well as find_package(studyrun).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(STUDYRUN_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(STUDYRUN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Boost 1.70 REQUIRED)
find_package(Threads REQUIRED)

# A record built as {location, stiffness, damping} leaves its later fields
# (a bearing's eight coefficients, its table) at their defaults on purpose.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers)
# GCC 12 reports a false -Wmaybe-uninitialized inside std::variant copies
# (GCC bug 105562 and kin); every other warning stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

add_subdirectory(engine)

# Install: the libraries, their headers, the command, and a CMake package.
install(TARGETS ${STUDYRUN_MODULES} studyrun_engine EXPORT studyrunTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/studyrun)
install(TARGETS studyrun EXPORT studyrunTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The report's Python (studyrun report runs share/studyrun/scripts/report).
install(PROGRAMS scripts/report scripts/plot DESTINATION ${CMAKE_INSTALL_DATADIR}/studyrun/scripts)
install(DIRECTORY scripts/studyrun_report scripts/studyrun_plot scripts/studyrun_data DESTINATION ${CMAKE_INSTALL_DATADIR}/studyrun/scripts
  PATTERN __pycache__ EXCLUDE)
install(DIRECTORY engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/studyrun/engine FILES_MATCHING PATTERN "*.h")
install(EXPORT studyrunTargets NAMESPACE studyrun:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/studyrun)
configure_package_config_file(cmake/studyrunConfig.cmake.in ${PROJECT_BINARY_DIR}/studyrunConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/studyrun)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/studyrunConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/studyrunConfig.cmake ${PROJECT_BINARY_DIR}/studyrunConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/studyrun)

if(STUDYRUN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STUDYRUN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
