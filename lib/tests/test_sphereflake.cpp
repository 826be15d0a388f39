// lib/tests/test_sphereflake.cpp — the SPD "balls" sphereflake: counts, preorder subtree ranges,
// tangent children of a third of the radius, the root's nine child directions, containment of
// subtrees in (c_i, 2 r_i), the SPD view, lights and floor.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <rayproof/scene/sphereflake.hpp>

#include "test_support.hpp"

using namespace rayproof_test;
using rayproof::make_sphereflake;
using rayproof::sphereflake_count;

namespace {

using L = long double;

L distance(const Vec3<L>& a, const Vec3<L>& b) { return glm::length(a - b); }

// Absolute slack for comparing distances between rounded centres of magnitude <= 1.
template <class T>
L slack(L scale)
{
    const L eps = std::numeric_limits<T>::epsilon();
    return std::is_same_v<T, double> ? 1e-12L * scale : 8 * eps * (1 + scale);
}

// The children of sphere i: indices in (i, subtree_end[i]) with depth[i] + 1.
template <class T>
std::vector<std::size_t> children(const rayproof::SphereFlake<T>& f, std::size_t i)
{
    std::vector<std::size_t> out;
    for (std::size_t j = i + 1; j < f.subtree_end[i]; ++j)
        if (f.depth[j] == f.depth[i] + 1) out.push_back(j);
    return out;
}

} // namespace

TEMPLATE_TEST_CASE("sphereflake: sphere counts", "[sphereflake]", float, double)
{
    using T = TestType;
    CHECK(sphereflake_count(0) == 1);
    CHECK(sphereflake_count(1) == 10);
    CHECK(sphereflake_count(2) == 91);
    CHECK(sphereflake_count(3) == 820);
    CHECK(sphereflake_count(4) == 7381);
    CHECK(sphereflake_count(5) == 66430);
    const std::size_t expected[] = {1, 10, 91, 820, 7381, 66430};
    for (int n = 0; n <= 5; ++n) {
        const auto f = make_sphereflake<T>(n);
        INFO("size factor " << n);
        CHECK(f.spheres.size() == expected[n]);
        CHECK(f.subtree_end.size() == expected[n]);
        CHECK(f.depth.size() == expected[n]);
    }
}

TEMPLATE_TEST_CASE("sphereflake: invalid size factor throws", "[sphereflake]", float, double)
{
    using T = TestType;
    CHECK_THROWS_AS(make_sphereflake<T>(-1), std::invalid_argument);
    CHECK_THROWS_AS(make_sphereflake<T>(7), std::invalid_argument);
    CHECK_THROWS_AS(make_sphereflake<T>(100), std::invalid_argument);
    CHECK_NOTHROW(make_sphereflake<T>(0));
}

TEMPLATE_TEST_CASE("sphereflake: preorder subtree ranges match depths", "[sphereflake]", float, double)
{
    using T = TestType;
    for (int n = 0; n <= 4; ++n) {
        const auto f = make_sphereflake<T>(n);
        const std::size_t count = f.spheres.size();
        INFO("size factor " << n);
        REQUIRE(f.depth[0] == 0);
        REQUIRE(f.subtree_end[0] == count);
        CHECK(*std::max_element(f.depth.begin(), f.depth.end()) == n);
        bool ok = true;
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t end = f.subtree_end[i];
            const int d = f.depth[i];
            ok = ok && end > i && end <= count;
            ok = ok && end - i == sphereflake_count(n - d);                  // full 9-ary subtree
            ok = ok && (end == count || f.depth[end] <= d);                  // range is maximal
            for (std::size_t j = i + 1; j < end && ok; ++j) ok = f.depth[j] > d; // and inside
            ok = ok && (i == 0 || f.depth[i] >= 1);
            ok = ok && children(f, i).size() == (d < n ? 9u : 0u);
            if (!ok) {
                INFO("sphere " << i << " depth " << d << " subtree_end " << end);
                CHECK(ok);
                break;
            }
        }
        CHECK(ok);
    }
}

TEMPLATE_TEST_CASE("sphereflake: children are tangent with a third of the radius", "[sphereflake]",
                   float, double)
{
    using T = TestType;
    const auto f = make_sphereflake<T>(4);
    CHECK(f.spheres[0].center == Vec3<T>(0, 0, 0));
    CHECK(f.spheres[0].radius == T(0.5));
    int checked = 0;
    for (std::size_t i = 0; i < f.spheres.size(); ++i) {
        const Sphere<T>& p = f.spheres[i];
        for (std::size_t j : children(f, i)) {
            const Sphere<T>& c = f.spheres[j];
            const L rp = p.radius, rc = c.radius;
            const L dist = distance(Vec3<L>(c.center), Vec3<L>(p.center));
            INFO("parent " << i << " child " << j << " dist " << double(dist) << " rp " << double(rp));
            CHECK(std::abs(dist - (rp + rc)) <= slack<T>(rp + rc));
            CHECK(std::abs(rc - rp / 3) <= rp / 3 * std::numeric_limits<T>::epsilon() * 2);
            ++checked;
        }
    }
    CHECK(checked == int(f.spheres.size()) - 1);
}

