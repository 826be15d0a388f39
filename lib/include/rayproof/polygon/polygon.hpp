// rayproof/polygon/polygon.hpp — a planar simple polygon (convex or concave, any number of
// vertices), defined exactly by its plane and the projection of its vertices.
#pragma once

#include <vector>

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

} // namespace rayproof
