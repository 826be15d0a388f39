// lib/tests/test_icosphere.cpp — the geodesic icosphere: counts, closedness (every edge used
// exactly twice, in opposite directions), outward counter-clockwise triangles, shared vertices,
// distance of every vertex from the sphere, argument checks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/scene/icosphere.hpp>

using rayproof::make_icosphere;
using rayproof::TriangleMesh;
using rayproof::Vec3;

namespace {

using L = long double;

// Directed-edge multiplicities of a mesh.
template <class T>
std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed_edges(const TriangleMesh<T>& m)
{
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> e;
    for (const auto& t : m.triangles)
        for (int i = 0; i < 3; ++i) ++e[{t[i], t[(i + 1) % 3]}];
    return e;
}

template <class T>
Vec3<L> to_l(const Vec3<T>& v)
{
    return Vec3<L>(static_cast<L>(v.x), static_cast<L>(v.y), static_cast<L>(v.z));
}

// Centres and radii exercised: the origin, an off-centre small sphere, a large far one.
template <class T>
struct Placement {
    Vec3<T> center;
    T radius;
};

template <class T>
std::vector<Placement<T>> placements()
{
    return {{Vec3<T>(0, 0, 0), T(1)}, {Vec3<T>(T(0.25), T(-3), T(7.5)), T(0.125)},
            {Vec3<T>(T(-1000), T(250), T(4096)), T(333.5)}};
}

} // namespace

TEST_CASE("icosphere: vertex and triangle counts are 10*4^k + 2 and 20*4^k", "[icosphere]")
{
    for (int k = 0; k <= 5; ++k) {
        CAPTURE(k);
        const auto m = make_icosphere<double>(k, {0, 0, 0}, 1.0);
        const std::size_t p = std::size_t{1} << (2 * k);
        CHECK(m.vertices.size() == 10 * p + 2);
        CHECK(m.triangles.size() == 20 * p);
        CHECK(rayproof::icosphere_vertex_count(k) == m.vertices.size());
        CHECK(rayproof::icosphere_triangle_count(k) == m.triangles.size());
    }
    CHECK(make_icosphere<float>(1, {0, 0, 0}, 1.0f).triangles.size() == 80); // the sphereflake's
}

TEMPLATE_TEST_CASE("icosphere: closed, every edge used exactly twice in opposite directions",
                   "[icosphere]", float, double)
{
    using T = TestType;
    for (int k = 0; k <= 4; ++k) {
        CAPTURE(k);
        const auto m = make_icosphere<T>(k, {T(1), T(2), T(3)}, T(0.5));
        const auto e = directed_edges(m);
        // Euler: V - E + F = 2 for a sphere; E = 3F/2.
        CHECK(e.size() == 3 * m.triangles.size());
        CHECK(m.vertices.size() - e.size() / 2 + m.triangles.size() == 2);
        bool all_once = true, all_opposite = true;
        for (const auto& [edge, count] : e) {
            all_once = all_once && count == 1;
            const auto it = e.find({edge.second, edge.first});
            all_opposite = all_opposite && it != e.end() && it->second == 1;
        }
        CHECK(all_once);
        CHECK(all_opposite);
        // No triangle repeats a vertex; indices in range.
        bool indices_ok = true;
        for (const auto& t : m.triangles)
            indices_ok = indices_ok && t[0] != t[1] && t[1] != t[2] && t[0] != t[2] &&
                         t[0] < m.vertices.size() && t[1] < m.vertices.size() && t[2] < m.vertices.size();
        CHECK(indices_ok);
    }
}

