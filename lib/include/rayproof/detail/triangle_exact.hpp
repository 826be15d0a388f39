// rayproof/detail/triangle_exact.hpp — stage 2 of the certified ray–triangle method: the exact
// predicate, evaluated with ExactFloat on exactly the given inputs, and the refinement of t from
// the exact terms.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/enclosure.hpp"
#include "rayproof/detail/triangle_filter.hpp"

namespace rayproof::detail {

/// The exact terms of a query (notation of triangle_filter.hpp).
struct ExactTriangleTerms {
    ExactFloat w[3], m, num, n[3];
};

/// Exact outcome of a valid query (finite inputs, t_min < t_max both finite): the w_i not of mixed
/// signs and not all zero (so M = w_0 + w_1 + w_2 != 0), and with s = sign(M):
///   s·(N - t_min·M) > 0  (t > t_min)   and   s·(t_max·M - N) >= 0  (t <= t_max).
/// Every quantity is a polynomial in the inputs: no division, no rounding.
inline TriangleOutcome triangle_exact_outcome(const TriangleQuery<double>& q, ExactTriangleTerms* terms = nullptr)
{
    using X = ExactFloat;
    struct V {
        X x, y, z;
    };
    const auto vec = [](const Vec3<double>& p) { return V{X(p.x), X(p.y), X(p.z)}; };
    const auto sub = [](const V& a, const V& b) { return V{a.x - b.x, a.y - b.y, a.z - b.z}; };
    const auto cross = [](const V& a, const V& b) {
        return V{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    };
    const auto dot = [](const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
    const V e = vec(q.e), d = vec(q.d), v0 = vec(q.v0), v1 = vec(q.v1), v2 = vec(q.v2);
    const V p0 = sub(v0, e), p1 = sub(v1, e), p2 = sub(v2, e);
    const V E0 = sub(v2, v1), E1 = sub(v0, v2), E2 = sub(v1, v0);
    const X w0 = dot(d, cross(p1, E0)), w1 = dot(d, cross(p2, E1)), w2 = dot(d, cross(p0, E2));
    const int s0 = w0.sign(), s1 = w1.sign(), s2 = w2.sign();
    if ((s0 > 0 || s1 > 0 || s2 > 0) && (s0 < 0 || s1 < 0 || s2 < 0)) return TriangleOutcome::miss;
    const X m = w0 + w1 + w2;
    const int s = m.sign();
    if (s == 0) return TriangleOutcome::miss; // all w_i zero: edge-on or degenerate
    const V n = cross(E1, E2);
    const X num = dot(p0, n);
    if (terms) *terms = ExactTriangleTerms{{w0, w1, w2}, m, num, {n.x, n.y, n.z}};
    const X t_min(q.t_min), t_max(q.t_max);
    if ((num - t_min * m).sign() * s <= 0) return TriangleOutcome::miss;
    if ((t_max * m - num).sign() * s < 0) return TriangleOutcome::miss;
    return TriangleOutcome::hit;
}

/// Enclosure of t = N/M from the exact terms: N and M are rounded to W with relative errors
/// r_N, r_M <= 3u (ExactFloat::to), then one division, so
///   |t~ - t| <= |t~|·((r_N + r_M)/(1 - r_M) + u)·(1 + 64u)  (+ the smallest subnormal below the
/// normal range): about 7u|t| however ill-conditioned the query. +inf if W's range is exceeded.
template <class W>
inline Enclosure<W> triangle_exact_t(const ExactTriangleTerms& x) noexcept
{
    constexpr W u = std::numeric_limits<W>::epsilon() / W(2);
    if (x.num.sign() == 0) return {W(0), W(0)};
    W en, em;
    const W num = x.num.to<W>(en), m = x.m.to<W>(em);
    Enclosure<W> r;
    r.t = num / m;
    const W rn = en / std::abs(num), rm = em / std::abs(m);
    r.err = std::abs(r.t) * ((rn + rm) / (W(1) - rm) + u) * (W(1) + W(64) * u);
    if (std::abs(r.t) < std::numeric_limits<W>::min()) r.err += std::numeric_limits<W>::denorm_min();
    if (!(r.err <= std::numeric_limits<W>::max()) || !(std::abs(r.t) <= std::numeric_limits<W>::max()))
        r.err = std::numeric_limits<W>::infinity();
    return r;
}

/// x / y rounded to W from two exact values (y != 0), for the barycentric weights; relative error
/// about 7u.
template <class W>
inline W triangle_exact_ratio(const ExactFloat& x, const ExactFloat& y) noexcept
{
    W ex, ey;
    return x.to<W>(ex) / y.to<W>(ey);
}

} // namespace rayproof::detail
