cmake_minimum_required(VERSION 3.25)
project(cellbreak VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ccache)
include(warnings)

option(CELLBREAK_BUILD_FEM "Build the deal.II cohesive-zone model (fem/)" ON)
option(CELLBREAK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CELLBREAK_BUILD_BENCH "Build the benchmarks in bench/" ON)

# Dependencies (Debian 12 packages, see scripts/install-deps.sh).
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
# Eigen: NO_MODULE, because deal.II ships a FindEigen3 module without a target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

set(CELLBREAK_VERSION_STRING "${PROJECT_VERSION}")

add_subdirectory(meshes)
add_subdirectory(dem)
add_subdirectory(limit)
if(CELLBREAK_BUILD_FEM)
  add_subdirectory(fem)
endif()
add_subdirectory(compare)
add_subdirectory(app)

if(CELLBREAK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(CELLBREAK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
