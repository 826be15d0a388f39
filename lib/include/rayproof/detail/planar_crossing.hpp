// rayproof/detail/planar_crossing.hpp — the certified inside–outside test of a polygon: the
// normative crossing rule (W. R. Franklin's pnpoly, context.md) for the *exact* hit point
// q = e + t d, t = N/M, decided per vertex and per edge by a floating-point filter with rigorous
// bounds and, where it cannot decide, exactly (detail/planar_exact.hpp). Derivations in
// docs/numerics_planar.md ("crossing test").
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
};

/// Whether the exact hit point (t within the enclosure `t`, exact terms in `x`) lies inside the
/// polygon by the normative rule: the number of edges (a, b) with (a.y > q.y) != (b.y > q.y) and
/// s·orient(a, b, q) > 0, s = sign(b.y - a.y), is odd. O(n): each vertex's side of q.y is decided
/// once, each straddling edge once. At least 3 vertices; non-finite vertex
/// coordinates give an unspecified answer (the caller rejects such polygons). `plane` is the
/// polygon's plane (materialised by the caller, see detail::materialize).
/// May throw std::bad_alloc (ExactFloat).
template <class W, class T>
inline bool certified_inside(const Ray<T>& ray, const Plane<T>& plane, const std::vector<Vec3<T>>& vertices,
                             const Enclosure<W>& t, ExactPlane& x)
{
    const Projection pr = projection(plane.normal);
    const HitPoint2<W> q = hit_point(ray, pr, t);
    const Bracket<W> by_q(q.y, q.dy), bx_q(q.x, q.dx);
    constexpr W eta = underflow_eta<W>();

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
        const W ex = bx - ax, ey = by - ay; // ey != 0 with its exact sign (differences keep signs)
        const W p1 = ex * (q.y - ay), p2 = ey * (q.x - ax);
        const W o = p1 - p2;
        const W err = inflate(gamma<W>(4) * (std::abs(p1) + std::abs(p2)) + std::abs(ex) * q.dy +
                              std::abs(ey) * q.dx + W(4) * eta);
        int so = proven_sign_finite(o, err);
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
    return inside;
}

} // namespace rayproof::detail
