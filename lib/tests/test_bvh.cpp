// lib/tests/test_bvh.cpp — the BVH (bvh/*.hpp, accel/mesh.hpp): closest / any / all hits equal
// brute force for spheres and triangle meshes, both build qualities, 1 and 2 threads (identical
// trees); the visitor sees every node tested; no false misses against the exact segment–box
// answer for rays through box corners, along faces, with ±0, denormal and huge components;
// invalid rays offer nothing; the sweep SAH is no worse than the binned one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <rayproof/accel/mesh.hpp>
#include <rayproof/accel/query.hpp>
#include <rayproof/box/intersect.hpp>
#include <rayproof/bvh/build.hpp>
#include <rayproof/bvh/primitives.hpp>
#include <rayproof/bvh/traverse.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/mesh/intersect.hpp>
#include <rayproof/scene/icosphere.hpp>
#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "test_bvh_support.hpp"
#include "test_support.hpp"

using namespace rayproof;
using namespace rayproof_bvh_test;
using rayproof_test::Rng;
using rayproof_test::test_seed;

namespace {

constexpr BvhQuality qualities[] = {BvhQuality::binned, BvhQuality::sweep};

template <class T>
bool same_tree(const Bvh<T>& a, const Bvh<T>& b)
{
    if (a.nodes.size() != b.nodes.size() || a.primitives != b.primitives || a.depth != b.depth) return false;
    return a.nodes.empty() || std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode<T>)) == 0;
}

/// Builds with every quality and 1 and 2 threads, checks that the thread count changes nothing,
/// and calls f(bvh, label) for each quality.
template <class T, class F>
void for_each_build(const std::vector<Box<T>>& boxes, F&& f)
{
    for (BvhQuality q : qualities) {
        BvhBuildOptions o;
        o.quality = q;
        const Bvh<T> one = build_bvh(boxes, o);
        o.threads = 2;
        const Bvh<T> two = build_bvh(boxes, o);
        INFO("quality " << (q == BvhQuality::sweep ? "sweep" : "binned"));
        REQUIRE(same_tree(one, two));
        REQUIRE(one.depth <= bvh_max_depth);
        f(one);
    }
}

/// Every stored primitive once, each leaf within its parent, every box the union below it.
template <class T>
void check_structure(const Bvh<T>& bvh, const std::vector<Box<T>>& boxes)
{
    std::size_t valid = 0;
    for (const Box<T>& b : boxes) valid += is_empty(b) ? 0 : 1;
    REQUIRE(bvh.primitives.size() == valid);
    std::vector<std::uint32_t> sorted = bvh.primitives;
    std::sort(sorted.begin(), sorted.end());
    REQUIRE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    for (std::uint32_t p : sorted) REQUIRE(!is_empty(boxes[p]));
    for (const BvhNode<T>& n : bvh.nodes) {
        Box<T> u;
        if (n.is_leaf()) {
            for (std::uint32_t k = n.index; k < n.index + n.count; ++k) {
                const Box<T>& b = boxes[bvh.primitives[k]];
                u.lo = glm::min(u.lo, b.lo);
                u.hi = glm::max(u.hi, b.hi);
            }
        } else {
            REQUIRE(n.index + 1 < bvh.nodes.size());
            for (std::uint32_t c : {n.index, n.index + 1}) {
                const Box<T> b = bvh.nodes[c].box();
                u.lo = glm::min(u.lo, b.lo);
                u.hi = glm::max(u.hi, b.hi);
            }
        }
        REQUIRE(u.lo == n.box().lo);
        REQUIRE(u.hi == n.box().hi);
    }
}

