// lib/tests/test_sphere_tree.cpp — the bounding-sphere hierarchy (accel/sphere_tree.hpp): exact
// containment of every node's subtree in its ball, closest hit and any hit equal to brute force
// on the sphereflake (levels 1–4, flake hierarchy and generic build) for random and primary rays,
// invalid rays, the stack bound.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/accel/query.hpp>
#include <rayproof/accel/sphere_tree.hpp>
#include <rayproof/camera.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "test_support.hpp"

using namespace rayproof_test;
using rayproof::SphereTree;
using rayproof::build_sphere_tree;
using rayproof::detail::ExactFloat;

namespace {

// Exactly: the ball (c, R) contains the sphere (s, r) iff R >= r and |c - s|^2 <= (R - r)^2.
template <class T>
bool contains_exactly(const Sphere<T>& ball, const Sphere<T>& s)
{
    if (!(ball.radius >= s.radius)) return false;
    ExactFloat d2;
    for (int a = 0; a < 3; ++a) {
        const ExactFloat x = ExactFloat(double(ball.center[a])) - ExactFloat(double(s.center[a]));
        d2 = d2 + x * x;
    }
    const ExactFloat g = ExactFloat(double(ball.radius)) - ExactFloat(double(s.radius));
    return (g * g - d2).sign() >= 0;
}

// Every primitive of the subtree of `node`.
template <class T>
void subtree_primitives(const SphereTree<T>& t, std::uint32_t node, std::vector<std::uint32_t>& out)
{
    const auto& n = t.nodes[node];
    for (std::uint32_t k = 0; k < n.primitive_count; ++k) out.push_back(t.primitives[n.first_primitive + k]);
    for (std::uint32_t k = 0; k < n.child_count; ++k) subtree_primitives(t, n.first_child + k, out);
}

template <class T>
std::optional<Hit<T>> brute_force(const std::vector<Sphere<T>>& s, const Ray<T>& r)
{
    std::optional<Hit<T>> best;
    for (std::uint32_t i = 0; i < s.size(); ++i) {
        auto h = rayproof::intersect(r, s[i]);
        if (h && (!best || h->t < best->t)) {
            best = h;
            best->primitive = i;
        }
    }
    return best;
}

template <class T>
void check_against_brute_force(const SphereTree<T>& tree, const std::vector<Sphere<T>>& s, const Ray<T>& r)
{
    const auto expected = brute_force(s, r);
    const auto got = rayproof::intersect(r, rayproof::accelerated(tree, s));
    REQUIRE(got.has_value() == expected.has_value());
    if (got) {
        CHECK(got->primitive == expected->primitive);
        CHECK(got->t == expected->t);
    }
    CHECK(rayproof::occluded(r, rayproof::accelerated(tree, s)) == expected.has_value());
}

template <class T>
std::vector<Ray<T>> test_rays(const std::vector<Sphere<T>>& s, Rng& rng, int count)
{
    std::vector<Ray<T>> rays;
    for (int k = 0; k < count; ++k) {
        const Vec3<double> o = rng.in_cube() * 3.0;
        Vec3<double> d;
        if (k % 2 == 0) {
            d = rng.unit_vector(); // random: mostly misses far away
        } else {
            // aimed at a random sphere's centre (hits, often grazing several)
            const Sphere<T>& t = s[rng.below(s.size())];
            d = widen<double>(t.center) - o;
        }
        rays.push_back(ray(Vec3<T>(o), Vec3<T>(d)));
    }
    return rays;
}

} // namespace

TEMPLATE_TEST_CASE("sphere tree: every node's ball contains its subtree exactly", "[sphere_tree]", float, double)
{
    using T = TestType;
    for (int level = 0; level <= 3; ++level) {
        const auto flake = rayproof::make_sphereflake<T>(level);
        for (int generic = 0; generic < 2; ++generic) {
            const SphereTree<T> t = generic ? build_sphere_tree(flake.spheres) : build_sphere_tree(flake);
            INFO("level " << level << " generic " << generic);
            REQUIRE(!t.nodes.empty());
            CHECK(t.stack_bound <= rayproof::sphere_tree_stack_capacity);
            std::vector<std::uint32_t> all;
            subtree_primitives(t, 0, all);
            CHECK(all.size() == flake.spheres.size()); // each primitive once
            for (std::uint32_t node = 0; node < t.nodes.size(); ++node) {
                std::vector<std::uint32_t> prims;
                subtree_primitives(t, node, prims);
                for (std::uint32_t p : prims) REQUIRE(contains_exactly(t.nodes[node].bound, flake.spheres[p]));
            }
        }
    }
}

TEMPLATE_TEST_CASE("sphere tree: the flake hierarchy mirrors the flake", "[sphere_tree]", float, double)
{
    using T = TestType;
    const auto flake = rayproof::make_sphereflake<T>(2);
    const SphereTree<T> t = build_sphere_tree(flake);
    CHECK(t.nodes.size() == 91);
    CHECK(t.nodes[0].child_count == 9);
    CHECK(t.nodes[0].primitive_count == 1);
    CHECK(t.primitives[t.nodes[0].first_primitive] == 0);
    // The root's ball: about twice the root radius (the flake's geometric series), no more.
    CHECK(t.nodes[0].bound.radius <= T(1.01));
    CHECK(t.stack_bound == 17); // 8 pending siblings per level, two levels, plus one
}

