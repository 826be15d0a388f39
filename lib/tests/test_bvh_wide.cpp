// lib/tests/test_bvh_wide.cpp — the wide BVH (bvh/wide.hpp, bvh/wide_traverse.hpp), N = 4 and 8:
// the collapse keeps every primitive once under exact binary boxes; closest / any / all hits equal
// brute force and the binary BVH on random spheres, sphereflakes, icosphere meshes and degenerate
// scenes; no false misses against the exact segment–box answer through box corners, edges and
// faces, with ±0, denormal and huge components; the offered set contains the binary one; invalid
// rays offer nothing; the visitor sees every lane tested; the SIMD lane test decides exactly as
// the scalar one (bit-identical entries).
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
#include <rayproof/bvh/wide.hpp>
#include <rayproof/bvh/wide_traverse.hpp>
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

// ---- the exact segment–box test (ExactFloat, no division) -----------------------------------

/// Both widths collapsed from both build qualities: f(binary, wide4, wide8, boxes).
template <class T, class F>
void for_each_wide(const std::vector<Box<T>>& boxes, F&& f)
{
    for (BvhQuality q : {BvhQuality::binned, BvhQuality::sweep}) {
        BvhBuildOptions o;
        o.quality = q;
        const Bvh<T> bvh = build_bvh(boxes, o);
        INFO("quality " << (q == BvhQuality::sweep ? "sweep" : "binned"));
        f(bvh, collapse_bvh<4>(bvh), collapse_bvh<8>(bvh));
    }
}

/// Every used lane's box is the exact union of the primitive boxes below it, every stored
/// primitive is under exactly one leaf lane, leaves are binary leaves, unused lanes trail.
template <class T, int N>
void check_collapse(const Bvh<T>& bvh, const WideBvh<T, N>& w, const std::vector<Box<T>>& boxes)
{
    REQUIRE(w.primitives == bvh.primitives);
    REQUIRE(w.depth <= std::max(bvh.depth, 1)); // a leaf root becomes a lane of depth 1
    REQUIRE(w.nodes.empty() == bvh.nodes.empty());
    std::set<std::pair<std::uint32_t, std::uint32_t>> binary_leaves;
    for (const BvhNode<T>& n : bvh.nodes)
        if (n.is_leaf()) binary_leaves.insert({n.index, n.count});
    std::vector<int> seen(bvh.primitives.size(), 0), reached(w.nodes.size(), 0);
    if (!w.nodes.empty()) reached[0] = 1;
    // Preorder: a node's children come after it, so one forward pass visits parents first.
    std::vector<Box<T>> node_box(w.nodes.size());
    for (std::size_t i = w.nodes.size(); i-- > 0;) {
        const WideBvhNode<T, N>& n = w.nodes[i];
        Box<T> all;
        bool tail = false;
        for (int k = 0; k < N; ++k) {
            if (!n.used(k)) {
                tail = true;
                REQUIRE(is_empty(n.box(k)));
                continue;
            }
            REQUIRE_FALSE(tail);
            Box<T> u;
            if (n.is_leaf(k)) {
                REQUIRE(binary_leaves.count({n.child[k], n.count[k]}) == 1);
                for (std::uint32_t p = n.child[k]; p < n.child[k] + n.count[k]; ++p) {
                    ++seen[p];
                    u.lo = glm::min(u.lo, boxes[bvh.primitives[p]].lo);
                    u.hi = glm::max(u.hi, boxes[bvh.primitives[p]].hi);
                }
            } else {
                REQUIRE(n.child[k] > i);
                REQUIRE(n.child[k] < w.nodes.size());
                ++reached[n.child[k]];
                u = node_box[n.child[k]];
            }
            REQUIRE(u.lo == n.box(k).lo);
            REQUIRE(u.hi == n.box(k).hi);
            all.lo = glm::min(all.lo, u.lo);
            all.hi = glm::max(all.hi, u.hi);
        }
        REQUIRE(n.used(0));
        node_box[i] = all;
    }
    for (int s : seen) REQUIRE(s == 1);
    for (int r : reached) REQUIRE(r == 1);
    if (!w.nodes.empty()) {
        REQUIRE(node_box[0].lo == bvh.nodes[0].box().lo);
        REQUIRE(node_box[0].hi == bvh.nodes[0].box().hi);
    }
}

