// rayproof/quadric/ellipsoid.hpp — the axis-aligned ellipsoid Σ ((p_i - c_i)/r_i)² = 1.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The axis-aligned ellipsoid Σ_i ((p_i - center_i)/radii_i)² = 1 (normative,
/// docs/numerics_quadric.md). Defining function f(p) = Σ ((p_i - c_i)/r_i)² - 1: inside is f < 0.
template <class T>
struct Ellipsoid {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> center{};
    Vec3<T> radii{};
};

/// True when center and radii are finite and every radius is > 0 (NaN, 0 and -0 are degenerate).
template <class T>
inline bool is_valid(const Ellipsoid<T>& e) noexcept
{
    using detail::is_finite;
    return is_finite(e.center.x) && is_finite(e.center.y) && is_finite(e.center.z) &&
           is_finite(e.radii.x) && is_finite(e.radii.y) && is_finite(e.radii.z) && e.radii.x > T(0) &&
           e.radii.y > T(0) && e.radii.z > T(0);
}

/// Unit outward normal ∇f/|∇f| at p: the direction of ((p_i - c_i)/r_i)·(r_min/r_i) (∇f scaled by
/// r_min/2, so nothing overflows for any finite valid radii), normalised without overflow. At the
/// centre or for non-finite values, returns `fallback` (assumed unit).
template <class T>
RAYPROOF_INLINE Vec3<T> normal(const Ellipsoid<T>& e, const Vec3<T>& p,
                               const Vec3<T>& fallback = Vec3<T>(0, 0, 1)) noexcept
{
    const T rmin = std::min(std::min(e.radii.x, e.radii.y), e.radii.z);
    const Vec3<T> x = (p - e.center) / e.radii;
    return detail::unit_vector(x * (Vec3<T>(rmin) / e.radii), fallback);
}

} // namespace rayproof
