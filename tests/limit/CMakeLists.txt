# limit/ tests: the LP against hand-proved limit loads, the contact sets, the CLI and the
# DEM's strength on a test sample against its limit load.
cellbreak_add_test(test_limit
  SOURCES test_limit_load.cpp test_limit_cli.cpp
  LIBS cellbreak_limit cellbreak_meshes)
target_include_directories(test_limit PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
