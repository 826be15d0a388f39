# The library: header-only, C++17, GLM only.
find_package(glm REQUIRED)

add_library(rayproof INTERFACE)
add_library(rayproof::rayproof ALIAS rayproof)

# Every public header, listed (no globbing). lib/tests checks that this list matches the tree and
# that each header compiles on its own.
set(RAYPROOF_HEADERS
  rayproof/bounding_sphere.hpp
  rayproof/camera.hpp
  rayproof/config.hpp
  rayproof/detail/exact_float.hpp
  rayproof/detail/float_bounds.hpp
  rayproof/detail/sphere_exact.hpp
  rayproof/detail/sphere_filter.hpp
  rayproof/detail/sphere_query.hpp
  rayproof/detail/small_limbs.hpp
  rayproof/detail/sphere_stage0.hpp
  rayproof/detail/unit_vector.hpp
  rayproof/hit.hpp
  rayproof/ray.hpp
  rayproof/rayproof.hpp
  rayproof/scene/sphereflake.hpp
  rayproof/sphere/certified.hpp
  rayproof/sphere/geometric.hpp
  rayproof/sphere/geometric_press.hpp
  rayproof/sphere/intersect.hpp
  rayproof/sphere/naive.hpp
  rayproof/sphere/press.hpp
  rayproof/sphere/roots.hpp
  rayproof/sphere/sphere.hpp
  rayproof/vec.hpp
)
set(RAYPROOF_HEADERS ${RAYPROOF_HEADERS} PARENT_SCOPE)
list(TRANSFORM RAYPROOF_HEADERS PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/include/" OUTPUT_VARIABLE _rayproof_header_paths)

target_sources(rayproof INTERFACE
  FILE_SET HEADERS BASE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include" FILES ${_rayproof_header_paths})
target_compile_features(rayproof INTERFACE cxx_std_17)
target_link_libraries(rayproof INTERFACE glm::glm)

# ---- install / find_package(rayproof) -------------------------------------------------------
include(CMakePackageConfigHelpers)
set(RAYPROOF_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/cmake/rayproof") # arch-independent: header-only
install(TARGETS rayproof EXPORT rayproofTargets FILE_SET HEADERS)
install(EXPORT rayproofTargets NAMESPACE rayproof:: DESTINATION "${RAYPROOF_CMAKE_DIR}")
configure_package_config_file(rayproofConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/rayproofConfig.cmake"
  INSTALL_DESTINATION "${RAYPROOF_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/rayproofConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rayproofConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/rayproofConfigVersion.cmake"
        DESTINATION "${RAYPROOF_CMAKE_DIR}")
