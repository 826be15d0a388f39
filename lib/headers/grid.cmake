# Acceleration: grid.
list(APPEND RAYPROOF_HEADERS
  rayproof/detail/grid_exact.hpp
  rayproof/detail/grid_walk.hpp
  rayproof/grid/amanatides_woo.hpp
  rayproof/grid/exact.hpp
  rayproof/grid/exit_face.hpp
  rayproof/grid/geometry.hpp
  rayproof/grid/grid.hpp
  rayproof/grid/traverse.hpp
  rayproof/grid/trial_plane.hpp
)
