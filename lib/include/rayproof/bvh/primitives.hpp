// rayproof/bvh/primitives.hpp — the boxes a BVH is built from: one per sphere or triangle, each
// containing the exact primitive.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "rayproof/box/box.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/mesh/access.hpp"
#include "rayproof/mesh/triangle_mesh.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

/// One box per sphere: [c - r, c + r] per axis, each end computed in T and moved one ULP outward
/// (next_down / next_up), so that the exact closed ball of the stored centre and radius lies inside
/// (the rounded difference and sum are within half an ULP of the exact ones; an overflow gives
/// ±inf, still containing). An invalid sphere (is_valid false: non-finite, radius <= 0 or NaN)
/// gets the empty Box{}, which build_bvh leaves out and no ray meets — every sphere method misses
/// such a sphere anyway.
template <class T>
std::vector<Box<T>> primitive_boxes(const std::vector<Sphere<T>>& spheres)
{
    std::vector<Box<T>> boxes(spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const Sphere<T>& s = spheres[i];
        if (!is_valid(s)) continue;
        for (int a = 0; a < 3; ++a) {
            boxes[i].lo[a] = detail::next_down(s.center[a] - s.radius);
            boxes[i].hi[a] = detail::next_up(s.center[a] + s.radius);
        }
    }
    return boxes;
}

/// One box per triangle of the mesh: the component-wise min and max of its three vertices (exact:
/// no arithmetic). A triangle with an out-of-range vertex index or a non-finite vertex gets the
/// empty Box{} (every triangle method misses it; see mesh_triangle). Degenerate (zero-area)
/// triangles keep their box: harmless, they are never hit.
template <class T>
std::vector<Box<T>> primitive_boxes(const TriangleMesh<T>& mesh)
{
    std::vector<Box<T>> boxes(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const std::optional<Triangle<T>> t = mesh_triangle(mesh, i);
        if (!t) continue;
        bool finite = true;
        for (const Vec3<T>* v : {&t->v0, &t->v1, &t->v2})
            for (int a = 0; a < 3; ++a) finite &= detail::is_finite((*v)[a]);
        if (!finite) continue;
        for (int a = 0; a < 3; ++a) {
            boxes[i].lo[a] = std::min(t->v0[a], std::min(t->v1[a], t->v2[a]));
            boxes[i].hi[a] = std::max(t->v0[a], std::max(t->v1[a], t->v2[a]));
        }
    }
    return boxes;
}

} // namespace rayproof
