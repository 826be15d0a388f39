# Indexed triangle meshes.
list(APPEND RAYPROOF_HEADERS
  rayproof/detail/prepared_ray.hpp
  rayproof/mesh/access.hpp
  rayproof/mesh/bounding_box.hpp
  rayproof/mesh/intersect.hpp
  rayproof/mesh/triangle_mesh.hpp
)
