# dem/: Contact Dynamics bonded-cell simulator (rigid Voronoi cells, Moreau-Jean, NLGS).
add_library(cellbreak_dem
  src/bodies.cpp
  src/adaptive_load.cpp
  src/anderson_mixing.cpp
  src/conjugate_sweeps.cpp
  src/bond_law.cpp
  src/brazilian_run.cpp
  src/equilibrium_watch.cpp
  src/detection.cpp
  src/frame.cpp
  src/local_problem_dump.cpp
  src/nlgs.cpp
  src/reference_nlgs.cpp
  src/simulation.cpp
  src/simulation_bond_queries.cpp
  src/sweep_chunks.cpp
  src/sweep_ownership.cpp
  src/sweep_order.cpp
  src/sweep_pool.cpp
  src/vtk_frames.cpp
)
target_include_directories(cellbreak_dem PUBLIC include PRIVATE src)
target_link_libraries(cellbreak_dem
  PUBLIC cellbreak_meshes
  PRIVATE fmt::fmt ${VTK_LIBRARIES})
cellbreak_warnings(cellbreak_dem)
