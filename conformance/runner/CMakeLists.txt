# The conformance runner: a library (shared with tools/report) and the rayproof-conformance CLI.
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_library(rayproof_conformance STATIC
  contracts.cpp
  output.cpp
  sphere_conformance.cpp)
add_library(rayproof::conformance ALIAS rayproof_conformance)
target_include_directories(rayproof_conformance PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rayproof_conformance
  PUBLIC rayproof::rayproof rayproof::cases rayproof::oracle
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
rayproof_target_options(rayproof_conformance)
rayproof_harness_options(rayproof_conformance)

add_executable(rayproof-conformance main.cpp)
target_link_libraries(rayproof-conformance PRIVATE rayproof::conformance CLI11::CLI11)
rayproof_target_options(rayproof-conformance)
rayproof_harness_options(rayproof-conformance)

# The contract gate: small case counts, fixed seed. Fails when a method breaks its contract.
add_test(NAME conformance.sphere
  COMMAND rayproof-conformance --scale 0.02 --flake-width 24 --levels 1-4 --min-time 0.002 --quiet
          --out "${CMAKE_CURRENT_BINARY_DIR}/ctest-out")
set_tests_properties(conformance.sphere PROPERTIES LABELS "conformance" TIMEOUT 900)
