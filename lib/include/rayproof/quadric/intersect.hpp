// rayproof/quadric/intersect.hpp — intersect(), occluded() and quadric_roots() for the quadric
// shapes (Quadric, Cylinder, Cone, Ellipsoid), one set of entry points for every method.
#pragma once

#include <limits>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/quadric_axial.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/quadric/cone.hpp"
#include "rayproof/quadric/cylinder.hpp"
#include "rayproof/quadric/ellipsoid.hpp"
#include "rayproof/quadric/geometric.hpp"
#include "rayproof/quadric/naive.hpp"
#include "rayproof/quadric/press.hpp"
#include "rayproof/quadric/quadric.hpp"
#include "rayproof/quadric/roots.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

namespace quadric_method {
/// The shipped default: geometric — measured the more accurate of the two stable forms
/// (lib/tests/test_quadric.cpp "quadric accuracy: geometric vs press"; docs/numerics_quadric.md).
using Default = Geometric;
} // namespace quadric_method

namespace detail {

template <class T>
RAYPROOF_INLINE bool quadric_extent_ok(const Ray<T>&, const Quadric<T>&, T) noexcept
{
    return true;
}
template <class T>
RAYPROOF_INLINE bool quadric_extent_ok(const Ray<T>&, const Ellipsoid<T>&, T) noexcept
{
    return true;
}
template <class T>
RAYPROOF_INLINE bool quadric_extent_ok(const Ray<T>& ray, const Cylinder<T>& c, T t) noexcept
{
    return axial_within_extent(ray, make_axial(c), t);
}
template <class T>
RAYPROOF_INLINE bool quadric_extent_ok(const Ray<T>& ray, const Cone<T>& c, T t) noexcept
{
    return axial_within_extent(ray, make_axial(c), t);
}

/// The first root in (t_min, t_max] that also lies within the shape's extent (finite cylinder,
/// cone: axial_within_extent), in increasing t; then the inputs are validated (on the hit path
/// only: misses cost nothing extra). NaN for "no hit".
template <class T, class Shape>
RAYPROOF_INLINE T quadric_first_root(const Ray<T>& ray, const Shape& shape, const QuadricRoots<T>& r) noexcept
{
    for (int i = 0; i < r.count; ++i) {
        const T t = i == 0 ? r.t0 : r.t1;
        if (quadric_in_interval(t, ray.t_min, ray.t_max) && quadric_extent_ok(ray, shape, t)) {
            if (RAYPROOF_UNLIKELY(!is_valid(ray) || !is_valid(shape))) break;
            return t;
        }
    }
    return std::numeric_limits<T>::quiet_NaN();
}

template <class T, class Shape, class Method>
RAYPROOF_INLINE std::optional<Hit<T>> quadric_intersect(const Ray<T>& ray, const Shape& shape) noexcept
{
    const T t = quadric_first_root(ray, shape, Method::roots(ray, shape));
    if (t != t) return std::nullopt;
    Hit<T> h;
    h.t = t;
    const Vec3<T> fallback = -unit_vector(ray.direction, Vec3<T>(0, 0, 1));
    h.normal = normal(shape, ray.origin + t * ray.direction, fallback);
    return h;
}

template <class T, class Shape, class Method>
RAYPROOF_INLINE bool quadric_occluded(const Ray<T>& ray, const Shape& shape) noexcept
{
    const T t = quadric_first_root(ray, shape, Method::roots(ray, shape));
    return t == t;
}

template <class T, class Shape, class Method>
RAYPROOF_INLINE QuadricRoots<T> quadric_checked_roots(const Ray<T>& ray, const Shape& shape) noexcept
{
    if (!is_valid(ray) || !is_valid(shape)) return QuadricRoots<T>{};
    return Method::roots(ray, shape);
}

} // namespace detail

