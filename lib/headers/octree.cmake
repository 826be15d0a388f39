# Acceleration: octree.
list(APPEND RAYPROOF_HEADERS
)
