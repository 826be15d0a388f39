// tools/meshio/src/mesh_stats.cpp — analyze(): degeneracy and edge topology of a triangle mesh.
#include "rayproof/meshio/mesh_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <vector>

#include "exact_predicates.hpp"

namespace rayproof::meshio {

namespace {

bool finite(const Vec3<double>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

MeshStats analyze(const TriangleMesh<double>& mesh)
{
    MeshStats s;
    s.vertices = mesh.vertices.size();
    s.triangles = mesh.triangles.size();
    const std::size_t nv = mesh.vertices.size();

    // Bounding-box centre of the finite vertices: the origin of the volume sum.
    Vec3<double> lo(INFINITY), hi(-INFINITY);
    for (const auto& v : mesh.vertices)
        if (finite(v)) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    const Vec3<double> o = lo.x <= hi.x ? (lo + hi) * 0.5 : Vec3<double>(0, 0, 0);

    // Half-edges (undirected key, direction) of the triangles with three distinct valid indices.
    struct HalfEdge {
        std::uint64_t key;
        bool forward; // from the smaller index to the larger
        bool operator<(const HalfEdge& e) const { return key < e.key || (key == e.key && forward < e.forward); }
    };
    std::vector<HalfEdge> half;
    half.reserve(mesh.triangles.size() * 3);
    std::vector<char> used(nv, 0);
    double volume6 = 0;
    for (const auto& t : mesh.triangles) {
        if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
            ++s.invalid_index;
            continue;
        }
        for (std::uint32_t i : t) used[i] = 1;
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            ++s.repeated_index;
            ++s.degenerate;
            continue;
        }
        const Vec3<double>& a = mesh.vertices[t[0]];
        const Vec3<double>& b = mesh.vertices[t[1]];
        const Vec3<double>& c = mesh.vertices[t[2]];
        if (!finite(a) || !finite(b) || !finite(c) || detail::collinear3(a, b, c)) ++s.degenerate;
        else volume6 += glm::dot(a - o, glm::cross(b - o, c - o));
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = t[static_cast<std::size_t>(k)], v = t[static_cast<std::size_t>((k + 1) % 3)];
            half.push_back({u < v ? (std::uint64_t{u} << 32 | v) : (std::uint64_t{v} << 32 | u), u < v});
        }
    }
    s.signed_volume = volume6 / 6;
    s.unreferenced_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));

    std::sort(half.begin(), half.end());
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i, fwd = 0;
        while (j < half.size() && half[j].key == half[i].key) fwd += half[j++].forward;
        const std::size_t n = j - i, back = n - fwd;
        ++s.edges;
        if (n == 1) ++s.boundary_edges;
        else if (n > 2) ++s.non_manifold_edges;
        else if (fwd != 1 || back != 1) ++s.misoriented_edges;
        i = j;
    }
    s.closed = s.triangles > 0 && s.invalid_index == 0 && s.edges > 0 && s.boundary_edges == 0 &&
               s.non_manifold_edges == 0 && s.misoriented_edges == 0;
    return s;
}

std::ostream& operator<<(std::ostream& out, const MeshStats& s)
{
    out << s.vertices << " vertices, " << s.triangles << " triangles (" << s.degenerate << " degenerate";
    if (s.invalid_index) out << ", " << s.invalid_index << " with invalid indices";
    out << "), " << s.edges << " edges: " << s.boundary_edges << " boundary, " << s.non_manifold_edges
        << " non-manifold, " << s.misoriented_edges << " misoriented; " << (s.closed ? "closed" : "open");
    return out;
}

} // namespace rayproof::meshio
