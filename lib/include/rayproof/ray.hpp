// rayproof/ray.hpp — the ray p(t) = origin + t * direction over the interval (t_min, t_max].
#pragma once

#include <limits>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// A ray p(t) = origin + t·direction; a hit counts only for t_min < t <= t_max.
///
/// Conventions shared by every routine in rayproof:
/// - The interval is half-open: t_min is excluded (a secondary ray with t_min = 0 never reports
///   its own origin), t_max is included. A shadow feeler toward a light at t = 1 that must ignore
///   the light itself uses t_max = the largest T below 1.
/// - The direction need not be unit length. Every intersection routine works in the ray's own
///   parametrisation (t is measured in units of |direction|); for unit directions the formulas
///   reduce to the lecture's. A zero direction is a degenerate ray: it never hits.
/// - t_max = +inf means "up to the largest finite T"; t_min = -inf means "from the most negative
///   finite T". Reported t are always finite.
/// - Any NaN in origin, direction, t_min or t_max, any infinite origin or direction component,
///   and t_min >= t_max make the ray empty: every routine reports a miss.
template <class T>
struct Ray {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> origin{};
    Vec3<T> direction{};
    T t_min = T(0);
    T t_max = std::numeric_limits<T>::infinity();
};

/// Convenience constructor (deduces T).
template <class T>
constexpr Ray<T> make_ray(const Vec3<T>& origin, const Vec3<T>& direction, T t_min = T(0),
                          T t_max = std::numeric_limits<T>::infinity()) noexcept
{
    return Ray<T>{origin, direction, t_min, t_max};
}

/// True when the ray can hit anything: finite origin and direction, a non-zero direction, no
/// NaN bound and t_min < t_max (infinite bounds are allowed).
template <class T>
inline bool is_valid(const Ray<T>& r) noexcept
{
    using detail::is_finite;
    const bool finite = is_finite(r.origin.x) && is_finite(r.origin.y) && is_finite(r.origin.z) &&
                        is_finite(r.direction.x) && is_finite(r.direction.y) &&
                        is_finite(r.direction.z);
    const bool nonzero = r.direction.x != T(0) || r.direction.y != T(0) || r.direction.z != T(0);
    return finite && nonzero && r.t_min < r.t_max; // false for NaN bounds
}

} // namespace rayproof
