// conformance/oracle/tests/test_csg_oracle.cpp — solve_csg / combine_spans: the literal cases of
// lib/tests/test_csg.cpp with exact answers, coincident surfaces, tangencies, invalid trees, and
// the generator's random trees checked against exact point classification (an independent
// reference for the sweep: membership of rational points strictly between span ends).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include <rayproof/csg/tree.hpp>

#include "csg_cases.hpp"
#include "csg_oracle.hpp"
#include "test_planar_util.hpp"

using namespace planar_test;
using rayproof::oracle::combine_spans;
using rayproof::oracle::csg_box;
using rayproof::oracle::csg_no_primitive;
using rayproof::oracle::csg_sphere;
using rayproof::oracle::CsgAnswer;
using rayproof::oracle::CsgInput;
using rayproof::oracle::CsgNodeInput;
using rayproof::oracle::CsgOperation;
using rayproof::oracle::CsgPrimitiveInput;
using rayproof::oracle::CsgPrimitiveKind;
using rayproof::oracle::CsgSpan;
using rayproof::oracle::CsgVerdict;
using rayproof::oracle::primitive_spans;
using rayproof::oracle::solve_csg;

namespace {

constexpr auto U = CsgOperation::union_;
constexpr auto X = CsgOperation::intersection;
constexpr auto D = CsgOperation::difference;

CsgSpan span(double a, double b, std::uint32_t prim)
{
    CsgSpan s;
    s.in = {ExactRoot(a), prim};
    s.out = {ExactRoot(b), prim};
    return s;
}

bool end_is(const rayproof::oracle::CsgSpanEnd& e, const Gmpq& q, std::uint32_t prim)
{
    return is_exactly(e.t, q) && e.primitive == prim;
}

CsgAnswer solve(const RayInput& r, const CsgInput& t) { return solve_csg(r, t, f64); }

/// The bite: unit sphere minus a unit sphere centred at (1, 0, 0).
CsgInput bite()
{
    CsgInput t;
    const auto a = t.add_leaf(csg_sphere({0, 0, 0}, 1));
    const auto b = t.add_leaf(csg_sphere({1, 0, 0}, 1));
    t.add_operation(D, a, b);
    return t;
}

/// Two primitives p, q combined by op.
CsgInput pair(const CsgPrimitiveInput& p, const CsgPrimitiveInput& q, CsgOperation op)
{
    CsgInput t;
    const auto a = t.add_leaf(p);
    const auto b = t.add_leaf(q);
    t.add_operation(op, a, b);
    return t;
}

template <class T>
CsgInput to_input(const rayproof::CsgTree<T>& tree)
{
    CsgInput in;
    for (const auto& p : tree.primitives)
        std::visit(
            [&](const auto& s) {
                using P = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<P, rayproof::Sphere<T>>)
                    in.primitives.push_back(csg_sphere({double(s.center.x), double(s.center.y), double(s.center.z)},
                                                       double(s.radius)));
                else if constexpr (std::is_same_v<P, rayproof::Box<T>>)
                    in.primitives.push_back(csg_box({double(s.lo.x), double(s.lo.y), double(s.lo.z)},
                                                    {double(s.hi.x), double(s.hi.y), double(s.hi.z)}));
                else // the sphere-and-box generator (csg_cases) makes no other leaf
                    throw std::invalid_argument("test_csg_oracle: only sphere and box leaves are converted here");
            },
            p);
    for (const auto& n : tree.nodes) in.nodes.push_back(CsgNodeInput{n.leaf, static_cast<CsgOperation>(n.op), n.a, n.b});
    in.root = tree.root;
    return in;
}

template <class T>
RayInput to_input(const rayproof::Ray<T>& r)
{
    return make_ray({double(r.origin.x), double(r.origin.y), double(r.origin.z)},
                    {double(r.direction.x), double(r.direction.y), double(r.direction.z)}, double(r.t_min),
                    double(r.t_max));
}

// ---- the independent reference: exact point classification ----------------------------------

/// Strict interior of a primitive at the exact point e + q d (closed slab for d_k = 0 axes, the
/// library's rule for lines in a face plane); invalid primitives contain nothing.
bool contains(const RayInput& r, const CsgPrimitiveInput& p, const Gmpq& q)
{
    const std::array<Gmpq, 3> x = point_at(r, q);
    if (p.kind == CsgPrimitiveKind::sphere) {
        if (!(p.radius > 0) || !std::isfinite(p.radius)) return false;
        for (double c : p.center)
            if (!std::isfinite(c)) return false;
        Gmpq d2(0);
        for (int k = 0; k < 3; ++k) {
            const Gmpq dk = x[std::size_t(k)] - Gmpq(p.center[k]);
            d2 += dk * dk;
        }
        return d2 < Gmpq(p.radius) * Gmpq(p.radius);
    }
    for (int k = 0; k < 3; ++k) {
        if (!(p.lo[k] <= p.hi[k]) || !std::isfinite(p.lo[k]) || !std::isfinite(p.hi[k])) return false;
        if (r.direction[k] == 0) {
            if (r.origin[k] < p.lo[k] || r.origin[k] > p.hi[k]) return false;
        } else if (!(Gmpq(p.lo[k]) < x[std::size_t(k)] && x[std::size_t(k)] < Gmpq(p.hi[k]))) {
            return false;
        }
    }
    return true;
}

