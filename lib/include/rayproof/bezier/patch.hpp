// rayproof/bezier/patch.hpp — the bicubic Bézier patch: evaluation, derivatives and normal by de
// Casteljau, halving, control-point bounding box.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "rayproof/box/box.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/bezier_casteljau.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The bicubic Bézier patch S(u, v) = Σ_i Σ_j B_i(u) B_j(v) P[i][j] on [0, 1]², with the cubic
/// Bernstein polynomials B_k(t) = C(3, k) t^k (1 - t)^(3-k). P is row-major: i runs along u, j
/// along v; the corners are S(0,0) = P[0][0], S(1,0) = P[3][0], S(0,1) = P[0][3], S(1,1) = P[3][3].
/// The patch is exactly the real-arithmetic surface of the stored T values. By the convex hull
/// property it lies in the convex hull of its 16 control points (hence in bounding_box()).
template <class T>
struct BicubicPatch {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    std::array<std::array<Vec3<T>, 4>, 4> P{};
};

/// True when every control-point coordinate is finite. (A patch collapsed to a curve or a point
/// is valid: it is simply never hit except within the methods' tolerances.)
template <class T>
inline bool is_valid(const BicubicPatch<T>& p) noexcept
{
    bool ok = true;
    for (const auto& row : p.P)
        for (const Vec3<T>& q : row) ok = ok && detail::is_finite(q.x) && detail::is_finite(q.y) && detail::is_finite(q.z);
    return ok;
}

/// max_ij ‖P_ij‖∞ — the scale of every error bound below (NaN propagates to NaN).
template <class T>
inline T max_abs_coordinate(const BicubicPatch<T>& p) noexcept
{
    T m = T(0);
    for (const auto& row : p.P)
        for (const Vec3<T>& q : row) {
            const T a = std::max(std::max(std::fabs(q.x), std::fabs(q.y)), std::fabs(q.z));
            m = (a > m || a != a) ? a : m;
        }
    return m;
}

/// Componentwise bound on |computed - exact| of evaluate(): six levels of de Casteljau lerps on
/// exact entries bounded by M = max_abs_coordinate (detail/bezier_casteljau.hpp): γ_18·M + 18η,
/// returned rounded up as γ_20·M + 32η.
template <class T>
inline T evaluation_error_bound(const BicubicPatch<T>& p) noexcept
{
    return detail::gamma<T>(20) * max_abs_coordinate(p) + T(32) * detail::underflow_eta<T>();
}

/// S(u, v) by de Casteljau: in u on the four columns, then in v. Numerically stable: within
/// evaluation_error_bound() of the exact S(u, v) for (u, v) in [0, 1]² (outside, the lerps
/// extrapolate and the bound grows). Exact control points at the corners; a boundary curve shared
/// by two patches with the same parametrisation evaluates bit-identically in both.
template <class T>
inline Vec3<T> evaluate(const BicubicPatch<T>& p, T u, T v) noexcept
{
    return detail::casteljau_net(p.P, u, v);
}

namespace detail {

// The hodograph nets: Δu[i][j] = P[i+1][j] - P[i][j] (3 x 4), Δv[i][j] = P[i][j+1] - P[i][j] (4 x 3).
// Differencing the stored points first keeps a collapsed edge's differences exactly zero, so a
// derivative that vanishes there is computed with relative accuracy nearby (see normal()).
template <class T>
inline BezierNet<Vec3<T>, 3, 4> hodograph_u(const BicubicPatch<T>& p) noexcept
{
    BezierNet<Vec3<T>, 3, 4> d;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) d[i][j] = p.P[i + 1][j] - p.P[i][j];
    return d;
}

template <class T>
inline BezierNet<Vec3<T>, 4, 3> hodograph_v(const BicubicPatch<T>& p) noexcept
{
    BezierNet<Vec3<T>, 4, 3> d;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) d[i][j] = p.P[i][j + 1] - p.P[i][j];
    return d;
}

} // namespace detail

/// ∂S/∂u = 3 Σ B²_i(u) B_j(v) (P[i+1][j] - P[i][j]) by de Casteljau on the difference net.
template <class T>
inline Vec3<T> derivative_u(const BicubicPatch<T>& p, T u, T v) noexcept
{
    return T(3) * detail::casteljau_net(detail::hodograph_u(p), u, v);
}

/// ∂S/∂v = 3 Σ B_i(u) B²_j(v) (P[i][j+1] - P[i][j]) by de Casteljau on the difference net.
template <class T>
inline Vec3<T> derivative_v(const BicubicPatch<T>& p, T u, T v) noexcept
{
    return T(3) * detail::casteljau_net(detail::hodograph_v(p), u, v);
}

/// ∂²S/∂u∂v = 9 Σ B²_i(u) B²_j(v) ΔuΔv P_ij (the twist; used by normal() at collapsed edges).
template <class T>
inline Vec3<T> derivative_uv(const BicubicPatch<T>& p, T u, T v) noexcept
{
    detail::BezierNet<Vec3<T>, 3, 3> d;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) d[i][j] = (p.P[i + 1][j + 1] - p.P[i + 1][j]) - (p.P[i][j + 1] - p.P[i][j]);
    return T(9) * detail::casteljau_net(d, u, v);
}

namespace detail {

// Whether a × b is too small, relative to |a||b|, to carry a direction: |â × b̂| <= γ_16 (â, b̂
// the unit vectors, so no overflow); a zero vector counts as parallel to everything.
template <class T>
inline bool bezier_parallel(const Vec3<T>& a, const Vec3<T>& b) noexcept
{
    const Vec3<T> zero(0, 0, 0);
    const Vec3<T> ua = unit_vector(a, zero), ub = unit_vector(b, zero);
    const Vec3<T> c = glm::cross(ua, ub);
    return !(std::max(std::max(std::fabs(c.x), std::fabs(c.y)), std::fabs(c.z)) > gamma<T>(16));
}

} // namespace detail

