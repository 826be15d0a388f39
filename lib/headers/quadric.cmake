# Quadrics: the general quadric, cylinders, cones (NFF's truncated cone), ellipsoids.
list(APPEND RAYPROOF_HEADERS
)
