// rayproof/polygon/polygon.hpp — a planar simple polygon (convex or concave, any number of
// vertices), defined exactly by its plane and the projection of its vertices.
#pragma once

#include <cmath>
#include <vector>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/plane/plane.hpp"

namespace rayproof {

/// A simple polygon. The exact region is {p : plane(p) = 0, proj(p) inside proj(vertices)}, where
/// proj drops the coordinate of the plane normal's largest |component| (the dominant axis; ties
/// to the lowest index). So the polygon is well defined for any float/double values, even when
/// rounding left the vertices slightly off the plane: they are used only through their
/// projection. Vertices are in order (either orientation); at least 3.
template <class T>
struct Polygon {
    Plane<T> plane;
    std::vector<Vec3<T>> vertices;
};

/// Which boundary points of a polygon count as inside (docs/numerics_planar.md, "edge rules"):
/// - half_open: the normative crossing rule of context.md alone (W. R. Franklin's pnpoly): every
///   point of an edge or vertex shared by polygons tiling one plane belongs to exactly one of them
///   (no cracks, no double hits). The default of every polygon method.
/// - closed: the crossing rule OR the point lies on the boundary, i.e. on some edge segment (a, b)
///   of the projection: orient(a, b, q) = 0 exactly and min(a, b) <= q <= max(a, b) in both
///   coordinates (a degenerate edge a = b contains only a). Edges and vertices belong to every
///   polygon containing them (shared points may be hit twice). The default of the polyhedron
///   procedure, whose faces lie in different planes with different projections.
enum class Edges : unsigned char { half_open, closed };

/// The projection of the normative edge rule: drop the dominant axis k of the normal (largest
/// |n_k|, ties to the lowest index); the 2D coordinates are the remaining axes in increasing index
/// order, x = axis x, y = axis y (k = 0: (y, z); k = 1: (x, z); k = 2: (x, y)).
struct Projection {
    int k, x, y;
};

template <class T>
inline Projection projection(const Vec3<T>& normal) noexcept
{
    const T a0 = std::fabs(normal.x), a1 = std::fabs(normal.y), a2 = std::fabs(normal.z);
    int k = 0;
    T m = a0;
    if (a1 > m) {
        k = 1;
        m = a1;
    }
    if (a2 > m) k = 2;
    return Projection{k, k == 0 ? 1 : 0, k == 2 ? 1 : 2};
}

/// A polygon can be hit only if it has at least 3 vertices, a valid plane (finite, non-zero
/// normal, finite d) and finite vertex coordinates. (A polygon whose projection has zero area —
/// e.g. collinear vertices — is valid but contains no point: the crossing count is even
/// everywhere.)
template <class T>
inline bool is_valid(const Polygon<T>& p) noexcept
{
    if (p.vertices.size() < 3 || !is_valid(p.plane)) return false;
    for (const Vec3<T>& v : p.vertices)
        if (!(detail::is_finite(v.x) && detail::is_finite(v.y) && detail::is_finite(v.z))) return false;
    return true;
}

} // namespace rayproof
