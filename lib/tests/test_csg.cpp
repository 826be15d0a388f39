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

// ---- curved leaves: quadrics, infinite cylinders, ellipsoids, tori (issue 4) ------------------
// Every expected value below is exact (integers or their halves); the leaf methods are measured
// only, so t is checked within a few ULP (kCurvedUlp) and the span structure exactly.

namespace {

constexpr std::uint64_t kCurvedUlp = 4;

template <class T>
void check_span(const Span<T>& s, T in, T out, std::uint32_t pin, std::uint32_t pout)
{
    CHECK_THAT(s.in.t, Catch::Matchers::WithinULP(in, kCurvedUlp));
    CHECK_THAT(s.out.t, Catch::Matchers::WithinULP(out, kCurvedUlp));
    CHECK(s.in.primitive == pin);
    CHECK(s.out.primitive == pout);
}

template <class T>
bool near_vec(const Vec3<T>& a, const Vec3<T>& b)
{
    const T tol = T(16) * std::numeric_limits<T>::epsilon();
    return std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol && std::abs(a.z - b.z) <= tol;
}

template <class T>
Quadric<T> half_space(Vec3<T> b, T c) // f = 2 b·p + c < 0
{
    Quadric<T> q;
    q.b = b;
    q.c = c;
    return q;
}

} // namespace

TEMPLATE_TEST_CASE("csg curved: a torus minus a sphere", "[csg][curved]", float, double)
{
    using T = TestType;
    // Torus R = 4, r = 1 about z; the x axis crosses it at x = -5, -3, 3, 5 (t = 5, 7, 13, 15).
    // The ball |p - (-4,0,0)| <= 1/2 bites [5.5, 6.5] out of the first tube crossing.
    CsgTree<T> tree;
    const auto a = tree.add_leaf(Torus<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(4), T(1)});
    const auto b = tree.add_leaf(Sphere<T>{Vec3<T>(-4, 0, 0), T(0.5)});
    tree.add_operation(CsgOp::difference, a, b);
    Ray<T> r = ray<T>(Vec3<T>(-10, 0, 0), Vec3<T>(1, 0, 0));
    const SpanList<T> s = csg_spans(r, tree);
    REQUIRE(s.size() == 3);
    CHECK(is_well_formed(s));
    check_span(s[0], T(5), T(5.5), 0, 1);
    check_span(s[1], T(6.5), T(7), 1, 0);
    check_span(s[2], T(13), T(15), 0, 0);
    CHECK(near_vec(s[0].in.normal, Vec3<T>(-1, 0, 0)));
    CHECK(near_vec(s[0].out.normal, Vec3<T>(1, 0, 0))); // the bite's entry normal (-x) negated
    CHECK(near_vec(s[1].in.normal, Vec3<T>(-1, 0, 0)));
    CHECK(near_vec(s[1].out.normal, Vec3<T>(1, 0, 0))); // inner equator of the tube
    r.t_min = T(5.25);
    const auto h = intersect(r, tree);
    REQUIRE(h);
    CHECK_THAT(h->t, Catch::Matchers::WithinULP(T(5.5), kCurvedUlp));
    CHECK(h->primitive == 1);
    CHECK(occluded(r, tree));
    // Over the top of the tube (z = 1): two tangent double roots, no volume, no span; the plain
    // torus query still reports the touch.
    const Ray<T> top = ray<T>(Vec3<T>(-10, 0, 1), Vec3<T>(1, 0, 0));
    CsgTree<T> lone;
    lone.add_leaf(Torus<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(4), T(1)});
    CHECK(csg_spans(top, lone).empty());
    CHECK_FALSE(intersect(top, lone));
    CHECK(intersect(top, Torus<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(4), T(1)}));
}

