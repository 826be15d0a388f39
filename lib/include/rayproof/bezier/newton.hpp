// rayproof/bezier/newton.hpp — ray–patch intersection by Newton's method in the leaves of the
// per-patch hierarchy (Martin, Cohen, Fish, Shirley, JGT 2000).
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
#include "rayproof/detail/bezier_clip.hpp"
#include "rayproof/detail/bezier_newton.hpp"
#include "rayproof/detail/bezier_ray_frame.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::bezier_method {

/// newton — W. Martin, E. Cohen, R. Fish, P. Shirley, "Practical Ray Tracing of Trimmed NURBS
/// Surfaces", JGT 5(1), 2000: traverse the patch's box hierarchy (BezierPatchAccel) with the
/// robust slab test (box_method::Robust: no false box misses), nearest box first, skipping boxes
/// that start beyond the closest accepted root; in every leaf whose box the ray meets, run
/// Newton's method on the two-plane formulation (the ray as the intersection of two planes,
/// solved for (u, v); detail/bezier_ray_frame.hpp) seeded at the leaf's domain centre; keep the
/// closest accepted root. Additions to the paper (each measured to remove misses, see
/// docs/numerics_bezier.md): a step that would leave the leaf's window is backtracked; if the
/// centre's run finds no root inside the leaf's own domain, the leaf is either excluded (its
/// projected control points' hull misses the ray: proven no root) or retried twice, seeded where
/// the ray crosses the leaf's corner quad and near the corner the ray passes closest to.
///
/// Tolerances: object space tol = 64u(M + ‖o‖∞) + 64η (M = largest |control-point coordinate|,
/// o the ray origin; bezier_tolerance(), BezierDiagnostics::tolerance); parameter space: a run
/// stops when the residual max|n_k·S + d_k| <= tol and the next step |Δu|, |Δv| <= 1024u; at most
/// 16 iterations (then converged iff the residual <= tol). A run's window is the leaf's domain
/// grown by 1-2 leaf widths (Node::window_u/v); leaving it ends the run. A converged root is
/// accepted iff it lies in [0, 1]² — or, found just off it (a rounding's width, as on seams
/// between patches), moved onto the nearest boundary curve (detail::bezier_onto_patch) it is
/// still within tol of the ray — and t = (S - o)·d/|d|² is finite and in (t_min, t_max]. Roots
/// found from a neighbouring leaf count like the leaf's own.
///
/// Numerics contract:
/// - A reported hit: Hit::u, v in [0, 1]²; ‖o + t·d - S(Hit::u, Hit::v)‖∞ <= 4·tol for the exact
///   surface point (the ray point at t lies on the patch within the tolerance). For a
///   well-conditioned root (the ray crossing the surface at an angle) (u, v) is within about the
///   last Newton step of the exact root; no bound is claimed near tangency. No claim of
///   exactness: Hit::t_error = +inf.
/// - Completeness is not proven: the boxes are conservative, but Newton may fail in a leaf the
///   ray meets (near-tangent rays, silhouettes) or converge to another root; every leaf entered
///   ends in exactly one BezierDiagnostics count — accepted, rejected, excluded (proven),
///   no_root (heuristic: left the window or stalled) or not_converged (unresolved) — never
///   silently. intersect() returns the closest accepted hit regardless. Two roots close together
///   (a ray almost tangent to the surface) may yield only the farther one.
/// - Seams: patches sharing a boundary curve (equal boundary control points) are hit along it
///   within the tolerance (no cracks) for rays crossing it at an angle: see docs/numerics_bezier.md.
/// - Hit::normal = normal(patch, u, v, -unit(d)) (unit(S_u × S_v), the parametrisation's
///   orientation, not flipped; documented fallback at collapsed edges); Hit::primitive =
///   no_primitive.
/// - Invalid input (NaN/Inf in the ray or the patch, zero direction, !(t_min < t_max)): miss.
///   Coordinates must stay well below the overflow threshold (tol finite), else miss.
/// - occluded() == intersect().has_value(): both run the same traversal up to the first
///   accepted root.
struct Newton {
    static constexpr const char* name = "newton";