bool tree_contains(const RayInput& r, const CsgInput& t, std::uint32_t node, const Gmpq& q)
{
    const CsgNodeInput& n = t.nodes[node];
    if (n.leaf) return contains(r, t.primitives[n.a], q);
    const bool a = tree_contains(r, t, n.a, q), b = tree_contains(r, t, n.b, q);
    return n.op == U ? (a || b) : n.op == X ? (a && b) : (a && !b);
}

/// A rational strictly between the exact values u < v (bisection on rationals).
Gmpq between(const ExactRoot& u, const ExactRoot& v)
{
    Gmpq lo(u.lower()), hi(v.upper());
    for (;;) {
        const Gmpq m = (lo + hi) / Gmpq(2);
        const ExactRoot em(m);
        if (compare(em, u) <= 0) lo = m;
        else if (compare(em, v) >= 0) hi = m;
        else return m;
    }
}

bool strictly_inside(const std::vector<CsgSpan>& spans, const Gmpq& q)
{
    const ExactRoot eq(q);
    for (const CsgSpan& s : spans)
        if (compare(s.in.t, eq) < 0 && compare(eq, s.out.t) < 0) return true;
    return false;
}

/// Checks the oracle's span list of a valid tree against point classification between every
/// pair of consecutive distinct primitive span ends (and beyond the first and last), that every
/// result end is an end of its primitive's own span, and that the reported first surface is the
/// first end in (t_min', t_max'].
void check_against_points(const RayInput& r, const CsgInput& t, const CsgAnswer& a, Precision p)
{
    REQUIRE(rayproof::oracle::is_well_formed(a.spans));
    std::vector<ExactRoot> ends;
    std::vector<std::vector<CsgSpan>> own(t.primitives.size());
    for (std::uint32_t i = 0; i < t.primitives.size(); ++i) {
        own[i] = primitive_spans(r, t.primitives[i], i);
        for (const CsgSpan& s : own[i]) {
            ends.push_back(s.in.t);
            ends.push_back(s.out.t);
        }
    }
    std::sort(ends.begin(), ends.end(), [](const ExactRoot& x, const ExactRoot& y) { return compare(x, y) < 0; });
    ends.erase(std::unique(ends.begin(), ends.end(), [](const ExactRoot& x, const ExactRoot& y) { return compare(x, y) == 0; }),
               ends.end());
    std::vector<Gmpq> probes;
    if (ends.empty()) probes.push_back(Gmpq(0));
    else {
        probes.push_back(ends.front().rational_part() - Gmpq(1) - Gmpq(std::abs(ends.front().lower())));
        probes.push_back(ends.back().rational_part() + Gmpq(1) + Gmpq(std::abs(ends.back().upper())));
        for (std::size_t i = 0; i + 1 < ends.size(); ++i) probes.push_back(between(ends[i], ends[i + 1]));
    }
    for (const Gmpq& q : probes) REQUIRE(strictly_inside(a.spans, q) == tree_contains(r, t, t.root, q));
    for (const CsgSpan& s : a.spans)
        for (const auto* e : {&s.in, &s.out}) {
            REQUIRE(e->primitive < t.primitives.size());
            bool found = false;
            for (const CsgSpan& o : own[e->primitive])
                found = found || compare(o.in.t, e->t) == 0 || compare(o.out.t, e->t) == 0;
            REQUIRE(found);
        }
    // The first end in (t_min', t_max'], independently.
    const double big = p == Precision::float32 ? double(std::numeric_limits<float>::max()) : std::numeric_limits<double>::max();
    const double t0 = std::max(r.t_min, -big), t1 = std::min(r.t_max, big);
    const rayproof::oracle::CsgSpanEnd* first = nullptr;
    bool entering = false;
    if (t0 < t1)
        for (const CsgSpan& s : a.spans) {
            for (const auto* e : {&s.in, &s.out})
                if (!first && compare(e->t, t0) > 0 && compare(e->t, t1) <= 0) {
                    first = e;
                    entering = e == &s.in;
                }
        }
    REQUIRE((a.verdict == CsgVerdict::hit) == (first != nullptr));
    if (first) {
        CHECK(compare(a.t, first->t) == 0);
        CHECK(a.primitive == first->primitive);
        CHECK(a.entering == entering);
    }
}

} // namespace

