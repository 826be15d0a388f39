// rayproof/bezier/clipping.hpp — ray–patch intersection by Bézier clipping (Nishita, Sederberg,
// Kakimoto, SIGGRAPH 1990).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "rayproof/bezier/accel.hpp"
#include "rayproof/bezier/diagnostics.hpp"
#include "rayproof/bezier/patch.hpp"
#include "rayproof/box/robust.hpp"
#include "rayproof/box/slabs.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/bezier_casteljau.hpp"
#include "rayproof/detail/bezier_clip.hpp"
#include "rayproof/detail/bezier_ray_frame.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::bezier_method {

/// clipping — T. Nishita, T. W. Sederberg, M. Kakimoto, "Ray Tracing Trimmed Rational Surface
/// Patches", SIGGRAPH 1990 (§3-4): project the patch onto the two planes containing the ray
/// (detail/bezier_ray_frame.hpp), which turns the ray into the origin of a 2D Bézier patch
/// p(u, v); alternately clip away the parameter ranges in u and in v where the convex hull of the
/// control points' signed distances to a line through the origin (parallel to the patch's mean v-
/// resp. u-direction) excludes a zero (detail/bezier_clip.hpp); where a clip removes less than
/// 20% of both ranges, split the wider range in half; keep the closest root.
///
/// Conservative clipping: every control distance is widened by tol (which exceeds the rounding
/// bound of the sub-net and the projection, about 50u(M + ‖o‖∞), docs/numerics_bezier.md), the
/// hull crossings by 8u, and the mapped range outward by an ulp, so no region that contains an
/// exact root of the exact patch is discarded. Regions whose ray-parameter range (of the control
/// points' projections onto the ray: convex hull property) lies outside (t_min, t_max], or not
/// more than t_slack = 2·tol/|d| before the closest root so far, are pruned. A region is terminal
/// when all its projected control points lie within 2·tol of the ray (max-norm; then the whole
/// sub-patch does, up to rounding: the clipping cannot decide more finely than its widening), or
/// when both its ranges are below 2^-(p-4) (p = 24, 53); its centre is the hit if that centre is
/// within 2·tol of the ray.
///
/// Numerics contract (tol = 64u(M + ‖o‖∞) + 64η as for newton; BezierDiagnostics::tolerance):
/// - A reported hit: (Hit::u, Hit::v) in [0, 1]² is the centre of a terminal region; the ray
///   point at t (the parameter of S(u, v)'s projection onto the ray) satisfies
///   ‖o + t·d - S(Hit::u, Hit::v)‖∞ <= 4·tol. It is the closest root up to t_slack. No claim of
///   exactness: Hit::t_error = +inf.
/// - Completeness: an exact root of the exact patch in (t_min, t_max] is never clipped away; it
///   is missed only if its terminal region's centre has t outside (t_min, t_max] (a root within
///   the region's t-range of an interval end), or if the step budget (4096) or the region stack
///   (128) runs out, or a minimum-width region's centre is not within 2·tol — the last three are
///   counted in BezierDiagnostics::not_converged (when they could hold a closer root), never
///   silent. intersect() returns the closest accepted hit regardless.
/// - Seams: a ray through a boundary curve shared by two patches meets both exact patches there
///   and is kept by both clippings; no cracks beyond the cases above (docs/numerics_bezier.md).
/// - Hit::normal = normal(patch, u, v, -unit(d)); primitive = no_primitive. Invalid input (NaN/Inf,
///   zero direction, !(t_min < t_max)): miss. occluded() == intersect().has_value().
struct Clipping {
    static constexpr const char* name = "clipping";

    template <class T>
    static std::optional<Hit<T>> intersect(const Ray<T>& ray, const BezierPatchAccel<T>& acc,
                                           BezierDiagnostics* diag = nullptr) noexcept
    {
        Hit<T> h;
        BezierDiagnostics d;
        const bool found = run(ray, acc, false, h, d);
        if (diag) *diag = d;
        if (!found) return std::nullopt;
        h.normal = normal(acc.patch, h.u, h.v, -detail::unit_vector(ray.direction, Vec3<T>(0, 0, 1)));
        return h;
    }

    template <class T>
    static bool occluded(const Ray<T>& ray, const BezierPatchAccel<T>& acc, BezierDiagnostics* diag = nullptr) noexcept
    {
        Hit<T> h;
        BezierDiagnostics d;
        const bool found = run(ray, acc, true, h, d);
        if (diag) *diag = d;
        return found;
    }

private:
    template <class T>
    struct Region {
        T u0, u1, v0, v1;
    };

    // Regions left undecided (the step budget or the stack ran out, or a terminal region whose
    // centre is not within tol of the ray); they count as not converged only if they could hold a
    // root closer than the reported one (t_lo < best_t - t_slack), decided at the end.
    template <class T>
    struct Undecided {
        std::array<T, 32> t_lo{};
        int n = 0;
        std::uint32_t overflow = 0; // beyond the array: always counted
        void add(T t) noexcept
        {
            if (n < static_cast<int>(t_lo.size())) t_lo[n++] = t;
            else ++overflow;
        }
        std::uint32_t count(bool found, T best_t, T slack) const noexcept
        {
            std::uint32_t c = overflow;
            for (int k = 0; k < n; ++k) c += (!found || t_lo[k] < best_t - slack) ? 1u : 0u;
            return c;
        }
    };