/// The unit normal unit(S_u × S_v) at (u, v) — the orientation of the parametrisation, never
/// flipped toward a ray. Where S_u × S_v carries no direction (|Ŝ_u × Ŝ_v| <= γ_16, e.g. on a
/// collapsed edge such as the teapot lid's and bottom's centre points, where a whole row of
/// control points coincides), the documented fallback is the limit normal from inside the patch:
///  1. S_v vanishes (|S_v| <= γ_16|S_u|): S_v(u0 + h, v) = h S_uv + O(h²), so the limit is
///     ±unit(S_u × S_uv), + for u < 1/2 (edge u = 0 approached from h > 0), - otherwise;
///  2. S_u vanishes: likewise ±unit(S_uv × S_v), + for v < 1/2;
///  3. still none (both vanish, or S_u ∥ S_v, or the twist vanishes too): the normal at the point
///     moved 2^-10 of the way toward the patch centre (0.5, 0.5), with rules 1-2 there;
///  4. else unit((P33 - P00) × (P03 - P30)) (the corner diagonals), else `fallback` (assumed unit).
/// NaN/Inf control points or parameters give `fallback`.
template <class T>
inline Vec3<T> normal(const BicubicPatch<T>& p, T u, T v, const Vec3<T>& fallback) noexcept
{
    if (!(detail::is_finite(u) && detail::is_finite(v) && is_valid(p))) return fallback;
    for (int attempt = 0; attempt < 2; ++attempt) {
        const Vec3<T> su = derivative_u(p, u, v), sv = derivative_v(p, u, v);
        if (!detail::bezier_parallel(su, sv)) return detail::unit_vector(glm::cross(su, sv), fallback);
        const T msu = std::max(std::max(std::fabs(su.x), std::fabs(su.y)), std::fabs(su.z));
        const T msv = std::max(std::max(std::fabs(sv.x), std::fabs(sv.y)), std::fabs(sv.z));
        const Vec3<T> twist = derivative_uv(p, u, v);
        if (msv <= detail::gamma<T>(16) * msu && !detail::bezier_parallel(su, twist)) {
            const Vec3<T> n = glm::cross(su, twist);
            return detail::unit_vector(u < T(0.5) ? n : -n, fallback);
        }
        if (msu <= detail::gamma<T>(16) * msv && !detail::bezier_parallel(twist, sv)) {
            const Vec3<T> n = glm::cross(twist, sv);
            return detail::unit_vector(v < T(0.5) ? n : -n, fallback);
        }
        const T h = T(1) / T(1024);
        u += (T(0.5) - u) * h;
        v += (T(0.5) - v) * h;
    }
    const Vec3<T> diag = glm::cross(p.P[3][3] - p.P[0][0], p.P[0][3] - p.P[3][0]);
    return detail::unit_vector(diag, fallback);
}

/// The halves [0, 1/2] and [1/2, 1] in u (each reparametrised to [0, 1]): de Casteljau at 1/2 on
/// the four columns, so first(u', v) = S(u'/2, v) and second(u', v) = S((1 + u')/2, v) exactly in
/// real arithmetic. Computed: every new point is 1-3 midpoints fl(fl(a + b)/2); the split is
/// exact (bit-identical to real arithmetic) when no sum rounds — e.g. when all coordinates are
/// integer multiples of 2^e bounded by 2^(e + p - 3) in magnitude (p = 24, 53; results are then
/// multiples of 2^(e-3)) — and otherwise within 3u·M + 3η per coordinate (M = max_abs_coordinate).
template <class T>
inline std::pair<BicubicPatch<T>, BicubicPatch<T>> split_u(const BicubicPatch<T>& p) noexcept
{
    std::pair<BicubicPatch<T>, BicubicPatch<T>> r;
    for (int j = 0; j < 4; ++j) {
        std::array<Vec3<T>, 4> left, right;
        detail::casteljau_halve(std::array<Vec3<T>, 4>{p.P[0][j], p.P[1][j], p.P[2][j], p.P[3][j]}, left, right);
        for (int i = 0; i < 4; ++i) {
            r.first.P[i][j] = left[i];
            r.second.P[i][j] = right[i];
        }
    }
    return r;
}

/// The halves [0, 1/2] and [1/2, 1] in v; as split_u (de Casteljau at 1/2 on the four rows).
template <class T>
inline std::pair<BicubicPatch<T>, BicubicPatch<T>> split_v(const BicubicPatch<T>& p) noexcept
{
    std::pair<BicubicPatch<T>, BicubicPatch<T>> r;
    for (int i = 0; i < 4; ++i) detail::casteljau_halve(p.P[i], r.first.P[i], r.second.P[i]);
    return r;
}

/// The axis-aligned box of the 16 control points (exact: min/max only). It contains the exact
/// patch (convex hull property); computed points of evaluate() lie in it up to
/// evaluation_error_bound(). Empty (lo > hi) if a coordinate is NaN.
template <class T>
inline Box<T> bounding_box(const BicubicPatch<T>& p) noexcept
{
    Box<T> b;
    for (const auto& row : p.P)
        for (const Vec3<T>& q : row)
            for (int k = 0; k < 3; ++k) {
                b.lo[k] = q[k] < b.lo[k] ? q[k] : b.lo[k];
                b.hi[k] = q[k] > b.hi[k] ? q[k] : b.hi[k];
            }
    if (!is_valid(p)) b = Box<T>{};
    return b;
}

} // namespace rayproof