/// Closest (geometric, certified), any and all hits over both wide trees against brute force
/// and the binary BVH.
template <class T>
void check_spheres(const std::vector<Sphere<T>>& spheres, Rng& rng, int rays, double extent, bool exact_ties = false)
{
    const std::vector<Box<T>> boxes = primitive_boxes(spheres);
    for_each_wide(boxes, [&](const Bvh<T>& bvh, const WideBvh<T, 4>& w4, const WideBvh<T, 8>& w8) {
        check_collapse(bvh, w4, boxes);
        check_collapse(bvh, w8, boxes);
        for (int k = 0; k < rays; ++k) {
            Ray<T> ray = random_ray<T>(rng, extent);
            if (!spheres.empty() && rng.coin()) { // aimed at a sphere's centre
                const Sphere<T>& s = spheres[rng.below(spheres.size())];
                ray.direction = s.center - ray.origin;
                if (ray.direction == Vec3<T>(0)) ray.direction = Vec3<T>(1, 0, 0);
            }
            if (rng.below(4) == 0) ray.t_max = T(rng.uniform(0.5, 20));
            const auto m = sphere_method::certified;
            const auto want_g = brute_closest(ray, spheres, sphere_method::geometric);
            const auto want_c = brute_closest(ray, spheres, m);
            const auto bin_g = intersect(ray, accelerated(bvh, spheres), sphere_method::geometric);
            std::set<std::uint32_t> brute;
            for (std::size_t i = 0; i < spheres.size(); ++i)
                if (intersect(ray, spheres[i], m)) brute.insert(static_cast<std::uint32_t>(i));
            const auto check = [&](const auto& w) {
                const auto got = intersect(ray, accelerated(w, spheres), sphere_method::geometric);
                if (exact_ties) {
                    require_same_or_tie(got, want_g);
                    require_same_or_tie(got, bin_g);
                } else {
                    require_same(got, want_g);
                    require_same(got, bin_g);
                }
                require_same_or_tie(intersect(ray, accelerated(w, spheres), m), want_c);
                REQUIRE(occluded(ray, accelerated(w, spheres), m) == want_c.has_value());
                std::set<std::uint32_t> all;
                all_hits(
                    w, ray, [&](std::uint32_t i, const Ray<T>& r) { return intersect(r, spheres[i], m); },
                    [&](std::uint32_t i, const Hit<T>&) { REQUIRE(all.insert(i).second); });
                REQUIRE(all == brute);
            };
            check(w4);
            check(w8);
        }
    });
}

/// The same for a triangle mesh through accel/mesh.hpp (watertight, Möller–Trumbore, certified).
template <class T>
void check_mesh(const TriangleMesh<T>& mesh, Rng& rng, int rays, double extent)
{
    const std::vector<Box<T>> boxes = primitive_boxes(mesh);
    for_each_wide(boxes, [&](const Bvh<T>& bvh, const WideBvh<T, 4>& w4, const WideBvh<T, 8>& w8) {
        check_collapse(bvh, w4, boxes);
        check_collapse(bvh, w8, boxes);
        for (int k = 0; k < rays; ++k) {
            Ray<T> ray = random_ray<T>(rng, extent);
            if (!mesh.vertices.empty() && rng.coin()) { // exactly through a vertex
                const Vec3<T>& v = mesh.vertices[rng.below(mesh.vertices.size())];
                if (v != ray.origin && v == v) ray.direction = v - ray.origin;
            }
            std::set<std::uint32_t> brute;
            for_each_hit(ray, mesh, triangle_method::watertight,
                         [&](std::uint32_t i, const Hit<T>&) { brute.insert(i); });
            const auto check = [&](const auto& w) {
                const auto acc = accelerated(w, mesh);
                require_same_or_tie(intersect(ray, acc, triangle_method::watertight),
                                    intersect(ray, mesh, triangle_method::watertight));
                require_same_or_tie(intersect(ray, acc, triangle_method::moller_trumbore),
                                    intersect(ray, mesh, triangle_method::moller_trumbore));
                require_same_or_tie(intersect(ray, acc, triangle_method::certified),
                                    intersect(ray, mesh, triangle_method::certified));
                require_same_or_tie(intersect(ray, acc, triangle_method::watertight),
                                    intersect(ray, accelerated(bvh, mesh), triangle_method::watertight));
                REQUIRE(occluded(ray, acc, triangle_method::watertight) ==
                        occluded(ray, mesh, triangle_method::watertight));
                std::set<std::uint32_t> all;
                all_hits(
                    w, ray,
                    [&](std::uint32_t i, const Ray<T>& r) -> std::optional<Hit<T>> {
                        const auto t = mesh_triangle(mesh, i);
                        return t ? intersect(r, *t, triangle_method::watertight) : std::nullopt;
                    },
                    [&](std::uint32_t i, const Hit<T>&) { all.insert(i); });
                REQUIRE(all == brute);
            };
            check(w4);
            check(w8);
        }
    });
}

