# Acceleration: bvh.
list(APPEND RAYPROOF_HEADERS
  rayproof/accel/mesh.hpp
  rayproof/bvh/build.hpp
  rayproof/bvh/bvh.hpp
  rayproof/bvh/primitives.hpp
  rayproof/bvh/traverse.hpp
  rayproof/bvh/wide.hpp
  rayproof/bvh/wide_traverse.hpp
  rayproof/detail/bvh_builder.hpp
  rayproof/detail/bvh_traversal.hpp
  rayproof/detail/wide_bvh_slab.hpp
  rayproof/detail/wide_bvh_traversal.hpp
)
