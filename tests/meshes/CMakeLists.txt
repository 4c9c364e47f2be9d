# meshes/ tests: one executable from every test_*.cpp here (generator, quad mesh, geometry,
# sample/result IO, validation, VTK output).
file(GLOB meshes_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
cellbreak_add_test(meshes_tests SOURCES ${meshes_test_sources} LIBS cellbreak_meshes ${VTK_LIBRARIES})
