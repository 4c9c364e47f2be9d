# limit/: the rigid-plastic limit load of a sample by linear programming (COIN-OR CLP, a Debian
# package), the referee of both methods for the plateau law. Depends on meshes/ only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

add_library(cellbreak_limit
  src/contact_set.cpp
  src/limit_load.cpp
  src/limit_output.cpp
  src/linear_program.cpp
)
target_include_directories(cellbreak_limit PUBLIC include PRIVATE src)
target_link_libraries(cellbreak_limit PUBLIC cellbreak_meshes PRIVATE PkgConfig::CLP)
cellbreak_warnings(cellbreak_limit)