TEMPLATE_TEST_CASE("icosphere: triangles are counter-clockwise seen from outside", "[icosphere]", float, double)
{
    using T = TestType;
    for (const auto& pl : placements<T>()) {
        for (int k = 0; k <= 3; ++k) {
            CAPTURE(k, pl.radius);
            const auto m = make_icosphere<T>(k, pl.center, pl.radius);
            const Vec3<L> c = to_l(pl.center);
            L min_cos = 1;
            L volume6 = 0; // six times the signed volume, about the centre
            for (const auto& t : m.triangles) {
                const Vec3<L> p0 = to_l(m.vertices[t[0]]) - c, p1 = to_l(m.vertices[t[1]]) - c,
                              p2 = to_l(m.vertices[t[2]]) - c;
                const Vec3<L> n = glm::cross(p1 - p0, p2 - p0);
                const Vec3<L> centroid = (p0 + p1 + p2) / L(3);
                min_cos = std::min(min_cos, glm::dot(n, centroid) / (glm::length(n) * glm::length(centroid)));
                volume6 += glm::dot(p0, glm::cross(p1, p2));
            }
            // The face normal and the direction to the face centre are almost parallel.
            CHECK(min_cos > L(0.9));
            // Positive volume, below that of the sphere, approaching it.
            const L pi = 3.14159265358979323846264338327950288L;
            const L r = pl.radius;
            CHECK(volume6 / 6 > 0);
            CHECK(volume6 / 6 < L(4) / 3 * pi * r * r * r);
            if (k == 3) CHECK(volume6 / 6 > L(0.98) * L(4) / 3 * pi * r * r * r);
        }
    }
}

TEMPLATE_TEST_CASE("icosphere: every vertex lies on the sphere within the rounding bound", "[icosphere]",
                   float, double)
{
    using T = TestType;
    for (const auto& pl : placements<T>()) {
        for (int k = 0; k <= 4; ++k) {
            CAPTURE(k, pl.radius);
            const auto m = make_icosphere<T>(k, pl.center, pl.radius);
            const Vec3<L> c = to_l(pl.center);
            const L r = pl.radius;
            // Rounding each coordinate of c + r·u to T moves the point by at most
            // sqrt(3)·u_T·max|coordinate| <= sqrt(3)·u_T·(|c|_inf + r); the double computation adds
            // a few double ulps of (|c| + r) (normalisation of the unit vertices: <= 4 ulps of 1).
            const L cmax = std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)});
            const L bound = std::sqrt(L(3)) * rayproof::detail::unit_roundoff<T>() * (cmax + r) +
                            8 * rayproof::detail::unit_roundoff<double>() * (glm::length(c) + r);
            L worst = 0;
            for (const auto& v : m.vertices) worst = std::max(worst, std::fabs(glm::length(to_l(v) - c) - r));
            CAPTURE(worst, bound);
            CHECK(worst <= bound);
        }
    }
}

TEST_CASE("icosphere: vertices are shared, not duplicated", "[icosphere]")
{
    for (int k = 0; k <= 3; ++k) {
        const auto m = make_icosphere<double>(k, {0, 0, 0}, 1.0);
        std::set<std::tuple<double, double, double>> distinct;
        for (const auto& v : m.vertices) distinct.insert({v.x, v.y, v.z});
        CHECK(distinct.size() == m.vertices.size());
    }
}

TEST_CASE("icosphere: float and double meshes share the topology; float is double rounded", "[icosphere]")
{
    const auto d = make_icosphere<double>(2, {0.1, 0.2, 0.3}, 0.7);
    const auto f = make_icosphere<float>(2, {0.1f, 0.2f, 0.3f}, 0.7f);
    REQUIRE(d.triangles == f.triangles);
    REQUIRE(d.vertices.size() == f.vertices.size());
    // The float mesh is computed from the float centre and radius, in double, rounded once.
    const auto d_of_f = make_icosphere<double>(2, {double(0.1f), double(0.2f), double(0.3f)}, double(0.7f));
    bool rounded_once = true;
    for (std::size_t i = 0; i < f.vertices.size(); ++i)
        rounded_once = rounded_once && f.vertices[i].x == static_cast<float>(d_of_f.vertices[i].x) &&
                       f.vertices[i].y == static_cast<float>(d_of_f.vertices[i].y) &&
                       f.vertices[i].z == static_cast<float>(d_of_f.vertices[i].z);
    CHECK(rounded_once);
}

TEST_CASE("icosphere: invalid arguments throw std::invalid_argument", "[icosphere]")
{
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(make_icosphere<double>(-1, {0, 0, 0}, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<double>(rayproof::icosphere_max_subdivisions + 1, {0, 0, 0}, 1.0),
                    std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<double>(1, {0, 0, 0}, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<double>(1, {0, 0, 0}, -1.0), std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<double>(1, {0, 0, 0}, inf), std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<double>(1, {0, 0, 0}, nan), std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<double>(1, {nan, 0, 0}, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(make_icosphere<float>(1, {0, std::numeric_limits<float>::infinity(), 0}, 1.0f),
                    std::invalid_argument);
}
