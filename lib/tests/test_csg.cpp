// lib/tests/test_csg.cpp — CSG: the span-list set operations (regularisation, coincident
// surfaces, normals of subtracted parts), trees of spheres and boxes with known answers, tree
// validation, and random trees checked against point classification.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <rayproof/csg/intersect.hpp>

#include "test_support.hpp"

using namespace rayproof;
using rayproof_test::Rng;
using rayproof_test::test_seed;

namespace {

template <class T>
Span<T> span(T a, T b, std::uint32_t prim = 0)
{
    Span<T> s;
    s.in = {a, Vec3<T>(-1, 0, 0), prim};
    s.out = {b, Vec3<T>(1, 0, 0), prim};
    return s;
}

template <class T>
bool inside(const SpanList<T>& s, T t)
{
    for (const auto& x : s)
        if (x.in.t < t && t < x.out.t) return true;
    return false;
}

template <class T>
Ray<T> ray(Vec3<T> o, Vec3<T> d)
{
    Ray<T> r;
    r.origin = o;
    r.direction = d;
    return r;
}

} // namespace

TEMPLATE_TEST_CASE("csg: combine is the regularised set operation", "[csg]", float, double)
{
    using T = TestType;
    const SpanList<T> a = {span<T>(1, 2, 0), span<T>(4, 6, 0)};
    const SpanList<T> b = {span<T>(2, 3, 1), span<T>(5, 7, 1)};
    SpanList<T> r;
    combine(a, b, CsgOp::union_, r); // [1,2] ∪ [2,3] touch: merged, no surface at 2
    REQUIRE(r.size() == 2);
    CHECK(r[0].in.t == 1);
    CHECK(r[0].out.t == 3);
    CHECK(r[0].out.primitive == 1);
    CHECK(r[1].in.t == 4);
    CHECK(r[1].out.t == 7);
    CHECK(is_well_formed(r));
    combine(a, b, CsgOp::intersection, r); // touching in t = 2 only: no volume
    REQUIRE(r.size() == 1);
    CHECK(r[0].in.t == 5);
    CHECK(r[0].in.primitive == 1);
    CHECK(r[0].out.t == 6);
    CHECK(r[0].out.primitive == 0);
    combine(a, b, CsgOp::difference, r);
    REQUIRE(r.size() == 2);
    CHECK(r[0].in.t == 1);
    CHECK(r[0].out.t == 2); // a ends where b begins: a's own surface (coincident: left wins)
    CHECK(r[0].out.primitive == 0);
    CHECK(r[1].in.t == 4);
    CHECK(r[1].out.t == 5); // b's entry bounds a − b: its normal negated
    CHECK(r[1].out.primitive == 1);
    CHECK(r[1].out.normal == Vec3<T>(1, 0, 0)); // b's in normal (-1,0,0) negated
    // Coincident surfaces: equal spans.
    combine(a, a, CsgOp::difference, r);
    CHECK(r.empty());
    combine(a, a, CsgOp::union_, r);
    REQUIRE(r.size() == 2);
    CHECK(r[0].in.primitive == 0);
    // b's exit coinciding with a's exit in a difference: nothing left at that end.
    combine(SpanList<T>{span<T>(0, 4, 0)}, SpanList<T>{span<T>(2, 4, 1)}, CsgOp::difference, r);
    REQUIRE(r.size() == 1);
    CHECK(r[0].out.t == 2);
    CHECK(r[0].out.normal == Vec3<T>(1, 0, 0));
    // Unbounded spans.
    const T inf = std::numeric_limits<T>::infinity();
    combine(SpanList<T>{span<T>(-inf, inf, 0)}, SpanList<T>{span<T>(1, 2, 1)}, CsgOp::difference, r);
    REQUIRE(r.size() == 2);
    CHECK(r[0].in.t == -inf);
    CHECK(r[0].out.t == 1);
    CHECK(r[1].in.t == 2);
    CHECK(r[1].out.t == inf);
}

TEMPLATE_TEST_CASE("csg: random span lists against point classification", "[csg]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 901);
    auto random_list = [&](std::uint32_t prim) {
        std::vector<int> ends;
        const int n = rng.integer(0, 5);
        for (int i = 0; i < 2 * n; ++i) ends.push_back(rng.integer(0, 20)); // small integers: many ties
        std::sort(ends.begin(), ends.end());
        ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
        if (ends.size() % 2) ends.pop_back();
        SpanList<T> s;
        for (std::size_t i = 0; i + 1 < ends.size(); i += 2) s.push_back(span<T>(T(ends[i]), T(ends[i + 1]), prim));
        return s;
    };
    for (int iter = 0; iter < 3000; ++iter) {
        const SpanList<T> a = random_list(0), b = random_list(1);
        for (CsgOp op : {CsgOp::union_, CsgOp::intersection, CsgOp::difference}) {
            SpanList<T> r;
            combine(a, b, op, r);
            REQUIRE(is_well_formed(r));
            // Membership at every half-integer equals the boolean of the operands'.
            for (int k = -1; k <= 21; ++k) {
                const T t = T(k) + T(0.5);
                const bool ia = inside(a, t), ib = inside(b, t);
                const bool want = op == CsgOp::union_ ? (ia || ib) : op == CsgOp::intersection ? (ia && ib) : (ia && !ib);
                REQUIRE(inside(r, t) == want);
            }
            // Every end of the result is an end of an operand with a consistent primitive.
            for (const auto& s : r)
                for (const SpanEnd<T>* e : {&s.in, &s.out}) {
                    const SpanList<T>& src = e->primitive == 0 ? a : b;
                    bool found = false;
                    for (const auto& x : src) found = found || x.in.t == e->t || x.out.t == e->t;
                    CHECK(found);
                }
        }
    }
}

