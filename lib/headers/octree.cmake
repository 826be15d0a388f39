# Acceleration: octree.
list(APPEND RAYPROOF_HEADERS
  rayproof/detail/octree_time.hpp
  rayproof/octree/octree.hpp
  rayproof/octree/revelles.hpp
  rayproof/octree/traverse.hpp
  rayproof/octree/visit.hpp
)
