cellbreak_add_test(compare_analysis_tests
  SOURCES anisotropy_tensors_test.cpp micro_stress_model_test.cpp weibull_fit_test.cpp
          critical_angle_test.cpp rigid_limit_test.cpp strength_ratio_limit_test.cpp
          fem_subset_test.cpp reproduction_table_test.cpp results_paper_test.cpp
          limit_referee_test.cpp
  LIBS cellbreak_compare)
target_compile_definitions(compare_analysis_tests PRIVATE
  CELLBREAK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Stand-in for `cellbreak dem|fem` in the campaign tests (deterministic synthetic results).
add_executable(compare_fake_solver fake_solver.cpp)
target_link_libraries(compare_fake_solver PRIVATE cellbreak_meshes)
cellbreak_warnings(compare_fake_solver)

cellbreak_add_test(compare_campaign_tests
  SOURCES campaign_test.cpp campaign_report_test.cpp results_page_test.cpp
  LIBS cellbreak_compare)
target_compile_definitions(compare_campaign_tests PRIVATE
  FAKE_SOLVER="$<TARGET_FILE:compare_fake_solver>")
add_dependencies(compare_campaign_tests compare_fake_solver cellbreak)

cellbreak_add_test(compare_report_tests
  SOURCES report_test.cpp force_curves_test.cpp crack_pattern_test.cpp
  LIBS cellbreak_compare fmt::fmt)

cellbreak_add_test(compare_command_tests
  SOURCES compare_command_test.cpp
  LIBS cellbreak_compare)
add_dependencies(compare_command_tests cellbreak)

# Both methods through the CLI on one sheared bond (the bond-force convention): needs the
# `cellbreak fem` subcommand.
if(CELLBREAK_BUILD_FEM)
  cellbreak_add_test(compare_bond_force_convention_tests
    SOURCES bond_force_convention_test.cpp
    LIBS cellbreak_meshes ${VTK_LIBRARIES})
  add_dependencies(compare_bond_force_convention_tests cellbreak)
endif()
