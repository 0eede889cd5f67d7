cmake_minimum_required(VERSION 3.20)
# Writes OUTPUT (a .cc defining studyrun::GitRevision) from `git rev-parse` in
# SOURCE_DIR, at build time, rewriting the file only when the revision changed
# (so an unchanged tree rebuilds nothing). Run as: cmake -DSOURCE_DIR=.. -DOUTPUT=.. -P GitRevision.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT revision)
  set(revision "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no
    WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    set(revision "${revision}-modified")
  endif()
endif()
set(text "#include \"engine/common/version.h\"\n\nnamespace studyrun {\nconst char* GitRevision() { return \"${revision}\"; }\n}  // namespace studyrun\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
