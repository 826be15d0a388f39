// conformance/cases/mesh_cases.hpp — rays aimed exactly at the vertices and edges of a closed
// triangle mesh: the watertightness experiment.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <rayproof/detail/materialize.hpp>
#include <rayproof/mesh/triangle_mesh.hpp>

#include "planar_cases.hpp"

namespace rayproof::cases {

/// The mesh with every vertex rounded to float (for both precisions), so that the midpoint of
/// every edge is exactly representable in double and reachable by exact_aim: the edge family
/// then really passes through the shared edges. Returned in double.
inline TriangleMesh<double> snap_to_float(const TriangleMesh<double>& m)
{
    TriangleMesh<double> out = m;
    for (Vec3<double>& v : out.vertices) {
        Vec3<float> f(v);
        detail::pin(f); // keep the rounding (GCC 12.2 SLP bug, see detail/materialize.hpp)
        v = Vec3<double>(f);
    }
    return out;
}

/// Unique undirected edges of a mesh (sorted vertex pairs).
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> mesh_edges(const TriangleMesh<double>& m)
{
    std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
    e.reserve(m.triangles.size() * 3);
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a > b) std::swap(a, b);
            e.emplace_back(a, b);
        }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    return e;
}

enum class AimKind : unsigned char { vertex, edge };

/// `n` rays of type T aimed exactly (origin + direction == target) at random vertices or edge
/// midpoints of the (float-snapped) mesh, from origins at a random distance of about
/// `distance` (the mesh's bounding radius is a good value); t_min = 0, t_max = +inf. Targets
/// that exact_aim cannot reach are skipped, so fewer than n rays may come back.
template <class T>
std::vector<Ray<T>> aimed_rays(const TriangleMesh<double>& snapped, AimKind kind, std::size_t n, double distance,
                               std::uint64_t seed)
{
    Rng rng(sub_seed(seed, kind == AimKind::vertex ? 31 : 32));
    std::vector<Ray<T>> out;
    out.reserve(n);
    const auto edges = kind == AimKind::edge ? mesh_edges(snapped) : std::vector<std::pair<std::uint32_t, std::uint32_t>>{};
    for (std::size_t i = 0; i < n; ++i) {
        Vec3<double> target;
        if (kind == AimKind::vertex) {
            target = snapped.vertices[rng.below(snapped.vertices.size())];
        } else {
            const auto& e = edges[rng.below(edges.size())];
            target = (snapped.vertices[e.first] + snapped.vertices[e.second]) * 0.5; // exact in double
        }
        if (auto r = exact_aim<T>(rng, target, distance)) out.push_back(*r);
    }
    return out;
}

} // namespace rayproof::cases
