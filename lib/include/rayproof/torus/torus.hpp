// rayproof/torus/torus.hpp — the torus (|q|² + R² - r²)² = 4R²ρ², its validity rule and its
// outward normal.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/torus/implicit.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// A torus around the line centre + s·axis (docs/numerics_torus.md; normative definition in the
/// project context): with q = p - center, h = q·axis/|axis| and ρ² = |q|² - h²,
///     F(p) = (|q|² + R² - r²)² - 4R²ρ² = 0,   inside where F < 0,
/// R = major (distance of the tube's centre circle from the axis), r = minor (tube radius).
/// r < R is a ring torus; r >= R is allowed (horn / spindle, self-intersecting). The axis is any
/// non-zero vector (its length and sign do not matter). The torus lies inside the ball of radius
/// R + r about the centre.
template <class T>
struct Torus {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> center{};
    Vec3<T> axis{};
    T major = T(0);
    T minor = T(0);
};

/// True when the torus is non-degenerate: finite centre, finite non-zero axis, finite R > 0 and
/// finite r > 0 (NaN fails every test). Every method reports a miss for an invalid torus.
template <class T>
inline bool is_valid(const Torus<T>& t) noexcept
{
    using detail::is_finite;
    const bool c = is_finite(t.center.x) && is_finite(t.center.y) && is_finite(t.center.z);
    const bool a = is_finite(t.axis.x) && is_finite(t.axis.y) && is_finite(t.axis.z) &&
                   (t.axis.x != T(0) || t.axis.y != T(0) || t.axis.z != T(0));
    return c && a && t.major > T(0) && is_finite(t.major) && t.minor > T(0) && is_finite(t.minor);
}

/// Unit outward normal at p: ∇F/|∇F|, the gradient of the defining quartic (outward = towards
/// growing F), computed from the factorised form F = G1·G2 (torus/implicit.hpp), not from the
/// expanded quartic, whose gradient cancels (4(|q|² + R² - r²) q - 8R² q⊥ loses ~R/r digits on a
/// thin tube). Coordinates are scaled by a power of two near max(R, r) first (exact), so nothing
/// over- or underflows for any finite torus.
///
/// Numerics contract: none claimed beyond "unit within a few ULP"; measured. For p within
/// rounding of the surface the direction error is about u·(|q| + R)/r radians (the position
/// error of p relative to the tube). Where ∇F vanishes or is not finite (the spindle's two
/// singular points on the axis, an invalid torus, a non-finite p) `fallback` is returned.
template <class T>
inline Vec3<T> normal(const Torus<T>& torus, const Vec3<T>& p, const Vec3<T>& fallback = Vec3<T>(0, 0, 1)) noexcept
{
    const Vec3<T> n = detail::unit_vector(torus.axis, Vec3<T>(0, 0, 0));
    if (n == Vec3<T>(0, 0, 0) || !is_valid(torus)) return fallback;
    const int k = std::ilogb(std::max(torus.major, torus.minor));
    const Vec3<T> q = p - torus.center;
    const Vec3<T> qs(std::ldexp(q.x, -k), std::ldexp(q.y, -k), std::ldexp(q.z, -k));
    const detail::TorusFactors<T> f =
        detail::torus_factors(qs, n, std::ldexp(torus.major, -k), std::ldexp(torus.minor, -k));
    return detail::unit_vector(detail::torus_gradient(f, n), fallback);
}

} // namespace rayproof