template <class T>
void require_conservative(const Bvh<T>& bvh, const std::vector<Box<T>>& boxes, const Ray<T>& ray)
{
    const std::vector<std::uint32_t> got = offered(bvh, ray);
    REQUIRE(std::adjacent_find(got.begin(), got.end()) == got.end()); // offered at most once
    for (std::size_t i = 0; i < boxes.size(); ++i)
        if (exact_meets(ray, boxes[i])) {
            INFO("primitive " << i << " box " << rayproof_test::str(boxes[i].lo) << " "
                              << rayproof_test::str(boxes[i].hi) << " ray o=" << rayproof_test::str(ray.origin)
                              << " d=" << rayproof_test::str(ray.direction) << " t=[" << ray.t_min << ", "
                              << ray.t_max << "]");
            REQUIRE(std::binary_search(got.begin(), got.end(), static_cast<std::uint32_t>(i)));
        }
}

/// Closest, any and all hits over the BVH against brute force, spheres, certified method.
template <class T>
void check_spheres(const std::vector<Sphere<T>>& spheres, Rng& rng, int rays, double extent, bool exact_ties = false)
{
    const std::vector<Box<T>> boxes = primitive_boxes(spheres);
    for_each_build(boxes, [&](const Bvh<T>& bvh) {
        check_structure(bvh, boxes);
        for (int k = 0; k < rays; ++k) {
            Ray<T> ray = random_ray<T>(rng, extent);
            if (!spheres.empty() && rng.coin()) { // aimed at a sphere's centre
                const Sphere<T>& s = spheres[rng.below(spheres.size())];
                ray.direction = s.center - ray.origin;
                if (ray.direction == Vec3<T>(0)) ray.direction = Vec3<T>(1, 0, 0);
            }
            if (rng.below(4) == 0) ray.t_max = T(rng.uniform(0.5, 20));
            const auto got = intersect(ray, accelerated(bvh, spheres), sphere_method::geometric);
            const auto want = brute_closest(ray, spheres, sphere_method::geometric);
            if (exact_ties)
                require_same_or_tie(got, want);
            else
                require_same(got, want);
            const auto m = sphere_method::certified;
            const std::optional<Hit<T>> expect = brute_closest(ray, spheres, m);
            require_same_or_tie(intersect(ray, accelerated(bvh, spheres), m), expect);
            REQUIRE(occluded(ray, accelerated(bvh, spheres), m) == expect.has_value());
            std::set<std::uint32_t> all;
            all_hits(
                bvh, ray, [&](std::uint32_t i, const Ray<T>& r) { return intersect(r, spheres[i], m); },
                [&](std::uint32_t i, const Hit<T>&) { REQUIRE(all.insert(i).second); });
            std::set<std::uint32_t> brute;
            for (std::size_t i = 0; i < spheres.size(); ++i)
                if (intersect(ray, spheres[i], m)) brute.insert(static_cast<std::uint32_t>(i));
            REQUIRE(all == brute);
        }
    });
}

/// The same for a triangle mesh, through accel/mesh.hpp, for three triangle methods.
template <class T>
void check_mesh(const TriangleMesh<T>& mesh, Rng& rng, int rays, double extent)
{
    const std::vector<Box<T>> boxes = primitive_boxes(mesh);
    for_each_build(boxes, [&](const Bvh<T>& bvh) {
        check_structure(bvh, boxes);
        const auto acc = accelerated(bvh, mesh);
        for (int k = 0; k < rays; ++k) {
            Ray<T> ray = random_ray<T>(rng, extent);
            if (!mesh.vertices.empty() && rng.coin()) { // exactly through a vertex
                const Vec3<T>& v = mesh.vertices[rng.below(mesh.vertices.size())];
                if (v != ray.origin && v == v) ray.direction = v - ray.origin;
            }
            require_same_or_tie(intersect(ray, acc, triangle_method::watertight),
                                intersect(ray, mesh, triangle_method::watertight));
            require_same_or_tie(intersect(ray, acc, triangle_method::certified),
                                intersect(ray, mesh, triangle_method::certified));
            require_same_or_tie(intersect(ray, acc, triangle_method::moller_trumbore),
                                intersect(ray, mesh, triangle_method::moller_trumbore));
            require_same_or_tie(intersect(ray, acc), intersect(ray, mesh));
            REQUIRE(occluded(ray, acc, triangle_method::watertight) ==
                    occluded(ray, mesh, triangle_method::watertight));
            REQUIRE(occluded(ray, acc, triangle_method::certified) == occluded(ray, mesh, triangle_method::certified));
            std::set<std::uint32_t> all, brute;
            all_hits(
                bvh, ray,
                [&](std::uint32_t i, const Ray<T>& r) -> std::optional<Hit<T>> {
                    const auto t = mesh_triangle(mesh, i);
                    return t ? intersect(r, *t, triangle_method::watertight) : std::nullopt;
                },
                [&](std::uint32_t i, const Hit<T>&) { all.insert(i); });
            for_each_hit(ray, mesh, triangle_method::watertight,
                         [&](std::uint32_t i, const Hit<T>&) { brute.insert(i); });
            REQUIRE(all == brute);
        }
    });
}

} // namespace

