// rayproof/mesh/bounding_box.hpp — the axis-aligned bounding box of a mesh.
#pragma once

#include <algorithm>

#include "rayproof/box/box.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/mesh/triangle_mesh.hpp"

namespace rayproof {

/// The smallest box containing every finite vertex of the mesh — exact (min/max do not round),
/// so it contains every triangle that any method can hit. Vertices with a non-finite coordinate
/// are skipped (triangles using them are never hit). An empty mesh (or one without finite
/// vertices) gives the empty default Box. Unreferenced vertices are included.
template <class T>
inline Box<T> bounding_box(const TriangleMesh<T>& mesh) noexcept
{
    using detail::is_finite;
    Box<T> b;
    for (const auto& v : mesh.vertices) {
        if (!(is_finite(v.x) && is_finite(v.y) && is_finite(v.z))) continue;
        for (int i = 0; i < 3; ++i) {
            b.lo[i] = std::min(b.lo[i], v[i]);
            b.hi[i] = std::max(b.hi[i], v[i]);
        }
    }
    return b;
}

} // namespace rayproof
