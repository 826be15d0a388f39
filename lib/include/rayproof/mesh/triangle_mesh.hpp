// rayproof/mesh/triangle_mesh.hpp — an indexed triangle mesh (vertex and triangle buffers).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rayproof/vec.hpp"

namespace rayproof {

/// Vertices and triangles (three vertex indices each, counter-clockwise seen from the front). No
/// loading here: files are read by tools/meshio (OpenMesh), outside the library.
template <class T>
struct TriangleMesh {
    std::vector<Vec3<T>> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

} // namespace rayproof