TEMPLATE_TEST_CASE("bvh: closest, any and all hits equal brute force on random spheres", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 501);
    CAPTURE(test_seed());
    for (int n : {0, 1, 2, 7, 300}) {
        CAPTURE(n);
        check_spheres(random_spheres<T>(rng, n), rng, 150, 15);
    }
}

TEMPLATE_TEST_CASE("bvh: sphereflake spheres equal brute force", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 502);
    CAPTURE(test_seed());
    const SphereFlake<T> f = make_sphereflake<T>(3);
    check_spheres(f.spheres, rng, 200, 2);
}

TEMPLATE_TEST_CASE("bvh: coincident spheres and spheres at one point, ties to the lowest index", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 503);
    CAPTURE(test_seed());
    std::vector<Sphere<T>> same(40, Sphere<T>{Vec3<T>(1, 2, 3), T(0.5)});
    check_spheres(same, rng, 100, 4, true);
    std::vector<Sphere<T>> nested;
    for (int i = 0; i < 40; ++i) nested.push_back({Vec3<T>(1, 2, 3), T(0.05) * T(1 + i % 10)});
    nested.push_back({Vec3<T>(1, 2, 3), T(-1)});                                      // invalid
    nested.push_back({Vec3<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0), T(1)});       // invalid
    nested.push_back({Vec3<T>(0, std::numeric_limits<T>::infinity(), 0), T(1)});        // invalid
    check_spheres(nested, rng, 100, 4, true);
}

TEMPLATE_TEST_CASE("bvh: triangle meshes equal brute force", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 504);
    CAPTURE(test_seed());
    check_mesh(make_icosphere<T>(3, Vec3<T>(0.25, -0.5, 1), T(2)), rng, 150, 4);
    check_mesh(flake_mesh<T>(2), rng, 150, 2);
    check_mesh(TriangleMesh<T>{}, rng, 10, 2);
    check_mesh(TriangleMesh<T>{{Vec3<T>(0, 0, 0), Vec3<T>(1, 0, 0), Vec3<T>(0, 1, 0)}, {{{0, 1, 2}}}}, rng, 50, 2);
}

TEMPLATE_TEST_CASE("bvh: coincident, degenerate and invalid triangles equal brute force", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 505);
    CAPTURE(test_seed());
    TriangleMesh<T> m = make_icosphere<T>(1, Vec3<T>(0, 0, 0), T(1));
    const std::size_t faces = m.triangles.size();
    for (int copy = 0; copy < 3; ++copy) // every face three more times: exact ties
        for (std::size_t i = 0; i < faces; ++i) m.triangles.push_back(m.triangles[i]);
    for (std::uint32_t i = 0; i < 30; ++i) m.triangles.push_back({i, i, (i + 1) % 42}); // zero area
    m.vertices.push_back(Vec3<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0));
    const auto nan = static_cast<std::uint32_t>(m.vertices.size() - 1);
    m.triangles.push_back({0, 1, nan});  // non-finite vertex
    m.triangles.push_back({0, 1, 9999}); // out of range
    check_mesh(m, rng, 200, 3);
    // All triangles at one point.
    TriangleMesh<T> point{{Vec3<T>(0.5, 0.5, 0.5)}, std::vector<std::array<std::uint32_t, 3>>(50, {0, 0, 0})};
    check_mesh(point, rng, 50, 2);
}

