cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK 9.1 and MPI configs need it.
project(rayproof VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Header-only ray-primitive intersection with measured accuracy")

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Everything beyond the library is on by default only when rayproof is the top-level project,
# so add_subdirectory(rayproof) in a consumer builds the INTERFACE target and nothing else.
option(RAYPROOF_BUILD_TESTS "Build the Catch2 unit tests" ${PROJECT_IS_TOP_LEVEL})
option(RAYPROOF_BUILD_CONFORMANCE "Build the CGAL oracle and the conformance runner" ${PROJECT_IS_TOP_LEVEL})
option(RAYPROOF_BUILD_FUZZ "Build fuzz targets (libFuzzer with clang) or their corpus replayers" ${PROJECT_IS_TOP_LEVEL})
option(RAYPROOF_BUILD_TOOLS "Build the command-line tools (report, bench)" ${PROJECT_IS_TOP_LEVEL})
option(RAYPROOF_BUILD_VIEWER "Build the VTK viewer" OFF)
option(RAYPROOF_WERROR "Treat warnings as errors on rayproof's own targets" ON)
set(RAYPROOF_SANITIZE "" CACHE STRING "Sanitizers for rayproof's own targets, e.g. address,undefined")
set(RAYPROOF_FUZZ_ENGINE "replay" CACHE STRING
    "Fuzz engine: 'replay' (corpus replayer, any compiler), 'libfuzzer' (clang), or 'env' (use $LIB_FUZZING_ENGINE)")

include(RayproofTargetOptions)

add_subdirectory(lib)

if(RAYPROOF_BUILD_TESTS OR RAYPROOF_BUILD_CONFORMANCE OR RAYPROOF_BUILD_FUZZ OR RAYPROOF_BUILD_TOOLS)
  enable_testing()
endif()
if(RAYPROOF_BUILD_TESTS)
  add_subdirectory(lib/tests)
  add_subdirectory(examples)
endif()
if(RAYPROOF_BUILD_CONFORMANCE OR RAYPROOF_BUILD_FUZZ OR RAYPROOF_BUILD_TOOLS)
  add_subdirectory(conformance/cases)
  add_subdirectory(tools/meshio) # mesh files via OpenMesh: conformance, fuzz and tools load meshes
endif()
if(RAYPROOF_BUILD_CONFORMANCE OR RAYPROOF_BUILD_TOOLS)
  add_subdirectory(tools/embree) # Embree 3 adapter (required): conformance and benchmarks compare with it
endif()
if(RAYPROOF_BUILD_CONFORMANCE OR RAYPROOF_BUILD_FUZZ)
  add_subdirectory(conformance) # the oracle serves both; the runner only with CONFORMANCE
endif()
if(RAYPROOF_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(RAYPROOF_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
