# fem/: deal.II cohesive-zone model. deal.II (with PETSc, MPI) is found here only and its
# includes stay in src/: the public headers are plain C++ so app/ and tests compile fast.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/deal.II/cmake /usr/share/cmake/deal.II)

# The options and their checks: plain C++, so that `cellbreak` checks `fem` options (and its
# --dry-run) without loading deal.II.
add_library(cellbreak_fem_parameters STATIC src/fem_parameters.cpp)
target_include_directories(cellbreak_fem_parameters PUBLIC include)
target_link_libraries(cellbreak_fem_parameters PUBLIC cellbreak_meshes nlohmann_json::nlohmann_json)
set_target_properties(cellbreak_fem_parameters PROPERTIES POSITION_INDEPENDENT_CODE ON)
cellbreak_warnings(cellbreak_fem_parameters)

add_library(cellbreak_fem
  src/interface_law.cpp
  src/mpi_session.cpp
  src/discretisation.cpp
  src/face_pairs.cpp
  src/bulk_elasticity.cpp
  src/interface_assembler.cpp
  src/platen_contact.cpp
  src/linear_system.cpp
  src/rigid_grains.cpp
  src/rigid_points.cpp
  src/reduced_system.cpp
  src/sparse_lu.cpp
  src/root_solver.cpp
  src/solution_output.cpp
  src/cohesive_model.cpp
  src/cohesive_model_state.cpp
  src/fem_runs.cpp
  src/step_control.cpp
  src/integration_error.cpp
  src/curve_rows.cpp
  src/brazilian_run.cpp
)
target_include_directories(cellbreak_fem PUBLIC include PRIVATE src)
# deal.II's imported target is not defined by its config file and its flags pin -std=c++17, so
# only its includes (as SYSTEM, without /usr/include itself), definitions and libraries are taken.
set(cellbreak_deal_ii_includes ${DEAL_II_INCLUDE_DIRS})
list(REMOVE_ITEM cellbreak_deal_ii_includes /usr/include)
target_include_directories(cellbreak_fem SYSTEM PRIVATE ${cellbreak_deal_ii_includes})
target_compile_definitions(cellbreak_fem PRIVATE ${DEAL_II_USER_DEFINITIONS})
target_link_libraries(cellbreak_fem
  PUBLIC cellbreak_fem_parameters cellbreak_meshes nlohmann_json::nlohmann_json
  PRIVATE ${DEAL_II_LIBRARIES_RELEASE} fmt::fmt)
# KLU (SuiteSparse, beside the UMFPACK deal.II links) for the rigid grains' reduced tangent.
find_path(CELLBREAK_KLU_INCLUDE klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CELLBREAK_KLU_LIBRARY klu REQUIRED)
target_include_directories(cellbreak_fem SYSTEM PRIVATE ${CELLBREAK_KLU_INCLUDE})
target_link_libraries(cellbreak_fem PRIVATE ${CELLBREAK_KLU_LIBRARY})
set_target_properties(cellbreak_fem PROPERTIES POSITION_INDEPENDENT_CODE ON)
cellbreak_warnings(cellbreak_fem)

# `cellbreak fem` as a module the executable loads only for a run
# (cellbreak/fem/fem_command_entry.hpp says why), beside the executable.
add_library(cellbreak_fem_module MODULE src/fem_command_entry.cpp)
target_link_libraries(cellbreak_fem_module PRIVATE cellbreak_fem ${DEAL_II_LIBRARIES_RELEASE} fmt::fmt)
# The entry catches deal.II's and PETSc's exceptions at the command boundary.
target_include_directories(cellbreak_fem_module SYSTEM PRIVATE ${cellbreak_deal_ii_includes})
target_compile_definitions(cellbreak_fem_module PRIVATE ${DEAL_II_USER_DEFINITIONS})
set_target_properties(cellbreak_fem_module PROPERTIES
  OUTPUT_NAME cellbreak_fem_module
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
cellbreak_warnings(cellbreak_fem_module)
