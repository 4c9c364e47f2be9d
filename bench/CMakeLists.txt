# Benchmarks: figures printed, never run by ctest. Each bench_*.cpp is one executable.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^bench_(fem|ladder)" AND NOT CELLBREAK_BUILD_FEM)
    continue()
  endif()
  add_executable(${name} ${source})
  string(REGEX REPLACE "^bench_([a-z]+).*" "\\1" module ${name})
  if(module STREQUAL "ladder")
    # the verification ladder runs both methods on the tests' hand-made problems
    target_link_libraries(${name} PRIVATE cellbreak_dem cellbreak_fem cellbreak_meshes)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  else()
    target_link_libraries(${name} PRIVATE cellbreak_${module} benchmark::benchmark)
  endif()
  cellbreak_warnings(${name})
endforeach()

# The sample.json fuzz driver: thousands of seeded mutants through `cellbreak dem`
# (the suite runs a few hundred, tests/app/test_sample_mutation.cpp).
add_executable(fuzz_sample_json fuzz_sample_json.cpp)
target_link_libraries(fuzz_sample_json PRIVATE cellbreak_cli cellbreak_meshes)
target_include_directories(fuzz_sample_json PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
cellbreak_warnings(fuzz_sample_json)