    template <class T>
    static std::optional<Hit<T>> intersect(const Ray<T>& ray, const BezierPatchAccel<T>& acc,
                                           BezierDiagnostics* diag = nullptr) noexcept
    {
        Hit<T> h;
        if (!run(ray, acc, false, h, diag)) return std::nullopt;
        h.normal = normal(acc.patch, h.u, h.v, -detail::unit_vector(ray.direction, Vec3<T>(0, 0, 1)));
        return h;
    }

    template <class T>
    static bool occluded(const Ray<T>& ray, const BezierPatchAccel<T>& acc, BezierDiagnostics* diag = nullptr) noexcept
    {
        Hit<T> h;
        return run(ray, acc, true, h, diag);
    }

private:
    template <class T>
    static bool run(const Ray<T>& ray, const BezierPatchAccel<T>& acc, bool any_hit, Hit<T>& best,
                    BezierDiagnostics* diag_out) noexcept
    {
        BezierDiagnostics diag;
        const bool found = run_impl(ray, acc, any_hit, best, diag);
        if (diag_out) *diag_out = diag;
        return found;
    }

    template <class T>
    static bool run_impl(const Ray<T>& ray, const BezierPatchAccel<T>& acc, bool any_hit, Hit<T>& best,
                         BezierDiagnostics& diag) noexcept
    {
        if (!acc.valid || acc.nodes.empty()) return false;
        const detail::BezierRayFrame<T> f = detail::make_bezier_ray_frame(ray, acc.scale);
        if (!f.valid) return false;
        diag.tolerance = double(f.tol);
        const RaySlabs<T> slabs = make_ray_slabs(ray);
        struct Entry {
            std::uint32_t node;
            T t_near;
        };
        std::array<Entry, 4 * 11 + 1> stack; // depth <= 10, at most 3 siblings pending per level
        int top = 0;
        bool found = false;
        T best_t = std::numeric_limits<T>::infinity();
        ++diag.boxes_tested;
        const SlabInterval<T> root = box_method::Robust::interval(slabs, acc.nodes[0].box);
        if (!root.nonempty()) return false;
        stack[top++] = {0, root.t_near};
        while (top > 0) {
            const Entry e = stack[--top];
            if (e.t_near > best_t) continue; // the box starts beyond the closest accepted root
            const auto& node = acc.nodes[e.node];
            if (node.leaf()) {
                ++diag.leaves_entered;
                if (leaf(acc, f, node, best, best_t, diag)) {
                    found = true;
                    if (any_hit) return true;
                }
                continue;
            }
            // Children nearest-first: push in decreasing t_near.
            Entry hits[4];
            int n = 0;
            for (std::uint32_t c = 0; c < node.child_count; ++c) {
                ++diag.boxes_tested;
                const SlabInterval<T> s = box_method::Robust::interval(slabs, acc.nodes[node.first_child + c].box);
                if (!s.nonempty()) continue;
                Entry x{node.first_child + c, s.t_near};
                int k = n++;
                while (k > 0 && hits[k - 1].t_near < x.t_near) { // insertion sort, descending
                    hits[k] = hits[k - 1];
                    --k;
                }
                hits[k] = x;
            }
            for (int k = 0; k < n; ++k) stack[top++] = hits[k];
        }
        return found;
    }

