# tools/embree/: rayproof_embree (rayproof::embree), Intel Embree 3 behind rayproof's types, so the
# conformance runner and the benchmark drive Embree (default and RTC_SCENE_FLAG_ROBUST) on the same
# rays and primitives as rayproof (issue 5). Embree is needed here and nowhere in lib/. Debian's
# libembree-dev ships a CMake package config (embree-config.cmake, imported target `embree`).
find_package(embree 3 CONFIG QUIET)
if(NOT embree_FOUND)
  message(FATAL_ERROR "rayproof: Embree 3 not found (apt install libembree-dev). It is required for the "
                      "conformance runner and the benchmarks (RAYPROOF_BUILD_CONFORMANCE / RAYPROOF_BUILD_TOOLS); "
                      "turn both off to build without it.")
endif()

add_library(rayproof_embree STATIC src/embree_scene.cpp)
add_library(rayproof::embree ALIAS rayproof_embree)
target_include_directories(rayproof_embree PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rayproof_embree PUBLIC rayproof::rayproof PRIVATE embree)
rayproof_target_options(rayproof_embree)

if(RAYPROOF_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED CONFIG)
  include(Catch)
  add_executable(rayproof_embree_tests tests/main.cpp tests/test_embree_scene.cpp)
  target_link_libraries(rayproof_embree_tests PRIVATE rayproof::embree Catch2::Catch2)
  rayproof_target_options(rayproof_embree_tests)
  catch_discover_tests(rayproof_embree_tests PROPERTIES LABELS tools)
endif()
