// tools/meshio/tests/test_triangulate.cpp — triangulate_polygon: triangles as they are, fans of
// strictly convex polygons, ear clipping of the others (non-convex, straight vertices), merged
// repeats, orientation kept, every projection plane, random star-shaped polygons.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "meshio_test_support.hpp"

using namespace meshio_test;
using rayproof::meshio::Triangulation;
using rayproof::meshio::triangulate_polygon;
using Tris = std::vector<std::array<std::uint32_t, 3>>;

namespace {

// Signed area of a 2D polygon given in the xy plane (shoelace).
double area_xy(const std::vector<Vec3<double>>& v, const std::vector<std::uint32_t>& p)
{
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& u = v[p[i]];
        const auto& w = v[p[(i + 1) % p.size()]];
        a += u.x * w.y - w.x * u.y;
    }
    return a / 2;
}

double tri_area_xy(const std::vector<Vec3<double>>& v, const std::array<std::uint32_t, 3>& t)
{
    const auto &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
}

Tris run(const std::vector<Vec3<double>>& v, const std::vector<std::uint32_t>& p, Triangulation expected)
{
    Tris out;
    CHECK(triangulate_polygon(v, p.data(), p.size(), out) == expected);
    return out;
}

// The triangulation of a simple polygon: n - 2 triangles, each with the polygon's orientation
// and positive area, areas summing to the polygon's.
void check_covers(const std::vector<Vec3<double>>& v, const std::vector<std::uint32_t>& p, const Tris& t)
{
    REQUIRE(t.size() == p.size() - 2);
    const double total = area_xy(v, p);
    double sum = 0;
    for (const auto& tri : t) {
        const double a = tri_area_xy(v, tri);
        CHECK(a * total > 0); // same orientation, non-degenerate
        sum += a;
    }
    CHECK(sum == Approx(total).epsilon(1e-12));
}

} // namespace

TEST_CASE("triangulate: a triangle is copied, repeated indices and all", "[meshio]")
{
    const std::vector<Vec3<double>> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK(run(v, {2, 0, 1}, Triangulation::as_is) == Tris{{2, 0, 1}});
    CHECK(run(v, {1, 1, 0}, Triangulation::as_is) == Tris{{1, 1, 0}});
}

TEST_CASE("triangulate: strictly convex polygons are fanned from their first vertex", "[meshio]")
{
    const std::vector<Vec3<double>> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-0.5, 0.5, 0}};
    CHECK(run(v, {0, 1, 2, 3}, Triangulation::fan) == Tris{{0, 1, 2}, {0, 2, 3}});
    CHECK(run(v, {3, 2, 1, 0}, Triangulation::fan) == Tris{{3, 2, 1}, {3, 1, 0}}); // clockwise: kept
    CHECK(run(v, {0, 1, 2, 3, 4}, Triangulation::fan) == Tris{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
}

TEST_CASE("triangulate: consecutive repeats are merged first", "[meshio]")
{
    const std::vector<Vec3<double>> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    CHECK(run(v, {0, 1, 2, 2}, Triangulation::fan) == Tris{{0, 1, 2}});
    CHECK(run(v, {0, 0, 1, 2, 3, 0}, Triangulation::fan) == Tris{{0, 1, 2}, {0, 2, 3}});
    // Fewer than three distinct corners: the fan of the original indices, all degenerate.
    CHECK(run(v, {0, 1, 1, 0}, Triangulation::fallback_fan) == Tris{{0, 1, 1}, {0, 1, 0}});
    CHECK(run(v, {2, 2, 2, 2}, Triangulation::fallback_fan).size() == 2);
}

TEST_CASE("triangulate: non-convex polygons are ear-clipped", "[meshio]")
{
    // An L (reflex vertex 3) in both orientations, and a comb.
    const std::vector<Vec3<double>> L = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    check_covers(L, {0, 1, 2, 3, 4, 5}, run(L, {0, 1, 2, 3, 4, 5}, Triangulation::ear_clipping));
    check_covers(L, {5, 4, 3, 2, 1, 0}, run(L, {5, 4, 3, 2, 1, 0}, Triangulation::ear_clipping));
    // The fan from vertex 4 would cover the notch; ear clipping never does.
    check_covers(L, {4, 5, 0, 1, 2, 3}, run(L, {4, 5, 0, 1, 2, 3}, Triangulation::ear_clipping));

    std::vector<Vec3<double>> comb;
    const int teeth = 200;
    for (int i = 0; i <= teeth; ++i) comb.push_back({double(i), i % 2 == 0 ? 0.0 : 1.0, 0});
    comb.push_back({double(teeth), 3, 0});
    comb.push_back({0, 3, 0});
    std::vector<std::uint32_t> idx(comb.size());
    std::iota(idx.begin(), idx.end(), 0u);
    std::reverse(idx.begin(), idx.end()); // counter-clockwise: bottom zigzag left to right is clockwise
    check_covers(comb, idx, run(comb, idx, Triangulation::ear_clipping));
}

TEST_CASE("triangulate: convex polygons with straight vertices get no zero-area triangle", "[meshio]")
{
    // A square with its edge midpoints: the fan from a midpoint would make a zero-area triangle.
    const std::vector<Vec3<double>> v = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0},
                                         {1, 2, 0}, {0, 2, 0}, {0, 1, 0}};
    const std::vector<std::uint32_t> p = {1, 2, 3, 4, 5, 6, 7, 0};
    check_covers(v, p, run(v, p, Triangulation::ear_clipping));
}