TEMPLATE_TEST_CASE("sphereflake: the nine children of the root", "[sphereflake]", float, double)
{
    using T = TestType;
    constexpr double pi = 3.14159265358979323846;
    const auto f = make_sphereflake<T>(1);
    REQUIRE(f.spheres.size() == 10);
    std::vector<double> equator, elevated;
    for (std::size_t j = 1; j < 10; ++j) {
        const Vec3<double> c = rayproof::widen<double>(f.spheres[j].center);
        CHECK(f.spheres[j].radius == T(0.5 / 3));
        CHECK(glm::length(c) == Approx(0.5 * 4 / 3).epsilon(1e-6));
        const double az = std::fmod(std::atan2(c.y, c.x) * 180 / pi + 360, 360);
        const double el = std::asin(c.z / glm::length(c)) * 180 / pi;
        if (c.z == 0) equator.push_back(az);
        else {
            CHECK(el == Approx(54.7356).margin(1e-4));
            CHECK(el == Approx(std::asin(2 / std::sqrt(6.0)) * 180 / pi).margin(1e-5));
            elevated.push_back(az);
        }
    }
    std::sort(equator.begin(), equator.end());
    std::sort(elevated.begin(), elevated.end());
    REQUIRE(equator.size() == 6);
    REQUIRE(elevated.size() == 3);
    const double eq_expected[] = {15, 75, 135, 195, 255, 315};
    const double el_expected[] = {45, 165, 285};
    for (int k = 0; k < 6; ++k) CHECK(equator[k] == Approx(eq_expected[k]).margin(1e-4));
    for (int k = 0; k < 3; ++k) CHECK(elevated[k] == Approx(el_expected[k]).margin(1e-4));
}

TEMPLATE_TEST_CASE("sphereflake: every subtree lies in the ball of twice its radius", "[sphereflake]",
                   float, double)
{
    using T = TestType;
    const auto f = make_sphereflake<T>(4);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < f.spheres.size(); ++i) {
        const Vec3<L> ci(f.spheres[i].center);
        const L ri = f.spheres[i].radius;
        L worst = 0;
        for (std::size_t j = i; j < f.subtree_end[i]; ++j) {
            const L reach = distance(Vec3<L>(f.spheres[j].center), ci) + L(f.spheres[j].radius);
            worst = std::max(worst, reach - 2 * ri);
            ++pairs;
        }
        INFO("sphere " << i << " radius " << double(ri) << " excess " << double(worst));
        CHECK(worst <= slack<T>(2 * ri));
    }
    CHECK(pairs > 20000);
    // The whole flake lies in the ball of radius 1 about the origin, and reaches beyond 5/6
    // (a child reaches 4r/3 + r/3 = 5/6 at r = 1/2).
    L reach = 0;
    for (const auto& s : f.spheres) reach = std::max(reach, glm::length(Vec3<L>(s.center)) + L(s.radius));
    CHECK(double(reach) <= 1.0 + 1e-6);
    CHECK(double(reach) >= 5.0 / 6);
}

TEMPLATE_TEST_CASE("sphereflake: SPD view, lights and floor", "[sphereflake]", float, double)
{
    using T = TestType;
    const auto f = make_sphereflake<T>(2);
    CHECK(f.view.from == Vec3<double>(2.1, 1.3, 1.7));
    CHECK(f.view.at == Vec3<double>(0, 0, 0));
    CHECK(f.view.up == Vec3<double>(0, 0, 1));
    CHECK(f.view.angle_deg == 45);
    CHECK(f.view.hither == 0.01);
    CHECK(f.view.width == 512);
    CHECK(f.view.height == 512);
    CHECK(f.lights[0] == Vec3<T>(4, 3, 2));
    CHECK(f.lights[1] == Vec3<T>(1, -4, 4));
    CHECK(f.lights[2] == Vec3<T>(-3, 1, 5));
    for (const auto& p : f.floor) {
        CHECK(p.z == T(-0.5));
        CHECK(std::abs(p.x) == T(12));
        CHECK(std::abs(p.y) == T(12));
    }
    // The four corners are distinct and in order around the square.
    for (int k = 0; k < 4; ++k) {
        const Vec3<T> e = f.floor[(k + 1) % 4] - f.floor[k];
        CHECK(glm::length(rayproof::widen<double>(e)) == Approx(24));
    }
    // The centre pixel of the view sees the flake (a sanity check of the whole scene).
    const rayproof::Camera<T> cam(f.view);
    const auto r = cam.primary_ray(255, 255);
    bool any = false;
    for (const auto& s : f.spheres) any = any || rayproof::occluded(r, s);
    CHECK(any);
}
