// conformance/oracle/tests/test_planar_mesh_support.hpp — meshes for the mesh oracle's tests: a
// brute-force hull (CGAL exact predicates), closed test solids, a terrain, an OFF reader, and a
// brute-force reference answer built from solve_triangle / triangle_meets_exact only.
#pragma once

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "test_planar_util.hpp"

namespace planar_test {

using rayproof::oracle::MeshAnswer;
using rayproof::oracle::MeshIndex;
using rayproof::oracle::MeshInput;

inline Point3 vertex(const MeshInput& m, std::uint32_t i) { return {m.xyz[3 * i], m.xyz[3 * i + 1], m.xyz[3 * i + 2]}; }

inline void add_vertex(MeshInput& m, const Point3& p) { m.xyz.insert(m.xyz.end(), p.begin(), p.end()); }

/// Convex hull faces of points in general position (brute force over triples, exact
/// orientation predicates), oriented outward (counter-clockwise seen from outside).
inline MeshInput convex_hull(const std::vector<Point3>& pts)
{
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    auto kp = [](const Point3& p) { return K::Point_3(p[0], p[1], p[2]); };
    MeshInput m;
    for (const Point3& p : pts) add_vertex(m, p);
    const std::uint32_t n = std::uint32_t(pts.size());
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
            for (std::uint32_t k = j + 1; k < n; ++k) {
                int pos = 0, neg = 0;
                for (std::uint32_t l = 0; l < n; ++l) {
                    if (l == i || l == j || l == k) continue;
                    const CGAL::Orientation o = CGAL::orientation(kp(pts[i]), kp(pts[j]), kp(pts[k]), kp(pts[l]));
                    pos += o == CGAL::POSITIVE;
                    neg += o == CGAL::NEGATIVE;
                }
                if (pos > 0 && neg > 0) continue;
                // All others on the negative side: (i, j, k) has its normal pointing outward.
                if (pos == 0) m.tri.insert(m.tri.end(), {i, j, k});
                else m.tri.insert(m.tri.end(), {i, k, j});
            }
    return m;
}

inline MeshInput tetrahedron() { return convex_hull({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}); }

/// The icosahedron (0, ±1, ±φ) and cyclic permutations with φ = 13/8 (dyadic; the combinatorics
/// of the golden-ratio icosahedron).
inline MeshInput icosahedron()
{
    const double f = 1.625;
    std::vector<Point3> p;
    for (double a : {-1.0, 1.0})
        for (double b : {-f, f}) {
            p.push_back({0, a, b});
            p.push_back({a, b, 0});
            p.push_back({b, 0, a});
        }
    return convex_hull(p);
}

/// The triangles of m containing all the given vertices.
inline std::vector<std::uint32_t> incident(const MeshInput& m, std::initializer_list<std::uint32_t> verts)
{
    std::vector<std::uint32_t> out;
    for (std::uint32_t t = 0; t < m.tri.size() / 3; ++t) {
        bool all = true;
        for (std::uint32_t v : verts)
            all = all && (m.tri[3 * t] == v || m.tri[3 * t + 1] == v || m.tri[3 * t + 2] == v);
        if (all) out.push_back(t);
    }
    return out;
}

/// An n x n terrain over [0, n]^2 with dyadic heights in {-4..4}/8, random diagonals; flat
/// patches (height 0 where `flat` says so) make coplanar rays meaningful.
inline MeshInput terrain(int n, Rng& rng)
{
    MeshInput m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool flat = i < n / 2 && j < n / 2;
            add_vertex(m, {double(i), double(j), flat ? 0.0 : rng.integer(-4, 4) * 0.125});
        }
    auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (rng.integer(0, 1)) m.tri.insert(m.tri.end(), {a, b, c, a, c, d});
            else m.tri.insert(m.tri.end(), {a, b, d, b, c, d});
        }
    return m;
}

/// Reads the vertices and (fan-triangulated) faces of an OFF file; empty on failure.
inline MeshInput read_off(const std::string& path)
{
    MeshInput m;
    std::ifstream in(path);
    std::string magic;
    std::size_t nv = 0, nf = 0, ne = 0;
    if (!(in >> magic) || magic != "OFF" || !(in >> nv >> nf >> ne)) return {};
    m.xyz.resize(3 * nv);
    for (double& x : m.xyz)
        if (!(in >> x)) return {};
    for (std::size_t f = 0; f < nf; ++f) {
        std::size_t k = 0;
        if (!(in >> k) || k < 3) return {};
        std::vector<std::uint32_t> v(k);
        for (std::uint32_t& i : v)
            if (!(in >> i)) return {};
        for (std::size_t j = 1; j + 1 < k; ++j) m.tri.insert(m.tri.end(), {v[0], v[j], v[j + 1]});
    }
    return m;
}

/// 1-to-4 midpoint subdivision (midpoints rounded to double; the result is just another mesh).
inline MeshInput subdivide(const MeshInput& m)
{
    MeshInput out;
    out.xyz = m.xyz;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> cache;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        const auto it = cache.find(key);
        if (it != cache.end()) return it->second;
        const Point3 p = vertex(m, a), q = vertex(m, b);
        const std::uint32_t id = std::uint32_t(out.xyz.size() / 3);
        add_vertex(out, {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])});
        cache.emplace(key, id);
        return id;
    };
    for (std::size_t t = 0; t < m.tri.size() / 3; ++t) {
        const std::uint32_t a = m.tri[3 * t], b = m.tri[3 * t + 1], c = m.tri[3 * t + 2];
        const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        out.tri.insert(out.tri.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    return out;
}

/// Reference answer from the single-triangle oracle over every triangle.
struct BruteMesh {
    int index = -1;
    ExactRoot t;
    std::vector<std::uint32_t> hits_at_t;
    bool crosses = false;
};

inline BruteMesh brute_force(const RayInput& r, const MeshInput& m, Precision p)
{
    using rayproof::oracle::classify_triangle;
    using rayproof::oracle::solve_triangle;
    BruteMesh out;
    const std::size_t nt = m.tri.size() / 3;
    for (std::uint32_t i = 0; i < nt; ++i) {
        const Point3 a = vertex(m, m.tri[3 * i]), b = vertex(m, m.tri[3 * i + 1]), c = vertex(m, m.tri[3 * i + 2]);
        if (classify_triangle(r, a, b, c, p) != PlanarVerdict::hit) continue;
        const ExactRoot t = solve_triangle(r, a, b, c, p).t;
        const int cmp = out.index < 0 ? -1 : compare(t, out.t);
        if (cmp < 0) {
            out.index = int(i);
            out.t = t;
            out.hits_at_t = {i};
        } else if (cmp == 0) {
            out.hits_at_t.push_back(i);
        }
    }
    out.crosses = out.index >= 0;
    for (std::uint32_t i = 0; i < nt && !out.crosses; ++i) {
        const Point3 a = vertex(m, m.tri[3 * i]), b = vertex(m, m.tri[3 * i + 1]), c = vertex(m, m.tri[3 * i + 2]);
        out.crosses = rayproof::oracle::triangle_meets_exact(r, a, b, c, p);
    }
    return out;
}

} // namespace planar_test
