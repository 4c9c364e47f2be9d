# fem/: deal.II cohesive-zone model. deal.II (with PETSc, MPI) is found here only and its
# includes stay in src/: the public headers are plain C++ so app/ and tests compile fast.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/deal.II/cmake /usr/share/cmake/deal.II)

add_library(cellbreak_fem
  src/interface_law.cpp
  src/fem_parameters.cpp
  src/mpi_session.cpp
  src/discretisation.cpp
  src/face_pairs.cpp
  src/bulk_elasticity.cpp
  src/interface_assembler.cpp
  src/platen_contact.cpp
  src/linear_system.cpp
  src/root_solver.cpp
  src/solution_output.cpp
  src/cohesive_model.cpp
  src/fem_runs.cpp
  src/step_control.cpp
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
  PUBLIC cellbreak_meshes nlohmann_json::nlohmann_json
  PRIVATE ${DEAL_II_LIBRARIES_RELEASE} fmt::fmt)
cellbreak_warnings(cellbreak_fem)
