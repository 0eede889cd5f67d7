# A project outside the tree that uses the installed engine as a library.
cmake_minimum_required(VERSION 3.20)
project(studyrun_consumer LANGUAGES CXX)
find_package(studyrun 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE studyrun::engine)