    template <class T, class Node>
    static bool leaf(const BezierPatchAccel<T>& acc, const detail::BezierRayFrame<T>& f, const Node& node,
                     Hit<T>& best, T& best_t, BezierDiagnostics& diag) noexcept
    {
        // Seeded at the centre (Martin et al.); while no root in this leaf's own domain is found,
        // again where the ray crosses the leaf's corner quad, then near the corner the ray passes
        // closest to (additions to the paper: they find roots near leaf edges and corners that
        // the centre's run misses, e.g. the second of two close roots).
        const T uc = (node.u0 + node.u1) * T(0.5), vc = (node.v0 + node.v1) * T(0.5);
        bool own = false;
        Outcome o = attempt(acc, f, node, uc, vc, best, best_t, diag, own);
        bool accepted = o == Outcome::accepted;
        if (!(accepted && own)) {
            // Before retrying: does the leaf's sub-patch exclude the ray? Its control points,
            // projected onto the ray's planes, bound it (convex hull property); the Bézier clipping
            // test (detail/bezier_clip.hpp, distances widened by tol) proves "no root here".
            const detail::ProjectedNet<T> q = detail::project_piece(acc.patch, f, node.u0, node.u1, node.v0, node.v1);
            T a0, a1;
            if (!q.may_contain_origin(f.tol) || !detail::clip_range(q, true, f.tol, a0, a1) ||
                !detail::clip_range(q, false, f.tol, a0, a1)) {
                if (accepted) ++diag.accepted;
                else ++diag.excluded;
                return accepted;
            }
        }
        const auto retry = [&](T us, T vs) {
            ++diag.retries;
            const Outcome o2 = attempt(acc, f, node, us, vs, best, best_t, diag, own);
            if (!accepted) o = o2;
            accepted = accepted || o2 == Outcome::accepted;
        };
        T us, vs;
        if (!(accepted && own) && detail::bezier_planar_seed(f, node, us, vs)) retry(us, vs);
        if (!(accepted && own)) { // the corner the ray passes nearest (projected), inset by 1/8
            int best_corner = 0;
            T dmin = std::numeric_limits<T>::infinity();
            for (int c = 0; c < 4; ++c) {
                const auto p = detail::bezier_project(f, node.corners[c]);
                const T d = std::max(std::fabs(p.x), std::fabs(p.y));
                if (d < dmin) {
                    dmin = d;
                    best_corner = c;
                }
            }
            const T wu = node.u1 - node.u0, wv = node.v1 - node.v0, in = T(detail::bezier_seed_slack);
            retry((best_corner & 1) ? node.u1 - in * wu : node.u0 + in * wu, (best_corner & 2) ? node.v1 - in * wv : node.v0 + in * wv);
        }
        switch (o) {
        case Outcome::accepted: ++diag.accepted; return true;
        case Outcome::rejected: ++diag.rejected; break;
        case Outcome::no_root: ++diag.no_root; break;
        case Outcome::not_converged: ++diag.not_converged; break;
        }
        return false;
    }

    enum class Outcome { accepted, rejected, no_root, not_converged };

    template <class T, class Node>
    static Outcome attempt(const BezierPatchAccel<T>& acc, const detail::BezierRayFrame<T>& f, const Node& node, T u,
                           T v, Hit<T>& best, T& best_t, BezierDiagnostics& diag, bool& own) noexcept
    {
        own = false;
        const T ou = node.window_u * T(detail::bezier_leaf_overlap);
        const T ov = node.window_v * T(detail::bezier_leaf_overlap);
        const detail::NewtonRun<T> r =
            detail::bezier_newton(acc, f, u, v, node.u0 - ou, node.u1 + ou, node.v0 - ov, node.v1 + ov);
        diag.iterations += static_cast<std::uint32_t>(r.iterations);
        if (r.outcome == detail::NewtonOutcome::no_root) return Outcome::no_root;
        if (r.outcome == detail::NewtonOutcome::not_converged) return Outcome::not_converged;
        // Acceptance: a converged root on the patch (one just off it moved onto its boundary,
        // bezier_onto_patch), with t in the ray interval. Roots of neighbouring leaves count too.
        own = r.u >= node.u0 && r.u <= node.u1 && r.v >= node.v0 && r.v <= node.v1;
        T cu = r.u, cv = r.v;
        Vec3<T> point = r.point;
        if (!(cu >= T(0) && cu <= T(1) && cv >= T(0) && cv <= T(1)) && !detail::bezier_onto_patch(acc, f, cu, cv, point))
            return Outcome::rejected;
        const T t = detail::bezier_ray_parameter(f, point);
        if (!(t > f.t_min && t <= f.t_max)) return Outcome::rejected;
        if (t < best_t) {
            best_t = t;
            best.t = t;
            best.u = cu;
            best.v = cv;
        }
        return Outcome::accepted;
    }
};

inline constexpr Newton newton{};

} // namespace rayproof::bezier_method
