# Spheres: the five methods, bounding spheres.
list(APPEND RAYPROOF_HEADERS
  rayproof/bounding_sphere.hpp
  rayproof/detail/sphere_exact.hpp
  rayproof/detail/sphere_filter.hpp
  rayproof/detail/sphere_query.hpp
  rayproof/detail/sphere_stage0.hpp
  rayproof/sphere/certified.hpp
  rayproof/sphere/geometric.hpp
  rayproof/sphere/geometric_press.hpp
  rayproof/sphere/intersect.hpp
  rayproof/sphere/naive.hpp
  rayproof/sphere/press.hpp
  rayproof/sphere/roots.hpp
  rayproof/sphere/sphere.hpp
)
