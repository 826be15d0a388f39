# tools/meshio/: rayproof_meshio (rayproof::meshio), the mesh file readers — OFF, OBJ, PLY and
# STL into rayproof::TriangleMesh<double>, validated by rayproof's own strict parsers and read by
# OpenMesh, which must agree — and analyze() (MeshStats). OpenMesh is needed here and nowhere in
# lib/. Tests (label meshio) read small files of tests/data and CGAL's data meshes.
find_package(OpenMesh REQUIRED CONFIG) # Debian's libopenmesh-dev: imported targets OpenMeshCore, OpenMeshTools

add_library(rayproof_meshio STATIC
  src/format.cpp
  src/mesh_stats.cpp
  src/obj_reader.cpp
  src/off_reader.cpp
  src/openmesh_check.cpp
  src/ply_reader.cpp
  src/read_mesh.cpp
  src/stl_reader.cpp
  src/text.cpp
  src/triangulate.cpp
  src/values.cpp
)
add_library(rayproof::meshio ALIAS rayproof_meshio)
target_include_directories(rayproof_meshio PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rayproof_meshio PUBLIC rayproof::rayproof PRIVATE OpenMeshCore)
rayproof_target_options(rayproof_meshio)
if(RAYPROOF_BUILD_FUZZ AND RAYPROOF_FUZZ_ENGINE STREQUAL "libfuzzer")
  # Coverage feedback from the readers, not only from the fuzz target's own TU.
  target_compile_options(rayproof_meshio PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_executable(rayproof-mesh-info mesh_info.cpp)
target_link_libraries(rayproof-mesh-info PRIVATE rayproof::meshio)
rayproof_target_options(rayproof-mesh-info)

include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/RayproofCgalMeshes.cmake")

if(RAYPROOF_BUILD_TESTS)
  rayproof_cgal_meshes()
  find_package(Catch2 2 REQUIRED CONFIG)
  include(Catch)
  add_executable(rayproof_meshio_tests
    tests/main.cpp
    tests/test_analyze.cpp
    tests/test_cgal_meshes.cpp
    tests/test_formats.cpp
    tests/test_fuzz_regressions.cpp
    tests/test_malformed.cpp
    tests/test_triangulate.cpp
  )
  target_link_libraries(rayproof_meshio_tests PRIVATE rayproof::meshio Catch2::Catch2)
  target_compile_definitions(rayproof_meshio_tests PRIVATE
    "RAYPROOF_MESHIO_TEST_DATA=\"${CMAKE_CURRENT_SOURCE_DIR}/tests/data\""
    "RAYPROOF_CGAL_MESH_DIR=\"${RAYPROOF_CGAL_MESH_DIR}\""
    "RAYPROOF_FUZZ_MESH_DIR=\"${PROJECT_SOURCE_DIR}/fuzz\"")
  rayproof_target_options(rayproof_meshio_tests)
  catch_discover_tests(rayproof_meshio_tests PROPERTIES LABELS meshio)
endif()
