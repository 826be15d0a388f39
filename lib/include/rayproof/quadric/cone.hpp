// rayproof/quadric/cone.hpp — NFF's truncated cone: open (no caps), radius varying linearly from
// base_radius at `base` to apex_radius at `apex`.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/quadric/cylinder.hpp" // detail::usable_axis
#include "rayproof/vec.hpp"

namespace rayproof {

/// The truncated cone (normative, docs/numerics_quadric.md): with a = apex - base and
/// s = (p - base)·a/(a·a), the points with 0 <= s <= 1 whose distance from the axis line is
/// r(s) = base_radius + s·(apex_radius - base_radius); exactly
///   |p - base - s a|² = (rb + s (ra - rb))²,  0 <= s <= 1.
/// Open: no caps. Equal radii give a finite cylinder; a zero radius puts the cone's tip at that
/// end. Defining function f(p) = |w⊥|² - r(s)², w = p - base, w⊥ = w - s a: inside is f < 0 (the
/// squared form also holds on the mirrored nappe beyond the tip, which 0 <= s <= 1 excludes).
template <class T>
struct Cone {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> base{};
    T base_radius = T(0);
    Vec3<T> apex{};
    T apex_radius = T(0);
};

/// True when every value is finite, both radii are >= 0 (not NaN) and not both 0, and
/// a = apex - base (computed in T) is non-zero with a·a in T's normal range
/// (detail::usable_axis). The computed difference apex - base is what every method uses.
template <class T>
inline bool is_valid(const Cone<T>& c) noexcept
{
    using detail::is_finite;
    const bool finite = is_finite(c.base.x) && is_finite(c.base.y) && is_finite(c.base.z) &&
                        is_finite(c.apex.x) && is_finite(c.apex.y) && is_finite(c.apex.z) &&
                        is_finite(c.base_radius) && is_finite(c.apex_radius);
    const bool radii = c.base_radius >= T(0) && c.apex_radius >= T(0) &&
                       (c.base_radius > T(0) || c.apex_radius > T(0));
    return finite && radii && detail::usable_axis(c.apex - c.base);
}

/// s = (p - base)·a/(a·a), a = apex - base, evaluated in T: 0 at the base, 1 at the apex end.
template <class T>
RAYPROOF_INLINE T axial_parameter(const Cone<T>& c, const Vec3<T>& p) noexcept
{
    const Vec3<T> a = c.apex - c.base;
    return glm::dot(p - c.base, a) / glm::dot(a, a);
}

/// Unit outward normal at p: ∇f/|∇f| for f = |w⊥|² - r(s)², evaluated as the direction of
/// |a|·ŵ⊥ - (ra - rb)·â (ŵ⊥, â unit; on the surface |w⊥| = r(s), so this is ∇f up to a positive
/// factor, and it depends on p only through its azimuth — no cancellation near the surface).
/// At a point on the axis (w⊥ == 0 as computed: the tip, where the cone has no tangent plane)
/// the tip's outward axis direction -sign(ra - rb)·â is returned; `fallback` (assumed unit)
/// only for equal radii there or non-finite values.
template <class T>
RAYPROOF_INLINE Vec3<T> normal(const Cone<T>& c, const Vec3<T>& p, const Vec3<T>& fallback = Vec3<T>(0, 0, 1)) noexcept
{
    const Vec3<T> a = c.apex - c.base;
    const T aa = glm::dot(a, a);
    const Vec3<T> w = p - c.base;
    const Vec3<T> perp = w - (glm::dot(w, a) / aa) * a;
    const T dr = c.apex_radius - c.base_radius;
    const Vec3<T> a_hat = detail::unit_vector(a, fallback);
    const T m = std::max(std::max(std::fabs(perp.x), std::fabs(perp.y)), std::fabs(perp.z));
    if (RAYPROOF_UNLIKELY(!(m > T(0)))) return dr != T(0) ? (dr < T(0) ? a_hat : -a_hat) : fallback;
    const Vec3<T> w_hat = detail::unit_vector(perp, fallback);
    return detail::unit_vector(std::sqrt(aa) * w_hat - dr * a_hat, fallback);
}

} // namespace rayproof
