# DEM tests: local solves, single bond closed forms, contacts, Brazilian test, CLI.
cellbreak_add_test(test_dem
  SOURCES test_local_solve.cpp test_single_bond.cpp test_contacts.cpp test_detection.cpp
          test_brazilian.cpp test_dem_cli.cpp test_failure.cpp test_parallel_sweep.cpp
          test_adaptive_load.cpp test_ladder.cpp test_sweep_order.cpp
          test_nlgs_acceleration.cpp test_instruction_sets.cpp test_reference_nlgs.cpp
  LIBS cellbreak_dem cellbreak_meshes ${VTK_LIBRARIES})
target_include_directories(test_dem PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