TEST_CASE("csg oracle: combine_spans is the regularised set operation (lib/tests/test_csg.cpp)", "[csg]")
{
    const std::vector<CsgSpan> a = {span(1, 2, 0), span(4, 6, 0)};
    const std::vector<CsgSpan> b = {span(2, 3, 1), span(5, 7, 1)};
    auto r = combine_spans(a, b, U); // touching at 2: merged, no surface there
    REQUIRE(r.size() == 2);
    CHECK(end_is(r[0].in, 1, 0));
    CHECK(end_is(r[0].out, 3, 1));
    CHECK(end_is(r[1].in, 4, 0));
    CHECK(end_is(r[1].out, 7, 1));
    r = combine_spans(a, b, X); // touching in t = 2 only: no volume
    REQUIRE(r.size() == 1);
    CHECK(end_is(r[0].in, 5, 1));
    CHECK(end_is(r[0].out, 6, 0));
    r = combine_spans(a, b, D);
    REQUIRE(r.size() == 2);
    CHECK(end_is(r[0].out, 2, 0)); // a ends where b begins: left wins
    CHECK(end_is(r[1].out, 5, 1));
    CHECK(combine_spans(a, a, D).empty());
    r = combine_spans(a, a, U);
    REQUIRE(r.size() == 2);
    CHECK(r[0].in.primitive == 0);
    r = combine_spans({span(0, 4, 0)}, {span(2, 4, 1)}, D);
    REQUIRE(r.size() == 1);
    CHECK(end_is(r[0].out, 2, 1));
    // Irrational ends: exactly equal irrational values (1 + sqrt 2) meet exactly.
    CsgSpan s1, s2;
    s1.in = {ExactRoot::quadratic(Gmpq(1), 1, Gmpq(2)), 0};
    s1.out = {ExactRoot(Gmpq(3)), 0};
    s2.in = {ExactRoot(Gmpq(0)), 1};
    s2.out = {ExactRoot::quadratic(Gmpq(1, 2), 1, Gmpq(1, 2)), 1};
    // s2.out = 1/2 + sqrt(1/2) ~ 1.207 < s1.in = 1 + sqrt 2 ~ 2.414: disjoint, union has two spans.
    CHECK(combine_spans({s1}, {s2}, U).size() == 2);
    s2.out = {ExactRoot::quadratic(Gmpq(1), 1, Gmpq(2)), 1}; // touching exactly at 1 + sqrt 2
    r = combine_spans({s1}, {s2}, U);
    REQUIRE(r.size() == 1);
    CHECK(end_is(r[0].in, 0, 1));
    CHECK(combine_spans({s1}, {s2}, X).empty());
    // Invalid operands and operations are rejected.
    CHECK_THROWS_AS(combine_spans({span(2, 1, 0)}, {}, U), std::invalid_argument);
    CHECK_THROWS_AS(combine_spans({span(1, 2, 0), span(2, 3, 0)}, {}, U), std::invalid_argument);
    CHECK_THROWS_AS(combine_spans({}, {}, static_cast<CsgOperation>(3)), std::invalid_argument);
}

TEST_CASE("csg oracle: random span lists against point classification", "[csg]")
{
    Rng rng(seed(9101));
    auto random_list = [&](std::uint32_t prim) {
        std::vector<int> ends;
        const int n = rng.integer(0, 5);
        for (int i = 0; i < 2 * n; ++i) ends.push_back(rng.integer(0, 20));
        std::sort(ends.begin(), ends.end());
        ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
        if (ends.size() % 2) ends.pop_back();
        std::vector<CsgSpan> s;
        for (std::size_t i = 0; i + 1 < ends.size(); i += 2) s.push_back(span(ends[i], ends[i + 1], prim));
        return s;
    };
    for (int iter = 0; iter < 1000; ++iter) {
        const auto a = random_list(0), b = random_list(1);
        for (CsgOperation op : {U, X, D}) {
            const auto r = combine_spans(a, b, op);
            REQUIRE(rayproof::oracle::is_well_formed(r));
            for (int k = -1; k <= 21; ++k) {
                const Gmpq q = Gmpq(k) + Gmpq(1, 2);
                const bool ia = strictly_inside(a, q), ib = strictly_inside(b, q);
                const bool want = op == U ? (ia || ib) : op == X ? (ia && ib) : (ia && !ib);
                REQUIRE(strictly_inside(r, q) == want);
            }
        }
    }
}

