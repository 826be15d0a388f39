// rayproof/csg/primitive_spans.hpp — the spans of the CSG leaves: where the ray's line is inside
// a sphere, a box, a quadric solid (general quadric, infinite cylinder, ellipsoid) or a torus,
// with the surface at each end.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "rayproof/box/box.hpp"
#include "rayproof/csg/span.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/quadric/intersect.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/sphere/geometric_press.hpp"
#include "rayproof/sphere/roots.hpp"
#include "rayproof/sphere/sphere.hpp"
#include "rayproof/torus/intersect.hpp"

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

namespace detail {

/// How a quadric leaf reads its computed coefficients (docs/numerics_csg.md "Quadric leaves").
enum class QuadricSolidKind {
    general,  ///< any sign of A: inside between the roots (A > 0) or outside them (A < 0)
    cylinder, ///< A = |d⊥|² >= 0 exactly: a computed A <= 0 means "parallel to the axis"
    bounded   ///< an ellipsoid: only the span between two roots (a line is never all inside)
};

/// Appends [lo, hi] if lo < hi (NaN and zero length fail), with normals from the shape's
/// normal() at the computed points; an infinite end gets no surface (zero normal; first_surface
/// never reports it, span.hpp). Fallbacks: -unit(d) at an entry, +unit(d) at an exit (outward).
template <class T, class Shape>
RAYPROOF_INLINE void push_quadric_span(const Ray<T>& ray, const Shape& shape, T lo, T hi, std::uint32_t primitive,
                                       SpanList<T>& out) noexcept
{
    if (!(lo < hi)) return;
    const Vec3<T> dhat = unit_vector(ray.direction, Vec3<T>(0, 0, 1));
    Span<T> sp;
    sp.in.t = lo;
    sp.in.primitive = primitive;
    if (is_finite(lo)) sp.in.normal = normal(shape, ray.origin + lo * ray.direction, -dhat);
    sp.out.t = hi;
    sp.out.primitive = primitive;
    if (is_finite(hi)) sp.out.normal = normal(shape, ray.origin + hi * ray.direction, dhat);
    out.push_back(sp);
}

/// The spans of f < 0 along the line from the method's QuadricRoots (quadric/roots.hpp): the
/// interval logic of docs/numerics_csg.md, on the computed roots and coefficient signs only.
template <class T, class Shape>
inline void quadric_spans(const Ray<T>& ray, const Shape& shape, const QuadricRoots<T>& r, QuadricSolidKind kind,
                          std::uint32_t primitive, SpanList<T>& out) noexcept
{
    const T inf = std::numeric_limits<T>::infinity();
    if (r.a != r.a || r.b != r.b || r.c != r.c) return; // invalid input or overflowed coefficients
    // Two roots of a true quadratic.
    if (r.count == 2 && r.a > T(0)) {
        push_quadric_span(ray, shape, r.t0, r.t1, primitive, out); // a double root: no volume
        return;
    }
    if (kind == QuadricSolidKind::bounded) return;
    if (kind == QuadricSolidKind::cylinder) {
        // A <= 0 as computed: the line is parallel to the axis (within rounding); inside
        // everywhere or nowhere by the sign of f at the origin.
        if (!(r.a > T(0)) && r.c < T(0)) push_quadric_span(ray, shape, -inf, inf, primitive, out);
        return;
    }
    if (r.count == 2 && r.a < T(0)) {
        if (r.t0 == r.t1) { // a double root of f <= 0: everything but one point, regularised
            push_quadric_span(ray, shape, -inf, inf, primitive, out);
            return;
        }
        push_quadric_span(ray, shape, -inf, r.t0, primitive, out);
        push_quadric_span(ray, shape, r.t1, inf, primitive, out);
        return;
    }
    if (r.count == 1 && r.a == T(0)) { // linear f = 2 b t + c: a half-line
        if (r.b > T(0)) push_quadric_span(ray, shape, -inf, r.t0, primitive, out);
        else if (r.b < T(0)) push_quadric_span(ray, shape, r.t0, inf, primitive, out);
        return;
    }
    if (r.count == 0) {
        // No root: f has one sign on the whole line. Constant f (a = b = 0): the sign of c;
        // a != 0: the signs of a and c agree when D < 0 — if they disagree the roots were lost
        // to overflow (the method's range limit) and nothing is reported.
        const bool all_inside = r.a == T(0) ? (r.b == T(0) && r.c < T(0)) : (r.a < T(0) && r.c < T(0));
        if (all_inside) push_quadric_span(ray, shape, -inf, inf, primitive, out);
    }
}

} // namespace detail