TEMPLATE_TEST_CASE("bvh: the visitor sees every node tested", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 506);
    CAPTURE(test_seed());
    const std::vector<Sphere<T>> spheres = random_spheres<T>(rng, 500);
    const std::vector<Box<T>> boxes = primitive_boxes(spheres);
    for_each_build(boxes, [&](const Bvh<T>& bvh) {
        for (int k = 0; k < 100; ++k) {
            Ray<T> ray = random_ray<T>(rng, 15);
            // Reference: a node is entered iff the robust slab test of it and of every ancestor
            // passes (t_max is never lowered here); a tested node is a child of an entered one.
            std::vector<int> entered(bvh.nodes.size(), 0), tested(bvh.nodes.size(), 0);
            const RaySlabs<T> slabs = make_ray_slabs(ray);
            std::vector<std::uint32_t> todo{0};
            tested[0] = 1;
            while (!todo.empty()) {
                const std::uint32_t n = todo.back();
                todo.pop_back();
                if (!slab_test(slabs, bvh.nodes[n].box(), box_method::robust)) continue;
                entered[n] = 1;
                if (!bvh.nodes[n].is_leaf())
                    for (std::uint32_t c : {bvh.nodes[n].index, bvh.nodes[n].index + 1}) {
                        tested[c] = 1;
                        todo.push_back(c);
                    }
            }
            std::vector<int> seen(bvh.nodes.size(), 0);
            std::size_t leaves_offered = 0;
            Ray<T> r = ray;
            traverse(
                bvh, r,
                [&](std::uint32_t, Ray<T>&) {
                    ++leaves_offered;
                    return false;
                },
                [&](const BvhVisit<T>& v) {
                    REQUIRE(v.node < bvh.nodes.size());
                    REQUIRE(seen[v.node] == 0); // one event per node
                    seen[v.node] = v.entered ? 2 : 1;
                    REQUIRE(v.leaf == bvh.nodes[v.node].is_leaf());
                    REQUIRE(v.box.lo == bvh.nodes[v.node].box().lo);
                });
            for (std::size_t n = 0; n < bvh.nodes.size(); ++n) {
                CAPTURE(n);
                REQUIRE((seen[n] != 0) == (tested[n] != 0));
                REQUIRE((seen[n] == 2) == (entered[n] != 0));
            }
            (void)leaves_offered;
        }
    });
}

TEMPLATE_TEST_CASE("bvh: no false misses through box corners, edges and faces, with zero components", "[bvh]",
                   float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 507);
    CAPTURE(test_seed());
    // Boxes on a small integer lattice (touching and shared faces), rays aimed exactly at a corner,
    // an edge or a face point of one of them, with forced +0 / -0 components.
    std::vector<Box<T>> boxes;
    for (int i = 0; i < 120; ++i) {
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            const int x = rng.integer(-4, 4), w = rng.integer(0, 2);
            b.lo[a] = T(x);
            b.hi[a] = T(x + w);
        }
        boxes.push_back(b);
    }
    boxes.push_back(Box<T>{}); // empty
    for_each_build(boxes, [&](const Bvh<T>& bvh) {
        for (int k = 0; k < 400; ++k) {
            const Box<T>& b = boxes[rng.below(boxes.size() - 1)];
            Vec3<T> target;
            for (int a = 0; a < 3; ++a) {
                const int sel = rng.integer(0, 2);
                target[a] = sel == 0 ? b.lo[a] : sel == 1 ? b.hi[a] : (b.lo[a] + b.hi[a]) / T(2);
            }
            Vec3<T> d(T(rng.integer(-3, 3)), T(rng.integer(-3, 3)), T(rng.integer(-3, 3)));
            for (int a = 0; a < 3; ++a)
                if (d[a] == T(0) && rng.coin()) d[a] = T(-0.0);
            if (d.x == 0 && d.y == 0 && d.z == 0) d.x = T(1);
            const T t = T(rng.integer(1, 4));
            Ray<T> ray{target - t * d, d, T(0), std::numeric_limits<T>::infinity()};
            const int end = rng.integer(0, 3); // segment ending exactly at the target, or starting there
            if (end == 1) ray.t_max = t;
            if (end == 2) ray.t_min = t;
            if (end == 3) ray.t_min = -std::numeric_limits<T>::infinity();
            require_conservative(bvh, boxes, ray);
        }
    });
}

