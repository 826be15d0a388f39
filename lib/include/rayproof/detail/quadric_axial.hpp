// rayproof/detail/quadric_axial.hpp — cylinders and cones as one "axial" shape: the tube whose
// distance from the line base + s·a is r(s) = rb + s·dr, and the two coefficient forms of its
// ray equation (expanded and geometric).
#pragma once

#include <cmath>

#include "rayproof/config.hpp"
#include "rayproof/detail/difference_of_products.hpp"
#include "rayproof/quadric/cone.hpp"
#include "rayproof/quadric/cylinder.hpp"
#include "rayproof/quadric/roots.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// f(p) = |w⊥|² - (rb + s·dr)², w = p - base, s = w·a/(a·a), w⊥ = w - s a. A cylinder is the
/// case dr = 0 (exactly: its coefficients then reduce to the cylinder's), a cone has
/// a = apex - base and dr = apex_radius - base_radius (both computed in T).
template <class T>
struct AxialShape {
    Vec3<T> base;
    Vec3<T> a;
    T aa; // a·a, in T's normal range for a valid shape
    T rb;
    T dr;
    bool finite; // the extent 0 <= s <= 1 applies
};

template <class T>
RAYPROOF_INLINE AxialShape<T> make_axial(const Cylinder<T>& c) noexcept
{
    return {c.base, c.axis, glm::dot(c.axis, c.axis), c.radius, T(0), c.finite};
}

template <class T>
RAYPROOF_INLINE AxialShape<T> make_axial(const Cone<T>& c) noexcept
{
    const Vec3<T> a = c.apex - c.base;
    return {c.base, a, glm::dot(a, a), c.base_radius, c.apex_radius - c.base_radius, true};
}

/// Expanded coefficients — the ray inserted into the surface equation written out,
///   |w|² - (w·a)²/(a·a) - (rb + (w·a) dr/(a·a))² = 0,  w = e - base + t d,
/// and collected in powers of t (the lecture's "parametric ray equation inserted into the
/// surface definition"), with k = 1/(a·a), s0 = k (w·a), sd = k (d·a):
///   A = d·d - (d·a) sd - (sd dr)²,  B = d·w - (d·a) s0 - (sd dr)(rb + s0 dr),
///   C = w·w - (w·a) s0 - (rb + s0 dr)².
/// A cancels for rays nearly parallel to the axis (or a generator), C for far origins.
template <class T>
RAYPROOF_INLINE QuadraticCoefficients<T> axial_expanded(const Ray<T>& ray, const AxialShape<T>& s) noexcept
{
    const Vec3<T>& d = ray.direction;
    const Vec3<T> w = ray.origin - s.base;
    const T k = T(1) / s.aa;
    const T da = glm::dot(d, s.a);
    const T wa = glm::dot(w, s.a);
    const T sd = da * k;
    const T s0 = wa * k;
    const T rd = sd * s.dr;
    const T r0 = s.rb + s0 * s.dr;
    return {glm::dot(d, d) - da * sd - rd * rd, glm::dot(d, w) - da * s0 - rd * r0, glm::dot(w, w) - wa * s0 - r0 * r0};
}

/// Geometric form: the coefficients together with a discriminant evaluated at the point of the
/// ray closest to the axis.
template <class T>
struct AxialGeometric {
    QuadraticCoefficients<T> k; // at the ray's origin (for the Press root selection)
    T disc;                     // B² - AC, shift-invariant, evaluated at the shifted origin
};

/// Geometric form (the cylinder analogue of Hearn & Baker's and of Haines et al., "Precision
/// Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7, 2019).
/// 1. Project onto the plane perpendicular to the axis (Gram–Schmidt): d⊥ = d - sd a,
///    w⊥ = w - s0 a with sd = d·a/(a·a), s0 = w·a/(a·a); r0 = rb + s0 dr, rd = sd dr. Then
///    A = d⊥·d⊥ - rd², B = d⊥·w⊥ - rd r0, C = w⊥·w⊥ - r0² (A >= 0 for a cylinder, whatever the
///    rounding: no cancellation for rays nearly parallel to the axis).
/// 2. Move the origin to the point of the ray closest to the axis, t_c = -(d⊥·w⊥)/(d⊥·d⊥):
///    l = w⊥ + t_c d⊥, r0' = r0 + t_c rd, B' = d⊥·l - rd r0', C' = l·l - r0'². The magnitudes
///    there are those of the shape (|l| <= |w⊥|), not of the distance: the analogue of the
///    sphere's |Δp - (d·Δp) d|. Taken only when it lowers |l|² + r0'² (the size of the rounding
///    error of C, hence of D) below |w⊥|² + r0² (for a cone, r0' grows along near-parallel rays);
///    never for d⊥ == 0 (a ray along the axis: no closest point).
/// 3. D = B'² - A C' by difference_of_products (D is invariant under the shift).
template <class T>
RAYPROOF_INLINE AxialGeometric<T> axial_geometric(const Ray<T>& ray, const AxialShape<T>& s) noexcept
{
    const Vec3<T>& d = ray.direction;
    const Vec3<T> w = ray.origin - s.base;
    // Step 1: project out the axis.
    const T sd = glm::dot(d, s.a) / s.aa;
    const T s0 = glm::dot(w, s.a) / s.aa;
    const Vec3<T> dp = d - sd * s.a;
    const Vec3<T> wp = w - s0 * s.a;
    const T rd = sd * s.dr;
    const T r0 = s.rb + s0 * s.dr;
    const T dd = glm::dot(dp, dp);
    const T dw = glm::dot(dp, wp);
    const T ww = glm::dot(wp, wp);
    const QuadraticCoefficients<T> k{dd - rd * rd, dw - rd * r0, ww - r0 * r0};
    // Step 2: the point closest to the axis.
    T bs = k.b, cs = k.c;
    if (dd > T(0)) {
        const T tc = -dw / dd;
        const Vec3<T> l = wp + tc * dp;
        const T r0s = r0 + tc * rd;
        const T ll = glm::dot(l, l);
        if (ll + r0s * r0s < ww + r0 * r0) {
            bs = glm::dot(dp, l) - rd * r0s;
            cs = ll - r0s * r0s;
        }
    }
    // Step 3: the discriminant as an accurate difference of products.
    return {k, difference_of_products(bs, bs, k.a, cs)};
}

/// The finite extent rule: p = fl(e + t d) (the same computed point the normal uses), then
/// 0 <= (p - base)·a <= a·a in T — s = (p - base)·a/(a·a) in [0, 1] without the division's
/// rounding. Always true for an infinite cylinder. Measured only: near the rim the decision
/// carries the rounding of p (about u·(|e| + |t d|)) and of the dot product.
template <class T>
RAYPROOF_INLINE bool axial_within_extent(const Ray<T>& ray, const AxialShape<T>& s, T t) noexcept
{
    if (!s.finite) return true;
    const Vec3<T> p = ray.origin + t * ray.direction;
    const T num = glm::dot(p - s.base, s.a);
    return num >= T(0) && num <= s.aa;
}

} // namespace rayproof::detail
