// rayproof/meshio/mesh_stats.hpp — topology and degeneracy counts of a triangle mesh.
#pragma once

#include <cstddef>
#include <iosfwd>

#include <rayproof/mesh/triangle_mesh.hpp>

namespace rayproof::meshio {

/// What analyze() finds. Edges are undirected vertex pairs {a, b}, a != b, of the triangles that
/// have valid, pairwise distinct indices; a triangle (a, b, c) uses the directed edges a→b, b→c,
/// c→a.
struct MeshStats {
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    /// Triangles no ray ever hits: exactly zero area (collinear or coincident vertices, decided
    /// exactly with ExactFloat), a repeated index, or a non-finite vertex. Out-of-range triangles
    /// are not counted here.
    std::size_t degenerate = 0;
    /// Triangles naming one vertex twice (part of degenerate); left out of the edge counts.
    std::size_t repeated_index = 0;
    /// Triangles with an index >= vertices; left out of everything else.
    std::size_t invalid_index = 0;
    std::size_t edges = 0;              ///< distinct undirected edges
    std::size_t boundary_edges = 0;     ///< used by exactly one triangle
    std::size_t non_manifold_edges = 0; ///< used by three or more triangles
    std::size_t misoriented_edges = 0;  ///< used by two triangles in the same direction
    std::size_t unreferenced_vertices = 0;
    /// At least one triangle, no invalid index, and every edge shared by exactly two triangles
    /// with opposite orientation (boundary, non-manifold and misoriented edges all zero).
    bool closed = false;
    /// Signed volume sum((v0 - o)·((v1 - o) × (v2 - o)))/6 about the bounding-box centre o, in
    /// double (approximate; over the finite, non-degenerate, valid triangles; finite unless the
    /// coordinates exceed about 1e100). Positive for a closed mesh whose triangles are
    /// counter-clockwise seen from outside.
    double signed_volume = 0;
};

/// Counts of the mesh's topology and degeneracies (see MeshStats). Accepts any mesh: invalid
/// indices and non-finite vertices are counted, never dereferenced or used.
MeshStats analyze(const TriangleMesh<double>& mesh);

/// One line: "V vertices, T triangles (D degenerate), E edges: B boundary, N non-manifold,
/// M misoriented; closed|open".
std::ostream& operator<<(std::ostream& out, const MeshStats& stats);

} // namespace rayproof::meshio