TEMPLATE_TEST_CASE("bvh: no false misses for denormal, tiny, huge and mixed direction components", "[bvh]", float,
                   double)
{
    using T = TestType;
    Rng rng(test_seed(), 508);
    CAPTURE(test_seed());
    const T denorm = std::numeric_limits<T>::denorm_min(), tiny = std::numeric_limits<T>::min();
    const T huge = std::numeric_limits<T>::max() / T(4);
    std::vector<Box<T>> boxes;
    for (int i = 0; i < 60; ++i) {
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            const T x = T(rng.integer(-4, 4)) * denorm;
            b.lo[a] = x;
            b.hi[a] = x + T(rng.integer(0, 2)) * denorm;
        }
        boxes.push_back(b);
    }
    for (int i = 0; i < 30; ++i) { // ordinary boxes
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = T(rng.integer(-4, 4));
            b.hi[a] = b.lo[a] + T(1);
        }
        boxes.push_back(b);
    }
    for (int i = 0; i < 10; ++i) { // near the overflow threshold, and unbounded slabs
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = T(rng.integer(-3, 2)) * huge;
            b.hi[a] = b.lo[a] + huge;
        }
        if (i % 3 == 0) b.hi[i % 3] = std::numeric_limits<T>::infinity();
        boxes.push_back(b);
    }
    const T comps[] = {T(0), T(-0.0), denorm, -denorm, T(3) * denorm, tiny, -tiny / T(2), T(1), T(-2), huge,
                       -huge, T(1) / huge};
    for_each_build(boxes, [&](const Bvh<T>& bvh) {
        for (int k = 0; k < 300; ++k) {
            Vec3<T> d;
            for (int a = 0; a < 3; ++a) d[a] = comps[rng.below(std::size(comps))];
            if (d.x == 0 && d.y == 0 && d.z == 0) d.z = denorm;
            const Box<T>& b = boxes[rng.below(boxes.size())];
            Vec3<T> target;
            for (int a = 0; a < 3; ++a) target[a] = rng.coin() ? b.lo[a] : b.hi[a];
            if (!(std::abs(target.x) <= huge * 4 && std::abs(target.y) <= huge * 4 && std::abs(target.z) <= huge * 4))
                target = b.lo;
            Vec3<T> o = target;
            if (rng.coin()) o = target - d; // one unit of t before the target (if it stays finite)
            if (!(std::abs(o.x) <= huge * 4 && std::abs(o.y) <= huge * 4 && std::abs(o.z) <= huge * 4)) o = target;
            Ray<T> ray{o, d, T(0), std::numeric_limits<T>::infinity()};
            if (rng.coin()) ray.t_min = -std::numeric_limits<T>::infinity();
            require_conservative(bvh, boxes, ray);
        }
    });
}

