// rayproof/polyhedron/bounding_sphere.hpp — a ball that provably contains polygons (for the
// lecture's "use bounding sphere to eliminate easy cases" in front of a polyhedron).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/enclosure.hpp"
#include "rayproof/polygon/polygon.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

namespace detail {

/// A vertex lifted onto its polygon's plane along the dominant axis k: the point of the exact
/// region with the vertex's projection, p_k = -(D + n_x v_x + n_y v_y)/n_k, computed in double
/// with |p~_k - p_k| <= err (γ_3 on the sum of absolute terms, u on the quotient, η per
/// underflowing product). The exact region lies in the convex hull of the lifted vertices (the
/// projection is an affine bijection of the plane onto the 2D plane, and the 2D region lies in
/// the hull of the projected vertices).
struct LiftedPoint {
    Vec3<double> p;
    double err;
};

template <class T>
inline LiftedPoint lift(const Vec3<T>& v, const Plane<T>& plane, const Projection& pr) noexcept
{
    const Vec3<double> n = widen<double>(plane.normal);
    LiftedPoint r{widen<double>(v), 0};
    const double a = n[pr.x] * r.p[pr.x], b = n[pr.y] * r.p[pr.y], dd = static_cast<double>(plane.d);
    const double s = (dd + a) + b;
    const double an = std::fabs(n[pr.k]);
    r.p[pr.k] = -s / n[pr.k];
    r.err = inflate(gamma<double>(3) * (std::fabs(dd) + std::fabs(a) + std::fabs(b)) / an +
                       unit_roundoff<double>() * std::fabs(r.p[pr.k]) + 2 * underflow_eta<double>() / an);
    return r;
}

} // namespace detail

/// A ball containing the exact region of every valid polygon in [first, last) (invalid polygons
/// are never hit and are skipped): centre = the midpoint of the bounding box of the lifted
/// vertices (detail::lift), rounded to T; radius = max over lifted vertices of
/// next_up(|c - p~|(1 + γ_8) + err), rounded up to T — so it contains the exact lifted vertices,
/// hence their convex hull, hence every region.
///
/// Numerics contract: conservative (contains every exact region). If no finite ball results
/// (double coordinates beyond ~1e150, whose squares overflow) the radius is +inf — an invalid
/// Sphere: the polyhedron methods then skip the early-out. No valid polygon: radius 0 (empty).
template <class T>
inline Sphere<T> bounding_sphere(const Polygon<T>* first, const Polygon<T>* last) noexcept
{
    Vec3<double> lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for (const Polygon<T>* f = first; f != last; ++f) {
        if (!is_valid(*f)) continue;
        const Projection pr = projection(f->plane.normal);
        for (const Vec3<T>& v : f->vertices) {
            const detail::LiftedPoint l = detail::lift(v, f->plane, pr);
            lo = glm::min(lo, l.p);
            hi = glm::max(hi, l.p);
            any = true;
        }
    }
    if (!any) return Sphere<T>{};
    const Vec3<double> mid = (lo + hi) * 0.5;
    const double big = static_cast<double>(std::numeric_limits<T>::max());
    if (!(std::fabs(mid.x) <= big && std::fabs(mid.y) <= big && std::fabs(mid.z) <= big))
        return Sphere<T>{Vec3<T>(0), std::numeric_limits<T>::infinity()};
    T cx = static_cast<T>(mid.x), cy = static_cast<T>(mid.y), cz = static_cast<T>(mid.z);
    RAYPROOF_FP_BARRIER(cx); // keep the narrowing: the radius must be measured from the stored centre
    RAYPROOF_FP_BARRIER(cy); // (GCC 12 -O2 drops double(float(x)) round trips, config.hpp)
    RAYPROOF_FP_BARRIER(cz);
    const Vec3<T> c(cx, cy, cz);
    double r = 0;
    for (const Polygon<T>* f = first; f != last; ++f) {
        if (!is_valid(*f)) continue;
        const Projection pr = projection(f->plane.normal);
        for (const Vec3<T>& v : f->vertices) {
            const detail::LiftedPoint l = detail::lift(v, f->plane, pr);
            const double dist = glm::length(widen<double>(c) - l.p);
            r = std::max(r, detail::next_up(dist * (1 + detail::gamma<double>(8)) + l.err));
        }
    }
    if (!(r <= static_cast<double>(std::numeric_limits<T>::max()))) // (no out-of-range narrowing)
        return Sphere<T>{c, std::numeric_limits<T>::infinity()};
    return Sphere<T>{c, std::max(detail::round_bound_up<T>(r), std::numeric_limits<T>::denorm_min())};
}

/// As above, for a vector of polygons.
template <class T>
inline Sphere<T> bounding_sphere(const std::vector<Polygon<T>>& polygons) noexcept
{
    return bounding_sphere(polygons.data(), polygons.data() + polygons.size());
}

} // namespace rayproof
