// rayproof/polygon/projected.hpp — the lecture's ray–polygon procedure in floating point: plane
// hit, then the inside–outside test in the dominant-axis projection (Franklin's pnpoly).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/planar_normal.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/plane/lecture.hpp"
#include "rayproof/polygon/polygon.hpp"

namespace rayproof::polygon_method {

/// projected — the lecture's procedure ("solve plane equation", then "intersection point inside
/// polygon boundaries? perform inside-outside test"), everything in T:
///   1. t = -(D + n·e)/(n·d) (plane_method::lecture, with this method's Faces option);
///   2. p = e + t d;
///   3. drop the dominant axis of the plane normal (Polygon, Projection) and count the edges
///      (a, b) with (a.y > p.y) != (b.y > p.y) and p.x < (b.x - a.x)(p.y - a.y)/(b.y - a.y) + a.x
///      — W. R. Franklin's crossing test "pnpoly" (1970s; the normative edge rule of context.md)
///      evaluated as written in floating point; inside iff the count is odd;
///   4. with `edges = Edges::closed`, if the count is even: inside iff p lies on an edge segment
///      (a, b) as evaluated in T: (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x) == 0 and
///      min(a, b) <= p <= max(a, b) in both coordinates.
/// O(n) per ray for n vertices; convex or concave.
///
/// Numerics contract: none claimed — measured only. The plane step inherits plane_method::lecture's
/// misclassifications; the rounded hit point p and the rounded edge abscissa misclassify points
/// within rounding distance of an edge or vertex, so two polygons sharing an edge may both miss
/// (a crack) or both report the shared point; Edges::closed only catches a rounded p that lands
/// exactly on a rounded edge line, so rays through edges of non-coplanar faces (B-reps) still
/// miss often (measured: test_polyhedron.cpp). Hit::t_error = +inf. Hit::normal = the unit plane
/// normal facing the ray's origin; u, v = NaN.
/// Inputs: invalid ray or plane, fewer than 3 vertices, a non-finite vertex coordinate: miss
/// (validated on the hit path). Never a NaN or infinite t.
struct Projected {
    static constexpr const char* name = "projected";
    Faces faces = Faces::both;
    Edges edges = Edges::half_open;

    template <class T>
    RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Polygon<T>& poly) const noexcept
    {
        T nd;
        const T t = parameter(ray, poly, nd);
        if (t != t) return std::nullopt;
        Hit<T> h;
        h.t = t;
        const Vec3<T> n = detail::plane_unit_normal(poly.plane);
        h.normal = nd < T(0) ? n : -n;
        return h;
    }

    template <class T>
    RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Polygon<T>& poly) const noexcept
    {
        T nd;
        const T t = parameter(ray, poly, nd);
        return t == t;
    }

    /// The accepted t, or NaN for a miss; nd receives the computed n·d.
    template <class T>
    RAYPROOF_INLINE T parameter(const Ray<T>& ray, const Polygon<T>& poly, T& nd) const noexcept
    {
        constexpr T nan = std::numeric_limits<T>::quiet_NaN();
        const std::size_t n = poly.vertices.size();
        if (n < 3) return nan;
        // Step 1-2: the lecture's plane hit and the hit point.
        const T t = plane_method::Lecture{faces}.parameter(ray, poly.plane, nd);
        if (t != t) return nan;
        const Vec3<T> p = ray.origin + t * ray.direction;
        // Step 3: Franklin's crossing test in the dominant-axis projection.
        const Projection pr = projection(poly.plane.normal);
        const T px = p[pr.x], py = p[pr.y];
        const Vec3<T>* v = poly.vertices.data();
        bool inside = false;
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const T ax = v[i][pr.x], ay = v[i][pr.y], bx = v[j][pr.x], by = v[j][pr.y];
            if (((ay > py) != (by > py)) && (px < (bx - ax) * (py - ay) / (by - ay) + ax)) inside = !inside;
        }
        // Step 4: Edges::closed — on an edge segment, as evaluated in T.
        if (!inside && edges == Edges::closed) inside = on_boundary(v, n, pr, px, py);
        if (!inside) return nan;
        if (RAYPROOF_UNLIKELY(!is_valid(poly))) return nan;
        return t;
    }

private:
    template <class T>
    static bool on_boundary(const Vec3<T>* v, std::size_t n, const Projection& pr, T px, T py) noexcept
    {
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const T ax = v[j][pr.x], ay = v[j][pr.y], bx = v[i][pr.x], by = v[i][pr.y];
            const bool in_x = ax <= bx ? (ax <= px && px <= bx) : (bx <= px && px <= ax);
            const bool in_y = ay <= by ? (ay <= py && py <= by) : (by <= py && py <= ay);
            if (in_x && in_y && (bx - ax) * (py - ay) - (by - ay) * (px - ax) == T(0)) return true;
        }
        return false;
    }
};

inline constexpr Projected projected{};

} // namespace rayproof::polygon_method