TEMPLATE_TEST_CASE("csg curved: an ellipsoid intersected with an infinite cylinder", "[csg][curved]", float, double)
{
    using T = TestType;
    CsgTree<T> tree;
    const auto a = tree.add_leaf(Ellipsoid<T>{Vec3<T>(0, 0, 0), Vec3<T>(4, 2, 2)});
    const auto b = tree.add_leaf(Cylinder<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 3), T(1), false});
    tree.add_operation(CsgOp::intersection, a, b);
    // Across the axis: ellipsoid x in [-4, 4], cylinder x in [-1, 1].
    SpanList<T> s = csg_spans(ray<T>(Vec3<T>(-10, 0, 0), Vec3<T>(1, 0, 0)), tree);
    REQUIRE(s.size() == 1);
    check_span(s[0], T(9), T(11), 1, 1);
    CHECK(near_vec(s[0].in.normal, Vec3<T>(-1, 0, 0)));
    // Along the axis (A = |d⊥|² = 0 exactly, origin inside): the cylinder is the whole line, the
    // ellipsoid's z in [-2, 2] decides.
    s = csg_spans(ray<T>(Vec3<T>(0, 0, -10), Vec3<T>(0, 0, 1)), tree);
    REQUIRE(s.size() == 1);
    check_span(s[0], T(8), T(12), 0, 0);
    CHECK(near_vec(s[0].in.normal, Vec3<T>(0, 0, -1)));
    // Parallel to the axis outside the tube: nothing.
    CHECK(csg_spans(ray<T>(Vec3<T>(3, 0, -10), Vec3<T>(0, 0, 1)), tree).empty());
    // The cylinder alone along its axis: one span (-inf, +inf), never a surface.
    CsgTree<T> tube;
    tube.add_leaf(Cylinder<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 3), T(1), false});
    s = csg_spans(ray<T>(Vec3<T>(0.5, 0, -10), Vec3<T>(0, 0, 1)), tube);
    REQUIRE(s.size() == 1);
    CHECK(s[0].in.t == -std::numeric_limits<T>::infinity());
    CHECK(s[0].out.t == std::numeric_limits<T>::infinity());
    CHECK(is_well_formed(s));
    CHECK_FALSE(intersect(ray<T>(Vec3<T>(0.5, 0, -10), Vec3<T>(0, 0, 1)), tube));
}

TEMPLATE_TEST_CASE("csg curved: coincident quadric surfaces in a union and a difference", "[csg][curved]", float, double)
{
    using T = TestType;
    // The same sphere of radius 2 twice: as a general quadric x² + y² + z² - 4 and as an
    // ellipsoid with radii 2. Both give exactly [8, 12] along the x axis from -10.
    Quadric<T> q;
    q.qxx = q.qyy = q.qzz = T(1);
    q.c = T(-4);
    const Ellipsoid<T> e{Vec3<T>(0, 0, 0), Vec3<T>(2, 2, 2)};
    const Ray<T> r = ray<T>(Vec3<T>(-10, 0, 0), Vec3<T>(1, 0, 0));
    for (int left = 0; left < 2; ++left) {
        CsgTree<T> tree;
        const auto a = left == 0 ? tree.add_leaf(q) : tree.add_leaf(e);
        const auto b = left == 0 ? tree.add_leaf(e) : tree.add_leaf(q);
        tree.add_operation(CsgOp::union_, a, b);
        const SpanList<T> s = csg_spans(r, tree);
        REQUIRE(s.size() == 1);
        check_span(s[0], T(8), T(12), 0, 0); // the left operand's surface wins
        const SpanList<T> sa = csg_spans(r, [&] {
            CsgTree<T> t2 = tree;
            t2.add_operation(CsgOp::difference, a, b);
            return t2;
        }());
        CHECK(sa.empty()); // A − A' with coincident ends: nothing left
    }
}