    template <class T>
    static bool run(const Ray<T>& ray, const BezierPatchAccel<T>& acc, bool any_hit, Hit<T>& best,
                    BezierDiagnostics& diag) noexcept
    {
        if (!acc.valid || acc.nodes.empty()) return false;
        const detail::BezierRayFrame<T> f = detail::make_bezier_ray_frame(ray, acc.scale);
        if (!f.valid) return false;
        diag.tolerance = double(f.tol);
        ++diag.boxes_tested;
        if (!box_method::Robust::interval(make_ray_slabs(ray), acc.nodes[0].box).nonempty()) return false;

        const T min_width = std::ldexp(T(1), -(std::numeric_limits<T>::digits - 4));
        const T t_slack = T(2) * f.tol / f.length; // rounding of the control points' t (covers γ·|S - o|/|d|)
        std::array<Region<T>, detail::bezier_clip_stack> stack;
        int top = 0;
        stack[top++] = {T(0), T(1), T(0), T(1)};
        bool found = false;
        T best_t = std::numeric_limits<T>::infinity();
        Undecided<T> undecided;
        std::uint32_t steps = 0;
        while (top > 0) {
            Region<T> r = stack[--top];
            for (;;) {
                if (steps >= detail::bezier_clip_budget) {
                    undecided.add(-std::numeric_limits<T>::infinity());
                    top = 0;
                    break;
                }
                ++steps;
                ++diag.boxes_tested;
                const detail::ProjectedNet<T> q = detail::project_piece(acc.patch, f, r.u0, r.u1, r.v0, r.v1);
                // Prune by the ray-parameter range and by the 2D box of the projected points.
                if (q.t_hi < f.t_min - t_slack || q.t_lo > f.t_max + t_slack) break;
                if (found && q.t_lo >= best_t - t_slack) break; // no root more than t_slack closer
                if (!q.may_contain_origin(f.tol)) break;
                // Terminal: the sub-patch lies within 2·tol of the ray (tol + the clipping's
                // widening: clipping cannot decide more finely), or both ranges are minimal.
                const bool tiny = (r.u1 - r.u0) <= min_width && (r.v1 - r.v0) <= min_width;
                if (q.radius <= T(2) * f.tol || tiny) {
                    ++diag.leaves_entered;
                    const int o = terminal(acc, f, r, best, best_t, diag);
                    if (o > 0) {
                        found = true;
                        if (any_hit) {
                            diag.iterations = steps;
                            return true;
                        }
                    } else if (o < 0) {
                        undecided.add(q.t_lo);
                    }
                    break;
                }
                // Clip in u (distances to the line along the mean v-direction), then in v.
                T a0, a1, b0, b1;
                if (!detail::clip_range(q, true, f.tol, a0, a1) || !detail::clip_range(q, false, f.tol, b0, b1)) break;
                const Region<T> c{detail::map_down(r.u0, r.u1, a0), detail::map_up(r.u0, r.u1, a1),
                                  detail::map_down(r.v0, r.v1, b0), detail::map_up(r.v0, r.v1, b1)};
                const T wu = r.u1 - r.u0, wv = r.v1 - r.v0;
                const bool need_u = wu > min_width, need_v = wv > min_width;
                const bool shrunk = (need_u && (c.u1 - c.u0) <= T(0.8) * wu) || (need_v && (c.v1 - c.v0) <= T(0.8) * wv);
                if (shrunk) {
                    r = c;
                    continue;
                }
                // Less than 20% removed: halve the wider range; the half nearer the ray origin
                // (smaller control-point t at its end) is pushed last, so examined first.
                if (top + 2 > detail::bezier_clip_stack) {
                    undecided.add(q.t_lo);
                    break;
                }
                Region<T> lo = c, hi = c;
                bool lo_first;
                if ((c.u1 - c.u0) >= (c.v1 - c.v0)) {
                    const T m = (c.u0 + c.u1) * T(0.5);
                    lo.u1 = m;
                    hi.u0 = m;
                    lo_first = q.t_end_u[0] <= q.t_end_u[1];
                } else {
                    const T m = (c.v0 + c.v1) * T(0.5);
                    lo.v1 = m;
                    hi.v0 = m;
                    lo_first = q.t_end_v[0] <= q.t_end_v[1];
                }
                stack[top++] = lo_first ? hi : lo;
                stack[top++] = lo_first ? lo : hi;
                break;
            }
        }
        diag.iterations = steps;
        diag.not_converged = undecided.count(found, best_t, t_slack);
        return found;
    }

    // +1: accepted; 0: rejected (t outside the interval); -1: undecided (centre not within 2·tol
    // of the ray; only possible for a minimum-width region: otherwise terminal means that the
    // whole sub-patch lies within 2·tol).
    template <class T>
    static int terminal(const BezierPatchAccel<T>& acc, const detail::BezierRayFrame<T>& f, const Region<T>& r,
                        Hit<T>& best, T& best_t, BezierDiagnostics& diag) noexcept
    {
        const T u = std::min(std::max((r.u0 + r.u1) * T(0.5), T(0)), T(1));
        const T v = std::min(std::max((r.v0 + r.v1) * T(0.5), T(0)), T(1));
        const Vec3<T> s = evaluate(acc.patch, u, v);
        const auto F = detail::bezier_project(f, s);
        if (!(std::max(std::fabs(F.x), std::fabs(F.y)) <= T(2) * f.tol)) return -1;
        const T t = detail::bezier_ray_parameter(f, s);
        if (!(t > f.t_min && t <= f.t_max)) {
            ++diag.rejected;
            return 0;
        }
        ++diag.accepted;
        if (t < best_t) {
            best_t = t;
            best.t = t;
            best.u = u;
            best.v = v;
        }
        return 1;
    }
};

inline constexpr Clipping clipping{};

} // namespace rayproof::bezier_method
