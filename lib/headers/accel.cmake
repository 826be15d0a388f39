# Acceleration: the traversal protocol and queries shared by every structure; the sphere tree.
list(APPEND RAYPROOF_HEADERS
  rayproof/accel/query.hpp
  rayproof/accel/sphere_tree.hpp
)
