// rayproof/scene/icosphere.hpp — the geodesic icosphere: a closed, consistently oriented
// triangle mesh approximating a sphere.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "rayproof/mesh/triangle_mesh.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// Largest subdivision level make_icosphere accepts (20·4^10 = 20 971 520 triangles).
constexpr int icosphere_max_subdivisions = 10;

/// Vertex count of the level-k icosphere: 10·4^k + 2 (12, 42, 162, 642, ...).
constexpr std::size_t icosphere_vertex_count(int subdivisions) noexcept
{
    return 10 * (std::size_t{1} << (2 * subdivisions)) + 2;
}

/// Triangle count of the level-k icosphere: 20·4^k (20, 80, 320, 1280, ...).
constexpr std::size_t icosphere_triangle_count(int subdivisions) noexcept
{
    return 20 * (std::size_t{1} << (2 * subdivisions));
}

namespace detail {

// Key of the undirected edge {a, b} for the midpoint cache.
inline std::uint64_t icosphere_edge_key(std::uint32_t a, std::uint32_t b) noexcept
{
    return a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a);
}

// The unit icosahedron: 12 vertices (cyclic permutations of (0, ±1, ±φ), normalised) and 20
// faces, each oriented so that (v1 - v0) × (v2 - v0) points away from the centre.
inline TriangleMesh<double> unit_icosahedron()
{
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    const double s = 1.0 / std::sqrt(1.0 + phi * phi); // normalises (0, ±1, ±φ)
    const double a = s, b = phi * s;
    TriangleMesh<double> m;
    m.vertices = {{-a, b, 0}, {a, b, 0}, {-a, -b, 0}, {a, -b, 0}, {0, -a, b}, {0, a, b},
                  {0, -a, -b}, {0, a, -b}, {b, 0, -a}, {b, 0, a}, {-b, 0, -a}, {-b, 0, a}};
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    // Orientation by construction rather than by transcription: flip any face whose normal
    // points inward (normal · centroid is about 0.76 for every face, far from zero).
    for (auto& t : m.triangles) {
        const Vec3<double>& p0 = m.vertices[t[0]];
        const Vec3<double>& p1 = m.vertices[t[1]];
        const Vec3<double>& p2 = m.vertices[t[2]];
        if (glm::dot(glm::cross(p1 - p0, p2 - p0), p0 + p1 + p2) < 0) std::swap(t[1], t[2]);
    }
    return m;
}

// One 1-to-4 subdivision of a unit-sphere mesh: each edge gets one shared midpoint, pushed onto
// the unit sphere; triangle (a, b, c) becomes (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca),
// which keeps the orientation.
inline void subdivide_unit_sphere(TriangleMesh<double>& m)
{
    std::unordered_map<std::uint64_t, std::uint32_t> midpoint;
    midpoint.reserve(m.triangles.size() * 3 / 2);
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
        const auto [it, inserted] =
            midpoint.try_emplace(icosphere_edge_key(a, b), static_cast<std::uint32_t>(m.vertices.size()));
        if (inserted) m.vertices.push_back(glm::normalize(m.vertices[a] + m.vertices[b]));
        return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> out;
    out.reserve(m.triangles.size() * 4);
    for (const auto& t : m.triangles) {
        const std::uint32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
        out.push_back({t[0], ab, ca});
        out.push_back({ab, t[1], bc});
        out.push_back({ca, bc, t[2]});
        out.push_back({ab, bc, ca});
    }
    m.triangles = std::move(out);
}

} // namespace detail

/// The level-k geodesic icosphere of the given centre and radius: the regular icosahedron
/// inscribed in the unit sphere, subdivided k times 1-to-4 (every edge split at its midpoint,
/// the midpoint pushed radially onto the unit sphere), then scaled by radius and translated by
/// center. It has 10·4^k + 2 shared vertices and 20·4^k triangles (k = 1: 42 and 80, the
/// sphereflake's spheres); every vertex lies on the sphere; the mesh is closed (each edge is used
/// by exactly two triangles, in opposite directions) and every triangle is counter-clockwise seen
/// from outside, so (v1 - v0) × (v2 - v0) points outward.
///
/// Numerics: everything is computed in double (unit vertices are normalised sums of two unit
/// vectors: within a few double ulps of the unit sphere) and each final coordinate
/// center + radius·u is rounded once to T, so a vertex is within (|center| + radius)·u_T·√3 plus
/// a few double ulps of the exact sphere. Throws std::invalid_argument if subdivisions is outside
/// 0..icosphere_max_subdivisions, or if the radius is not finite and positive, or the centre not
/// finite.
template <class T>
TriangleMesh<T> make_icosphere(int subdivisions, Vec3<T> center, T radius)
{
    if (subdivisions < 0 || subdivisions > icosphere_max_subdivisions)
        throw std::invalid_argument("icosphere subdivisions must be in 0..10");
    if (!(std::isfinite(radius) && radius > 0))
        throw std::invalid_argument("icosphere radius must be finite and positive");
    if (!(std::isfinite(center.x) && std::isfinite(center.y) && std::isfinite(center.z)))
        throw std::invalid_argument("icosphere centre must be finite");

    TriangleMesh<double> unit = detail::unit_icosahedron();
    for (int k = 0; k < subdivisions; ++k) detail::subdivide_unit_sphere(unit);

    const Vec3<double> c = widen<double>(center);
    const double r = static_cast<double>(radius);
    TriangleMesh<T> m;
    m.vertices.reserve(unit.vertices.size());
    for (const Vec3<double>& u : unit.vertices) {
        const Vec3<double> p = c + r * u; // in double; rounded once to T below
        m.vertices.push_back(Vec3<T>(static_cast<T>(p.x), static_cast<T>(p.y), static_cast<T>(p.z)));
    }
    m.triangles = std::move(unit.triangles);
    return m;
}

} // namespace rayproof
