// rayproof/detail/planar_crossing.hpp — the certified inside–outside test of a polygon: the
// normative crossing rule (W. R. Franklin's pnpoly, context.md) for the *exact* hit point
// q = e + t d, t = N/M, and for Edges::closed the exact on-boundary test, decided per vertex and
// per edge by a floating-point filter with rigorous bounds and, where it cannot decide, exactly
// (detail/planar_exact.hpp). Derivations in docs/numerics_planar.md ("crossing test", "edge
// rules").
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "rayproof/config.hpp"
#include "rayproof/detail/planar_exact.hpp"
#include "rayproof/detail/planar_filter.hpp"
#include "rayproof/polygon/polygon.hpp"

namespace rayproof::detail {

/// The projected hit point q~ with per-coordinate bounds |q~ - q| <= delta. With p = fl(t~ d_a),
/// q~ = fl(e_a + p) and |t~ - t| <= E:  |q~ - q| <= u(|q~| + |p|)(1 + γ_1) + E|d_a| + (1 + u)η
/// (η: an underflowing product).
template <class W>
struct HitPoint2 {
    W x, y, dx, dy;
};

template <class W, class T>
RAYPROOF_INLINE HitPoint2<W> hit_point(const Ray<T>& ray, const Projection& pr, const Enclosure<W>& t) noexcept
{
    constexpr W u = unit_roundoff<W>();
    auto coord = [&](int a, W& delta) {
        const W e = static_cast<W>(ray.origin[a]), d = static_cast<W>(ray.direction[a]);
        const W p = t.t * d;
        const W q = e + p;
        delta = inflate(u * (std::abs(q) + std::abs(p)) + t.err * std::abs(d)) + W(2) * underflow_eta<W>();
        return q;
    };
    HitPoint2<W> h;
    h.x = coord(pr.x, h.dx);
    h.y = coord(pr.y, h.dy);
    return h;
}

/// The proven range of an exact coordinate q known as q~ ± delta: every v > hi is above q, every
/// v <= lo is at or below it (hi = next_up(fl(q~ + delta)) >= q~ + delta, lo likewise downward).
/// A non-finite q~ or delta gives an empty proof (every comparison fails or undecides).
template <class W>
struct Bracket {
    W lo, hi;
    RAYPROOF_INLINE Bracket(W q, W delta) noexcept : lo(next_down(q - delta)), hi(next_up(q + delta)) {}
    /// +1: v > q proven; -1: v <= q proven; 0: undecided.
    RAYPROOF_INLINE int compare(W v) const noexcept { return v > hi ? 1 : (v <= lo ? -1 : 0); }
    /// +1: v > q proven; -1: v < q proven; 0: undecided (v may equal q).
    RAYPROOF_INLINE int position(W v) const noexcept { return v > hi ? 1 : (v < lo ? -1 : 0); }
};

/// The sign of orient(a, b, q) = (b_x - a_x)(q_y - a_y) - (b_y - a_y)(q_x - a_x) for the exact
/// hit point q (known as q~ ± delta) when the filter proves it, 0 when it cannot: with e = fl(b - a)
/// and the products p_1 = fl(e_x fl(q~_y - a_y)), p_2 = fl(e_y fl(q~_x - a_x)), o~ = fl(p_1 - p_2),
///   |o~ - orient(a, b, q)| <= inflate(γ_4(|p_1| + |p_2|) + |e_x| δ_y + |e_y| δ_x + 4η),
/// and the sign of a finite o~ beyond that bound is proven (docs/numerics_planar.md, "edges").
template <class W>
RAYPROOF_INLINE int orient_filter(W ax, W ay, W bx, W by, const HitPoint2<W>& q) noexcept
{
    const W ex = bx - ax, ey = by - ay;
    const W p1 = ex * (q.y - ay), p2 = ey * (q.x - ax);
    const W o = p1 - p2;
    const W err = inflate(gamma<W>(4) * (std::abs(p1) + std::abs(p2)) + std::abs(ex) * q.dy + std::abs(ey) * q.dx +
                          W(4) * underflow_eta<W>());
    return proven_sign_finite(o, err);
}

/// Whether the exact hit point q (coordinates known as q~ ± delta) lies on the boundary of the
/// polygon in the projection `pr`: on some edge segment (a, b), i.e. orient(a, b, q) = 0 and
/// min(a, b) <= q <= max(a, b) in both coordinates (for a = b: q = a). The extent test first,
/// from the three-way positions of the endpoints against q (filter, else the exact sign of
/// v - q; each vertex and axis decided at most once): an edge whose endpoints lie strictly on one
/// side of q in either axis cannot contain it. Then an edge through q's row or column (both
/// endpoints level with q), or with q at an endpoint, contains q; otherwise orient_filter, else
/// the exact sign of orient. O(n). May throw std::bad_alloc (ExactFloat).
template <class W, class T>
inline bool certified_on_boundary(const Projection& pr, const std::vector<Vec3<T>>& vertices, const HitPoint2<W>& q,
                                  ExactPlane& x)
{
    const Bracket<W> by_q(q.y, q.dy), bx_q(q.x, q.dx);
    constexpr int unknown = 2;
    struct Position {
        int x = unknown, y = unknown; // sign(v - q) per axis, once known
    };
    auto position = [&](int& cache, const Bracket<W>& b, T v, int axis) -> int {
        if (cache == unknown) {
            cache = b.position(static_cast<W>(v));
            if (RAYPROOF_UNLIKELY(cache == 0)) cache = x.position(static_cast<double>(v), axis);
        }
        return cache;
    };
    auto on_edge = [&](const Vec3<T>& a, Position& pa, const Vec3<T>& b, Position& pb) -> bool {
        const int ya = position(pa.y, by_q, a[pr.y], pr.y), yb = position(pb.y, by_q, b[pr.y], pr.y);
        if (ya == yb && ya != 0) return false; // strictly above or below q: outside the extent
        const int xa = position(pa.x, bx_q, a[pr.x], pr.x), xb = position(pb.x, bx_q, b[pr.x], pr.x);
        if (xa == xb && xa != 0) return false;
        // q lies in the closed bounding box of the edge (exactly).
        if ((ya == 0 && yb == 0) || (xa == 0 && xb == 0)) return true; // level edge through q
        if ((ya == 0 && xa == 0) || (yb == 0 && xb == 0)) return true;  // q is an endpoint
        const W ax = static_cast<W>(a[pr.x]), ay = static_cast<W>(a[pr.y]);
        const W bx = static_cast<W>(b[pr.x]), by = static_cast<W>(b[pr.y]);
        if (orient_filter(ax, ay, bx, by, q) != 0) return false;
        return x.orient_sign(static_cast<double>(a[pr.x]), static_cast<double>(a[pr.y]), static_cast<double>(b[pr.x]),
                             static_cast<double>(b[pr.y]), pr.x, pr.y) == 0;
    };

    const std::size_t n = vertices.size();
    const Vec3<T>* v = vertices.data();
    Position last{}, prev{}; // vertex n - 1 (first edge's start, last edge's end); vertex i - 1
    for (std::size_t i = 0; i < n; ++i) {
        Position cur{};
        Position& pa = i == 0 ? last : prev;
        Position& pb = i + 1 == n ? last : cur;
        if (on_edge(v[i == 0 ? n - 1 : i - 1], pa, v[i], pb)) return true;
        prev = pb;
    }
    return false;
}

/// Whether the exact hit point (t within the enclosure `t`, exact terms in `x`) lies inside the
/// polygon by the normative rule: the number of edges (a, b) with (a.y > q.y) != (b.y > q.y) and
/// s·orient(a, b, q) > 0, s = sign(b.y - a.y), is odd; with Edges::closed also when it lies on
/// the boundary (certified_on_boundary, evaluated only when the crossing count is even).
/// O(n): each vertex's side of q.y is decided once, each straddling edge once. At least 3
/// vertices; non-finite vertex coordinates give an unspecified answer (the caller rejects such
/// polygons). `plane` is the polygon's plane (materialised by the caller, see
/// detail::materialize). May throw std::bad_alloc (ExactFloat).
template <class W, class T>
inline bool certified_inside(const Ray<T>& ray, const Plane<T>& plane, const std::vector<Vec3<T>>& vertices,
                             const Enclosure<W>& t, ExactPlane& x, Edges edges = Edges::half_open)
{
    const Projection pr = projection(plane.normal);
    const HitPoint2<W> q = hit_point(ray, pr, t);
    const Bracket<W> by_q(q.y, q.dy), bx_q(q.x, q.dx);

    // (1) v.y > q.y, per vertex.
    auto above = [&](const Vec3<T>& v) -> bool {
        const int c = by_q.compare(static_cast<W>(v[pr.y]));
        if (RAYPROOF_LIKELY(c != 0)) return c > 0;
        return x.above(static_cast<double>(v[pr.y]), pr.y);
    };
    // (2) for a straddling edge: s·orient(a, b, q) > 0, i.e. q.x left of the edge's abscissa at q.y.
    auto crosses = [&](const Vec3<T>& a, const Vec3<T>& b) -> bool {
        const W ax = static_cast<W>(a[pr.x]), ay = static_cast<W>(a[pr.y]);
        const W bx = static_cast<W>(b[pr.x]), by = static_cast<W>(b[pr.y]);
        // The abscissa lies between a.x and b.x (q.y lies between a.y and b.y): decide by the
        // endpoints when both are on one side of q.x (Franklin's quick accept/reject).
        const int ca = bx_q.compare(ax), cb = bx_q.compare(bx);
        if (ca > 0 && cb > 0) return true;
        if (ca < 0 && cb < 0) return false;
        const W ey = by - ay; // ey != 0 with its exact sign (differences keep signs)
        int so = orient_filter(ax, ay, bx, by, q);
        if (so == 0)
            so = x.orient_sign(static_cast<double>(a[pr.x]), static_cast<double>(a[pr.y]),
                               static_cast<double>(b[pr.x]), static_cast<double>(b[pr.y]), pr.x, pr.y);
        return (ey > W(0) ? so : -so) > 0;
    };

    const std::size_t n = vertices.size();
    const Vec3<T>* v = vertices.data();
    bool inside = false;
    bool above_j = above(v[n - 1]);
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const bool above_i = above(v[i]);
        if (above_i != above_j && crosses(v[i], v[j])) inside = !inside;
        above_j = above_i;
    }
    if (inside || edges == Edges::half_open) return inside;
    // Edges::closed: the boundary too.
    return certified_on_boundary(pr, vertices, q, x);
}

} // namespace rayproof::detail
