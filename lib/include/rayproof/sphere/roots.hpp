// rayproof/sphere/roots.hpp — the step all floating-point ray–sphere forms share: choose the
// first root in (t_min, t_max] and build the Hit.
#pragma once

#include <cmath>
#include <limits>
#include <utility>

#include "rayproof/config.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof::detail {

/// Two candidate roots of |o + t d - c|^2 = R^2 in any order; either may be NaN or ±inf
/// (a negative discriminant is reported as two NaNs).
template <class T>
struct RootPair {
    T first;
    T second;
};

template <class T>
RAYPROOF_INLINE bool in_interval(T t, T t_min, T t_max) noexcept
{
    // NaN fails every comparison; |t| <= max rejects ±inf (t_max = +inf means "largest finite").
    return t > t_min && t <= t_max && std::abs(t) <= std::numeric_limits<T>::max();
}

/// The smaller root inside (t_min, t_max], else the larger one, else NaN. (A NaN sentinel, not
/// std::optional: GCC 12 spills an optional<T> through the stack on every miss.)
template <class T>
RAYPROOF_INLINE T first_root_in(RootPair<T> r, T t_min, T t_max) noexcept
{
    T lo = r.first, hi = r.second;
    if (hi < lo) std::swap(lo, hi); // no swap when either is NaN: both are then tested below
    if (in_interval(lo, t_min, t_max)) return lo;
    if (in_interval(hi, t_min, t_max)) return hi;
    return std::numeric_limits<T>::quiet_NaN();
}

/// Unit outward normal at the hit: the direction from the centre to the computed point
/// o + t d, normalised without overflow (unit within a few ULP for any radius, subnormal
/// included). If the computed point coincides with the centre (a radius below the rounding of
/// the point), the normal opposing the ray direction is returned.
template <class T>
RAYPROOF_INLINE Vec3<T> sphere_normal(const Ray<T>& ray, const Sphere<T>& s, T t) noexcept
{
    return unit_vector(ray.origin + t * ray.direction - s.center, -unit_vector(ray.direction, Vec3<T>(0, 0, 1)));
}

/// Shared tail of the floating-point forms: select the root, then validate the inputs. The
/// validation runs only on the (rare) hit path, so misses cost nothing extra; any invalid input
/// (see is_valid) turns a would-be hit into a miss. Returns NaN for "no hit".
template <class T>
RAYPROOF_INLINE T accept_root(const Ray<T>& ray, const Sphere<T>& s, RootPair<T> roots) noexcept
{
    const T t = first_root_in(roots, ray.t_min, ray.t_max);
    if (t != t) return t;
    if (RAYPROOF_UNLIKELY(!is_valid(ray) || !is_valid(s))) return std::numeric_limits<T>::quiet_NaN();
    return t;
}

} // namespace rayproof::detail
