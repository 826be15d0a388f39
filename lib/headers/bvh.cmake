# Acceleration: bvh.
list(APPEND RAYPROOF_HEADERS
)