/// No false misses: every box the exact segment meets is offered, once, by both wide trees, and
/// the wide trees offer everything the binary one does.
template <class T>
void require_conservative(const Bvh<T>& bvh, const WideBvh<T, 4>& w4, const WideBvh<T, 8>& w8,
                          const std::vector<Box<T>>& boxes, const Ray<T>& ray)
{
    const std::vector<std::uint32_t> bin = offered(bvh, ray);
    for (const std::vector<std::uint32_t>& got : {offered(w4, ray), offered(w8, ray)}) {
        REQUIRE(std::adjacent_find(got.begin(), got.end()) == got.end());
        REQUIRE(std::includes(got.begin(), got.end(), bin.begin(), bin.end()));
        for (std::size_t i = 0; i < boxes.size(); ++i)
            if (exact_meets(ray, boxes[i])) {
                INFO("primitive " << i << " box " << rayproof_test::str(boxes[i].lo) << " "
                                  << rayproof_test::str(boxes[i].hi) << " ray o=" << rayproof_test::str(ray.origin)
                                  << " d=" << rayproof_test::str(ray.direction) << " t=[" << ray.t_min << ", "
                                  << ray.t_max << "]");
                REQUIRE(std::binary_search(got.begin(), got.end(), static_cast<std::uint32_t>(i)));
            }
    }
}

/// One event per used lane of every entered node; entered exactly when the robust slab test of
/// the lane's box passes (t_max never lowered; the root node is always entered).
template <class T, int N>
void check_visitor(const WideBvh<T, N>& w, const Ray<T>& ray)
{
    const RaySlabs<T> slabs = make_ray_slabs(ray);
    std::set<std::pair<std::uint32_t, int>> tested, entered;
    std::vector<std::uint32_t> todo;
    if (!w.nodes.empty()) todo.push_back(0);
    std::size_t expect_offers = 0;
    while (!todo.empty()) {
        const std::uint32_t n = todo.back();
        todo.pop_back();
        for (int k = 0; k < N; ++k) {
            if (!w.nodes[n].used(k)) continue;
            tested.insert({n, k});
            if (!slab_test(slabs, w.nodes[n].box(k), box_method::robust)) continue;
            entered.insert({n, k});
            if (w.nodes[n].is_leaf(k))
                expect_offers += w.nodes[n].count[k];
            else
                todo.push_back(w.nodes[n].child[k]);
        }
    }
    std::set<std::pair<std::uint32_t, int>> seen_t, seen_e;
    std::size_t offers = 0;
    Ray<T> r = ray;
    traverse(
        w, r,
        [&](std::uint32_t, Ray<T>&) {
            ++offers;
            return false;
        },
        [&](const WideBvhVisit<T>& v) {
            REQUIRE(v.node < w.nodes.size());
            REQUIRE(seen_t.insert({v.node, v.lane}).second);
            if (v.entered) seen_e.insert({v.node, v.lane});
            REQUIRE(v.leaf == w.nodes[v.node].is_leaf(v.lane));
            REQUIRE(v.box.lo == w.nodes[v.node].box(v.lane).lo);
        });
    REQUIRE(seen_t == tested);
    REQUIRE(seen_e == entered);
    REQUIRE(offers == expect_offers);
}

