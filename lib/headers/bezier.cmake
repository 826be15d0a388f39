# Bicubic Bézier patches and the Utah teapot.
list(APPEND RAYPROOF_HEADERS
  rayproof/bezier/accel.hpp
  rayproof/bezier/clipping.hpp
  rayproof/bezier/diagnostics.hpp
  rayproof/bezier/intersect.hpp
  rayproof/bezier/newton.hpp
  rayproof/bezier/patch.hpp
  rayproof/detail/bezier_casteljau.hpp
  rayproof/detail/bezier_clip.hpp
  rayproof/detail/bezier_newton.hpp
  rayproof/detail/bezier_ray_frame.hpp
  rayproof/scene/teapot.hpp
)
