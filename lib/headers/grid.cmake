# Acceleration: grid.
list(APPEND RAYPROOF_HEADERS
)
