# Writes OUTPUT (a header defining CELLBREAK_GIT_DESCRIBE, `git describe --always --dirty`
# of SOURCE_DIR, empty outside a git checkout), only when its text changes: run at every
# build by app/CMakeLists.txt, so the commit stated in a report is the one built.
find_package(Git QUIET)
set(describe "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} describe --always --dirty
                  OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    set(describe "")
  endif()
endif()
set(text "// Generated at build time by cmake/git_describe.cmake.\n#pragma once\n#define CELLBREAK_GIT_DESCRIBE \"${describe}\"\n")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
