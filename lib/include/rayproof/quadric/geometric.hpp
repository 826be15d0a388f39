// rayproof/quadric/geometric.hpp — the geometric reformulation: the discriminant evaluated at a
// point of the ray near the shape, then the stable root selection.
#pragma once

#include <algorithm>
#include <cmath>

#include "rayproof/config.hpp"
#include "rayproof/detail/difference_of_products.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/quadric_axial.hpp"
#include "rayproof/detail/quadric_expanded.hpp"
#include "rayproof/quadric/ellipsoid.hpp"
#include "rayproof/quadric/quadric.hpp"
#include "rayproof/quadric/roots.hpp"

namespace rayproof::quadric_method {

/// geometric — the quadric analogue of the sphere's geometric form (Hearn & Baker; Haines,
/// Günther & Akenine-Möller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing
/// Gems ch. 7, 2019). The discriminant D = B² - AC does not change when the ray's origin moves
/// along the ray, so it is evaluated at a point e' = e + t' d near the shape, where the
/// coefficients are of the shape's size instead of the distance's; D' = B'² - A C' by
/// difference_of_products; then the Press selection (Numerical Recipes §5.6) with B and C taken
/// at the original origin: q = -(B + sign(B) sqrt(D')), roots q/A and C/q (no near-root
/// cancellation for origins on or near the surface; A == 0 solved as the linear equation).
/// Per shape:
/// - Cylinder, Cone: coefficients from the components perpendicular to the axis
///   (detail::axial_geometric), e' the point of the ray closest to the axis.
/// - Ellipsoid: scaled to the unit sphere first (x = (e - c)/r, v = d/r componentwise; the ray
///   parameter is unchanged), then the sphere's geometric form: e' the point closest to the centre.
/// - Quadric: e' the stationary point of f along the ray, t' = -B/A (where B' = 0 and
///   C' = f(e') is the extreme value of f on the line), taken when A != 0 and e' is smaller than e
///   in max-norm (the rounding error of f(x) grows with |x| in the quadric's coordinates, so only
///   then is C' the more accurate). No reformulation applies when A == 0 (no stationary point:
///   the linear equation) or when the quadric's features lie far from its coordinate origin (its
///   coefficients then cancel at every point): D falls back to press's B² - AC.
///
/// Numerics contract: none claimed — measured only (docs/numerics_quadric.md for the measured
/// comparison with press). Removes the far-origin cancellation for cylinders, cones and
/// ellipsoids (D's error is ~u·|w|·r instead of ~u·|w|²) and, for cylinders, the cancellation of A
/// for rays nearly parallel to the axis (A = |d⊥|² >= 0). It cannot decide grazing rays within
/// the rounding of the silhouette, origins within rounding of the surface, or rays near a
/// cone's apex (D ≈ 0 there for every ray through the tip); a ray parallel to an axis whose d⊥
/// does not round to 0 hits an infinite cylinder at a huge t; a ray lying in the surface misses.
/// Inputs (checked by the entry points, quadric/intersect.hpp): NaN/Inf anywhere, zero
/// direction, degenerate shape, !(t_min < t_max): miss. Never reports a NaN or infinite t.
struct Geometric {
    static constexpr const char* name = "geometric";

    template <class T>
    static RAYPROOF_INLINE QuadricRoots<T> roots(const Ray<T>& ray, const Cylinder<T>& c) noexcept
    {
        const detail::AxialGeometric<T> g = detail::axial_geometric(ray, detail::make_axial(c));
        return detail::solve_press(g.k, g.disc);
    }

    template <class T>
    static RAYPROOF_INLINE QuadricRoots<T> roots(const Ray<T>& ray, const Cone<T>& c) noexcept
    {
        const detail::AxialGeometric<T> g = detail::axial_geometric(ray, detail::make_axial(c));
        return detail::solve_press(g.k, g.disc);
    }

    template <class T>
    static RAYPROOF_INLINE QuadricRoots<T> roots(const Ray<T>& ray, const Ellipsoid<T>& el) noexcept
    {
        // Scale to the unit sphere (the ray parameter t is unchanged).
        const Vec3<T> x = (ray.origin - el.center) / el.radii;
        const Vec3<T> v = ray.direction / el.radii;
        const detail::QuadraticCoefficients<T> k{glm::dot(v, v), glm::dot(v, x), glm::dot(x, x) - T(1)};
        // The sphere's geometric form: the point closest to the centre (Ray Tracing Gems ch. 7).
        T bs = k.b, cs = k.c;
        if (k.a > T(0)) {
            const Vec3<T> l = x + (-k.b / k.a) * v;
            bs = glm::dot(v, l);
            cs = glm::dot(l, l) - T(1);
        }
        return detail::solve_press(k, detail::difference_of_products(bs, bs, k.a, cs));
    }

    template <class T>
    static RAYPROOF_INLINE QuadricRoots<T> roots(const Ray<T>& ray, const Quadric<T>& q) noexcept
    {
        const detail::QuadraticCoefficients<T> k = detail::expanded_coefficients(ray, q);
        // The stationary point of f along the ray, when it is the better place to evaluate f.
        T bs = k.b, cs = k.c;
        if (k.a != T(0)) {
            const T ts = -k.b / k.a;
            const Vec3<T> es = ray.origin + ts * ray.direction;
            if (detail::is_finite(ts) && max_abs(es) < max_abs(ray.origin)) {
                bs = glm::dot(ray.direction, detail::quadric_apply(q, es) + q.b);
                cs = evaluate(q, es);
            }
        }
        return detail::solve_press(k, detail::difference_of_products(bs, bs, k.a, cs));
    }

private:
    template <class T>
    static RAYPROOF_INLINE T max_abs(const Vec3<T>& v) noexcept
    {
        return std::max(std::max(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
    }
};

inline constexpr Geometric geometric{};

} // namespace rayproof::quadric_method
