// rayproof/mesh/access.hpp — checked access to the triangles of a TriangleMesh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/mesh/triangle_mesh.hpp"
#include "rayproof/triangle/triangle.hpp"

namespace rayproof {

/// Triangle i of the mesh, or nullopt when i is out of range or one of its vertex indices is
/// (never undefined behaviour). Non-finite vertices are returned as they are (every triangle
/// method misses such a triangle).
template <class T>
inline std::optional<Triangle<T>> mesh_triangle(const TriangleMesh<T>& mesh, std::size_t i) noexcept
{
    if (i >= mesh.triangles.size()) return std::nullopt;
    const auto& f = mesh.triangles[i];
    const std::size_t n = mesh.vertices.size();
    if (f[0] >= n || f[1] >= n || f[2] >= n) return std::nullopt;
    return Triangle<T>{mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]};
}

/// True when every triangle's indices are in range and every vertex is finite. The mesh routines
/// do not require it (a triangle with an invalid index is never hit, a triangle with a non-finite
/// vertex neither); validate once with this when such input indicates a bug upstream.
template <class T>
inline bool is_valid(const TriangleMesh<T>& mesh) noexcept
{
    const std::size_t n = mesh.vertices.size();
    for (const auto& f : mesh.triangles)
        if (f[0] >= n || f[1] >= n || f[2] >= n) return false;
    using detail::is_finite;
    for (const auto& v : mesh.vertices)
        if (!(is_finite(v.x) && is_finite(v.y) && is_finite(v.z))) return false;
    return true;
}

} // namespace rayproof
