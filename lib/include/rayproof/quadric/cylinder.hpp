// rayproof/quadric/cylinder.hpp — the circular cylinder around the line base + s·axis, infinite
// or finite (open, no caps: NFF's "c" with equal radii).
#pragma once

#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The points at distance `radius` from the line base + s·axis (normative,
/// docs/numerics_quadric.md), with s = (p - base)·axis/(axis·axis). Finite: additionally
/// 0 <= s <= 1 (an open tube from base to base + axis, no caps). The axis need not be unit.
/// Defining function f(p) = |w⊥|² - radius², w = p - base, w⊥ = w - s·axis: inside is f < 0.
template <class T>
struct Cylinder {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> base{};
    Vec3<T> axis{};
    T radius = T(0);
    bool finite = false;
};

namespace detail {
/// axis·axis is usable as a divisor: a normal, finite number in T (neither zero, nor subnormal,
/// nor overflowed). A non-zero axis whose squared length leaves T's normal range is degenerate
/// *in T*: s could not be formed.
template <class T>
RAYPROOF_INLINE bool usable_axis(const Vec3<T>& a) noexcept
{
    const T aa = glm::dot(a, a);
    return aa >= std::numeric_limits<T>::min() && aa <= std::numeric_limits<T>::max();
}
} // namespace detail

/// True when base, axis and radius are finite, radius > 0 (so NaN, 0 and -0 are degenerate), and
/// the axis is non-zero with axis·axis (computed in T) in T's normal range (detail::usable_axis).
template <class T>
inline bool is_valid(const Cylinder<T>& c) noexcept
{
    using detail::is_finite;
    return is_finite(c.base.x) && is_finite(c.base.y) && is_finite(c.base.z) && is_finite(c.axis.x) &&
           is_finite(c.axis.y) && is_finite(c.axis.z) && is_finite(c.radius) && c.radius > T(0) &&
           detail::usable_axis(c.axis);
}

/// s = (p - base)·axis/(axis·axis) evaluated in T: 0 at the base circle, 1 at base + axis.
template <class T>
RAYPROOF_INLINE T axial_parameter(const Cylinder<T>& c, const Vec3<T>& p) noexcept
{
    return glm::dot(p - c.base, c.axis) / glm::dot(c.axis, c.axis);
}

/// Unit outward normal at p: the component w⊥ = w - ((w·axis)/(axis·axis))·axis of
/// w = p - base perpendicular to the axis, normalised without overflow. On the axis (w⊥ == 0 as
/// computed; never a surface point) or for non-finite w⊥, returns `fallback` (assumed unit).
template <class T>
RAYPROOF_INLINE Vec3<T> normal(const Cylinder<T>& c, const Vec3<T>& p,
                               const Vec3<T>& fallback = Vec3<T>(0, 0, 1)) noexcept
{
    const Vec3<T> w = p - c.base;
    const Vec3<T> perp = w - (glm::dot(w, c.axis) / glm::dot(c.axis, c.axis)) * c.axis;
    return detail::unit_vector(perp, fallback);
}

} // namespace rayproof
