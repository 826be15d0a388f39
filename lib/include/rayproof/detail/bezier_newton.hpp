// rayproof/detail/bezier_newton.hpp — one Newton run of the ray–patch method newton (Martin,
// Cohen, Fish, Shirley, "Practical Ray Tracing of Trimmed NURBS Surfaces", JGT 5(1), 2000, §3.3)
// and its helpers: moving a root found just off the patch onto its boundary, and the seed of a
// retry where the ray crosses a leaf's corner quad.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/bezier/accel.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/bezier_casteljau.hpp"
#include "rayproof/detail/bezier_ray_frame.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

#include <glm/vec2.hpp>

namespace rayproof::detail {

/// Iteration cap of one Newton run (measured on the teapot: converged runs take 3-8 evaluations,
/// 99.8% at most 6).
inline constexpr int bezier_newton_max_iterations = 16;
/// Parameter-space tolerance: the iterate is settled when its last Newton step has
/// |Δu|, |Δv| <= bezier_step_factor·u (float 6.1e-5, double 1.1e-13).
inline constexpr int bezier_step_factor = 1024;
/// The search window of a leaf: its domain grown on every side by bezier_leaf_overlap times its
/// window margins (BezierPatchAccel::Node::window_u, window_v: one to two leaf widths, two where
/// the leaf is thin in object space in that direction). A root found anywhere is kept even if it
/// lies in a neighbouring leaf (it is a root of the patch all the same; duplicates are harmless).
/// Measured on the crack test (docs/numerics_bezier.md): accepting only roots within 1/8 leaf
/// width of the leaf's domain, as first written after the paper, lost hits of oblique rays at
/// seams (the leaf holding the root sent Newton out, the neighbour found the root just outside
/// its own domain and rejected it).
inline constexpr double bezier_leaf_overlap = 1.0;
/// The retry's planar seed must lie in the leaf's domain grown by this fraction of its width; the
/// corner seed lies this fraction inside the corner.
inline constexpr double bezier_seed_slack = 0.125;
/// Halvings tried on a step that would leave the window (see bezier_newton).
inline constexpr int bezier_newton_backtracks = 6;
/// Iterations in a row without halving the residual after which a run counts as stalled.
inline constexpr int bezier_newton_stall = 3;

enum class NewtonOutcome { converged, no_root, not_converged };

template <class T>
struct NewtonRun {
    NewtonOutcome outcome = NewtonOutcome::not_converged;
    T u = T(0), v = T(0);
    Vec3<T> point{};
    int iterations = 0;
};

/// Newton's method on F(u, v) = (n1·S + d1, n2·S + d2) = 0 from (u, v), Jacobian
/// [[n1·S_u, n1·S_v], [n2·S_u, n2·S_v]] (Martin et al. §3.3), S, S_u, S_v by de Casteljau.
/// Ends as
/// - converged: residual max|F_k| <= tol and the next step |Δu|, |Δv| <= 1024u; or at the
///   iteration cap / a singular Jacobian (|det| within 4u of its terms) with residual <= tol;
/// - not_converged: the cap or a singular Jacobian with the residual above tol;
/// - no_root: the iterate left the window [wu0, wu1] x [wv0, wv1] (unless it is within tol of the
///   ray out there: then converged), or the residual stalled above tol (not halved in 3
///   iterations in a row: the ray passes near a local minimum of |F|, where J is singular).
/// A step that would leave the window is first halved (up to 6 times) until it stays inside and
/// decreases |F|² — the Newton step is a descent direction of |F|² — so that one nearly singular
/// step (a ray almost tangent at the seed) does not throw the iterate out (addition to the paper).
template <class T>
inline NewtonRun<T> bezier_newton(const BezierPatchAccel<T>& acc, const BezierRayFrame<T>& f, T u, T v, T wu0,
                                  T wu1, T wv0, T wv1) noexcept
{
    NewtonRun<T> run;
    const T step_tol = T(bezier_step_factor) * unit_roundoff<T>();
    T r_prev = std::numeric_limits<T>::infinity();
    int slow = 0; // consecutive iterations that did not halve the residual
    for (int k = 0;; ++k) {
        run.iterations = k + 1;
        const Vec3<T> s = casteljau_net(acc.patch.P, u, v);
        const Vec3<T> su = T(3) * casteljau_net(acc.hodograph_u, u, v);
        const Vec3<T> sv = T(3) * casteljau_net(acc.hodograph_v, u, v);
        const auto F = bezier_project(f, s);
        const T r = std::max(std::fabs(F.x), std::fabs(F.y));
        run.u = u;
        run.v = v;
        run.point = s;
        if (!(r <= std::numeric_limits<T>::max())) return run; // NaN/overflow: not converged
        // Stalled above the tolerance: read as no root here, like leaving the window.
        slow = (r > T(0.5) * r_prev) ? slow + 1 : 0;
        r_prev = r;
        if (r > f.tol && slow >= bezier_newton_stall) {
            run.outcome = NewtonOutcome::no_root;
            return run;
        }
        const T a = glm::dot(f.n1, su), b = glm::dot(f.n1, sv);
        const T c = glm::dot(f.n2, su), e = glm::dot(f.n2, sv);
        const T det = a * e - b * c;
        const bool singular = !(std::fabs(det) > T(4) * unit_roundoff<T>() * (std::fabs(a * e) + std::fabs(b * c))) ||
                              !is_finite(det);
        if (singular || k + 1 >= bezier_newton_max_iterations) {
            run.outcome = r <= f.tol ? NewtonOutcome::converged : NewtonOutcome::not_converged;
            return run;
        }
        // Cramer's rule on J (du, dv)^T = -F.
        const T du = (b * F.y - e * F.x) / det;
        const T dv = (c * F.x - a * F.y) / det;
        if (r <= f.tol && std::max(std::fabs(du), std::fabs(dv)) <= step_tol) {
            run.outcome = NewtonOutcome::converged;
            return run;
        }
        // Backtracking, only for a step that would leave the window.
        T lambda = T(1);
        const auto inside = [&](T x, T y) { return x >= wu0 && x <= wu1 && y >= wv0 && y <= wv1; };
        if (!inside(u + du, v + dv)) {
            const T f2 = F.x * F.x + F.y * F.y;
            for (int h = 0; h < bezier_newton_backtracks; ++h) {
                lambda *= T(0.5);
                if (!inside(u + lambda * du, v + lambda * dv)) continue;
                const auto G = bezier_project(f, casteljau_net(acc.patch.P, u + lambda * du, v + lambda * dv));
                if (G.x * G.x + G.y * G.y < f2) break;
            }
            if (!inside(u + lambda * du, v + lambda * dv)) lambda = T(1);
        }
        u += lambda * du;
        v += lambda * dv;
        if (!(u >= wu0 && u <= wu1 && v >= wv0 && v <= wv1)) {
            // Left the window: a miss for this leaf unless the new iterate is itself a root (as
            // at a collapsed edge, where v is free and drifts).
            run.iterations = k + 2;
            const Vec3<T> x = casteljau_net(acc.patch.P, u, v);
            const auto G = bezier_project(f, x);
            const bool root = std::max(std::fabs(G.x), std::fabs(G.y)) <= f.tol;
            run.outcome = root ? NewtonOutcome::converged : NewtonOutcome::no_root;
            if (root) {
                run.u = u;
                run.v = v;
                run.point = x;
            }
            return run;
        }
    }
}

/// A converged root (u, v) off [0, 1]² (typically by a rounding's worth, at a seam) moved onto the
/// patch: clamp to the nearest boundary curve and minimise the ray distance along it by
/// Gauss–Newton on the fixed-u (or fixed-v) curve, the free parameter kept in [0, 1]; at a corner
/// (or a collapsed edge) the clamped point itself. True iff the result is within tol of the ray;
/// (u, v) and `point` are then the boundary point.
template <class T>
inline bool bezier_onto_patch(const BezierPatchAccel<T>& acc, const BezierRayFrame<T>& f, T& u, T& v,
                              Vec3<T>& point) noexcept
{
    const T cu = std::min(std::max(u, T(0)), T(1)), cv = std::min(std::max(v, T(0)), T(1));
    const bool free_v = cu != u && cv == v, free_u = cv != v && cu == u;
    u = cu;
    v = cv;
    const T step_tol = T(bezier_step_factor) * unit_roundoff<T>();
    for (int k = 0; k < 8 && (free_u || free_v); ++k) {
        const Vec3<T> s = casteljau_net(acc.patch.P, u, v);
        const Vec3<T> ds = free_v ? T(3) * casteljau_net(acc.hodograph_v, u, v) : T(3) * casteljau_net(acc.hodograph_u, u, v);
        const auto F = bezier_project(f, s);
        const T gx = glm::dot(f.n1, ds), gy = glm::dot(f.n2, ds);
        const T gg = gx * gx + gy * gy;
        if (!(gg > T(0)) || !is_finite(gg)) break; // collapsed edge: every point is the same
        const T step = -(gx * F.x + gy * F.y) / gg;
        T& w = free_v ? v : u;
        const T next = std::min(std::max(w + step, T(0)), T(1));
        const bool settled = std::fabs(next - w) <= step_tol;
        w = next;
        if (settled) break;
    }
    point = casteljau_net(acc.patch.P, u, v);
    const auto F = bezier_project(f, point);
    return std::max(std::fabs(F.x), std::fabs(F.y)) <= f.tol;
}

/// The seed of the retry: where the ray crosses the two triangles (c00, c10, c11), (c00, c11, c01)
/// of the leaf's corner points, in the (n1, n2) projection, mapped affinely to the leaf's domain.
/// False unless that crossing lies in the leaf's domain grown by bezier_seed_slack of its width
/// (the ray passes the leaf's corner quad there) and differs from the centre.
template <class T, class Node>
inline bool bezier_planar_seed(const BezierRayFrame<T>& f, const Node& node, T& u, T& v) noexcept
{
    using V2 = glm::vec<2, T, glm::defaultp>;
    const V2 q00 = bezier_project(f, node.corners[0]), q10 = bezier_project(f, node.corners[1]);
    const V2 q01 = bezier_project(f, node.corners[2]), q11 = bezier_project(f, node.corners[3]);
    const auto cross = [](const V2& a, const V2& b) { return a.x * b.y - a.y * b.x; };
    // Solve q00 + s·e1 + t·e2 = 0 by Cramer's rule.
    const auto solve = [&](const V2& e1, const V2& e2, T& s, T& t) {
        const T det = cross(e1, e2);
        if (!(std::fabs(det) > T(0)) || !is_finite(det)) return false;
        s = cross(e2, q00) / det;
        t = cross(q00, e1) / det;
        return is_finite(s) && is_finite(t);
    };
    const T slack = T(bezier_seed_slack);
    T s, t;
    bool ok = false;
    if (solve(q10 - q00, q11 - q10, s, t) && t >= -slack && s <= T(1) + slack && t <= s + slack) ok = true;      // (c00, c10, c11)
    else if (solve(q11 - q01, q01 - q00, s, t) && s >= -slack && t <= T(1) + slack && s <= t + slack) ok = true; // (c00, c11, c01)
    if (!ok) return false;
    s = std::min(std::max(s, -slack), T(1) + slack);
    t = std::min(std::max(t, -slack), T(1) + slack);
    u = node.u0 + s * (node.u1 - node.u0);
    v = node.v0 + t * (node.v1 - node.v0);
    return !(u == (node.u0 + node.u1) * T(0.5) && v == (node.v0 + node.v1) * T(0.5));
}

} // namespace rayproof::detail