TEST_CASE("csg oracle: the spherical bite", "[csg]")
{
    const CsgInput t = bite();
    CHECK(rayproof::oracle::is_valid(t));
    // From x = -3 along +x: the solid is x in [-1, 0], entry at t = 2 on sphere 0.
    CsgAnswer a = solve(make_ray({-3, 0, 0}, {1, 0, 0}), t);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, 2));
    CHECK(a.primitive == 0);
    CHECK(a.entering);
    REQUIRE(a.spans.size() == 1);
    CHECK(end_is(a.spans[0].in, 2, 0));
    CHECK(end_is(a.spans[0].out, 3, 1)); // the bite's surface at x = 0
    // From x = -0.5: inside; the exit is the bite's surface at x = 0 (t = 0.5, primitive 1).
    a = solve(make_ray({-0.5, 0, 0}, {1, 0, 0}), t);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1, 2)));
    CHECK(a.primitive == 1);
    CHECK_FALSE(a.entering);
    // From inside the bite (x = 0.5) along +x: nothing; along -x: x = 0 at t = 0.5, primitive 1.
    CHECK(solve(make_ray({0.5, 0, 0}, {1, 0, 0}), t).verdict == CsgVerdict::miss);
    a = solve(make_ray({0.5, 0, 0}, {-1, 0, 0}), t);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1, 2)));
    CHECK(a.primitive == 1);
    CHECK(a.entering);
    // Off axis (y = 0.5): irrational ends, sphere 0 enters at -sqrt(0.75), the bite starts at
    // x = 1 - sqrt(0.75): t = 3 - sqrt(3/4) and t = 4 - sqrt(3/4).
    a = solve(make_ray({-3, 0.5, 0}, {1, 0, 0}), t);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(compare(a.t, ExactRoot::quadratic(Gmpq(3), -1, Gmpq(3, 4))) == 0);
    CHECK_FALSE(a.t.is_rational());
    REQUIRE(a.spans.size() == 1);
    CHECK(compare(a.spans[0].out.t, ExactRoot::quadratic(Gmpq(4), -1, Gmpq(3, 4))) == 0);
    CHECK(a.spans[0].out.primitive == 1);
}

TEMPLATE_TEST_CASE("csg oracle: the rounded box (float and double inputs)", "[csg]", float, double)
{
    using T = TestType;
    const Precision p = std::is_same_v<T, float> ? f32 : f64;
    CsgInput t;
    const auto b = t.add_leaf(csg_box({-1, -1, -1}, {1, 1, 1}));
    const auto s = t.add_leaf(csg_sphere({0, 0, 0}, 1.5));
    t.add_operation(X, b, s);
    // Along the z axis the box decides: t = 3, primitive 0.
    CsgAnswer a = solve_csg(make_ray({0, 0, -4}, {0, 0, 1}), t, p);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, 3));
    CHECK(a.primitive == 0);
    // Along the diagonal the ball decides. With k = 1/sqrt(3) rounded to T, d = (k, k, k),
    // e = -4d: b/a = 4 exactly, D = 2.25·a, so t = 4 - sqrt(2.25/a), a = 3k² (irrational, about
    // 2.5), while the box's entry is 4 - 1/k (about 2.27).
    const T k = T(1) / std::sqrt(T(3));
    const double kd = double(k), m4 = double(T(-4) * k);
    a = solve_csg(make_ray({m4, m4, m4}, {kd, kd, kd}), t, p);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(a.primitive == 1);
    CHECK(a.entering);
    const Gmpq aa = Gmpq(3) * Gmpq(kd) * Gmpq(kd);
    CHECK(compare(a.t, ExactRoot::quadratic(Gmpq(4), -1, Gmpq(9, 4) / aa)) == 0);
    CHECK_FALSE(a.t.is_rational());
    CHECK(std::abs(rayproof::oracle::to_double(a.t) - 2.5) < 1e-6);
    REQUIRE(a.spans.size() == 1);
    CHECK(compare(a.spans[0].out.t, ExactRoot::quadratic(Gmpq(4), 1, Gmpq(9, 4) / aa)) == 0);
    // The ray stops before the ball: t_max just below the entry is a miss, at 3 a hit.
    a = solve_csg(make_ray({0, 0, -4}, {0, 0, 1}, 0, 2.9375), t, p);
    CHECK(a.verdict == CsgVerdict::miss);
    CHECK(a.spans.size() == 1);
    CHECK(solve_csg(make_ray({0, 0, -4}, {0, 0, 1}, 0, 3), t, p).verdict == CsgVerdict::hit);
    // From inside with t_min on the exit: the half-open interval excludes it.
    CHECK(solve_csg(make_ray({0, 0, -4}, {0, 0, 1}, 5, inf), t, p).verdict == CsgVerdict::miss);
    const double below5 = double(std::nextafter(T(5), T(0)));
    CHECK(solve_csg(make_ray({0, 0, -4}, {0, 0, 1}, below5, inf), t, p).verdict == CsgVerdict::hit);
}

