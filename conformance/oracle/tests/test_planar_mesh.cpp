// conformance/oracle/tests/test_planar_mesh.cpp — solve_mesh on closed solids (rays through
// vertices, edges and faces), duplicates, degenerate and coplanar cases, and against the
// brute-force single-triangle reference.
#include <catch2/catch.hpp>

#include <set>

#include "test_planar_mesh_support.hpp"

using namespace planar_test;
using rayproof::oracle::solve_mesh;

namespace {

void check_answer(const MeshAnswer& a, const Gmpq& t, std::vector<std::uint32_t> hits)
{
    std::sort(hits.begin(), hits.end());
    REQUIRE(a.verdict == PlanarVerdict::hit);
    REQUIRE(a.index == int(hits.front()));
    CHECK(is_exactly(a.t, t));
    CHECK(a.hits_at_t == hits);
    CHECK(a.crosses);
}

void check_against_brute(const RayInput& r, const MeshIndex& index, Precision p = f64)
{
    const MeshAnswer a = solve_mesh(r, index, p);
    const BruteMesh b = brute_force(r, index.mesh(), p);
    REQUIRE(a.index == b.index);
    REQUIRE(a.crosses == b.crosses);
    if (b.index >= 0) {
        REQUIRE(compare(a.t, b.t) == 0);
        REQUIRE(a.hits_at_t == b.hits_at_t);
        const Point3 v0 = vertex(index.mesh(), index.mesh().tri[3 * std::size_t(b.index)]);
        const Point3 v1 = vertex(index.mesh(), index.mesh().tri[3 * std::size_t(b.index) + 1]);
        const Point3 v2 = vertex(index.mesh(), index.mesh().tri[3 * std::size_t(b.index) + 2]);
        const auto s = rayproof::oracle::solve_triangle(r, v0, v1, v2, p);
        REQUIRE(compare(a.u, s.u) == 0);
        REQUIRE(compare(a.v, s.v) == 0);
        REQUIRE(a.front_face == s.front_face);
    }
}

// Rays from the centre and from outside through every vertex, edge midpoint and face centroid.
void closed_solid(const MeshInput& m, std::size_t faces, int valence)
{
    REQUIRE(m.tri.size() / 3 == faces);
    const MeshIndex index(m);
    const std::size_t nv = m.xyz.size() / 3;
    for (std::uint32_t i = 0; i < nv; ++i) {
        const Point3 v = vertex(m, i);
        const auto inc = incident(m, {i});
        REQUIRE(inc.size() == std::size_t(valence));
        check_answer(solve_mesh(make_ray({0, 0, 0}, v), index, f64), Gmpq(1), inc);
        const MeshAnswer out = solve_mesh(make_ray(scaled(v, 3), scaled(v, -1)), index, f64);
        check_answer(out, Gmpq(2), inc);
        CHECK(out.front_face);
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t t = 0; t < faces; ++t)
        for (int k = 0; k < 3; ++k) edges.insert(std::minmax(m.tri[3 * t + std::size_t(k)], m.tri[3 * t + std::size_t(k + 1) % 3]));
    REQUIRE(edges.size() == faces * 3 / 2);
    for (const auto& [i, j] : edges) {
        const Point3 a = vertex(m, i), b = vertex(m, j);
        const Point3 s = {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
        const auto inc = incident(m, {i, j});
        REQUIRE(inc.size() == 2);
        check_answer(solve_mesh(make_ray({0, 0, 0}, s), index, f64), Gmpq(1, 2), inc);
        check_answer(solve_mesh(make_ray(scaled(s, 2), scaled(s, -1)), index, f64), Gmpq(3, 2), inc);
    }
    for (std::uint32_t t = 0; t < faces; ++t) {
        const Point3 a = vertex(m, m.tri[3 * t]), b = vertex(m, m.tri[3 * t + 1]), c = vertex(m, m.tri[3 * t + 2]);
        const Point3 s = {a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
        const MeshAnswer ans = solve_mesh(make_ray({0, 0, 0}, s), index, f64);
        check_answer(ans, Gmpq(1, 3), {t});
        CHECK(is_exactly(ans.u, Gmpq(1, 3)));
        CHECK(is_exactly(ans.v, Gmpq(1, 3)));
        CHECK_FALSE(ans.front_face); // from inside
    }
}

} // namespace

TEST_CASE("mesh: tetrahedron through vertices, edges and faces", "[planar][mesh]")
{
    closed_solid(tetrahedron(), 4, 3);
}

TEST_CASE("mesh: icosahedron through vertices, edges and faces", "[planar][mesh]")
{
    closed_solid(icosahedron(), 20, 5);
}

TEST_CASE("mesh: duplicated faces, degenerate and non-finite triangles, index validation", "[planar][mesh]")
{
    MeshInput m = tetrahedron();
    const std::size_t n = m.tri.size() / 3;
    // Face 0 again, reversed; a degenerate triangle; a triangle with a NaN vertex.
    m.tri.insert(m.tri.end(), {m.tri[0], m.tri[2], m.tri[1]});
    add_vertex(m, {qnan, 0, 0});
    const std::uint32_t nanv = std::uint32_t(m.xyz.size() / 3 - 1);
    m.tri.insert(m.tri.end(), {m.tri[0], m.tri[0], m.tri[1]});
    m.tri.insert(m.tri.end(), {nanv, m.tri[1], m.tri[2]});
    const MeshIndex index(m);
    CHECK(index.size() == n + 3);
    CHECK(index.hittable(n));
    CHECK_FALSE(index.hittable(n + 1));
    CHECK_FALSE(index.hittable(n + 2));
    const Point3 a = vertex(m, m.tri[0]), b = vertex(m, m.tri[1]), c = vertex(m, m.tri[2]);
    const Point3 s = {a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
    const MeshAnswer ans = solve_mesh(make_ray({0, 0, 0}, s), index, f64);
    check_answer(ans, Gmpq(1, 3), {0, std::uint32_t(n)});
    CHECK_FALSE(ans.front_face); // triangle 0 seen from inside
    check_against_brute(make_ray({0, 0, 0}, s), index);
    check_against_brute(make_ray({0, 0, 0}, a), index);
    // Validation.
    MeshInput bad = tetrahedron();
    bad.tri.push_back(99);
    bad.tri.push_back(0);
    bad.tri.push_back(1);
    CHECK_THROWS_AS(MeshIndex(bad), std::invalid_argument);
    bad = tetrahedron();
    bad.tri.pop_back();
    CHECK_THROWS_AS(MeshIndex(bad), std::invalid_argument);
    bad = tetrahedron();
    bad.xyz.pop_back();
    CHECK_THROWS_AS(MeshIndex(bad), std::invalid_argument);
    // Empty mesh; invalid rays; float32 values.
    const MeshIndex empty{MeshInput{}};
    CHECK(solve_mesh(make_ray({0, 0, 0}, {1, 0, 0}), empty, f64).verdict == PlanarVerdict::miss);
    CHECK(solve_mesh(make_ray({0, 0, 0}, {0, 0, 0}), index, f64).verdict == PlanarVerdict::invalid);
    CHECK(solve_mesh(make_ray({0, qnan, 0}, {1, 0, 0}), index, f64).verdict == PlanarVerdict::invalid);
    CHECK(solve_mesh(make_ray({0, 0, 0}, {1, 0, 0}, 1, 1), index, f64).verdict == PlanarVerdict::invalid);
    CHECK_THROWS_AS(solve_mesh(make_ray({0, 0.1, 0}, {1, 0, 0}), index, f32), std::invalid_argument);
}

TEST_CASE("mesh: coplanar rays cross the surface without a triangle hit", "[planar][mesh]")
{
    MeshInput sq;
    for (const Point3& p : {Point3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}) add_vertex(sq, p);
    sq.tri = {0, 1, 2, 0, 2, 3};
    const MeshIndex index(sq);
    MeshAnswer a = solve_mesh(make_ray({-1, 0.5, 0}, {1, 0, 0}), index, f64);
    CHECK(a.verdict == PlanarVerdict::miss);
    CHECK(a.crosses);
    CHECK_FALSE(solve_mesh(make_ray({-1, 0.5, 0}, {1, 0, 0}, 0, down(1)), index, f64).crosses);
    CHECK(solve_mesh(make_ray({-1, 0.5, 0}, {1, 0, 0}, 0, 1), index, f64).crosses);
    CHECK_FALSE(solve_mesh(make_ray({-1, 1.5, 0}, {1, 0, 0}), index, f64).crosses);
    CHECK_FALSE(solve_mesh(make_ray({-1, 0.5, 0x1p-1074}, {1, 0, 0}), index, f64).crosses);
    // Through the diagonal shared by both triangles, from above: both at t = 1.
    check_answer(solve_mesh(make_ray({0.25, 0.25, 1}, {0, 0, -1}), index, f64), Gmpq(1), {0, 1});
    // The shared corner (0,0,0) from below.
    check_answer(solve_mesh(make_ray({0, 0, -2}, {0, 0, 4}), index, f64), Gmpq(1, 2), {0, 1});
}

TEST_CASE("mesh: extreme magnitudes and float clamping", "[planar][mesh]")
{
    const MeshInput ico = icosahedron();
    for (double s : {0x1p500, 0x1p-500, 0x1p-1020}) {
        MeshInput m = ico;
        for (double& x : m.xyz) x *= s;
        const MeshIndex index(m);
        for (std::uint32_t i = 0; i < 12; ++i) {
            const Point3 v = vertex(ico, i);
            check_answer(solve_mesh(make_ray(scaled(v, 3 * s), scaled(v, -s)), index, f64), Gmpq(2), incident(ico, {i}));
            check_answer(solve_mesh(make_ray(scaled(v, 3 * s), scaled(v, -1)), index, f64), Gmpq(2) * Gmpq(s),
                         incident(ico, {i}));
        }
    }
    // 2^160 away: a float64 hit, a float32 miss.
    MeshInput far = ico;
    for (std::size_t k = 0; k < far.xyz.size(); k += 3) far.xyz[k] += 0x1p100;
    const MeshIndex index(far);
    const RayInput r = make_ray({0, 0.25, 0.125}, {0x1p-60, 0, 0});
    CHECK(solve_mesh(r, index, f32).verdict == PlanarVerdict::miss);
    CHECK(solve_mesh(r, index, f64).verdict == PlanarVerdict::hit);
    check_against_brute(r, index);
}

TEST_CASE("mesh: agrees with the brute-force single-triangle reference", "[planar][mesh]")
{
    Rng rng(seed(71));
    const MeshInput ter = terrain(24, rng);
    const MeshIndex ti(ter);
    const MeshInput sph = subdivide(subdivide(icosahedron()));
    const MeshIndex si(sph);
    int hits = 0, ties = 0, crosses_only = 0;
    auto run = [&](const RayInput& r, const MeshIndex& index) {
        const MeshAnswer a = solve_mesh(r, index, f64);
        check_against_brute(r, index);
        hits += a.index >= 0;
        ties += a.hits_at_t.size() > 1;
        crosses_only += a.crosses && a.index < 0;
    };
    for (int k = 0; k < 150; ++k) {
        // Terrain: random rays, rays aimed at vertices and edge midpoints, rays in the flat patch.
        const Point3 e = {rng.integer(-4, 28) * 1.0, rng.integer(-4, 28) * 1.0, rng.integer(1, 6) * 1.0};
        run(make_ray(e, {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 0)}), ti);
        const std::uint32_t v = std::uint32_t(rng.integer(0, int(ter.xyz.size() / 3) - 1));
        const Point3 p = vertex(ter, v), q = vertex(ter, v + 1 < ter.xyz.size() / 3 ? v + 1 : v);
        run(make_ray(e, {p[0] - e[0], p[1] - e[1], p[2] - e[2]}), ti);
        run(make_ray(e, {0.5 * (p[0] + q[0]) - e[0], 0.5 * (p[1] + q[1]) - e[1], 0.5 * (p[2] + q[2]) - e[2]}), ti);
        run(make_ray({rng.integer(-2, 14) * 0.5, -1, 0}, {rng.uniform(-1, 1), 1, 0}, 0, rng.uniform(1, 20)), ti);
        // Sphere: from outside toward random points and vertices, and from inside.
        const Point3 o = scaled(rng.in_box(-1, 1), 4);
        run(make_ray(o, {rng.uniform(-1, 1) - o[0], rng.uniform(-1, 1) - o[1], rng.uniform(-1, 1) - o[2]}), si);
        const Point3 w = vertex(sph, std::uint32_t(rng.integer(0, int(sph.xyz.size() / 3) - 1)));
        run(make_ray({0, 0, 0}, w), si);
        run(make_ray(rng.in_box(-0.5, 0.5), rng.in_box(-1, 1), 0, rng.uniform(0.1, 3)), si);
    }
    CHECK(hits > 400);
    CHECK(ties > 100);
    CHECK(crosses_only > 5);
}

TEST_CASE("mesh: the crossing degree tells passing through from touching", "[planar][mesh]")
{
    // The cube [0, 1]^3 as the convex hull of its corners would not be in general position, so
    // use the octahedron (±1, 0, 0), (0, ±1, 0), (0, 0, ±1): vertices, edges and faces exactly.
    const MeshIndex index(convex_hull({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}));
    auto degree = [&](const Point3& o, const Point3& d) {
        const MeshAnswer a = solve_mesh(make_ray(o, d), index, f64);
        REQUIRE(a.verdict == PlanarVerdict::hit);
        return a.degree;
    };
    // Through a face interior, an edge (0.5, 0.5, 0) and a vertex (1, 0, 0) from outside, entering:
    // the surface winds once around the ray (front faces: -1).
    CHECK(degree({2, 2, 2}, {-1, -1, -1}) == -1);
    CHECK(degree({2, 2, 0.5}, {-1.5, -1.5, -0.5}) == -1);
    CHECK(degree({3, 0.25, 0.125}, {-2, -0.25, -0.125}) == -1);
    // Leaving through the same kinds of points from inside: +1.
    CHECK(degree({0, 0, 0}, {1, 1, 1}) == 1);
    CHECK(degree({0, 0, 0}, {0.5, 0.5, 0}) == 1);
    CHECK(degree({0, 0, 0}, {1, 0, 0}) == 1);
    // Touching only: near the edge point (0.5, 0.5, 0) the solid is x + y <= 1 - |z|, which the
    // line (0.5, 0.5, 0) + s(0.5, -0.5, 1) leaves for every s != 0 (|a + b| < |c|); near the vertex
    // (1, 0, 0) the line (1, s, s) stays outside (|x| + |y| + |z| = 1 + 2|s|).
    CHECK(degree({0, 1, -1}, {0.5, -0.5, 1}) == 0);
    CHECK(degree({1, -1, -1}, {0, 1, 1}) == 0);
    // Not a silhouette although the ray is in an edge's plane: through the vertex (0, 0, 1) along
    // -z (the whole fan of 4 front faces winds once).
    CHECK(degree({0, 0, 3}, {0, 0, -1}) == -1);
}
