// lib/tests/test_mesh.cpp — brute-force mesh traversal: closed meshes (tetrahedron, icosahedron)
// crossed through every vertex and edge midpoint, closest hit and its ties, for_each_hit,
// invalid indices, bounding boxes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include <rayproof/mesh/bounding_box.hpp>

#include "test_triangle_support.hpp"

using namespace rayproof_tri_test;
namespace tmethod = rayproof::triangle_method;

namespace {

// Orients every face outward (the meshes are convex and contain the origin).
template <class T>
void orient_outward(TriangleMesh<T>& m)
{
    for (auto& f : m.triangles) {
        const Vec3<double> a = widen<double>(m.vertices[f[0]]), b = widen<double>(m.vertices[f[1]]),
                           c = widen<double>(m.vertices[f[2]]);
        if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0) std::swap(f[1], f[2]);
    }
}

template <class T>
TriangleMesh<T> tetrahedron()
{
    TriangleMesh<T> m{{Vec3<T>(1, 1, 1), Vec3<T>(1, -1, -1), Vec3<T>(-1, 1, -1), Vec3<T>(-1, -1, 1)},
                      {{{0, 1, 2}}, {{0, 3, 1}}, {{0, 2, 3}}, {{1, 3, 2}}}};
    orient_outward(m);
    return m;
}

template <class T>
TriangleMesh<T> icosahedron()
{
    const T p = T((1 + std::sqrt(5.0)) / 2); // rounded: the mesh stays closed (indexed vertices)
    TriangleMesh<T> m;
    m.vertices = {Vec3<T>(-1, p, 0), Vec3<T>(1, p, 0),   Vec3<T>(-1, -p, 0), Vec3<T>(1, -p, 0),
                  Vec3<T>(0, -1, p), Vec3<T>(0, 1, p),   Vec3<T>(0, -1, -p), Vec3<T>(0, 1, -p),
                  Vec3<T>(p, 0, -1), Vec3<T>(p, 0, 1),   Vec3<T>(-p, 0, -1), Vec3<T>(-p, 0, 1)};
    m.triangles = {{{0, 11, 5}}, {{0, 5, 1}},  {{0, 1, 7}},   {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
                   {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}},   {{3, 9, 4}},  {{3, 4, 2}},   {{3, 2, 6}}, {{3, 6, 8}},
                   {{3, 8, 9}},  {{4, 9, 5}},  {{2, 4, 11}},  {{6, 2, 10}}, {{8, 6, 7}},   {{9, 8, 1}}};
    orient_outward(m);
    return m;
}

template <class T>
std::vector<Vec3<T>> vertices_and_edge_midpoints(const TriangleMesh<T>& m)
{
    std::vector<Vec3<T>> pts = m.vertices;
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& f : m.triangles)
        for (int i = 0; i < 3; ++i) edges.insert(std::minmax(f[i], f[(i + 1) % 3]));
    for (const auto& e : edges) pts.push_back((m.vertices[e.first] + m.vertices[e.second]) / T(2));
    return pts;
}

template <class T, class M>
std::size_t count_hits(const Ray<T>& r, const TriangleMesh<T>& m, M method)
{
    return rayproof::for_each_hit(r, m, method, [](std::uint32_t, const Hit<T>&) {});
}

// Rays crossing the closed mesh at point p (a vertex or an edge midpoint): from outside, aimed
// at p, inward (toward the centre, tilted by up to 0.2 rad-ish), with t_max just past p so the far
// exit does not count; and from the centre outward through p (a single crossing).
template <class T>
void check_crossings(const TriangleMesh<T>& m, std::uint64_t stream)
{
    Rng rng(rayproof_test::test_seed(), stream);
    const auto pts = vertices_and_edge_midpoints(m);
    int mt_holes = 0, rays = 0;
    for (const auto& p : pts) {
        for (int k = 0; k < 200; ++k) {
            const Vec3<double> pd = widen<double>(p);
            const Vec3<double> inward = -pd / glm::length(pd) + 0.2 * rng.in_ball(1);
            Ray<T> r;
            if (k % 2 == 0) {
                const Vec3<T> d = to_t<T>(inward);
                r = Ray<T>{p - T(2) * d, d, T(0), T(2.5)};
            } else {
                r = Ray<T>{Vec3<T>(0, 0, 0), to_t<T>(-inward), T(0), std::numeric_limits<T>::infinity()};
            }
            INFO(describe(r, Triangle<T>{p, p, p}));
            std::size_t exact = 0;
            for (const auto& f : m.triangles) {
                const Triangle<T> tri{m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]};
                exact += ExactTriangle(r, tri).hit(r) ? 1 : 0;
            }
            CHECK(exact >= 1);
            CHECK(count_hits(r, m, tmethod::certified) == exact);
            CHECK(count_hits(r, m, tmethod::watertight) >= 1);
            CHECK(rayproof::occluded(r, m, tmethod::watertight));
            CHECK(rayproof::intersect(r, m, tmethod::certified).has_value());
            mt_holes += count_hits(r, m, tmethod::moller_trumbore) == 0;
            ++rays;
        }
    }
    CAPTURE(rays, mt_holes); // Moller-Trumbore recorded, not asserted
    CHECK(rays > 0);
}

} // namespace

TEMPLATE_TEST_CASE("mesh: a tetrahedron crossed through every vertex and edge midpoint", "[mesh][watertight]", float,
                   double)
{
    check_crossings(tetrahedron<TestType>(), 71);
}