TEST_CASE("csg oracle: invalid trees and inputs", "[csg]")
{
    const RayInput r = make_ray({0, 0, -4}, {0, 0, 1});
    CsgInput empty;
    CHECK_FALSE(rayproof::oracle::is_valid(empty));
    CsgAnswer a = solve(r, empty);
    CHECK(a.verdict == CsgVerdict::invalid);
    CHECK_FALSE(a.tree_valid);
    CHECK(a.ray_valid);
    // A cycle, an out-of-range leaf, a bad operation, an out-of-range root.
    CsgInput cyc;
    cyc.add_leaf(csg_sphere({0, 0, 0}, 1));
    cyc.nodes.push_back(CsgNodeInput{false, U, 0, 1});
    cyc.root = 1;
    CHECK(solve(r, cyc).verdict == CsgVerdict::invalid);
    CsgInput bad_leaf;
    bad_leaf.nodes.push_back(CsgNodeInput{true, U, 3, 0});
    CHECK(solve(r, bad_leaf).verdict == CsgVerdict::invalid);
    CsgInput bad_op;
    bad_op.add_leaf(csg_sphere({0, 0, 0}, 1));
    bad_op.nodes.push_back(CsgNodeInput{false, static_cast<CsgOperation>(7), 0, 0});
    bad_op.root = 1;
    CHECK(solve(r, bad_op).verdict == CsgVerdict::invalid);
    // A bad operation in a node the root does not reach still makes the tree invalid.
    CsgInput unreachable = bad_op;
    unreachable.root = 0;
    CHECK(solve(r, unreachable).verdict == CsgVerdict::invalid);
    CsgInput bad_root;
    bad_root.add_leaf(csg_sphere({0, 0, 0}, 1));
    bad_root.root = 1;
    CHECK(solve(r, bad_root).verdict == CsgVerdict::invalid);
    // Depth: a chain of 63 unions over a leaf has depth 64 (valid), one more is too deep.
    CsgInput deep;
    std::uint32_t top = deep.add_leaf(csg_sphere({0, 0, 0}, 1));
    for (int i = 0; i < rayproof::oracle::csg_max_depth - 1; ++i)
        top = deep.add_operation(U, top, deep.add_leaf(csg_box({-1, -1, -1}, {1, 1, 1})));
    CHECK(rayproof::oracle::is_valid(deep));
    a = solve(r, deep);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, 3));
    CHECK(a.primitive == 0); // sphere and box enter at z = -1 together: the left operand wins
    deep.add_operation(U, top, deep.add_leaf(csg_box({-1, -1, -1}, {1, 1, 1})));
    CHECK_FALSE(rayproof::oracle::is_valid(deep));
    CHECK(solve(r, deep).verdict == CsgVerdict::invalid);
    // Shared subtrees (a DAG) are valid; 40 levels of x ∪ x evaluate in linear time (memoised).
    CsgInput dag;
    top = dag.add_leaf(csg_box({-1, -1, -1}, {1, 1, 1}));
    for (int i = 0; i < 40; ++i) top = dag.add_operation(U, top, top);
    a = solve(r, dag);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, 3));
    // Invalid primitives contribute nothing; invalid rays are invalid.
    CsgInput t = pair(csg_sphere({qnan, 0, 0}, 1), csg_box({-1, -1, -1}, {1, 1, 1}), U);
    a = solve(r, t);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, 3));
    CHECK(a.primitive == 1);
    for (double radius : {0.0, -0.0, -1.0, inf, qnan})
        CHECK(solve(r, pair(csg_sphere({0, 0, 0}, radius), csg_box({-1, -1, -1}, {1, 1, 1}), U)).primitive == 1);
    for (const auto& box : {csg_box({1, -1, -1}, {-1, 1, 1}), csg_box({-1, -1, -inf}, {1, 1, 1}),
                            csg_box({-1, -1, -1}, {1, qnan, 1})})
        CHECK(solve(r, pair(box, csg_sphere({0, 0, 0}, 0.5), U)).primitive == 1);
    CHECK(solve(make_ray({0, 0, -4}, {0, 0, 0}), t).verdict == CsgVerdict::invalid);
    CHECK(solve(make_ray({qnan, 0, -4}, {0, 0, 1}), t).verdict == CsgVerdict::invalid);
    CHECK(solve(make_ray({0, 0, -4}, {0, 0, 1}, 1, 1), t).verdict == CsgVerdict::invalid);
    CHECK_FALSE(solve(make_ray({0, 0, -4}, {0, 0, 1}, 0, qnan), t).ray_valid);
    // Axis-parallel rays with ±0 components on a box face plane: the face plane is inside.
    a = solve(make_ray({1, 0, -4}, {-0.0, 0.0, 1}), t);
    REQUIRE(a.verdict == CsgVerdict::hit);
    CHECK(is_exactly(a.t, 3));
    CHECK(solve(make_ray({down(-1), 0, -4}, {-0.0, 0.0, 1}), t).verdict == CsgVerdict::miss);
    // Clamping: t_min = FLT_MAX with t_max = +inf is an empty interval for float32 (a valid miss).
    const double fmax = double(std::numeric_limits<float>::max());
    CHECK(solve_csg(make_ray({0, 0, -4}, {0, 0, 1}, fmax, inf), t, f32).verdict == CsgVerdict::miss);
    // Precision: a float32 case with a non-float primitive value is rejected.
    CHECK_THROWS_AS(solve_csg(r, pair(csg_sphere({0.1, 0, 0}, 1), csg_box({-1, -1, -1}, {1, 1, 1}), U), f32),
                    std::invalid_argument);
}

