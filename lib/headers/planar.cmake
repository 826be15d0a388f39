# Planes, polygons, polyhedra (B-rep).
list(APPEND RAYPROOF_HEADERS
  rayproof/detail/planar_crossing.hpp
  rayproof/detail/planar_decision.hpp
  rayproof/detail/planar_exact.hpp
  rayproof/detail/planar_filter.hpp
  rayproof/detail/planar_normal.hpp
  rayproof/plane/certified.hpp
  rayproof/plane/intersect.hpp
  rayproof/plane/lecture.hpp
  rayproof/plane/plane.hpp
  rayproof/polygon/certified.hpp
  rayproof/polygon/intersect.hpp
  rayproof/polygon/make_polygon.hpp
  rayproof/polygon/polygon.hpp
  rayproof/polygon/projected.hpp
  rayproof/polyhedron/bounding_sphere.hpp
  rayproof/polyhedron/intersect.hpp
  rayproof/polyhedron/lecture.hpp
  rayproof/polyhedron/polyhedron.hpp
)