TEMPLATE_TEST_CASE("csg: a sphere with a spherical bite, a rounded box", "[csg]", float, double)
{
    using T = TestType;
    // Unit sphere minus a sphere of radius 1 centred at (1, 0, 0): along the x axis from -3 the
    // solid is [-1, 0] (the bite starts at x = 0).
    CsgTree<T> bite;
    const auto s0 = bite.add_leaf(Sphere<T>{Vec3<T>(0, 0, 0), T(1)});
    const auto s1 = bite.add_leaf(Sphere<T>{Vec3<T>(1, 0, 0), T(1)});
    bite.add_operation(CsgOp::difference, s0, s1);
    REQUIRE(is_valid(bite));
    auto h = intersect(ray<T>({-3, 0, 0}, {1, 0, 0}), bite);
    REQUIRE(h);
    CHECK(h->t == T(2));
    CHECK(h->primitive == 0);
    CHECK(h->normal == Vec3<T>(-1, 0, 0));
    // From the inside of the remaining part, at x = -0.5 towards +x: the exit is the bite's
    // surface at x = 0, normal negated (pointing into the bite: +x... i.e. -(-1, 0, 0)).
    h = intersect(ray<T>({-0.5, 0, 0}, {1, 0, 0}), bite);
    REQUIRE(h);
    CHECK(h->t == T(0.5));
    CHECK(h->primitive == 1);
    CHECK(h->normal == Vec3<T>(1, 0, 0));
    // From inside the bite (x = 0.5): not inside the solid; the next surface along +x is none
    // (the bite covers [0, 1] of the unit sphere, then the sphere ends), along -x it is x = 0.
    CHECK_FALSE(intersect(ray<T>({0.5, 0, 0}, {1, 0, 0}), bite));
    h = intersect(ray<T>({0.5, 0, 0}, {-1, 0, 0}), bite);
    REQUIRE(h);
    CHECK(h->t == T(0.5));
    // A rounded box: [-1, 1]^3 ∩ ball of radius 1.5: along the diagonal the ball decides, along an
    // axis the box does.
    CsgTree<T> rounded;
    const auto b = rounded.add_leaf(Box<T>{Vec3<T>(-1), Vec3<T>(1)});
    const auto s = rounded.add_leaf(Sphere<T>{Vec3<T>(0), T(1.5)});
    rounded.add_operation(CsgOp::intersection, b, s);
    h = intersect(ray<T>({0, 0, -4}, {0, 0, 1}), rounded);
    REQUIRE(h);
    CHECK(h->t == T(3));
    CHECK(h->normal == Vec3<T>(0, 0, -1));
    CHECK(h->primitive == 0);
    const T k = T(1) / std::sqrt(T(3));
    h = intersect(ray<T>({-4 * k, -4 * k, -4 * k}, {k, k, k}), rounded);
    REQUIRE(h);
    CHECK(std::abs(h->t - T(2.5)) <= T(8) * std::numeric_limits<T>::epsilon() * T(4));
    CHECK(h->primitive == 1);
    CHECK(occluded(ray<T>({0, 0, -4}, {0, 0, 1}), rounded));
}