TEST_CASE("triangulate: every projection plane, tilted polygons", "[meshio]")
{
    // The L in the yz, xz and xy planes (through a rotation of coordinates), slightly tilted.
    const double L2[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    for (int axis = 0; axis < 3; ++axis) {
        CAPTURE(axis);
        std::vector<Vec3<double>> v;
        for (const auto& q : L2) {
            Vec3<double> p;
            p[(axis + 1) % 3] = q[0];
            p[(axis + 2) % 3] = q[1];
            p[axis] = 0.01 * q[0] + 0.02 * q[1]; // a plane most nearly perpendicular to the axis
            v.push_back(p);
        }
        Tris out;
        const std::vector<std::uint32_t> p = {0, 1, 2, 3, 4, 5};
        CHECK(triangulate_polygon(v, p.data(), p.size(), out) == Triangulation::ear_clipping);
        REQUIRE(out.size() == 4);
        // Orientation kept: every triangle's normal has the sign of the polygon's on the axis.
        for (const auto& t : out) {
            const Vec3<double> n = glm::cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
            CHECK(n[axis] > 0);
        }
    }
}

TEST_CASE("triangulate: random star-shaped polygons are covered exactly once", "[meshio]")
{
    std::mt19937_64 rng(20261214);
    std::uniform_real_distribution<double> radius(0.2, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 4 + trial % 40;
        std::vector<Vec3<double>> v;
        for (int i = 0; i < n; ++i) {
            const double a = 2 * 3.14159265358979323846 * i / n;
            const double r = radius(rng);
            v.push_back({r * std::cos(a), r * std::sin(a), 0});
        }
        std::vector<std::uint32_t> p(static_cast<std::size_t>(n));
        std::iota(p.begin(), p.end(), 0u);
        if (trial % 2) std::reverse(p.begin(), p.end());
        Tris out;
        const Triangulation how = triangulate_polygon(v, p.data(), p.size(), out);
        CHECK((how == Triangulation::fan || how == Triangulation::ear_clipping));
        check_covers(v, p, out);
    }
}

TEST_CASE("triangulate: degenerate and self-intersecting polygons still give n - 2 triangles", "[meshio]")
{
    const std::vector<Vec3<double>> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    CHECK(run(line, {0, 1, 2, 3}, Triangulation::fallback_fan).size() == 2);
    // A bow tie: zero signed area, so no orientation to clip by.
    const std::vector<Vec3<double>> bow = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK(run(bow, {0, 1, 2, 3}, Triangulation::fallback_fan).size() == 2);
    // A pentagram winds twice: not convex; whatever ears exist, five vertices give 3 triangles.
    std::vector<Vec3<double>> star;
    for (int i = 0; i < 5; ++i) {
        const double a = 2 * 3.14159265358979323846 * (2 * i % 5) / 5;
        star.push_back({std::cos(a), std::sin(a), 0});
    }
    Tris out;
    const std::vector<std::uint32_t> p = {0, 1, 2, 3, 4};
    CHECK(triangulate_polygon(star, p.data(), p.size(), out) != Triangulation::fan);
    CHECK(out.size() == 3);
}
