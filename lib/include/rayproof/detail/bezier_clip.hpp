// rayproof/detail/bezier_clip.hpp — the steps of Bézier clipping (Nishita, Sederberg, Kakimoto,
// "Ray Tracing Trimmed Rational Surface Patches", SIGGRAPH 1990, §4): a region's sub-net projected
// onto the ray's two planes, and the convex-hull clip of one parameter range.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "rayproof/bezier/patch.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/bezier_casteljau.hpp"
#include "rayproof/detail/bezier_ray_frame.hpp"
#include "rayproof/detail/float_bounds.hpp"

#include <glm/vec2.hpp>

namespace rayproof::detail {

/// Clipping steps per ray–patch query before the query gives up (counted as not converged).
/// Measured on the teapot (27 000 hitting queries): 4-100 steps, 99.8% below 64.
inline constexpr std::uint32_t bezier_clip_budget = 4096;
/// Pending regions at most (each halving adds one; depth <= 2·53 halvings in double).
inline constexpr int bezier_clip_stack = 128;

/// A region's sub-net projected: p[i][j] = (n1·Q_ij + d1, n2·Q_ij + d2) and the ray parameters
/// t_ij of the Q_ij (their orthogonal projections onto the ray).
template <class T>
struct ProjectedNet {
    std::array<std::array<glm::vec<2, T, glm::defaultp>, 4>, 4> p{};
    T t_lo = T(0), t_hi = T(0);   // min/max t_ij: every point of the sub-patch projects into it
    std::array<T, 2> t_end_u{};   // min_j t_0j, min_j t_3j (for ordering the halves)
    std::array<T, 2> t_end_v{};   // min_i t_i0, min_i t_i3
    T radius = T(0);              // max_ij ‖p_ij‖∞

    /// Whether the box of the p_ij grown by eps contains the origin.
    bool may_contain_origin(T eps) const noexcept
    {
        T xlo = std::numeric_limits<T>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
        for (const auto& row : p)
            for (const auto& q : row) {
                xlo = std::min(xlo, q.x);
                xhi = std::max(xhi, q.x);
                ylo = std::min(ylo, q.y);
                yhi = std::max(yhi, q.y);
            }
        return xlo - eps <= T(0) && xhi + eps >= T(0) && ylo - eps <= T(0) && yhi + eps >= T(0);
    }
};

/// The sub-net of [u0, u1] x [v0, v1] (blossoms, detail/bezier_casteljau.hpp; the stored net itself
/// for [0, 1]²), projected.
template <class T>
inline ProjectedNet<T> project_piece(const BicubicPatch<T>& patch, const BezierRayFrame<T>& f, T u0, T u1, T v0,
                                     T v1) noexcept
{
    const bool whole = u0 == T(0) && u1 == T(1) && v0 == T(0) && v1 == T(1);
    const BezierNet<Vec3<T>, 4, 4> q = whole ? patch.P : bicubic_piece(patch.P, u0, u1, v0, v1);
    ProjectedNet<T> r;
    T t[4][4];
    r.t_lo = std::numeric_limits<T>::infinity();
    r.t_hi = -r.t_lo;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            r.p[i][j] = bezier_project(f, q[i][j]);
            t[i][j] = bezier_ray_parameter(f, q[i][j]);
            r.t_lo = std::min(r.t_lo, t[i][j]);
            r.t_hi = std::max(r.t_hi, t[i][j]);
            r.radius = std::max(r.radius, std::max(std::fabs(r.p[i][j].x), std::fabs(r.p[i][j].y)));
        }
    r.t_end_u = {std::min(std::min(t[0][0], t[0][1]), std::min(t[0][2], t[0][3])),
                 std::min(std::min(t[3][0], t[3][1]), std::min(t[3][2], t[3][3]))};
    r.t_end_v = {std::min(std::min(t[0][0], t[1][0]), std::min(t[2][0], t[3][0])),
                 std::min(std::min(t[0][3], t[1][3]), std::min(t[2][3], t[3][3]))};
    return r;
}

