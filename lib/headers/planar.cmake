# Planes, polygons, polyhedra (B-rep).
list(APPEND RAYPROOF_HEADERS
  rayproof/plane/plane.hpp
  rayproof/polygon/polygon.hpp
)
