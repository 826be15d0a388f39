# Indexed triangle meshes.
list(APPEND RAYPROOF_HEADERS
  rayproof/mesh/triangle_mesh.hpp
)
