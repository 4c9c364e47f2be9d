# meshes/: samples (generation, sample.json, .vtp), the shared file formats (result.json,
# interfaces .vtp, .pvd) and the FEM quad mesh of a sample. No deal.II here.
add_library(cellbreak_meshes
  src/atomic_file.cpp
  src/directory_lock.cpp
  src/geometry.cpp
  src/json_format.cpp
  src/material_json.cpp
  src/sample_io.cpp
  src/sample_validation.cpp
  src/quantity_range.cpp
  src/result.cpp
  src/result_io.cpp
  src/limit_result_io.cpp
  src/platen_contact_set.cpp
  src/platen_contact_json.cpp
  src/fragments.cpp
  src/failure_monitor.cpp
  src/sample_fingerprint.cpp
  src/vtk_output.cpp
  src/vtk_input.cpp
  # generator and quad mesh (sample_generator.hpp, quad_mesh.hpp)
  src/sample_generator.cpp
  src/clipped_voronoi.cpp
  src/short_edge_collapse.cpp
  src/bond_list.cpp
  src/quad_mesh.cpp
)
target_include_directories(cellbreak_meshes PUBLIC include PRIVATE src)
target_link_libraries(cellbreak_meshes
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL Eigen3::Eigen fmt::fmt ${VTK_LIBRARIES})
# Position-independent: also linked into the FEM module (fem/CMakeLists.txt).
set_target_properties(cellbreak_meshes PROPERTIES POSITION_INDEPENDENT_CODE ON)
cellbreak_warnings(cellbreak_meshes)
