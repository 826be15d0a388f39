# Tori (quartic roots) and the polynomial root finder.
list(APPEND RAYPROOF_HEADERS
  rayproof/detail/poly_closed_form.hpp
  rayproof/detail/poly_eval.hpp
  rayproof/detail/poly_newton.hpp
  rayproof/detail/polynomial.hpp
  rayproof/torus/frame.hpp
  rayproof/torus/implicit.hpp
  rayproof/torus/intersect.hpp
  rayproof/torus/naive.hpp
  rayproof/torus/polished.hpp
  rayproof/torus/quartic.hpp
  rayproof/torus/roots.hpp
  rayproof/torus/torus.hpp
  rayproof/torus/yuksel.hpp
)
