// rayproof/bounding_sphere.hpp — the lecture's "use bounding sphere to eliminate easy cases":
// a conservative ray–ball test usable in front of any primitive, and enclosing balls.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "rayproof/detail/sphere_filter.hpp"
#include "rayproof/detail/sphere_stage0.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

/// Whether the ray segment (t_min, t_max] may meet the closed ball bounded by `ball`.
///
/// Numerics contract: conservative — no false misses: it returns false only when the exact
/// segment is proven disjoint from the exact closed ball (rounding-error bounds of the certified
/// sphere filter, evaluated in double). It may return true for segments that pass within
/// rounding distance of the ball. Rays whose origin lies inside the ball return true even when
/// the segment ends before the surface (the ball, not its surface, is tested).
/// Inputs: an invalid ray or ball (see is_valid) returns false — such rays hit nothing.
template <class T>
inline bool may_intersect(const Ray<T>& ray, const Sphere<T>& ball) noexcept
{
    using W = double;
    const detail::SphereQuery<W> q = detail::make_query<W>(ray, ball);
    // Step 1: the line misses the ball with proof (cheap test of the certified method).
    if (detail::certainly_misses_line<W, std::is_same_v<T, double>>(q.e, q.d, q.c, q.radius)) return false;
    if (!is_valid(ray) || !is_valid(ball)) return false;
    if constexpr (std::is_same_v<T, double>) {
        // Outside the filter's exponent domain the bounds are not proven: answer "maybe".
        constexpr double lo = 0x1p-180, hi = 0x1p180;
        const Vec3<double> dp = ball.center - ray.origin;
        for (double x : {ray.direction.x, ray.direction.y, ray.direction.z, dp.x, dp.y, dp.z, ball.radius})
            if (x != 0.0 && !(std::abs(x) >= lo && std::abs(x) <= hi)) return true;
    }
    // Step 2: no real roots, or the chord [t-, t+] proven to end at or before t_min or to
    // start after t_max.
    const detail::FilterResult<W> f = detail::sphere_chord(q);
    if (f.no_real_roots) return false;
    if (detail::compare_enclosure(f.far, q.t_min) < 0) return false;
    if (detail::compare_enclosure(f.near, q.t_max) > 0) return false;
    return true;
}

/// A primitive guarded by a bounding ball: intersect/occluded first run may_intersect.
template <class Shape, class T>
struct Bounded {
    Sphere<T> bound;
    Shape shape;
};

/// intersect(ray, shape, method) if the ball may be hit, else nothing. Exactly as accurate as the
/// guarded routine (the guard has no false misses).
template <class Shape, class T, class... Method>
inline auto intersect(const Ray<T>& ray, const Bounded<Shape, T>& b, Method... m)
    -> decltype(intersect(ray, b.shape, m...))
{
    if (!may_intersect(ray, b.bound)) return std::nullopt;
    return intersect(ray, b.shape, m...);
}

template <class Shape, class T, class... Method>
inline auto occluded(const Ray<T>& ray, const Bounded<Shape, T>& b, Method... m)
    -> decltype(occluded(ray, b.shape, m...))
{
    return may_intersect(ray, b.bound) && occluded(ray, b.shape, m...);
}

/// A ball containing every given sphere (centre of their bounding box; radius rounded up so that
/// containment holds for the exact values: each distance is inflated by γ_8 plus an underflow
/// slack of sqrt(3η) and the sum rounded upward). Empty input gives an empty (radius 0) ball.
template <class T>
inline Sphere<T> bounding_sphere(const Sphere<T>* first, const Sphere<T>* last) noexcept
{
    if (first == last) return Sphere<T>{};
    Vec3<double> lo = widen<double>(first->center), hi = lo;
    for (const Sphere<T>* s = first; s != last; ++s) {
        lo = glm::min(lo, widen<double>(s->center) - double(s->radius));
        hi = glm::max(hi, widen<double>(s->center) + double(s->radius));
    }
    const Vec3<T> c = Vec3<T>((lo + hi) * 0.5);
    // Underflow: each square in the length may lose up to η (the smallest subnormal) absolutely,
    // so the rounded length can fall short by at most sqrt(3η) beyond the relative γ_8 term.
    const double underflow_slack = std::sqrt(3 * detail::underflow_eta<double>());
    double r = 0;
    for (const Sphere<T>* s = first; s != last; ++s) {
        const double dist = glm::length(widen<double>(s->center) - widen<double>(c));
        r = std::max(r, detail::next_up((dist * (1 + detail::gamma<double>(8)) + underflow_slack) + double(s->radius)));
    }
    return Sphere<T>{c, detail::round_bound_up<T>(r)};
}

} // namespace rayproof
