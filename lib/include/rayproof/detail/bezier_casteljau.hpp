// rayproof/detail/bezier_casteljau.hpp — de Casteljau's algorithm on Bézier control nets: the
// evaluation of tensor-product nets of any (small) size, halving at 1/2 and sub-curves by
// blossoming. Used by rayproof/bezier/ (derivations in docs/numerics_bezier.md).
//
// Every step is a convex combination lerp(a, b, t) = (1 - t)·a + t·b of two values (P. de
// Casteljau, 1959; G. Farin, "Curves and Surfaces for CAGD", 5th ed., §4.1, §5.4 blossoms). With
// round-to-nearest one lerp of inputs |a|, |b| <= M carrying absolute errors <= E has error
// <= γ_3·M + (1 + γ_3)·E + 2η, so k levels of a net whose entries are exact and bounded by M
// err by at most ((1 + γ_3)^k - 1)·M + 2kη(1 + γ_3)^k <= γ_{3k}·M + 3kη (for 3ku < 1/2).
#pragma once

#include <array>
#include <cstddef>

#include "rayproof/config.hpp"
#include "rayproof/vec.hpp"

namespace rayproof::detail {

/// A control net of M x N entries, net[i][j] (i along u, j along v).
template <class V, std::size_t M, std::size_t N>
using BezierNet = std::array<std::array<V, N>, M>;

/// (1 - t)·a + t·b: exactly a at t = 0 and exactly b at t = 1 (the two products are then exact
/// and one of them is ±0), and within γ_3·max(|a|, |b|) (+2η on underflow) for t in [0, 1].
/// (The form a + t·(b - a) is not exact at t = 1 and can leave [a, b].)
template <class V, class T>
RAYPROOF_INLINE V bezier_lerp(const V& a, const V& b, T t) noexcept
{
    const T s = T(1) - t;
    return s * a + t * b;
}

/// The point at t of the Bézier curve of degree N-1 with control points p (de Casteljau's
/// triangle: N-1 levels of lerps). Exact at t = 0 and t = 1 (returns p[0], p[N-1] bit for bit).
template <class V, std::size_t N, class T>
RAYPROOF_INLINE V casteljau(std::array<V, N> p, T t) noexcept
{
    static_assert(N >= 1, "a Bézier curve needs a control point");
    for (std::size_t level = N - 1; level > 0; --level)
        for (std::size_t k = 0; k < level; ++k) p[k] = bezier_lerp(p[k], p[k + 1], t);
    return p[0];
}

/// The point at (u, v) of the tensor-product Bézier function with the M x N net: de Casteljau in
/// u on each of the N columns, then in v on the resulting curve ((M-1) + (N-1) lerp levels).
/// A boundary (u or v exactly 0 or 1) reduces to the boundary curve's own control points, so two
/// patches sharing a boundary curve with the same parametrisation evaluate it identically.
template <class V, std::size_t M, std::size_t N, class T>
RAYPROOF_INLINE V casteljau_net(const BezierNet<V, M, N>& net, T u, T v) noexcept
{
    std::array<V, N> column_points;
    for (std::size_t j = 0; j < N; ++j) {
        std::array<V, M> column;
        for (std::size_t i = 0; i < M; ++i) column[i] = net[i][j];
        column_points[j] = casteljau(column, u);
    }
    return casteljau(column_points, v);
}

/// Split a cubic at t = 1/2 (de Casteljau): left = control points of [0, 1/2], right = of
/// [1/2, 1], both reparametrised to [0, 1]. Each new point is 1-3 midpoints fl(fl(a + b)·1/2);
/// the halving is exact (barring underflow), the sum rounds once: see docs/numerics_bezier.md
/// ("subdivision") for when the split is exact.
template <class V>
RAYPROOF_INLINE void casteljau_halve(const std::array<V, 4>& p, std::array<V, 4>& left, std::array<V, 4>& right) noexcept
{
    using T = typename V::value_type;
    const T h = T(0.5);
    const V p01 = (p[0] + p[1]) * h, p12 = (p[1] + p[2]) * h, p23 = (p[2] + p[3]) * h;
    const V p012 = (p01 + p12) * h, p123 = (p12 + p23) * h;
    const V mid = (p012 + p123) * h;
    left = {p[0], p01, p012, mid};
    right = {mid, p123, p23, p[3]};
}

/// The blossom (polar form) f(t1, t2, t3) of a cubic: de Casteljau with a different parameter at
/// each level. f(t, t, t) is the point at t; symmetric in its arguments in exact arithmetic.
template <class V, class T>
RAYPROOF_INLINE V cubic_blossom(const std::array<V, 4>& p, T t1, T t2, T t3) noexcept
{
    const V a = bezier_lerp(p[0], p[1], t1), b = bezier_lerp(p[1], p[2], t1), c = bezier_lerp(p[2], p[3], t1);
    const V ab = bezier_lerp(a, b, t2), bc = bezier_lerp(b, c, t2);
    return bezier_lerp(ab, bc, t3);
}

/// The control points of the piece [a, b] of a cubic, reparametrised to [0, 1]: the blossom values
/// f(a,a,a), f(a,a,b), f(a,b,b), f(b,b,b) (Ramshaw's polar forms; the interval ends are used as
/// given, no division). The first and last are the curve's points at a and b.
template <class V, class T>
RAYPROOF_INLINE std::array<V, 4> cubic_piece(const std::array<V, 4>& p, T a, T b) noexcept
{
    return {cubic_blossom(p, a, a, a), cubic_blossom(p, a, a, b), cubic_blossom(p, a, b, b),
            cubic_blossom(p, b, b, b)};
}

/// The control net of the piece [u0, u1] x [v0, v1] of a bicubic net (cubic_piece on every
/// column, then on every row): 3 + 3 lerp levels per entry, like one evaluation.
template <class V, class T>
inline BezierNet<V, 4, 4> bicubic_piece(const BezierNet<V, 4, 4>& net, T u0, T u1, T v0, T v1) noexcept
{
    BezierNet<V, 4, 4> tmp, out;
    for (std::size_t j = 0; j < 4; ++j) {
        const std::array<V, 4> col = cubic_piece(std::array<V, 4>{net[0][j], net[1][j], net[2][j], net[3][j]}, u0, u1);
        for (std::size_t i = 0; i < 4; ++i) tmp[i][j] = col[i];
    }
    for (std::size_t i = 0; i < 4; ++i) out[i] = cubic_piece(tmp[i], v0, v1);
    return out;
}

} // namespace rayproof::detail