/// A node of N lanes with boxes from `pick` (some unused), for the lane-test comparison.
template <class T, int N, class F>
WideBvhNode<T, N> random_node(Rng& rng, F&& pick)
{
    WideBvhNode<T, N> n{};
    const int used = 1 + int(rng.below(N));
    for (int k = 0; k < N; ++k) {
        Box<T> b;
        if (k < used) b = pick();
        for (int a = 0; a < 3; ++a) {
            n.bounds[0][a][k] = k < used ? b.lo[a] : std::numeric_limits<T>::infinity();
            n.bounds[1][a][k] = k < used ? b.hi[a] : -std::numeric_limits<T>::infinity();
        }
        n.child[k] = k < used ? 0 : wide_bvh_empty_lane;
        n.count[k] = k < used ? 1 : 0;
    }
    return n;
}

template <class T>
bool same_bits(T a, T b)
{
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// wide_slab_simd (float) and wide_slab_scalar against bvh_slab, lane by lane, bit for bit.
template <class T, int N>
void check_lane_tests(Rng& rng)
{
    const T inf = std::numeric_limits<T>::infinity(), den = std::numeric_limits<T>::denorm_min();
    const T vals[] = {T(0), T(-0.0), T(1), T(-1), T(2), T(0.5), T(-3), den, -den, T(1e-30), T(1e30), inf, -inf};
    const T comps[] = {T(0), T(-0.0), T(1), T(-1), T(0.25), T(-3), T(1e-20), T(7)};
    for (int it = 0; it < 3000; ++it) {
        const WideBvhNode<T, N> n = random_node<T, N>(rng, [&] {
            Box<T> b;
            for (int a = 0; a < 3; ++a) {
                T x = rng.coin() ? vals[rng.below(std::size(vals))] : T(rng.uniform(-4, 4));
                T y = rng.coin() ? x : (rng.coin() ? vals[rng.below(std::size(vals))] : T(rng.uniform(-4, 4)));
                if (y < x) std::swap(x, y);
                if (x == inf) x = T(1);
                if (y == -inf) y = T(1);
                if (y < x) y = x;
                b.lo[a] = x;
                b.hi[a] = y;
            }
            return b;
        });
        Vec3<T> o, d;
        for (int a = 0; a < 3; ++a) {
            o[a] = rng.coin() ? T(rng.integer(-3, 3)) : T(rng.uniform(-5, 5));
            d[a] = rng.coin() ? comps[rng.below(std::size(comps))] : T(rng.uniform(-1, 1));
        }
        if (d == Vec3<T>(0)) d.x = T(1);
        Ray<T> ray{o, d, rng.coin() ? T(0) : -inf, rng.coin() ? inf : T(rng.uniform(0, 10))};
        const auto r = detail::make_bvh_ray<T>(ray);
        const T t_max = detail::bvh_t_max<T>(ray);
        T e[N], f[N];
        const unsigned m = detail::wide_slab_scalar(r, n, t_max, e);
        for (int k = 0; k < N; ++k) {
            BvhNode<T> b{};
            for (int a = 0; a < 3; ++a) {
                b.bounds[0][a] = n.bounds[0][a][k];
                b.bounds[1][a] = n.bounds[1][a][k];
            }
            T ek;
            const bool hit = detail::bvh_slab(r, b, t_max, ek);
            REQUIRE(hit == (((m >> k) & 1u) != 0));
            if (!n.used(k)) REQUIRE_FALSE(hit);
            if (hit) REQUIRE(same_bits(ek, e[k]));
        }
        if constexpr (std::is_same_v<T, float>) {
            const detail::WideSimdRay s = detail::make_wide_simd_ray(r);
            const unsigned ms = detail::wide_slab_simd<N>(r, s, n, t_max, f);
            CAPTURE(it, m, ms);
            REQUIRE(ms == m);
            for (int k = 0; k < N; ++k)
                if ((m >> k) & 1u) REQUIRE(same_bits(e[k], f[k]));
        }
    }
}

} // namespace

