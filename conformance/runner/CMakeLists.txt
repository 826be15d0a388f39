# The conformance runner: a library (shared with tools/report) and the rayproof-conformance CLI.
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

include("${PROJECT_SOURCE_DIR}/tools/meshio/cmake/RayproofCgalMeshes.cmake")
rayproof_cgal_meshes() # sets RAYPROOF_CGAL_MESH_DIR
configure_file(conformance_paths.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/conformance_paths.hpp" @ONLY)

add_library(rayproof_conformance STATIC
  accel_conformance.cpp
  bezier_conformance.cpp
  cell_conformance.cpp
  contracts.cpp
  csg_conformance.cpp
  mesh_loading.cpp
  output.cpp
  planar_conformance.cpp
  quadric_conformance.cpp
  sphere_conformance.cpp
  torus_conformance.cpp)
add_library(rayproof::conformance ALIAS rayproof_conformance)
target_include_directories(rayproof_conformance PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(rayproof_conformance
  PUBLIC rayproof::rayproof rayproof::cases rayproof::oracle
  PRIVATE rayproof::meshio rayproof::embree nlohmann_json::nlohmann_json Threads::Threads)
rayproof_target_options(rayproof_conformance)
rayproof_harness_options(rayproof_conformance)

add_executable(rayproof-conformance main.cpp)
target_link_libraries(rayproof-conformance PRIVATE rayproof::conformance CLI11::CLI11)
rayproof_target_options(rayproof-conformance)
rayproof_harness_options(rayproof-conformance)

# The contract gate: small case counts, fixed seed. Fails when a method breaks its contract.
add_test(NAME conformance.contracts
  COMMAND rayproof-conformance --scale 0.02 --flake-width 24 --levels 1-4 --min-time 0.002 --quiet
          --meshes elephant,bunny00
          --out "${CMAKE_CURRENT_BINARY_DIR}/ctest-out")
set_tests_properties(conformance.contracts PROPERTIES LABELS "conformance" TIMEOUT 900)