TEMPLATE_TEST_CASE("csg: invalid trees and inputs are misses, never a crash", "[csg]", float, double)
{
    using T = TestType;
    const auto r = ray<T>({0, 0, -4}, {0, 0, 1});
    CsgTree<T> empty;
    CHECK_FALSE(is_valid(empty));
    CHECK_FALSE(intersect(r, empty));
    // A cycle (a child index not below its parent's) and an out-of-range leaf.
    CsgTree<T> cyc;
    cyc.add_leaf(Sphere<T>{Vec3<T>(0), T(1)});
    cyc.nodes.push_back(CsgNode{false, CsgOp::union_, 0, 1});
    cyc.root = 1;
    CHECK_FALSE(is_valid(cyc));
    CHECK_FALSE(intersect(r, cyc));
    CsgTree<T> bad_leaf;
    bad_leaf.nodes.push_back(CsgNode{true, CsgOp::union_, 3, 0});
    CHECK_FALSE(is_valid(bad_leaf));
    CsgTree<T> bad_op;
    bad_op.add_leaf(Sphere<T>{Vec3<T>(0), T(1)});
    bad_op.nodes.push_back(CsgNode{false, static_cast<CsgOp>(7), 0, 0});
    bad_op.root = 1;
    CHECK_FALSE(is_valid(bad_op));
    // Too deep: a chain of csg_max_depth unions.
    CsgTree<T> deep;
    std::uint32_t top = deep.add_leaf(Sphere<T>{Vec3<T>(0), T(1)});
    for (int i = 0; i < csg_max_depth; ++i) top = deep.add_operation(CsgOp::union_, top, deep.add_leaf(Box<T>{Vec3<T>(-1), Vec3<T>(1)}));
    CHECK_FALSE(is_valid(deep));
    CHECK_FALSE(intersect(r, deep));
    // Invalid primitives contribute nothing; invalid rays miss.
    CsgTree<T> t;
    const auto nan = std::numeric_limits<T>::quiet_NaN();
    const auto a = t.add_leaf(Sphere<T>{Vec3<T>(nan, 0, 0), T(1)});
    const auto b = t.add_leaf(Box<T>{Vec3<T>(-1), Vec3<T>(1)});
    t.add_operation(CsgOp::union_, a, b);
    auto h = intersect(r, t);
    REQUIRE(h);
    CHECK(h->t == T(3));
    CHECK_FALSE(intersect(ray<T>({0, 0, -4}, {0, 0, 0}), t));
    CHECK_FALSE(intersect(ray<T>({nan, 0, -4}, {0, 0, 1}), t));
    // Axis-parallel rays with ±0 components on a box face plane: no NaN span.
    const auto on_face = ray<T>({T(1), 0, -4}, {-T(0), T(0), 1});
    h = intersect(on_face, t);
    REQUIRE(h);
    CHECK(h->t == T(3));
}

TEMPLATE_TEST_CASE("csg: random trees give well-formed spans and consistent hits", "[csg]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 902);
    for (int iter = 0; iter < 300; ++iter) {
        CsgTree<T> tree;
        std::vector<std::uint32_t> pool;
        const int leaves = rng.integer(1, 6);
        for (int i = 0; i < leaves; ++i) {
            const Vec3<T> c(rng.in_ball(1.0));
            if (rng.coin()) pool.push_back(tree.add_leaf(Sphere<T>{c, T(rng.uniform(0.2, 1.0))}));
            else {
                const Vec3<T> e(T(rng.uniform(0.1, 1)), T(rng.uniform(0.1, 1)), T(rng.uniform(0.1, 1)));
                pool.push_back(tree.add_leaf(Box<T>{c - e, c + e}));
            }
        }
        while (pool.size() > 1) {
            const std::size_t i = rng.below(pool.size());
            const std::uint32_t a = pool[i];
            pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(i));
            const std::size_t j = rng.below(pool.size());
            const std::uint32_t b = pool[j];
            const CsgOp op = static_cast<CsgOp>(rng.below(3));
            pool[j] = tree.add_operation(op, a, b);
        }
        REQUIRE(is_valid(tree));
        for (int k = 0; k < 20; ++k) {
            const Vec3<T> o(rng.unit_vector() * 4.0);
            const Vec3<T> d(rng.in_ball(0.5) - Vec3<double>(o) * 0.25);
            const Ray<T> r = ray<T>(o, d);
            const SpanList<T> s = csg_spans(r, tree);
            REQUIRE(is_well_formed(s));
            const auto h = intersect(r, tree);
            CHECK(occluded(r, tree) == h.has_value());
            if (h) {
                CHECK(h->t > r.t_min);
                CHECK(std::isfinite(h->t));
                CHECK(h->primitive < tree.primitives.size());
                CHECK(std::abs(glm::length(h->normal) - T(1)) < T(1e-3));
            }
        }
    }
}

// Found while writing the CSG oracle: evaluation recursed without remembering results, so a
// subtree shared by several parents was evaluated once per path — `x = x ∪ x` chained 23 deep
// took 0.45 s for one ray, 64 deep (a valid tree) would never finish. Now bottom-up, once per node.
TEMPLATE_TEST_CASE("regression: shared subtrees are evaluated once", "[csg][regression]", float, double)
{
    using T = TestType;
    CsgTree<T> t;
    std::uint32_t x = t.add_leaf(Box<T>{Vec3<T>(-1), Vec3<T>(1)});
    for (int i = 1; i < csg_max_depth; ++i) x = t.add_operation(CsgOp::union_, x, x);
    REQUIRE(is_valid(t));
    const auto h = intersect(ray<T>({0, 0, -4}, {0, 0, 1}), t); // finishes: 63 combines
    REQUIRE(h);
    CHECK(h->t == T(3));
    // Difference of a shared subtree with itself is empty; intersection is itself.
    CsgTree<T> u;
    const auto s = u.add_leaf(Sphere<T>{Vec3<T>(0), T(1)});
    const auto d = u.add_operation(CsgOp::difference, s, s);
    u.add_operation(CsgOp::union_, d, u.add_operation(CsgOp::intersection, s, s));
    const auto hu = intersect(ray<T>({0, 0, -4}, {0, 0, 1}), u);
    REQUIRE(hu);
    CHECK(hu->t == T(3));
}