TEST_CASE("csg oracle: coincident surfaces", "[csg]")
{
    const CsgPrimitiveInput a = csg_box({0, 0, 0}, {2, 2, 2});
    const CsgPrimitiveInput b = csg_box({1, 0, 0}, {2, 2, 2}); // shares the face x = 2 (and three more)
    const RayInput fwd = make_ray({-1, 0.5, 0.5}, {1, 0, 0});
    const RayInput back = make_ray({3, 0.5, 0.5}, {-1, 0, 0});
    // A − B along +x: [1, 2] (x in [0, 1]); the exit is B's face x = 1; at t = 3 both exit together.
    CsgAnswer r = solve(fwd, pair(a, b, D));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].in, 1, 0));
    CHECK(end_is(r.spans[0].out, 2, 1));
    // Along -x both enter at x = 2 together: nothing; the solid starts where B ends (t = 2).
    r = solve(back, pair(a, b, D));
    REQUIRE(r.verdict == CsgVerdict::hit);
    CHECK(is_exactly(r.t, 2));
    CHECK(r.primitive == 1);
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].out, 3, 0));
    // A ∪ B, A ∩ B along -x: both enter at x = 2, the left operand's surface wins.
    CHECK(solve(back, pair(a, b, U)).primitive == 0);
    CHECK(solve(back, pair(b, a, U)).primitive == 0);
    CHECK(solve(back, pair(a, b, X)).primitive == 0);
    r = solve(back, pair(b, a, X));
    CHECK(r.primitive == 0);
    CHECK(end_is(r.spans[0].out, 2, 0)); // B (now primitive 0) exits at x = 1
    // Boxes sharing only a face from outside: the union merges, the intersection is empty.
    const CsgPrimitiveInput c = csg_box({2, 0, 0}, {3, 2, 2});
    r = solve(fwd, pair(a, c, U));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].out, 4, 1));
    CHECK(solve(fwd, pair(a, c, X)).verdict == CsgVerdict::miss);
    CHECK(solve(fwd, pair(a, c, X)).spans.empty());
    // A ray inside the shared face plane x = 2 (d_x = 0): both boxes contain the line, so the
    // intersection is the line segment's slab span in y.
    r = solve(make_ray({2, -1, 0.5}, {0, 1, 0}), pair(a, c, X));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].in, 1, 0));
    CHECK(end_is(r.spans[0].out, 3, 0));
    // Boxes sharing an edge (x = 2, y = 2): a ray along the edge line sees both; a ray crossing
    // the edge touches both in one point: no span.
    const CsgPrimitiveInput e = csg_box({2, 2, 0}, {3, 3, 2});
    r = solve(make_ray({2, 2, -1}, {0, 0, 1}), pair(a, e, X));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].in, 1, 0));
    CHECK(solve(make_ray({1, 1, 1}, {1, 1, 0}), pair(e, e, U)).spans.size() == 1);
    CHECK(solve(make_ray({1, 3, 1}, {1, -1, 0}), pair(a, e, U)).spans.empty());
    // Equal spheres (distinct primitives): irrational ends, exactly equal; left wins, A − A empty.
    const CsgPrimitiveInput s = csg_sphere({0, 0, 0}, 1);
    const RayInput off = make_ray({-3, 0.5, 0}, {1, 0, 0});
    r = solve(off, pair(s, s, U));
    REQUIRE(r.spans.size() == 1);
    CHECK(r.primitive == 0);
    CHECK(r.spans[0].out.primitive == 0);
    CHECK_FALSE(r.t.is_rational());
    CHECK(solve(off, pair(s, s, D)).verdict == CsgVerdict::miss);
    r = solve(off, pair(s, s, X));
    REQUIRE(r.spans.size() == 1);
    CHECK(r.spans[0].out.primitive == 0);
}