// ---- intersect ---------------------------------------------------------------------------------
// First hit in (t_min, t_max] by the given method (quadric_method::naive, press, geometric; each
// method's numerics contract applies — all are "measured only"). Shared rules:
// - the first root in increasing t that lies in (t_min, t_max] and, for a finite cylinder and
//   every cone, within the extent 0 <= s <= 1 at the computed hit point (axial_within_extent in
//   detail/quadric_axial.hpp): a ray may enter through an open end and hit the inside wall;
// - a double root (tangent ray) inside the interval is a hit; a ray lying in the surface (f ≡ 0
//   along it, e.g. along a cylinder's or cone's generator line) has no first root: a miss;
// - A == 0 (a linear equation: a ray parallel to a cone's generator or a paraboloid's axis) is
//   solved by press and geometric and lost by naive; a ray parallel to a cylinder's axis never
//   crosses it (A = B = 0) unless rounding leaves d⊥ != 0 (then possibly a hit at a huge t);
//   a ray along a cone's axis meets only the tip (a double root, decided by rounding);
// - an origin on the surface gives a root at t ≈ 0: exactly 0 is excluded by the open t_min,
//   an origin within rounding of the surface may report a tiny positive t (use t_min > 0);
// - Hit::normal is the unit outward normal of the shape's header at the computed point (not
//   flipped toward the ray); at a singular point (a cone's tip) the tip's outward axis direction,
//   otherwise -unit(direction) where no normal exists; Hit::t_error = +inf (no bound claimed),
//   Hit::u = Hit::v = NaN, Hit::primitive = no_primitive;
// - invalid input (ray.hpp's rules, the shape's is_valid) is a miss; never a NaN or infinite t.

/// First hit of the ray with the quadric surface (see the shared rules above).
template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Quadric<T>& q, Method = {}) noexcept
{
    return detail::quadric_intersect<T, Quadric<T>, Method>(ray, q);
}

/// First hit of the ray with the cylinder (infinite, or finite: 0 <= s <= 1; see the rules above).
template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Cylinder<T>& c, Method = {}) noexcept
{
    return detail::quadric_intersect<T, Cylinder<T>, Method>(ray, c);
}

/// First hit of the ray with the open truncated cone (0 <= s <= 1; see the rules above).
template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Cone<T>& c, Method = {}) noexcept
{
    return detail::quadric_intersect<T, Cone<T>, Method>(ray, c);
}

/// First hit of the ray with the ellipsoid (see the rules above).
template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Ellipsoid<T>& e, Method = {}) noexcept
{
    return detail::quadric_intersect<T, Ellipsoid<T>, Method>(ray, e);
}

// ---- occluded ----------------------------------------------------------------------------------
// Whether the ray hits the shape in (t_min, t_max]; always equal to
// intersect(ray, shape, method).has_value() (same roots, same selection; no normal computed).

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Quadric<T>& q, Method = {}) noexcept
{
    return detail::quadric_occluded<T, Quadric<T>, Method>(ray, q);
}

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Cylinder<T>& c, Method = {}) noexcept
{
    return detail::quadric_occluded<T, Cylinder<T>, Method>(ray, c);
}

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Cone<T>& c, Method = {}) noexcept
{
    return detail::quadric_occluded<T, Cone<T>, Method>(ray, c);
}

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Ellipsoid<T>& e, Method = {}) noexcept
{
    return detail::quadric_occluded<T, Ellipsoid<T>, Method>(ray, e);
}

// ---- quadric_roots (for CSG) -------------------------------------------------------------------
// Both real roots of the unrestricted quadratic f(e + t d) = a t² + 2 b t + c along the ray's
// whole line, sorted, with the method's computed coefficients (QuadricRoots in
// quadric/roots.hpp): t_min/t_max and the finite extent are NOT applied, roots may be negative,
// beyond t_max or ±inf (overflowed quotients); count == 0 flags "no real root". Invalid input
// (ray.hpp's is_valid, including !(t_min < t_max); the shape's is_valid): count 0 with NaN
// coefficients. Numerics: the method's ("measured only").

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE QuadricRoots<T> quadric_roots(const Ray<T>& ray, const Quadric<T>& q, Method = {}) noexcept
{
    return detail::quadric_checked_roots<T, Quadric<T>, Method>(ray, q);
}

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE QuadricRoots<T> quadric_roots(const Ray<T>& ray, const Cylinder<T>& c, Method = {}) noexcept
{
    return detail::quadric_checked_roots<T, Cylinder<T>, Method>(ray, c);
}

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE QuadricRoots<T> quadric_roots(const Ray<T>& ray, const Cone<T>& c, Method = {}) noexcept
{
    return detail::quadric_checked_roots<T, Cone<T>, Method>(ray, c);
}

template <class T, class Method = quadric_method::Default>
RAYPROOF_INLINE QuadricRoots<T> quadric_roots(const Ray<T>& ray, const Ellipsoid<T>& e, Method = {}) noexcept
{
    return detail::quadric_checked_roots<T, Ellipsoid<T>, Method>(ray, e);
}

} // namespace rayproof