TEMPLATE_TEST_CASE("csg curved: unbounded quadrics and plane half-spaces", "[csg][curved]", float, double)
{
    using T = TestType;
    const T inf = std::numeric_limits<T>::infinity();
    // Hyperboloid of one sheet x² + y² - z² - 16 < 0 (the part around the z axis). Along z at
    // x = 5: f = 9 - (t - 10)², outside the sheet for t in (7, 13): spans (-inf, 7], [13, inf).
    Quadric<T> h;
    h.qxx = h.qyy = T(1);
    h.qzz = T(-1);
    h.c = T(-16);
    CsgTree<T> tree;
    tree.add_leaf(h);
    Ray<T> r = ray<T>(Vec3<T>(5, 0, -10), Vec3<T>(0, 0, 1));
    SpanList<T> s = csg_spans(r, tree);
    REQUIRE(s.size() == 2);
    CHECK(s[0].in.t == -inf);
    CHECK_THAT(s[0].out.t, Catch::Matchers::WithinULP(T(7), kCurvedUlp));
    CHECK_THAT(s[1].in.t, Catch::Matchers::WithinULP(T(13), kCurvedUlp));
    CHECK(s[1].out.t == inf);
    CHECK(near_vec(s[0].out.normal, Vec3<T>(5, 0, 3) / std::sqrt(T(34))));
    auto hit = intersect(r, tree); // the origin is inside: the first surface is the exit at 7
    REQUIRE(hit);
    CHECK_THAT(hit->t, Catch::Matchers::WithinULP(T(7), kCurvedUlp));
    // Bounded by the ball |p - (5,0,0)| <= 5 (t in [5, 15]).
    const auto ball = tree.add_leaf(Sphere<T>{Vec3<T>(5, 0, 0), T(5)});
    tree.add_operation(CsgOp::intersection, 0, ball);
    s = csg_spans(r, tree);
    REQUIRE(s.size() == 2);
    check_span(s[0], T(5), T(7), 1, 0);
    check_span(s[1], T(13), T(15), 0, 1);
    // Along the axis the whole line is inside (f = -(t - 10)² - 16 < 0: no root, a < 0, c < 0).
    CsgTree<T> lone;
    lone.add_leaf(h);
    s = csg_spans(ray<T>(Vec3<T>(0, 0, -10), Vec3<T>(0, 0, 1)), lone);
    REQUIRE(s.size() == 1);
    CHECK(s[0].in.t == -inf);
    CHECK(s[0].out.t == inf);
    // A capped cylinder: infinite cylinder ∩ (z < 1) ∩ (z > -1), the caps as plane quadrics.
    CsgTree<T> can;
    const auto cyl = can.add_leaf(Cylinder<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(1), false});
    const auto top = can.add_leaf(half_space<T>(Vec3<T>(0, 0, T(0.5)), T(-1)));    // z - 1 < 0
    const auto bottom = can.add_leaf(half_space<T>(Vec3<T>(0, 0, T(-0.5)), T(-1))); // -z - 1 < 0
    can.add_operation(CsgOp::intersection, can.add_operation(CsgOp::intersection, cyl, top), bottom);
    s = csg_spans(ray<T>(Vec3<T>(T(0.5), 0, -10), Vec3<T>(0, 0, 1)), can);
    REQUIRE(s.size() == 1);
    check_span(s[0], T(9), T(11), 2, 1);
    CHECK(near_vec(s[0].in.normal, Vec3<T>(0, 0, -1)));
    CHECK(near_vec(s[0].out.normal, Vec3<T>(0, 0, 1)));
    s = csg_spans(ray<T>(Vec3<T>(-10, 0, 0), Vec3<T>(1, 0, 0)), can); // the caps are whole lines here
    REQUIRE(s.size() == 1);
    check_span(s[0], T(9), T(11), 0, 0);
    // A two-sheet hyperboloid's inside -x² - y² + z² - 1 < 0, along z: between the sheets [9, 11].
    Quadric<T> two;
    two.qxx = two.qyy = T(-1);
    two.qzz = T(1);
    two.c = T(-1);
    CsgTree<T> t2;
    t2.add_leaf(two);
    s = csg_spans(ray<T>(Vec3<T>(0, 0, -10), Vec3<T>(0, 0, 1)), t2);
    REQUIRE(s.size() == 1);
    check_span(s[0], T(9), T(11), 0, 0);
}