TEST_CASE("csg oracle: tangencies", "[csg]")
{
    const CsgPrimitiveInput s0 = csg_sphere({0, 0, 0}, 1), s1 = csg_sphere({2, 0, 0}, 1);
    const RayInput x_axis = make_ray({-3, 0, 0}, {1, 0, 0});
    // Tangent spheres: along the line of centres they touch at t = 3.
    CsgAnswer r = solve(x_axis, pair(s0, s1, U));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].in, 2, 0));
    CHECK(end_is(r.spans[0].out, 6, 1));
    CHECK(solve(x_axis, pair(s0, s1, X)).verdict == CsgVerdict::miss);
    r = solve(x_axis, pair(s0, s1, D));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].out, 4, 0)); // s0's own exit (left wins at the contact)
    // A tangent line (D = 0) has no span: the sphere is not hit, the box behind it is.
    const RayInput tangent = make_ray({-3, 1, 0}, {1, 0, 0});
    CHECK(primitive_spans(tangent, s0, 0).empty());
    r = solve(tangent, pair(s0, csg_box({-1, 0, -1}, {1, 1, 1}), U));
    REQUIRE(r.verdict == CsgVerdict::hit);
    CHECK(r.primitive == 1);
    CHECK(is_exactly(r.t, 2));
    // A sphere tangent to a box face (the point (1, 0, 0)): union merges, box − sphere ends with
    // the box's own face, sphere − box starts with the sphere's entry.
    const CsgPrimitiveInput box = csg_box({-1, -1, -1}, {1, 1, 1});
    r = solve(x_axis, pair(box, s1, U));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].in, 2, 0));
    CHECK(end_is(r.spans[0].out, 6, 1));
    r = solve(x_axis, pair(box, s1, D));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].out, 4, 0));
    r = solve(x_axis, pair(s1, box, D));
    REQUIRE(r.spans.size() == 1);
    CHECK(end_is(r.spans[0].in, 4, 0));
    CHECK(end_is(r.spans[0].out, 6, 0));
    // The corner of a box: the line through the corner only (entry == exit) gives no span.
    CHECK(primitive_spans(make_ray({2, 2, 0}, {1, 1, 1}), box, 0).empty());
    CHECK(primitive_spans(make_ray({2, 2, 2}, {1, 1, 1}), box, 0).size() == 1);
}

TEMPLATE_TEST_CASE("csg oracle: generator trees against exact point classification", "[csg]", float, double)
{
    using T = TestType;
    const Precision p = std::is_same_v<T, float> ? f32 : f64;
    const auto cases = rayproof::cases::csg_cases<T>(3000, seed(9102));
    const auto again = rayproof::cases::csg_cases<T>(50, seed(9102));
    for (std::size_t i = 0; i < again.size(); ++i) { // deterministic
        REQUIRE(again[i].shape.nodes.size() == cases[i].shape.nodes.size());
        REQUIRE(std::memcmp(&again[i].ray, &cases[i].ray, sizeof(again[i].ray)) == 0);
    }
    std::size_t hits = 0, invalid = 0, from_inside = 0, boxes_hit = 0, spheres_hit = 0, multi = 0;
    std::size_t kinds[rayproof::cases::csg_ray_kind_count] = {};
    for (const auto& k : cases) {
        const CsgInput t = to_input(k.shape);
        const RayInput r = to_input(k.ray);
        const CsgAnswer a = solve_csg(r, t, p);
        CHECK(a.tree_valid == rayproof::is_valid(k.shape));
        ++kinds[std::size_t(k.kind)];
        if (a.verdict == CsgVerdict::invalid) {
            ++invalid;
            continue;
        }
        check_against_points(r, t, a, p);
        if (a.verdict != CsgVerdict::hit) continue;
        ++hits;
        from_inside += !a.entering;
        multi += a.spans.size() > 1;
        (t.primitives[a.primitive].kind == CsgPrimitiveKind::box ? boxes_hit : spheres_hit) += 1;
    }
    CAPTURE(hits, invalid, from_inside, boxes_hit, spheres_hit, multi);
    CHECK(hits > cases.size() / 5);
    CHECK(invalid > 0);
    CHECK(invalid < cases.size() / 20);
    CHECK(from_inside > 0);
    CHECK(boxes_hit > 0);
    CHECK(spheres_hit > 0);
    CHECK(multi > 0);
    for (std::size_t c : kinds) CHECK(c > 0);
}