TEMPLATE_TEST_CASE("sphere tree: closest hit equals brute force on the sphereflake", "[sphere_tree]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    for (int level = 1; level <= 4; ++level) {
        const auto flake = rayproof::make_sphereflake<T>(level);
        const SphereTree<T> own = build_sphere_tree(flake);
        const SphereTree<T> generic = build_sphere_tree(flake.spheres);
        Rng rng(seed, static_cast<std::uint64_t>(level));
        const int count = level == 4 ? 60 : 200;
        INFO("level " << level);
        for (const Ray<T>& r : test_rays(flake.spheres, rng, count)) {
            check_against_brute_force(own, flake.spheres, r);
            check_against_brute_force(generic, flake.spheres, r);
        }
        // Primary rays of the SPD view (a coarse 8x8 sample of the 512x512 image).
        const rayproof::Camera<T> cam(flake.view);
        for (int j = 0; j < 512; j += 64)
            for (int i = 0; i < 512; i += 64) {
                check_against_brute_force(own, flake.spheres, cam.primary_ray(i + 17, j + 23));
                check_against_brute_force(generic, flake.spheres, cam.primary_ray(i + 31, j + 5));
            }
    }
}

TEMPLATE_TEST_CASE("sphere tree: all hits equal brute force, each primitive once", "[sphere_tree]", float, double)
{
    using T = TestType;
    const auto flake = rayproof::make_sphereflake<T>(2);
    const SphereTree<T> t = build_sphere_tree(flake);
    Rng rng(test_seed(), 9);
    for (const Ray<T>& r : test_rays(flake.spheres, rng, 100)) {
        std::vector<std::uint32_t> got, expected;
        rayproof::all_hits(
            t, r, [&](std::uint32_t i, const Ray<T>& q) { return rayproof::intersect(q, flake.spheres[i]); },
            [&](std::uint32_t i, const Hit<T>&) { got.push_back(i); });
        for (std::uint32_t i = 0; i < flake.spheres.size(); ++i)
            if (rayproof::intersect(r, flake.spheres[i])) expected.push_back(i);
        std::sort(got.begin(), got.end());
        CHECK(got == expected);
    }
}

TEMPLATE_TEST_CASE("sphere tree: invalid rays offer nothing, the visitor sees entered nodes", "[sphere_tree]", float,
                   double)
{
    using T = TestType;
    const auto flake = rayproof::make_sphereflake<T>(1);
    const SphereTree<T> t = build_sphere_tree(flake);
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const Ray<T> bad[] = {ray(v3<T>(nan, 0, 0), v3<T>(1, 0, 0)), ray(v3<T>(-5, 0, 0), v3<T>(inf, 0, 0)),
                          ray(v3<T>(-5, 0, 0), v3<T>(0, 0, 0)), ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0), T(1), T(1)),
                          ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0), T(0), nan)};
    for (Ray<T> r : bad) {
        int offered = 0, visited = 0;
        rayproof::traverse(
            t, r, [&](std::uint32_t, Ray<T>&) { return ++offered, false; },
            [&](const rayproof::SphereTreeVisit<T>&) { ++visited; });
        CHECK(offered == 0);
        CHECK(visited == 0);
    }
    // A ray along -0/+0 components straight through the root: root entered, root sphere offered.
    Ray<T> r = ray(v3<T>(-5, 0, 0), Vec3<T>(T(1), T(-0.0), T(0)));
    int root_entered = 0, offered_root = 0;
    rayproof::traverse(
        t, r, [&](std::uint32_t i, Ray<T>&) { return offered_root += i == 0, false; },
        [&](const rayproof::SphereTreeVisit<T>& v) { root_entered += v.node == 0 && v.entered && v.depth == 0; });
    CHECK(root_entered == 1);
    CHECK(offered_root == 1);
}

TEMPLATE_TEST_CASE("sphere tree: generic build skips invalid spheres, handles huge ones", "[sphere_tree]", float,
                   double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), big = std::numeric_limits<T>::max();
    std::vector<Sphere<T>> s = {sphere(v3<T>(0, 0, 0), T(1)), sphere(v3<T>(nan, 0, 0), T(1)),
                                sphere(v3<T>(4, 0, 0), T(0)), sphere(Vec3<T>(big, big, T(0)), big / 2),
                                sphere(v3<T>(-4, 0, 0), T(1))};
    const SphereTree<T> t = build_sphere_tree(s);
    std::vector<std::uint32_t> all;
    subtree_primitives(t, 0, all);
    CHECK(all.size() == 3);
    // The huge sphere's ball overflows: marked unbounded (always entered), still found.
    const Ray<T> r = ray(v3<T>(0, 0, 0), v3<T>(1, 1, 0));
    const auto h = rayproof::intersect(r, rayproof::accelerated(t, s));
    const auto e = brute_force(s, r);
    REQUIRE(h.has_value() == e.has_value());
    if (h) CHECK(h->primitive == e->primitive);
    CHECK(rayproof::memory_bytes(t) >= t.nodes.size() * sizeof(rayproof::SphereTreeNode<T>));
    CHECK(build_sphere_tree(std::vector<Sphere<T>>{}).nodes.empty());
}
