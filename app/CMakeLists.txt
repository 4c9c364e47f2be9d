# The one `cellbreak` executable: argument parsing and dispatch to the modules.
add_executable(cellbreak main.cpp sample_command.cpp)
target_link_libraries(cellbreak PRIVATE cellbreak_meshes CLI11::CLI11 fmt::fmt)
target_compile_definitions(cellbreak PRIVATE CELLBREAK_VERSION="${CELLBREAK_VERSION_STRING}")
cellbreak_warnings(cellbreak)

# Subcommands of the solver and analysis modules: <module>_command.cpp links cellbreak_<module>.
foreach(module dem fem compare)
  if(module STREQUAL "fem" AND NOT CELLBREAK_BUILD_FEM)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}_command.cpp)
    target_sources(cellbreak PRIVATE ${module}_command.cpp)
    target_link_libraries(cellbreak PRIVATE cellbreak_${module})
    string(TOUPPER ${module} upper)
    target_compile_definitions(cellbreak PRIVATE CELLBREAK_HAVE_${upper}_COMMAND=1)
  endif()
endforeach()
