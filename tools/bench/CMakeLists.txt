# tools/bench/: Google Benchmark timings of the ray–primitive methods (rayproof-bench-sphere,
# -planar, -curved; the shared ratio-table machinery is ratio_table.hpp).
# Speed is measured and reported, never tested: the CTest entry below is a smoke run only.
find_package(benchmark 1.6 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)

add_executable(rayproof-bench-sphere sphere_bench.cpp)
target_link_libraries(rayproof-bench-sphere PRIVATE
  rayproof::rayproof rayproof::cases benchmark::benchmark nlohmann_json::nlohmann_json)
rayproof_target_options(rayproof-bench-sphere)

# Smoke test: tiny sizes, one short repetition; checks that every benchmark runs and the ratio
# table and JSON are produced. It never looks at the timings.
add_test(NAME rayproof-bench-sphere-smoke
  COMMAND rayproof-bench-sphere --quick --benchmark_min_time=0.01 --benchmark_repetitions=1
          --json "${CMAKE_CURRENT_BINARY_DIR}/bench-smoke.json")
set_tests_properties(rayproof-bench-sphere-smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)

# rayproof-bench-planar: the ray–triangle and ray–box methods (mesh, aimed, BVH-node and box
# families), same conventions as rayproof-bench-sphere.
add_executable(rayproof-bench-planar planar_bench.cpp)
target_link_libraries(rayproof-bench-planar PRIVATE
  rayproof::rayproof rayproof::cases benchmark::benchmark nlohmann_json::nlohmann_json)
rayproof_target_options(rayproof-bench-planar)

add_test(NAME rayproof-bench-planar-smoke
  COMMAND rayproof-bench-planar --quick --benchmark_min_time=0.01 --benchmark_repetitions=1
          --json "${CMAKE_CURRENT_BINARY_DIR}/bench-planar-smoke.json")
set_tests_properties(rayproof-bench-planar-smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)

# rayproof-bench-curved: the curved shapes (quadric forms, tori, the teapot's Bézier patches) on
# random, near-tangent and far rays, same conventions as rayproof-bench-sphere.
add_executable(rayproof-bench-curved curved_bench.cpp)
target_link_libraries(rayproof-bench-curved PRIVATE
  rayproof::rayproof rayproof::cases benchmark::benchmark nlohmann_json::nlohmann_json)
rayproof_target_options(rayproof-bench-curved)

add_test(NAME rayproof-bench-curved-smoke
  COMMAND rayproof-bench-curved --quick --benchmark_min_time=0.01 --benchmark_repetitions=1
          --json "${CMAKE_CURRENT_BINARY_DIR}/bench-curved-smoke.json")
set_tests_properties(rayproof-bench-curved-smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)
