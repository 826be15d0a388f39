// rayproof/csg/primitive_spans.hpp — the spans of the CSG leaves: where the ray's line is inside
// a sphere or a box, with the surface at each end.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "rayproof/box/box.hpp"
#include "rayproof/csg/span.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/sphere/geometric_press.hpp"
#include "rayproof/sphere/roots.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

/// Appends the span of the ray's line inside the ball (at most one), ends from the sphere method's
/// two roots (`SphereMethod::roots`, e.g. sphere_method::geometric_press, the default; the plain
/// floating-point forms all provide it) and the normal of sphere/roots.hpp at each computed point.
/// Contract: that of the method's roots (measured only); a tangent line (equal roots) or a miss
/// gives no span (a tangent contact has no volume); an invalid ray or sphere (ray.hpp,
/// sphere/sphere.hpp) gives no span; never a NaN or inverted span. `primitive` tags both ends.
template <class T, class SphereMethod = sphere_method::GeometricPress>
inline void append_spans(const Ray<T>& ray, const Sphere<T>& s, std::uint32_t primitive, SpanList<T>& out,
                         SphereMethod = {}) noexcept
{
    if (!is_valid(ray) || !is_valid(s)) return;
    detail::RootPair<T> r = SphereMethod::roots(ray, s);
    T lo = r.first, hi = r.second;
    if (hi < lo) std::swap(lo, hi);
    if (!(lo < hi) || !detail::is_finite(lo) || !detail::is_finite(hi)) return; // miss, tangent, NaN
    Span<T> sp;
    sp.in = {lo, detail::sphere_normal(ray, s, lo), primitive};
    sp.out = {hi, detail::sphere_normal(ray, s, hi), primitive};
    out.push_back(sp);
}

/// Appends the span of the ray's line inside the closed box (at most one): the slab method of
/// Kay & Kajiya (1986) per axis, entry = max of the near planes, exit = min of the far planes,
/// over the whole line. An axis with d_i = 0 (either sign) constrains nothing if the origin lies
/// within [lo_i, hi_i] and empties the span otherwise (no 0·inf NaN). Normals are the outward
/// axis normals of the faces attaining entry and exit (ties to the lowest axis). Contract:
/// measured only (the computed plane distances, as box_method::naive); an empty box, an invalid
/// ray, or a line touching the box in one point gives no span; never NaN or inverted.
template <class T>
inline void append_spans(const Ray<T>& ray, const Box<T>& b, std::uint32_t primitive, SpanList<T>& out) noexcept
{
    if (!is_valid(ray) || is_empty(b)) return;
    for (int i = 0; i < 3; ++i)
        if (!detail::is_finite(b.lo[i]) || !detail::is_finite(b.hi[i])) return;
    T entry = -std::numeric_limits<T>::infinity(), exit = std::numeric_limits<T>::infinity();
    int ea = 0, xa = 0;
    for (int i = 0; i < 3; ++i) {
        const T d = ray.direction[i], o = ray.origin[i];
        if (d == T(0)) {
            if (o < b.lo[i] || o > b.hi[i]) return;
            continue;
        }
        T t0 = (b.lo[i] - o) / d, t1 = (b.hi[i] - o) / d;
        if (t1 < t0) std::swap(t0, t1);
        if (t0 > entry) {
            entry = t0;
            ea = i;
        }
        if (t1 < exit) {
            exit = t1;
            xa = i;
        }
    }
    if (!(entry < exit) || !detail::is_finite(entry) || !detail::is_finite(exit)) return;
    Span<T> sp;
    sp.in.t = entry;
    sp.in.normal[ea] = ray.direction[ea] > T(0) ? T(-1) : T(1);
    sp.in.primitive = primitive;
    sp.out.t = exit;
    sp.out.normal[xa] = ray.direction[xa] > T(0) ? T(1) : T(-1);
    sp.out.primitive = primitive;
    out.push_back(sp);
}

} // namespace rayproof
