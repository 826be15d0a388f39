// rayproof/polygon/certified.hpp — the certified ray–polygon method: the exact plane decision,
// then the normative crossing test evaluated exactly for the exact hit point.
#pragma once

#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/planar_crossing.hpp"
#include "rayproof/detail/planar_decision.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/polygon/polygon.hpp"

namespace rayproof::polygon_method {

/// certified — the lecture's procedure decided exactly:
///   1. the plane hit as plane_method::certified (exact side, exact N/M in (t_min, t_max]);
///   2. the crossing test of the normative edge rule (W. R. Franklin's pnpoly; context.md) for
///      the exact hit point q = e + (N/M) d in the dominant-axis projection, each inequality
///      multiplied through by M with its sign, so every decision is the sign of a polynomial in
///      the inputs: a floating-point filter with rigorous bounds first, ExactFloat per vertex or
///      edge where it cannot decide (Shewchuk, DCG 1997) — detail/planar_crossing.hpp;
///   3. with `edges = Edges::closed`, when the crossing count is even: whether q lies on an edge
///      segment (exact orientation zero and within the segment's extent), decided the same way.
/// O(n) per ray for n vertices (each vertex and each straddling edge is decided once); convex or
/// concave, any n. Working precision as plane_method::certified. Derivations:
/// docs/numerics_planar.md.
///
/// Numerics contract:
/// - Classification exact for exactly the given values: a hit iff the plane decision is a hit and
///   the exact hit point is inside by the edge rule `edges` (polygon.hpp, Edges). With
///   Edges::half_open (the default), points on a shared edge or vertex of polygons tiling a plane
///   (same Plane, so the same projection and hit point) belong to exactly one of them: no cracks,
///   no double hits. With Edges::closed every boundary point belongs to the polygon (shared
///   points are hit by each polygon containing them). occluded() is exact too.
/// - t, Hit::t_error, Hit::normal, u, v as plane_method::certified (t_error <= 2^-45·|t| + the
///   rounding to T; normal facing the ray's origin).
/// - Inputs: invalid ray or plane, fewer than 3 vertices, a non-finite vertex coordinate: miss.
///   A zero-area projection (e.g. collinear vertices) has no interior: never hit with
///   Edges::half_open, only on its edge segments with Edges::closed. Never a NaN or infinite t.
///   std::bad_alloc inside ExactFloat (beyond 512-bit magnitudes, memory exhausted): miss.
struct Certified {
    static constexpr const char* name = "certified";
    Faces faces = Faces::both;
    Edges edges = Edges::half_open;

    template <class T>
    RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Polygon<T>& poly) const noexcept
    {
        return run(ray, poly, true);
    }

    template <class T>
    RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Polygon<T>& poly) const noexcept
    {
        return run(ray, poly, false).has_value();
    }

private:
    template <class T>
    std::optional<Hit<T>> run(const Ray<T>& ray_in, const Polygon<T>& poly, bool want_hit) const noexcept
    {
        if (poly.vertices.size() < 3) return std::nullopt;
        const Ray<T> ray = detail::materialize(ray_in);
        const Plane<T> plane = detail::materialize(poly.plane);
        try {
            detail::ExactPlane x = detail::ExactPlane::of(ray, plane);
            return detail::with_planar_precision(ray, plane, [&](auto w, bool use_filter) -> std::optional<Hit<T>> {
                using W = decltype(w);
                // Step 1: the exact plane decision; t refined when loose (the hit point needs it).
                const detail::PlaneDecision<W> d = detail::decide_plane<W>(ray, plane, faces, use_filter, true, x);
                if (!d.hit) return std::nullopt;
                // Steps 2-3: the exact crossing (and boundary) test; vertex validity on the hit path only.
                if (!detail::certified_inside(ray, plane, poly.vertices, d.t, x, edges) || !is_valid(poly))
                    return std::nullopt;
                if (!want_hit) return Hit<T>{};
                return detail::planar_hit(ray, plane, d);
            });
        } catch (...) { // std::bad_alloc in ExactFloat: nothing can be proven
            return std::nullopt;
        }
    }
};

inline constexpr Certified certified{};

} // namespace rayproof::polygon_method
