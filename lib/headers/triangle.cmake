# Triangles: Möller–Trumbore, watertight, certified.
list(APPEND RAYPROOF_HEADERS
  rayproof/triangle/triangle.hpp
)