TEST_CASE("csg oracle: curved leaves (quadrics, infinite cylinders, ellipsoids)", "[csg]")
{
    using rayproof::oracle::csg_cylinder;
    using rayproof::oracle::csg_ellipsoid;
    using rayproof::oracle::csg_quadric;
    using rayproof::oracle::CylinderInput;
    using rayproof::oracle::EllipsoidInput;
    using rayproof::oracle::QuadricInput;
    // One-sheet hyperboloid x² + y² - z² - 16 < 0 along z at x = 5: (-inf, 7] and [13, +inf).
    const CsgPrimitiveInput hyp = csg_quadric(QuadricInput{1, 1, -1, 0, 0, 0, {0, 0, 0}, -16});
    CsgInput t;
    t.add_leaf(hyp);
    CsgAnswer a = solve(make_ray({5, 0, -10}, {0, 0, 1}), t);
    REQUIRE(a.spans.size() == 2);
    CHECK(a.spans[0].in.infinity == -1);
    CHECK(end_is(a.spans[0].out, 7, 0));
    CHECK(end_is(a.spans[1].in, 13, 0));
    CHECK(a.spans[1].out.infinity == 1);
    REQUIRE(a.verdict == CsgVerdict::hit); // the origin is inside: the exit at 7
    CHECK(is_exactly(a.t, 7));
    CHECK_FALSE(a.entering);
    // Along the axis: no root, a < 0: the whole line, never a surface.
    a = solve(make_ray({0, 0, -10}, {0, 0, 1}), t);
    REQUIRE(a.spans.size() == 1);
    CHECK(a.spans[0].in.infinity == -1);
    CHECK(a.spans[0].out.infinity == 1);
    CHECK(a.verdict == CsgVerdict::miss);
    // Capped cylinder: infinite cylinder ∩ (z < 1) ∩ (z > -1); along z at x = 1/2: [9, 11],
    // entry on the bottom plane (primitive 2), exit on the top plane (primitive 1).
    CsgInput can;
    const auto cyl = can.add_leaf(csg_cylinder(CylinderInput{{0, 0, 0}, {0, 0, 1}, 1, false}));
    const auto top = can.add_leaf(csg_quadric(QuadricInput{0, 0, 0, 0, 0, 0, {0, 0, 0.5}, -1}));
    const auto bottom = can.add_leaf(csg_quadric(QuadricInput{0, 0, 0, 0, 0, 0, {0, 0, -0.5}, -1}));
    can.add_operation(X, can.add_operation(X, cyl, top), bottom);
    a = solve(make_ray({0.5, 0, -10}, {0, 0, 1}), can);
    REQUIRE(a.spans.size() == 1);
    CHECK(end_is(a.spans[0].in, 9, 2));
    CHECK(end_is(a.spans[0].out, 11, 1));
    a = solve(make_ray({-10, 0, 0}, {1, 0, 0}), can);
    REQUIRE(a.spans.size() == 1);
    CHECK(end_is(a.spans[0].in, 9, 0));
    // A finite (open) cylinder is no solid: no span.
    CsgInput open;
    open.add_leaf(csg_cylinder(CylinderInput{{0, 0, 0}, {0, 0, 1}, 1, true}));
    CHECK(solve(make_ray({-10, 0, 0.5}, {1, 0, 0}), open).spans.empty());
    // Coincident surfaces: the sphere x² + y² + z² - 4 as a quadric and as an ellipsoid; the
    // left operand's surface wins, the difference is empty.
    const CsgPrimitiveInput qs = csg_quadric(QuadricInput{1, 1, 1, 0, 0, 0, {0, 0, 0}, -4});
    const CsgPrimitiveInput es = csg_ellipsoid(EllipsoidInput{{0, 0, 0}, {2, 2, 2}});
    a = solve(make_ray({-10, 0, 0}, {1, 0, 0}), pair(es, qs, U));
    REQUIRE(a.spans.size() == 1);
    CHECK(end_is(a.spans[0].in, 8, 0));
    CHECK(end_is(a.spans[0].out, 12, 0));
    CHECK(solve(make_ray({-10, 0, 0}, {1, 0, 0}), pair(qs, es, D)).spans.empty());
    // Tangent line of the ellipsoid (x = 2 plane touching): no span; an irrational chord.
    CHECK(solve(make_ray({-10, 2, 0}, {1, 0, 0}), pair(es, es, U)).spans.empty());
    a = solve(make_ray({-10, 1, 0}, {1, 0, 0}), pair(es, es, U));
    REQUIRE(a.spans.size() == 1);
    CHECK(compare(a.spans[0].in.t, ExactRoot::quadratic(Gmpq(10), -1, Gmpq(3))) == 0);
}