TEMPLATE_TEST_CASE("wide bvh: the SIMD lane test decides exactly as the scalar and binary tests", "[bvh]", float,
                   double)
{
    using T = TestType;
    Rng rng(test_seed(), 521);
    CAPTURE(test_seed(), detail::wide_bvh_simd);
    check_lane_tests<T, 4>(rng);
    check_lane_tests<T, 8>(rng);
}

TEMPLATE_TEST_CASE("wide bvh: closest, any and all hits equal brute force and the binary bvh on random spheres",
                   "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 522);
    CAPTURE(test_seed());
    for (int n : {0, 1, 2, 3, 5, 9, 300}) {
        CAPTURE(n);
        check_spheres(random_spheres<T>(rng, n), rng, 120, 15);
    }
}

TEMPLATE_TEST_CASE("wide bvh: sphereflake spheres equal brute force", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 523);
    CAPTURE(test_seed());
    check_spheres(make_sphereflake<T>(3).spheres, rng, 200, 2);
}

TEMPLATE_TEST_CASE("wide bvh: coincident, nested and invalid spheres", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 524);
    CAPTURE(test_seed());
    check_spheres(std::vector<Sphere<T>>(40, Sphere<T>{Vec3<T>(1, 2, 3), T(0.5)}), rng, 80, 4, true);
    std::vector<Sphere<T>> nested;
    for (int i = 0; i < 40; ++i) nested.push_back({Vec3<T>(1, 2, 3), T(0.05) * T(1 + i % 10)});
    nested.push_back({Vec3<T>(1, 2, 3), T(-1)});
    nested.push_back({Vec3<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0), T(1)});
    nested.push_back({Vec3<T>(0, std::numeric_limits<T>::infinity(), 0), T(1)});
    check_spheres(nested, rng, 80, 4, true);
}

TEMPLATE_TEST_CASE("wide bvh: triangle meshes, coincident and degenerate triangles", "[bvh]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 525);
    CAPTURE(test_seed());
    check_mesh(make_icosphere<T>(3, Vec3<T>(0.25, -0.5, 1), T(2)), rng, 100, 4);
    check_mesh(flake_mesh<T>(2), rng, 100, 2);
    check_mesh(TriangleMesh<T>{}, rng, 10, 2);
    TriangleMesh<T> m = make_icosphere<T>(1, Vec3<T>(0, 0, 0), T(1));
    const std::size_t faces = m.triangles.size();
    for (std::size_t i = 0; i < faces; ++i) m.triangles.push_back(m.triangles[i]);
    for (std::uint32_t i = 0; i < 30; ++i) m.triangles.push_back({i, i, (i + 1) % 42});
    m.vertices.push_back(Vec3<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0));
    m.triangles.push_back({0, 1, static_cast<std::uint32_t>(m.vertices.size() - 1)});
    m.triangles.push_back({0, 1, 9999});
    check_mesh(m, rng, 150, 3);
    check_mesh(TriangleMesh<T>{{Vec3<T>(0.5, 0.5, 0.5)}, std::vector<std::array<std::uint32_t, 3>>(50, {0, 0, 0})},
               rng, 40, 2);
}

TEMPLATE_TEST_CASE("wide bvh: no false misses through box corners, edges and faces, with zero components", "[bvh]",
                   float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 526);
    CAPTURE(test_seed());
    std::vector<Box<T>> boxes;
    for (int i = 0; i < 120; ++i) {
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            const int x = rng.integer(-4, 4), wd = rng.integer(0, 2);
            b.lo[a] = T(x);
            b.hi[a] = T(x + wd);
        }
        boxes.push_back(b);
    }
    boxes.push_back(Box<T>{});
    for_each_wide(boxes, [&](const Bvh<T>& bvh, const WideBvh<T, 4>& w4, const WideBvh<T, 8>& w8) {
        check_collapse(bvh, w4, boxes);
        check_collapse(bvh, w8, boxes);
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
            const int end = rng.integer(0, 3);
            if (end == 1) ray.t_max = t;
            if (end == 2) ray.t_min = t;
            if (end == 3) ray.t_min = -std::numeric_limits<T>::infinity();
            require_conservative(bvh, w4, w8, boxes, ray);
            if (k % 8 == 0) {
                check_visitor(w4, ray);
                check_visitor(w8, ray);
            }
        }
    });
}

