// conformance/oracle/tests/test_solve.cpp — solve()/classify() on cases with closed-form answers.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "oracle_test_util.hpp"
#include "sphere_cases.hpp"

using namespace oracle_test;
using rayproof::oracle::classify;
using rayproof::oracle::compare;
using rayproof::oracle::solve;
using rayproof::oracle::SphereAnswer;
using CGAL::Gmpq;

namespace {

const SphereInput head_on = make_input({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1);

void check_rational_root(const SphereAnswer& a, Verdict v, const Gmpq& root)
{
    REQUIRE(a.verdict == v);
    CHECK(a.root.is_rational());
    CHECK(compare(a.root, ExactRoot(root)) == 0);
}

} // namespace

TEST_CASE("unit sphere head-on: near root 4, far root 6", "[solve]")
{
    check_rational_root(solve(head_on, Precision::float64), Verdict::hit_near, Gmpq(4));
    check_rational_root(solve(head_on, Precision::float32), Verdict::hit_near, Gmpq(4));
    SphereInput in = head_on;
    in.t_min = 5; // between the roots: the origin side is inside
    check_rational_root(solve(in, Precision::float64), Verdict::hit_far, Gmpq(6));
    CHECK(classify(head_on, Precision::float64) == Verdict::hit_near);
}

TEST_CASE("3-4-5 rational roots, non-unit direction", "[solve]")
{
    // (t·2 - 10)^2 + 3^2 = 5^2  ->  2t - 10 = ±4  ->  t = 3, 7.
    const SphereInput in = make_input({-10, 0, 0}, {2, 0, 0}, {0, 3, 0}, 5);
    check_rational_root(solve(in, Precision::float64), Verdict::hit_near, Gmpq(3));
    SphereInput far = in;
    far.t_min = 3;
    check_rational_root(solve(far, Precision::float64), Verdict::hit_far, Gmpq(7));
}

TEST_CASE("irrational root 5 - sqrt(2)", "[solve]")
{
    // (t - 5)^2 + 1 + 1 = 4  ->  t = 5 ± sqrt(2).
    const SphereAnswer a = solve(make_input({0, 0, 0}, {0, 0, 1}, {1, 1, 5}, 2), Precision::float64);
    REQUIRE(a.verdict == Verdict::hit_near);
    CHECK_FALSE(a.root.is_rational());
    CHECK(compare(a.root, ExactRoot::quadratic(Gmpq(5), -1, Gmpq(2))) == 0);
    const double y = 0x1.cafb0ccc0621ap+1; // correctly rounded 5 - sqrt(2)
    CHECK(compare(a.root, y) < 0);         // 5 - sqrt 2 = 3.58578643762690495119...
    CHECK(compare(a.root, down(y)) > 0);
    CHECK(rayproof::oracle::to_double(a.root) == y);
}

TEST_CASE("tangent ray is a hit with the double root", "[solve]")
{
    // (t - 5)^2 + 1 = 1: D = 0 exactly, double root 5.
    const SphereInput in = make_input({-5, 1, 0}, {1, 0, 0}, {0, 0, 0}, 1);
    check_rational_root(solve(in, Precision::float64), Verdict::hit_near, Gmpq(5));
    SphereInput t_max_at_root = in;
    t_max_at_root.t_max = 5;
    check_rational_root(solve(t_max_at_root, Precision::float64), Verdict::hit_near, Gmpq(5));
    SphereInput t_min_at_root = in;
    t_min_at_root.t_min = 5; // the only root is excluded
    CHECK(solve(t_min_at_root, Precision::float64).verdict == Verdict::miss);
    SphereInput outside = in;
    outside.origin[1] = up(1.0);
    CHECK(solve(outside, Precision::float64).verdict == Verdict::miss);
    SphereInput inside = in;
    inside.origin[1] = down(1.0);
    CHECK(solve(inside, Precision::float64).verdict == Verdict::hit_near);
}

TEST_CASE("origin inside gives the far root", "[solve]")
{
    const SphereInput in = make_input({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, 1);
    check_rational_root(solve(in, Precision::float64), Verdict::hit_far, Gmpq(1));
}

TEST_CASE("origin exactly on the surface with t_min = 0", "[solve]")
{
    // Roots 0 and 2 when entering; 0 and -2 when leaving.
    const SphereInput entering = make_input({0, 0, -1}, {0, 0, 1}, {0, 0, 0}, 1);
    check_rational_root(solve(entering, Precision::float64), Verdict::hit_far, Gmpq(2));
    check_rational_root(solve(entering, Precision::float32), Verdict::hit_far, Gmpq(2));
    const SphereInput leaving = make_input({0, 0, -1}, {0, 0, -1}, {0, 0, 0}, 1);
    CHECK(solve(leaving, Precision::float64).verdict == Verdict::miss);
    SphereInput back = leaving;
    back.t_min = -inf; // then -2 is the first root
    check_rational_root(solve(back, Precision::float64), Verdict::hit_near, Gmpq(-2));
}

TEST_CASE("rays pointing away miss", "[solve]")
{
    CHECK(solve(make_input({0, 0, -5}, {0, 0, -1}, {0, 0, 0}, 1), Precision::float64).verdict == Verdict::miss);
    CHECK(solve(make_input({0, 0, -5}, {0, 1, 0}, {0, 0, 0}, 1), Precision::float64).verdict == Verdict::miss);
    CHECK(classify(make_input({3, 0, 0}, {1, 1e-3, 0}, {0, 0, 0}, 1), Precision::float64) == Verdict::miss);
}

TEST_CASE("t_max and t_min exactly at a root", "[solve]")
{
    SphereInput in = head_on;
    in.t_max = 4;
    check_rational_root(solve(in, Precision::float64), Verdict::hit_near, Gmpq(4));
    in.t_max = down(4.0);
    CHECK(solve(in, Precision::float64).verdict == Verdict::miss);
    in.t_max = std::nextafter(4.0f, 0.0f);
    CHECK(solve(in, Precision::float32).verdict == Verdict::miss);

    SphereInput at_min = head_on;
    at_min.t_min = 4;
    check_rational_root(solve(at_min, Precision::float64), Verdict::hit_far, Gmpq(6));
    at_min.t_min = down(4.0);
    check_rational_root(solve(at_min, Precision::float64), Verdict::hit_near, Gmpq(4));
    at_min.t_min = 6;
    CHECK(solve(at_min, Precision::float64).verdict == Verdict::miss);
    at_min.t_min = down(6.0);
    check_rational_root(solve(at_min, Precision::float64), Verdict::hit_far, Gmpq(6));
}

TEST_CASE("every invalid-input rule", "[solve]")
{
    auto verdict = [](const SphereInput& in) { return solve(in, Precision::float64).verdict; };
    for (int field = 0; field < 12; ++field) {
        SphereInput in = head_on;
        double* slot[12] = {&in.origin[0], &in.origin[1], &in.origin[2], &in.direction[0], &in.direction[1],
                            &in.direction[2], &in.center[0], &in.center[1], &in.center[2], &in.radius,
                            &in.t_min, &in.t_max};
        *slot[field] = qnan;
        CHECK(verdict(in) == Verdict::invalid);
        if (field < 10) { // infinities are invalid except in t_min / t_max
            *slot[field] = inf;
            CHECK(verdict(in) == Verdict::invalid);
            *slot[field] = -inf;
            CHECK(verdict(in) == Verdict::invalid);
        }
    }
    SphereInput zero_dir = head_on;
    zero_dir.direction[0] = -0.0;
    zero_dir.direction[1] = 0.0;
    zero_dir.direction[2] = -0.0;
    CHECK(verdict(zero_dir) == Verdict::invalid);
    for (double r : {0.0, -0.0, -1.0, -std::numeric_limits<double>::denorm_min()}) {
        SphereInput in = head_on;
        in.radius = r;
        CHECK(verdict(in) == Verdict::invalid);
    }
    SphereInput empty = head_on;
    empty.t_min = empty.t_max = 4;
    CHECK(verdict(empty) == Verdict::invalid);
    empty.t_min = 5;
    CHECK(verdict(empty) == Verdict::invalid);
    empty.t_min = inf;
    empty.t_max = inf;
    CHECK(verdict(empty) == Verdict::invalid);
    empty.t_min = -inf;
    empty.t_max = -inf;
    CHECK(verdict(empty) == Verdict::invalid);
    // Infinite bounds are fine.
    SphereInput both = head_on;
    both.t_min = -inf;
    check_rational_root(solve(both, Precision::float64), Verdict::hit_near, Gmpq(4));
    // t_min = maxT with t_max = +inf is valid but the clamped interval is empty.
    SphereInput top = head_on;
    top.t_min = std::numeric_limits<double>::max();
    CHECK(verdict(top) == Verdict::miss);
    // Tiny but valid values.
    SphereInput tiny = head_on;
    tiny.direction[2] = 0x1p-1000;
    check_rational_root(solve(tiny, Precision::float64), Verdict::hit_near, Gmpq(0x1p1002));
    tiny.direction[2] = std::numeric_limits<double>::denorm_min(); // roots 2^1076, 3·2^1075 > DBL_MAX
    CHECK(verdict(tiny) == Verdict::miss);
    CHECK_THROWS_AS(solve(make_input({0, 0, 0.1}, {0, 0, 1}, {0, 0, 0}, 1), Precision::float32),
                    std::invalid_argument);
}

TEST_CASE("float clamping of t_max = +inf and t_min = -inf", "[solve]")
{
    // Roots (2^100 ∓ 1)·2^100 ≈ 2^200 > FLT_MAX; all inputs are floats.
    const SphereInput in = make_input({0, 0, 0}, {0, 0, 0x1p-100}, {0, 0, 0x1p100}, 1);
    CHECK(solve(in, Precision::float32).verdict == Verdict::miss);
    const SphereAnswer d = solve(in, Precision::float64);
    check_rational_root(d, Verdict::hit_near, (Gmpq(0x1p100) - Gmpq(1)) * Gmpq(0x1p100));
    SphereInput behind = in;
    behind.direction[2] = -0x1p-100;
    behind.t_min = -inf;
    behind.t_max = 0;
    CHECK(solve(behind, Precision::float32).verdict == Verdict::miss);
    check_rational_root(solve(behind, Precision::float64), Verdict::hit_near,
                        -(Gmpq(0x1p100) + Gmpq(1)) * Gmpq(0x1p100));
    // A root just inside FLT_MAX stays a float hit.
    const SphereInput ok = make_input({0, 0, 0}, {0, 0, 1}, {0, 0, 0x1p127}, 0x1p100);
    check_rational_root(solve(ok, Precision::float32), Verdict::hit_near, Gmpq(0x1p127) - Gmpq(0x1p100));
}

TEST_CASE("extreme-exponent scaled copies stay hits with the scaled root", "[solve]")
{
    // Base: origin (0.25, -0.5, -5), direction +z, unit sphere: near root 5 - sqrt(11/16).
    for (int k = -1072; k <= 1019; ++k) {
        const double s = std::ldexp(1.0, k);
        for (int j : {0, -k / 2, 7}) {
            if (k - j > 1020) continue; // the root 2^(k-j)·4.17 must stay below DBL_MAX
            const double ds = std::ldexp(1.0, j);
            const SphereInput in = make_input({0.25 * s, -0.5 * s, -5 * s}, {0, 0, ds}, {0, 0, 0}, s);
            const SphereAnswer a = solve(in, Precision::float64);
            REQUIRE(a.verdict == Verdict::hit_near);
            // root = 2^(k-j) (5 - sqrt(11/16))
            const Gmpq scale = Gmpq(std::ldexp(1.0, k)) / Gmpq(ds);
            const ExactRoot want = ExactRoot::quadratic(Gmpq(5) * scale, -1, Gmpq(11, 16) * scale * scale);
            REQUIRE(compare(a.root, want) == 0);
        }
    }
}

TEST_CASE("oracle agrees with a slow root-locating reference on the case families", "[solve]")
{
    auto run = [](const auto& cases, Precision p) {
        for (const auto& k : cases) {
            const SphereInput in = from_case(k.ray, k.sphere);
            const SphereAnswer a = solve(in, p);
            REQUIRE(classify(in, p) == a.verdict);
            if (!rayproof::oracle::is_valid(in)) {
                REQUIRE(a.verdict == Verdict::invalid);
                continue;
            }
            const Reference r = reference(in, p);
            REQUIRE(a.verdict == r.verdict);
            if (r.verdict != Verdict::miss) REQUIRE(compare(a.root, r.root) == 0);
        }
    };
    namespace c = rayproof::cases;
    run(c::random_cases<double>(3000, 7), Precision::float64);
    run(c::random_cases<float>(3000, 7), Precision::float32);
    run(c::grazing<double>(2000, 8), Precision::float64);
    run(c::grazing<float>(2000, 8), Precision::float32);
    run(c::surface_origin<double>(2000, 9), Precision::float64);
    run(c::surface_origin<float>(2000, 9), Precision::float32);
    run(c::far_tiny<double>(2000, 10), Precision::float64);
    run(c::degenerate<double>(2000, 11), Precision::float64);
    run(c::degenerate<float>(2000, 11), Precision::float32);
}

TEST_CASE("float32 cases must hold floats", "[solve]")
{
    auto with_radius = [](double r) { return make_input({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, r); };
    const double fmax = std::numeric_limits<float>::max();
    for (double r : {0x1p-149, 0x1.fffffcp-127, fmax, double(0.1f), 1.0 + 0x1p-23})
        CHECK_NOTHROW(classify(with_radius(r), Precision::float32));
    for (double r : {0x1p-150, 0x1.8p-149, 0x1.fffffep-127, up(fmax), 1e39, 0.1, 1.0 + 0x1p-24, 0x1p-1074})
        CHECK_THROWS_AS(classify(with_radius(r), Precision::float32), std::invalid_argument);
    for (double r : {0x1p-150, 0.1, 1e39}) // any double is fine for float64
        CHECK_NOTHROW(classify(with_radius(r), Precision::float64));
}
