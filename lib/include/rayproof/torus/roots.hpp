// rayproof/torus/roots.hpp — what every ray–torus method shares: the root list, the validation
// and bounding-ball early-out, and the selection of roots inside (t_min, t_max].
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "rayproof/bounding_sphere.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/poly_eval.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/sphere/sphere.hpp"
#include "rayproof/torus/torus.hpp"

namespace rayproof {

/// The real roots of a ray–torus quartic inside the ray's (t_min, t_max], sorted ascending (at
/// most 4). A root the method reports as double (a tangent touch) appears twice in a row, so the
/// count keeps the parity of crossings: between t[2i] and t[2i+1] the ray is inside the solid
/// when it starts outside (CSG: pass t_min = -inf to see the whole line).
template <class T>
struct TorusRoots {
    std::array<T, 4> t{};
    int count = 0;
};

namespace detail {

/// Validation and the bounding-ball early-out (the lecture's "use bounding sphere to eliminate
/// easy cases"): false for any invalid ray or torus (docs/numerics.md: invalid input is a miss),
/// and for rays that may_intersect proves to miss the ball of radius R + r (rounded up: the torus
/// lies inside it, and may_intersect has no false misses, so neither has this test). If R + r
/// overflows T the ball test is skipped.
template <class T>
RAYPROOF_INLINE bool torus_candidate(const Ray<T>& ray, const Torus<T>& torus) noexcept
{
    if (!is_valid(ray) || !is_valid(torus)) return false;
    const T bound = next_up(torus.major + torus.minor);
    if (!(bound <= std::numeric_limits<T>::max())) return true;
    return may_intersect(ray, Sphere<T>{torus.center, bound});
}

/// The finite values among t[0..n) inside (t_min, t_max] (t_max = +inf: the largest finite T),
/// sorted. Duplicates (double roots) are kept.
template <class T, std::size_t M>
RAYPROOF_INLINE TorusRoots<T> roots_in_window(const std::array<T, M>& t, int n, T t_min, T t_max) noexcept
{
    TorusRoots<T> out;
    for (int i = 0; i < n && out.count < 4; ++i) {
        const T x = t[static_cast<std::size_t>(i)];
        if (x > t_min && x <= t_max && std::abs(x) <= std::numeric_limits<T>::max())
            out.t[static_cast<std::size_t>(out.count++)] = x;
    }
    sort_ascending(out.t, out.count);
    return out;
}

/// The Hit of the first root (if any), with torus.hpp's normal() at e + t d in T (fallback:
/// against the ray direction). Shared by the methods that compute in T.
template <class T>
RAYPROOF_INLINE std::optional<Hit<T>> first_hit(const Ray<T>& ray, const Torus<T>& torus, const TorusRoots<T>& r) noexcept
{
    if (r.count == 0) return std::nullopt;
    Hit<T> h;
    h.t = r.t[0];
    h.normal = normal(torus, ray.origin + h.t * ray.direction, -unit_vector(ray.direction, Vec3<T>(0, 0, 1)));
    return h;
}

} // namespace detail
} // namespace rayproof