TEMPLATE_TEST_CASE("bvh: invalid rays offer nothing and visit nothing", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 509);
    const std::vector<Sphere<T>> spheres = random_spheres<T>(rng, 50);
    const Bvh<T> bvh = build_bvh(primitive_boxes(spheres));
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const Ray<T> bad[] = {
        {Vec3<T>(0), Vec3<T>(0, 0, 0), T(0), inf},        {Vec3<T>(0), Vec3<T>(-0.0, 0, -0.0), T(0), inf},
        {Vec3<T>(0), Vec3<T>(nan, 1, 0), T(0), inf},      {Vec3<T>(nan, 0, 0), Vec3<T>(1, 0, 0), T(0), inf},
        {Vec3<T>(0), Vec3<T>(inf, 0, 0), T(0), inf},      {Vec3<T>(-inf, 0, 0), Vec3<T>(1, 0, 0), T(0), inf},
        {Vec3<T>(0), Vec3<T>(1, 0, 0), T(1), T(1)},       {Vec3<T>(0), Vec3<T>(1, 0, 0), nan, inf},
        {Vec3<T>(0), Vec3<T>(1, 0, 0), T(0), nan},        {Vec3<T>(0), Vec3<T>(1, 0, 0), T(2), T(1)},
    };
    for (const Ray<T>& ray : bad) {
        Ray<T> r = ray;
        int events = 0, offers = 0;
        traverse(
            bvh, r,
            [&](std::uint32_t, Ray<T>&) {
                ++offers;
                return false;
            },
            [&](const BvhVisit<T>&) { ++events; });
        REQUIRE(offers == 0);
        REQUIRE(events == 0);
        REQUIRE_FALSE(intersect(ray, accelerated(bvh, spheres)).has_value());
        REQUIRE_FALSE(occluded(ray, accelerated(bvh, spheres)));
    }
}

TEMPLATE_TEST_CASE("bvh: origins inside boxes, on faces and outside, axis-parallel rays", "[bvh]", float, double)
{
    using T = TestType;
    const std::vector<Box<T>> boxes = {
        {Vec3<T>(0, 0, 0), Vec3<T>(1, 1, 1)}, {Vec3<T>(1, 0, 0), Vec3<T>(2, 1, 1)}, {Vec3<T>(0, 1, 0), Vec3<T>(1, 2, 1)},
        {Vec3<T>(5, 5, 5), Vec3<T>(5, 5, 5)}, // a point
        {Vec3<T>(-1, -1, 3), Vec3<T>(4, 4, 3)}, // a flat square
    };
    for_each_build(boxes, [&](const Bvh<T>& bvh) {
        const T inf = std::numeric_limits<T>::infinity();
        const Ray<T> rays[] = {
            {Vec3<T>(0.5, 0.5, 0.5), Vec3<T>(1, 0, 0), T(0), inf},        // inside
            {Vec3<T>(1, 0.5, 0.5), Vec3<T>(0, 1, -0.0), T(0), inf},       // on the shared face, in it
            {Vec3<T>(1, 1, 0), Vec3<T>(-0.0, -0.0, 1), T(0), inf},        // along the shared edge
            {Vec3<T>(5, 5, 0), Vec3<T>(0, 0, 1), T(0), inf},              // through the point box
            {Vec3<T>(5, 5, 10), Vec3<T>(-0.0, 0, -1), T(0), T(5)},        // ending exactly at the point
            {Vec3<T>(-3, -3, 3), Vec3<T>(1, 1, 0), T(0), inf},            // in the plane of the square
            {Vec3<T>(2, 2, 2), Vec3<T>(-1, -1, -1), T(0), inf},           // through the corner (1,1,1)
            {Vec3<T>(-1, 0, 0), Vec3<T>(1, 0, 0), T(0), T(1)},            // along an edge, ending at the corner
        };
        for (const Ray<T>& ray : rays) require_conservative(bvh, boxes, ray);
        REQUIRE(offered(bvh, rays[3]) == std::vector<std::uint32_t>{3}); // x = 5 is beyond the square
        REQUIRE(offered(bvh, rays[4]) == std::vector<std::uint32_t>{3});
        REQUIRE(offered(bvh, rays[6]) == std::vector<std::uint32_t>{0, 1, 2});
    });
}