TEMPLATE_TEST_CASE("wide bvh: no false misses for denormal, tiny, huge and mixed direction components", "[bvh]",
                   float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 527);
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
    for (int i = 0; i < 30; ++i) {
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = T(rng.integer(-4, 4));
            b.hi[a] = b.lo[a] + T(1);
        }
        boxes.push_back(b);
    }
    for (int i = 0; i < 10; ++i) {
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
    for_each_wide(boxes, [&](const Bvh<T>& bvh, const WideBvh<T, 4>& w4, const WideBvh<T, 8>& w8) {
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
            if (rng.coin()) o = target - d;
            if (!(std::abs(o.x) <= huge * 4 && std::abs(o.y) <= huge * 4 && std::abs(o.z) <= huge * 4)) o = target;
            Ray<T> ray{o, d, T(0), std::numeric_limits<T>::infinity()};
            if (rng.coin()) ray.t_min = -std::numeric_limits<T>::infinity();
            require_conservative(bvh, w4, w8, boxes, ray);
        }
    });
}

TEMPLATE_TEST_CASE("wide bvh: invalid rays offer nothing and visit nothing; the visitor on random spheres", "[bvh]",
                   float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 528);
    CAPTURE(test_seed());
    const std::vector<Sphere<T>> spheres = random_spheres<T>(rng, 400);
    const Bvh<T> bvh = build_bvh(primitive_boxes(spheres));
    const WideBvh<T, 4> w4 = collapse_bvh<4>(bvh);
    const WideBvh<T, 8> w8 = collapse_bvh<8>(bvh);
    REQUIRE(memory_bytes(w4) >= w4.nodes.size() * sizeof(WideBvhNode<T, 4>) + 4 * spheres.size());
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const Ray<T> bad[] = {
        {Vec3<T>(0), Vec3<T>(0, 0, 0), T(0), inf},   {Vec3<T>(0), Vec3<T>(-0.0, 0, -0.0), T(0), inf},
        {Vec3<T>(0), Vec3<T>(nan, 1, 0), T(0), inf}, {Vec3<T>(nan, 0, 0), Vec3<T>(1, 0, 0), T(0), inf},
        {Vec3<T>(0), Vec3<T>(inf, 0, 0), T(0), inf}, {Vec3<T>(-inf, 0, 0), Vec3<T>(1, 0, 0), T(0), inf},
        {Vec3<T>(0), Vec3<T>(1, 0, 0), T(1), T(1)},  {Vec3<T>(0), Vec3<T>(1, 0, 0), nan, inf},
        {Vec3<T>(0), Vec3<T>(1, 0, 0), T(0), nan},   {Vec3<T>(0), Vec3<T>(1, 0, 0), T(2), T(1)},
    };
    for (const Ray<T>& ray : bad) {
        int events = 0;
        Ray<T> r = ray;
        traverse(
            w8, r, [&](std::uint32_t, Ray<T>&) { return false; }, [&](const WideBvhVisit<T>&) { ++events; });
        REQUIRE(events == 0);
        REQUIRE(offered(w4, ray).empty());
        REQUIRE(offered(w8, ray).empty());
        REQUIRE_FALSE(intersect(ray, accelerated(w4, spheres)).has_value());
        REQUIRE_FALSE(occluded(ray, accelerated(w8, spheres)));
    }
    for (int k = 0; k < 100; ++k) {
        const Ray<T> ray = random_ray<T>(rng, 15);
        check_visitor(w4, ray);
        check_visitor(w8, ray);
    }
    // A single primitive: the binary root is a leaf, the wide root one lane.
    const std::vector<Sphere<T>> one{{Vec3<T>(0, 0, 5), T(1)}};
    const WideBvh<T, 8> w1 = collapse_bvh<8>(build_bvh(primitive_boxes(one)));
    REQUIRE(w1.nodes.size() == 1);
    REQUIRE(w1.nodes[0].used(0));
    REQUIRE_FALSE(w1.nodes[0].used(1));
    const Ray<T> up{Vec3<T>(0), Vec3<T>(0, 0, 1), T(0), inf};
    REQUIRE(offered(w1, up) == std::vector<std::uint32_t>{0});
}
