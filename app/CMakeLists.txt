# The one `cellbreak` executable: argument parsing and dispatch to the modules. The
# subcommands are a library (cellbreak_cli) so that the tests walk the same option
# definitions the executable parses (tests/app).
add_library(cellbreak_cli STATIC cli.cpp numeric_option.cpp run_directory.cpp sample_command.cpp)
target_include_directories(cellbreak_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cellbreak_cli PUBLIC cellbreak_meshes CLI11::CLI11 PRIVATE fmt::fmt)
cellbreak_warnings(cellbreak_cli)

# Subcommands of the solver and analysis modules: <module>_command.cpp links cellbreak_<module>.
foreach(module dem fem compare limit)
  if(module STREQUAL "fem" AND NOT CELLBREAK_BUILD_FEM)
    continue()
  endif()
  if(module STREQUAL "fem")
    # Only the options are linked; the solver is a module loaded for a run (fem/CMakeLists.txt).
    target_sources(cellbreak_cli PRIVATE fem_command.cpp fem_module.cpp)
    target_link_libraries(cellbreak_cli PUBLIC cellbreak_fem_parameters PRIVATE ${CMAKE_DL_LIBS})
    target_compile_definitions(cellbreak_cli PUBLIC CELLBREAK_HAVE_FEM_COMMAND=1)
  elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}_command.cpp)
    target_sources(cellbreak_cli PRIVATE ${module}_command.cpp)
    target_link_libraries(cellbreak_cli PUBLIC cellbreak_${module})
    string(TOUPPER ${module} upper)
    target_compile_definitions(cellbreak_cli PUBLIC CELLBREAK_HAVE_${upper}_COMMAND=1)
    if(module STREQUAL "compare")
      target_sources(cellbreak_cli PRIVATE view_command.cpp)  # the ParaView script of a run
    endif()
  endif()
endforeach()

# The version and the commit built (git describe, refreshed at every build) for the
# reports' headers (reproduction.md).
add_custom_target(cellbreak_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.hpp)
add_dependencies(cellbreak_cli cellbreak_git_describe)
target_include_directories(cellbreak_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(cellbreak_cli PRIVATE CELLBREAK_VERSION="${CELLBREAK_VERSION_STRING}")

add_executable(cellbreak main.cpp)
target_link_libraries(cellbreak PRIVATE cellbreak_cli)
if(CELLBREAK_BUILD_FEM)
  add_dependencies(cellbreak cellbreak_fem_module)
endif()
target_compile_definitions(cellbreak PRIVATE CELLBREAK_VERSION="${CELLBREAK_VERSION_STRING}")
cellbreak_warnings(cellbreak)
