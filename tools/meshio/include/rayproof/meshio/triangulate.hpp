// rayproof/meshio/triangulate.hpp — splitting one polygon face into triangles.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <rayproof/vec.hpp>

namespace rayproof::meshio {

/// How triangulate_polygon split a face.
enum class Triangulation {
    as_is,        ///< a triangle (3 indices, possibly repeated), copied
    fan,          ///< strictly convex polygon: fan (v0, v_i, v_i+1), as OpenMesh's TriMesh does
    ear_clipping, ///< any other polygon: ear clipping, every ear strictly convex
    fallback_fan, ///< degenerate or non-simple polygon: fan over what could not be clipped
};

/// Appends the triangles of the polygon indices[0..count) (count >= 3, every index <
/// vertices.size(), finite vertices) to out, preserving the polygon's orientation, and returns
/// how it split it. Always appends count - 2 triangles for a polygon with no repeated index.
///
/// Method. Cyclically consecutive repeated indices are merged first ("4 a b c c" is the triangle
/// a b c); a polygon left with fewer than three distinct corners becomes the fan of its original
/// indices (degenerate triangles, which analyze() counts and no ray hits). Otherwise the polygon
/// is projected onto the coordinate plane most nearly parallel to it (dropping the dominant axis
/// of its Newell normal, as in the polygon edge rule) and its orientation there is decided
/// exactly (ExactFloat). A strictly convex polygon (every turn a left turn, edge directions
/// winding once) is fanned from its first vertex, which is exactly the triangulation OpenMesh's
/// TriMesh::add_face makes. Any other polygon is ear-clipped (Meisters' two-ears theorem; ear
/// tests with exact orientation predicates, straight and reflex vertices as obstacles, O(n·r)):
/// OpenMesh's fan would cover the wrong region for a non-convex face, and for a convex face
/// with straight vertices (a square with its edge midpoints) it would make zero-area triangles
/// that ear clipping avoids. A polygon without an ear left (self-intersecting, or non-planar
/// enough that its projection is not simple) gets the fan of its remaining vertices:
/// fallback_fan.
Triangulation triangulate_polygon(const std::vector<Vec3<double>>& vertices, const std::uint32_t* indices,
                                  std::size_t count, std::vector<std::array<std::uint32_t, 3>>& out);

} // namespace rayproof::meshio