/// Appends the spans of the ray's line inside the solid f < 0 of a general quadric
/// (quadric/quadric.hpp), from `quadric_roots(ray, q, method)` (default quadric_method::Default)
/// and the signs of the method's computed coefficients a, b, c of f = a t² + 2 b t + c:
/// - a > 0, two roots: [t0, t1] (an ellipsoid-like section; a double root gives nothing);
/// - a < 0, two roots: (-inf, t0] and [t1, +inf) (a hyperboloid's or cone's outside part); a
///   double root: the whole line (-inf, +inf) (regularised: one point of f = 0 is no surface);
/// - a == 0 (linear, one root t0): (-inf, t0] if b > 0, [t0, +inf) if b < 0 (a plane quadric
///   is a half-space: planes are CSG leaves this way);
/// - no root: the whole line when f < 0 everywhere (a == b == 0 and c < 0, or a < 0 and c < 0),
///   else nothing; a > 0 with c < 0 and no root (the discriminant overflowed) gives nothing.
/// Unbounded spans end at ±inf (SpanList allows it; first_surface never reports an infinite
/// end, whose normal is the zero vector). A root that overflowed to ±inf is such an end.
/// Normals: normal(q, p) (∇f/|∇f|, outward of f < 0) at the computed points, fallback ∓unit(d).
/// Contract: the method's (measured only; docs/numerics_quadric.md); spans are well formed
/// (sorted, separated, no NaN); an invalid ray or quadric gives no span. `primitive` tags ends.
template <class T, class QuadricMethod = quadric_method::Default>
inline void append_spans(const Ray<T>& ray, const Quadric<T>& q, std::uint32_t primitive, SpanList<T>& out,
                         QuadricMethod m = {}) noexcept
{
    if (!is_valid(ray) || !is_valid(q)) return;
    detail::quadric_spans(ray, q, quadric_roots(ray, q, m), detail::QuadricSolidKind::general, primitive, out);
}

/// Appends the span of the ray's line inside the INFINITE solid cylinder |w⊥| < radius
/// (quadric/cylinder.hpp): [t0, t1] of quadric_roots when the computed a = |d⊥|² > 0 and there
/// are two distinct roots; a computed a <= 0 (the ray parallel to the axis within rounding) gives
/// the whole line (-inf, +inf) when the origin is inside (c < 0) and nothing otherwise; a tangent
/// line (double root) or a miss gives nothing.
/// A FINITE cylinder (`finite == true`) is an open tube without caps — not a solid — and gives
/// no span at all (it behaves like an invalid leaf; docs/numerics_csg.md): write a capped
/// cylinder as an infinite cylinder intersected with two plane half-spaces (Quadric leaves with
/// Q = 0). (Cone<T>, NFF's open truncated cone, is not a CsgPrimitive for the same reason: a
/// compile-time rejection.) Normals, ends, contract: as append_spans(Quadric).
template <class T, class QuadricMethod = quadric_method::Default>
inline void append_spans(const Ray<T>& ray, const Cylinder<T>& c, std::uint32_t primitive, SpanList<T>& out,
                         QuadricMethod m = {}) noexcept
{
    if (c.finite || !is_valid(ray) || !is_valid(c)) return;
    detail::quadric_spans(ray, c, quadric_roots(ray, c, m), detail::QuadricSolidKind::cylinder, primitive, out);
}

/// Appends the span of the ray's line inside the solid ellipsoid (quadric/ellipsoid.hpp), at
/// most one and always finite: [t0, t1] of quadric_roots when the computed a > 0 and the roots
/// are distinct; a tangent line, a miss, or a lost quadratic (a underflowed to 0, overflow) gives
/// nothing. Normals, contract: as append_spans(Quadric).
template <class T, class QuadricMethod = quadric_method::Default>
inline void append_spans(const Ray<T>& ray, const Ellipsoid<T>& e, std::uint32_t primitive, SpanList<T>& out,
                         QuadricMethod m = {}) noexcept
{
    if (!is_valid(ray) || !is_valid(e)) return;
    detail::quadric_spans(ray, e, quadric_roots(ray, e, m), detail::QuadricSolidKind::bounded, primitive, out);
}

/// Appends the spans of the ray's line inside the solid torus F < 0 (torus/torus.hpp), at most
/// two, from `torus_roots` of the method (default torus_method::Default) over the whole line
/// (the ray with t_min = -inf, t_max = +inf: every finite root). The line starts and ends outside
/// (the torus is bounded), so F < 0 between crossings 1-2 and 3-4: the sorted roots are swept,
/// equal roots grouped, and a group of odd size toggles inside/outside while an even group (a
/// tangent double root, which the methods report twice) changes nothing and gives no span. If
/// the method reports an odd number of crossings (a root it took for a triple root, or a
/// rounding failure) the last, unclosed span is dropped. Normals: normal(torus, p) at the
/// computed points (∇F/|∇F|, outward), fallback ∓unit(d). Contract: the method's (measured
/// only; docs/numerics_torus.md); spans are well formed; an invalid ray or torus gives no span.
template <class T, class TorusMethod = torus_method::Default>
inline void append_spans(const Ray<T>& ray, const Torus<T>& torus, std::uint32_t primitive, SpanList<T>& out,
                         TorusMethod m = {}) noexcept
{
    if (!is_valid(ray) || !is_valid(torus)) return;
    Ray<T> line = ray;
    line.t_min = -std::numeric_limits<T>::infinity();
    line.t_max = std::numeric_limits<T>::infinity();
    const TorusRoots<T> r = torus_roots(line, torus, m);
    const Vec3<T> dhat = detail::unit_vector(ray.direction, Vec3<T>(0, 0, 1));
    bool in = false;
    Span<T> sp;
    for (int i = 0; i < r.count;) {
        const T t = r.t[static_cast<std::size_t>(i)];
        int j = i + 1;
        while (j < r.count && r.t[static_cast<std::size_t>(j)] == t) ++j;
        const bool toggles = (j - i) % 2 == 1;
        i = j;
        if (!toggles) continue;
        const Vec3<T> p = ray.origin + t * ray.direction;
        if (!in) {
            sp.in = {t, normal(torus, p, -dhat), primitive};
        } else {
            sp.out = {t, normal(torus, p, dhat), primitive};
            out.push_back(sp);
        }
        in = !in;
    }
}

} // namespace rayproof
