# Triangles: Möller–Trumbore, watertight, certified.
list(APPEND RAYPROOF_HEADERS
  rayproof/detail/triangle_exact.hpp
  rayproof/detail/triangle_filter.hpp
  rayproof/detail/triangle_normal.hpp
  rayproof/detail/triangle_watertight.hpp
  rayproof/triangle/certified.hpp
  rayproof/triangle/intersect.hpp
  rayproof/triangle/moller_trumbore.hpp
  rayproof/triangle/triangle.hpp
  rayproof/triangle/watertight.hpp
)
