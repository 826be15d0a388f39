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

# rayproof-bench-accel: Mrays/s of every acceleration structure (BVH binned/sweep, sphere tree,
# grid, octree) against Embree 3 fast and robust on the sphereflake as spheres and as triangles
# (docs/benchmarks.md, "Acceleration structures versus Embree"). RAYPROOF_BENCH_NATIVE adds
# -march=native to this target only, so that any AVX2/AVX-512 code paths of the library (chosen
# at compile time) and the compiler's vectorisation use the host's ISA; turn it off for a binary
# that runs on any x86-64. Embree (the adapter rayproof::embree, tools/embree) is required.
option(RAYPROOF_BENCH_NATIVE "Compile rayproof-bench-accel with -march=native" ON)
find_package(Threads REQUIRED)
add_executable(rayproof-bench-accel accel_bench.cpp)
target_link_libraries(rayproof-bench-accel PRIVATE
  rayproof::rayproof rayproof::cases rayproof::embree benchmark::benchmark nlohmann_json::nlohmann_json
  Threads::Threads)
if(RAYPROOF_BENCH_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # (rayproof::rayproof itself adds -ffp-contract=off: no FMA contraction behind the bounds.)
  target_compile_options(rayproof-bench-accel PRIVATE -march=native)
endif()
rayproof_target_options(rayproof-bench-accel)

add_test(NAME rayproof-bench-accel-smoke
  COMMAND rayproof-bench-accel --quick --benchmark_min_time=0.01 --benchmark_repetitions=1
          --json "${CMAKE_CURRENT_BINARY_DIR}/bench-accel-smoke.json")
set_tests_properties(rayproof-bench-accel-smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)