/// Unit 2D vector along w (scaled first: no overflow), or `fallback` if w is zero or not finite.
template <class T>
inline glm::vec<2, T, glm::defaultp> bezier_unit2(const glm::vec<2, T, glm::defaultp>& w,
                                                  const glm::vec<2, T, glm::defaultp>& fallback) noexcept
{
    const T m = std::max(std::fabs(w.x), std::fabs(w.y));
    if (!(m > T(0) && m <= std::numeric_limits<T>::max())) return fallback;
    const glm::vec<2, T, glm::defaultp> s = w / m;
    return s / std::sqrt(s.x * s.x + s.y * s.y);
}

/// Nishita et al.'s clip of the u range (in_u) or the v range: with L the line through the origin
/// along the mean v-direction (for u; the mean u-direction for v) — its perpendicular if that
/// vanishes, else the x axis — the signed distances d_ij of the p_ij to L are the control values of
/// a scalar Bézier function that vanishes at every root. For each index k along the clipped
/// direction, [lo_k, hi_k] = [min, max] of the d over the other index, widened by eps; the convex
/// hull of the points (k/3, lo_k), (k/3, hi_k) meets d = 0 in [s0, s1], which contains every root
/// (the graph of d along any iso-line lies in that hull). [s0, s1] is the hull ∩ axis (points on
/// the axis and crossings of all point pairs), widened by 8u and clamped to [0, 1]. False: empty.
template <class T>
inline bool clip_range(const ProjectedNet<T>& q, bool in_u, T eps, T& s0, T& s1) noexcept
{
    using V2 = glm::vec<2, T, glm::defaultp>;
    const auto& p = q.p;
    const V2 vdir = (p[0][3] - p[0][0]) + (p[3][3] - p[3][0]);
    const V2 udir = (p[3][0] - p[0][0]) + (p[3][3] - p[0][3]);
    const V2 along = in_u ? vdir : udir, across = in_u ? udir : vdir;
    const V2 l = bezier_unit2(along, bezier_unit2(V2(-across.y, across.x), V2(1, 0)));
    T lo[4], hi[4];
    for (int k = 0; k < 4; ++k) {
        lo[k] = std::numeric_limits<T>::infinity();
        hi[k] = -lo[k];
        for (int m = 0; m < 4; ++m) {
            const V2& x = in_u ? p[k][m] : p[m][k];
            const T d = l.x * x.y - l.y * x.x;
            lo[k] = std::min(lo[k], d);
            hi[k] = std::max(hi[k], d);
        }
        lo[k] -= eps;
        hi[k] += eps;
    }
    T a = std::numeric_limits<T>::infinity(), b = -a;
    for (int k = 0; k < 4; ++k) {
        const T xk = T(k) / T(3);
        if (lo[k] <= T(0) && hi[k] >= T(0)) {
            a = std::min(a, xk);
            b = std::max(b, xk);
        }
        for (int m = k + 1; m < 4; ++m) {
            const T xm = T(m) / T(3);
            const T ys[2] = {lo[k], hi[k]}, zs[2] = {lo[m], hi[m]};
            for (const T y : ys)
                for (const T z : zs)
                    if ((y < T(0) && z > T(0)) || (y > T(0) && z < T(0))) {
                        const T x = xk + (xm - xk) * (y / (y - z));
                        a = std::min(a, x);
                        b = std::max(b, x);
                    }
        }
    }
    if (!(a <= b)) return false;
    const T pad = T(8) * unit_roundoff<T>();
    s0 = std::max(T(0), a - pad);
    s1 = std::min(T(1), b + pad);
    return true;
}

/// lo + s·(hi - lo) rounded down (exactly lo for s = 0), kept in [lo, hi].
template <class T>
inline T map_down(T lo, T hi, T s) noexcept
{
    if (s <= T(0)) return lo;
    return std::max(lo, next_down(lo + s * (hi - lo)));
}

/// lo + s·(hi - lo) rounded up (exactly hi for s = 1), kept in [lo, hi].
template <class T>
inline T map_up(T lo, T hi, T s) noexcept
{
    if (s >= T(1)) return hi;
    return std::min(hi, next_up(lo + s * (hi - lo)));
}

} // namespace rayproof::detail
