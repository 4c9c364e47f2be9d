# One GoogleTest executable per module; ctest runs them test by test.
include(GoogleTest)

# cellbreak_add_test(name SOURCES ... LIBS ...): a gtest executable registered with ctest.
function(cellbreak_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  cellbreak_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES ENVIRONMENT "CELLBREAK_EXE=$<TARGET_FILE:cellbreak>" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module meshes dem fem limit compare app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    if(NOT module STREQUAL "fem" OR CELLBREAK_BUILD_FEM)
      add_subdirectory(${module})
    endif()
  endif()
endforeach()
