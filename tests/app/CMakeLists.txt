# app/ tests: the cellbreak command line from the outside (exit codes, one-line errors, no
# output on bad input), driven by the option definitions of cellbreak_cli and the range
# tables of the docs.
file(GLOB app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
cellbreak_add_test(app_tests SOURCES ${app_test_sources}
  LIBS cellbreak_cli cellbreak_compare cellbreak_meshes fmt::fmt)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(app_tests PRIVATE CELLBREAK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
