// rayproof/sphere/roots.hpp — the step all floating-point ray–sphere forms share: choose the
// first root in (t_min, t_max] and build the Hit.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "rayproof/config.hpp"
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

/// The smaller root inside (t_min, t_max], else the larger one, else nothing.
template <class T>
RAYPROOF_INLINE std::optional<T> first_root_in(RootPair<T> r, T t_min, T t_max) noexcept
{
    T lo = r.first, hi = r.second;
    if (hi < lo) std::swap(lo, hi); // no swap when either is NaN: both are then tested below
    if (in_interval(lo, t_min, t_max)) return lo;
    if (in_interval(hi, t_min, t_max)) return hi;
    return std::nullopt;
}

/// Unit outward normal at o + t d of the sphere (c, R), computed as (o + t d - c) / R.
template <class T>
RAYPROOF_INLINE Vec3<T> sphere_normal(const Ray<T>& ray, const Sphere<T>& s, T t) noexcept
{
    return (ray.origin + t * ray.direction - s.center) / s.radius;
}

/// Shared tail of the floating-point forms: select the root, then validate the inputs. The
/// validation runs only on the (rare) hit path, so misses cost nothing extra; any invalid input
/// (see is_valid) turns a would-be hit into a miss.
template <class T>
RAYPROOF_INLINE std::optional<T> accept_root(const Ray<T>& ray, const Sphere<T>& s,
                                             RootPair<T> roots) noexcept
{
    const std::optional<T> t = first_root_in(roots, ray.t_min, ray.t_max);
    if (!t) return std::nullopt;
    if (RAYPROOF_UNLIKELY(!is_valid(ray) || !is_valid(s))) return std::nullopt;
    return t;
}

} // namespace rayproof::detail
