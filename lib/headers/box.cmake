# Axis-aligned boxes: the slab tests.
list(APPEND RAYPROOF_HEADERS
  rayproof/box/box.hpp
)