TEMPLATE_TEST_CASE("mesh: an icosahedron crossed through every vertex and edge midpoint", "[mesh][watertight]", float,
                   double)
{
    check_crossings(icosahedron<TestType>(), 72);
}

TEMPLATE_TEST_CASE("mesh: closest hit, primitive index, ties, occluded", "[mesh]", float, double)
{
    using T = TestType;
    const TriangleMesh<T> m = icosahedron<T>();
    Rng rng(rayproof_test::test_seed(), 73);
    for (int k = 0; k < 500; ++k) {
        const Ray<T> r{to_t<T>(rng.in_ball(5)), to_t<T>(rng.unit_vector()), T(rng.uniform(-1, 0.5)),
                       rng.coin() ? std::numeric_limits<T>::infinity() : T(rng.uniform(1, 8))};
        for_each_triangle_method([&](auto method) {
            INFO(method.name << " " << describe(r, Triangle<T>{}));
            // The closest hit equals the minimum over for_each_hit (ties: lowest index).
            std::optional<Hit<T>> best;
            const std::size_t n = rayproof::for_each_hit(r, m, method, [&](std::uint32_t i, const Hit<T>& h) {
                CHECK(h.primitive == i);
                if (!best || h.t < best->t) best = h;
            });
            const auto h = rayproof::intersect(r, m, method);
            CHECK(h.has_value() == (n > 0));
            CHECK(rayproof::occluded(r, m, method) == h.has_value());
            if (h && best) {
                CHECK(h->primitive == best->primitive);
                CHECK(h->t == best->t);
            }
        });
    }
    // Ties: the same triangle twice (indices 1 and 2) in front of another one (index 0) behind.
    const TriangleMesh<T> dup{{Vec3<T>(0, 0, 0), Vec3<T>(4, 0, 0), Vec3<T>(0, 4, 0), Vec3<T>(0, 0, -1),
                               Vec3<T>(4, 0, -1), Vec3<T>(0, 4, -1)},
                              {{{3, 4, 5}}, {{0, 1, 2}}, {{0, 1, 2}}}};
    const Ray<T> down{Vec3<T>(1, 1, 5), Vec3<T>(0, 0, -1), T(0), std::numeric_limits<T>::infinity()};
    for_each_triangle_method([&](auto method) {
        const auto h = rayproof::intersect(down, dup, method);
        REQUIRE(h.has_value());
        CHECK(h->primitive == 1u);
        CHECK(h->t == T(5));
        CHECK(count_hits(down, dup, method) == 3u);
    });
}

TEMPLATE_TEST_CASE("mesh: invalid indices and non-finite vertices are never hit", "[mesh][invalid]", float, double)
{
    using T = TestType;
    TriangleMesh<T> m{{Vec3<T>(0, 0, 0), Vec3<T>(4, 0, 0), Vec3<T>(0, 4, 0)},
                      {{{0, 1, 99}}, {{7, 1, 2}}, {{0, 1, 2}}, {{0xFFFFFFFFu, 0, 1}}}};
    CHECK_FALSE(rayproof::is_valid(m));
    CHECK_FALSE(rayproof::mesh_triangle(m, 0).has_value());
    CHECK_FALSE(rayproof::mesh_triangle(m, 4).has_value());
    REQUIRE(rayproof::mesh_triangle(m, 2).has_value());
    const Ray<T> r{Vec3<T>(1, 1, 5), Vec3<T>(0, 0, -1), T(0), std::numeric_limits<T>::infinity()};
    for_each_triangle_method([&](auto method) {
        const auto h = rayproof::intersect(r, m, method);
        REQUIRE(h.has_value());
        CHECK(h->primitive == 2u);
        CHECK(count_hits(r, m, method) == 1u);
    });
    m.triangles = {{{0, 1, 2}}};
    CHECK(rayproof::is_valid(m));
    m.vertices.push_back(Vec3<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0));
    m.triangles.push_back({{0, 3, 2}});
    CHECK_FALSE(rayproof::is_valid(m));
    for_each_triangle_method([&](auto method) { CHECK(count_hits(r, m, method) == 1u); });
    const TriangleMesh<T> empty;
    CHECK(rayproof::is_valid(empty));
    CHECK_FALSE(rayproof::occluded(r, empty));
    CHECK(rayproof::is_empty(rayproof::bounding_box(empty)));
}

TEMPLATE_TEST_CASE("mesh: bounding box contains every hit", "[mesh][box]", float, double)
{
    using T = TestType;
    TriangleMesh<T> m = icosahedron<T>();
    m.vertices.push_back(Vec3<T>(std::numeric_limits<T>::infinity(), 0, 0)); // skipped
    const Box<T> b = rayproof::bounding_box(m);
    const T p = T((1 + std::sqrt(5.0)) / 2);
    CHECK(b.lo == Vec3<T>(-p, -p, -p));
    CHECK(b.hi == Vec3<T>(p, p, p));
    Rng rng(rayproof_test::test_seed(), 74);
    for (int k = 0; k < 2000; ++k) {
        // Rays aimed at vertices (box corners are near them): a certified mesh hit implies the
        // robust slab test passes on the bounding box.
        const Vec3<T> target = m.vertices[rng.below(12)] + to_t<T>(rng.in_ball(0.01));
        const Vec3<T> o = to_t<T>(rng.unit_vector() * 10.0);
        const Ray<T> r{o, target - o, T(0), std::numeric_limits<T>::infinity()};
        if (rayproof::occluded(r, m, tmethod::certified))
            CHECK(rayproof::slab_test(rayproof::make_ray_slabs(r), b, rayproof::box_method::robust));
    }
}
