# Use ccache for every compiler launch when it is installed: deal.II translation units
# cost ~30 s of CPU each, and CI rebuilds from a clean clone.
find_program(CELLBREAK_CCACHE ccache)
if(CELLBREAK_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${CELLBREAK_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CELLBREAK_CCACHE}")
endif()
