# Axis-aligned boxes: the slab tests.
list(APPEND RAYPROOF_HEADERS
  rayproof/box/box.hpp
  rayproof/box/intersect.hpp
  rayproof/box/naive.hpp
  rayproof/box/robust.hpp
  rayproof/box/slabs.hpp
  rayproof/detail/box_padding.hpp
)