TEMPLATE_TEST_CASE("bvh: the sweep SAH costs no more than the binned SAH on random scenes", "[bvh]", float, double)
{
    // Per node the sweep's candidates are a superset of the binned ones (a bin boundary is a
    // prefix of the centroid order), so its best split is never worse: checked exactly on node
    // ranges. Over a whole tree the greedy top-down choice guarantees nothing (a better split
    // high up can lead to worse ones below; measured on uniform spheres: sweep 0.2% above 16
    // bins on one scene in eight), so the tree check is on the total over the scenes, and per
    // scene against 4 bins.
    using T = TestType;
    Rng rng(test_seed(), 510);
    CAPTURE(test_seed());
    double total_binned = 0, total_sweep = 0;
    for (int scene = 0; scene < 6; ++scene) {
        std::vector<Sphere<T>> s = random_spheres<T>(rng, 2000 + 1000 * scene);
        if (scene % 2) // clustered
            for (auto& x : s) x.center = x.center * x.center * x.center / T(100);
        const std::vector<Box<T>> boxes = primitive_boxes(s);
        BvhBuildOptions o;
        const double binned = sah_cost(build_bvh(boxes, o));
        o.bins = 4;
        const double binned4 = sah_cost(build_bvh(boxes, o));
        o.quality = BvhQuality::sweep;
        const double sweep = sah_cost(build_bvh(boxes, o));
        CAPTURE(scene, binned, binned4, sweep);
        REQUIRE(std::isfinite(binned));
        REQUIRE(sweep <= binned4);
        total_binned += binned;
        total_sweep += sweep;
        // Per node: random sub-ranges of the references, both split finders.
        std::vector<detail::BvhRef> refs;
        for (std::uint32_t i = 0; i < boxes.size(); ++i) {
            detail::BvhRef r{};
            for (int a = 0; a < 3; ++a) {
                r.lo[a] = double(boxes[i].lo[a]);
                r.hi[a] = double(boxes[i].hi[a]);
                r.c[a] = r.lo[a] * 0.5 + r.hi[a] * 0.5;
            }
            r.prim = i;
            refs.push_back(r);
        }
        const detail::BvhBuilder<T> builder{refs, 0, 16, 4};
        for (int k = 0; k < 20; ++k) {
            const auto b = static_cast<std::uint32_t>(rng.below(refs.size() - 2));
            const auto e = b + 2 + static_cast<std::uint32_t>(rng.below(refs.size() - b - 1));
            detail::BvhBounds cb;
            for (std::uint32_t i = b; i < e; ++i) cb.grow(refs[i].c, refs[i].c);
            const detail::BvhSplit sb = builder.binned(b, e, cb), ss = builder.sweep(b, e);
            REQUIRE(ss.cost <= sb.cost);
        }
    }
    CAPTURE(total_binned, total_sweep);
    REQUIRE(total_sweep <= total_binned);
}

TEMPLATE_TEST_CASE("bvh: build options, determinism across thread counts, memory", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 511);
    const std::vector<Box<T>> boxes = primitive_boxes(random_spheres<T>(rng, 20000));
    for (BvhQuality q : qualities)
        for (unsigned leaf : {1u, 4u, 9u}) {
            BvhBuildOptions o;
            o.quality = q;
            o.max_leaf_size = leaf;
            o.bins = leaf == 9 ? 7 : 16;
            const Bvh<T> a = build_bvh(boxes, o);
            o.threads = 3;
            const Bvh<T> b = build_bvh(boxes, o);
            REQUIRE(same_tree(a, b));
            check_structure(a, boxes);
            for (const BvhNode<T>& n : a.nodes)
                if (n.is_leaf()) REQUIRE(n.count <= leaf);
            REQUIRE(memory_bytes(a) >= a.nodes.size() * sizeof(BvhNode<T>) + 4 * boxes.size());
        }
    REQUIRE(sizeof(BvhNode<float>) == 32);
}