TEMPLATE_TEST_CASE("csg curved: open shapes are not solids", "[csg][curved]", float, double)
{
    using T = TestType;
    static_assert(!std::is_constructible_v<CsgPrimitive<T>, Cone<T>>, "an open NFF cone is no CSG leaf");
    // A finite (open, capless) cylinder is accepted by the variant but contributes no span.
    CsgTree<T> tree;
    const auto a = tree.add_leaf(Cylinder<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(1), true});
    const auto b = tree.add_leaf(Sphere<T>{Vec3<T>(0, 0, 0), T(2)});
    tree.add_operation(CsgOp::union_, a, b);
    const SpanList<T> s = csg_spans(ray<T>(Vec3<T>(-10, 0, T(0.5)), Vec3<T>(1, 0, 0)), tree);
    REQUIRE(s.size() == 1);
    CHECK(s[0].in.primitive == 1);
    // Invalid curved leaves contribute nothing either.
    CsgTree<T> bad;
    bad.add_leaf(Torus<T>{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 0), T(4), T(1)});
    bad.add_leaf(Ellipsoid<T>{Vec3<T>(0, 0, 0), Vec3<T>(1, 0, 1)});
    bad.add_leaf(Quadric<T>{});
    bad.add_operation(CsgOp::union_, bad.add_operation(CsgOp::union_, 0, 1), 2);
    CHECK(csg_spans(ray<T>(Vec3<T>(-10, 0, 0), Vec3<T>(1, 0, 0)), bad).empty());
}

TEMPLATE_TEST_CASE("csg curved: random rays through curved trees against point classification", "[csg][curved]",
                   float, double)
{
    using T = TestType;
    // Torus ∪ ellipsoid − cylinder ∩ half-space; at points of the line well away from every span
    // end (relative margin 1e-3 of the t range) the spans must agree with the implicit functions.
    const Torus<T> tor{Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(3), T(1)};
    const Ellipsoid<T> ell{Vec3<T>(1, 0, 0), Vec3<T>(2, T(1.5), 1)};
    const Cylinder<T> cyl{Vec3<T>(0, 0, 0), Vec3<T>(1, 1, 0), T(0.75), false};
    const Quadric<T> hs = half_space<T>(Vec3<T>(0, T(0.5), 0), T(-2)); // y < 2
    CsgTree<T> tree;
    const auto n0 = tree.add_leaf(tor), n1 = tree.add_leaf(ell), n2 = tree.add_leaf(cyl), n3 = tree.add_leaf(hs);
    tree.add_operation(CsgOp::intersection,
                       tree.add_operation(CsgOp::difference, tree.add_operation(CsgOp::union_, n0, n1), n2), n3);
    auto classify = [&](const Vec3<double>& p) {
        const double R = 3, r = 1;
        const double qq = glm::dot(p, p), h = p.z;
        const double ft = (qq + R * R - r * r) * (qq + R * R - r * r) - 4 * R * R * (qq - h * h);
        const Vec3<double> w = (p - Vec3<double>(1, 0, 0)) / Vec3<double>(2, 1.5, 1);
        const bool in_e = glm::dot(w, w) < 1;
        const Vec3<double> ax = glm::normalize(Vec3<double>(1, 1, 0));
        const Vec3<double> perp = p - glm::dot(p, ax) * ax;
        const bool in_c = glm::dot(perp, perp) < 0.75 * 0.75;
        return ((ft < 0 || in_e) && !in_c) && p.y < 2;
    };
    Rng rng(test_seed());
    int checked = 0;
    for (int i = 0; i < 300; ++i) {
        const T ox = T(rng.uniform(-8, 8));
        const T oy = T(rng.uniform(-8, 8));
        const T oz = T(rng.uniform(-3, 3));
        const T tx = T(rng.uniform(-3, 3));
        const T ty = T(rng.uniform(-3, 3));
        const T tz = T(rng.uniform(-0.8, 0.8));
        const Vec3<T> o(ox, oy, oz), d = Vec3<T>(tx, ty, tz) - o;
        const Ray<T> r = ray<T>(o, d);
        const SpanList<T> s = csg_spans(r, tree);
        REQUIRE(is_well_formed(s));
        for (int k = 0; k <= 40; ++k) {
            const double t = -1.0 + 3.0 * k / 40.0;
            bool near_end = false;
            for (const auto& x : s)
                near_end = near_end || std::abs(t - double(x.in.t)) < 1e-3 || std::abs(t - double(x.out.t)) < 1e-3;
            if (near_end) continue;
            const Vec3<double> p = Vec3<double>(o) + t * Vec3<double>(d);
            const bool lib_inside = inside(s, T(t));
            INFO("ray " << i << " t " << t);
            CHECK(lib_inside == classify(p));
            ++checked;
        }
    }
    CHECK(checked > 9000);
}
