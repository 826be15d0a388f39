// lib/tests/test_certified.cpp — the certified method's exactness on constructed cases whose
// exact answer is known analytically: far tiny spheres, grazing by one ULP, origins exactly on
// the surface, tangency at the interval ends, extreme magnitudes.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <rayproof/bounding_sphere.hpp>
#include <rayproof/detail/sphere_filter.hpp>

#include "test_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_test;

namespace {

constexpr rayproof::sphere_method::Certified cert{};

template <class T>
T up(T x) { return std::nextafter(x, std::numeric_limits<T>::infinity()); }
template <class T>
T down(T x) { return std::nextafter(x, -std::numeric_limits<T>::infinity()); }

// A certified hit at an exactly known t: classification, t within `ulps`, t_error encloses it,
// the exact outcome agrees, and occluded agrees.
template <class T>
void expect_hit(const Ray<T>& r, const Sphere<T>& s, T t_exact, std::uint64_t ulps = 1)
{
    INFO(describe(r, s));
    const auto h = rayproof::intersect(r, s, cert);
    CHECK(h.has_value());
    CHECK(rayproof::occluded(r, s, cert));
    if (!h) return;
    CHECK_THAT(h->t, WithinULP(t_exact, ulps));
    CHECK(std::abs((long double)h->t - (long double)t_exact) <= (long double)h->t_error);
    CHECK(certified_hit_is_exact(r, s, h));
}

template <class T>
void expect_miss(const Ray<T>& r, const Sphere<T>& s)
{
    INFO(describe(r, s));
    CHECK_FALSE(rayproof::intersect(r, s, cert).has_value());
    CHECK_FALSE(rayproof::occluded(r, s, cert));
    CHECK(exact_outcome(r, s) == rayproof::detail::SphereOutcome::miss);
}

// Hit whose exact t is irrational: checked against the exact quadratic only.
template <class T>
void expect_hit_exact_root(const Ray<T>& r, const Sphere<T>& s)
{
    INFO(describe(r, s));
    const auto h = rayproof::intersect(r, s, cert);
    CHECK(h.has_value());
    CHECK(rayproof::occluded(r, s, cert));
    if (!h) return;
    CHECK(finite(h->t_error));
    CHECK(certified_hit_is_exact(r, s, h));
}

} // namespace

TEMPLATE_TEST_CASE("certified: far tiny sphere", "[certified][far]", float, double)
{
    using T = TestType;
    // Unit sphere at distance L along z (1e7 in float, 1e15 in double: both exact), rays from
    // (x, 0, 0) along +z: hit iff x <= 1 exactly, tangent (t = L) at x = 1.
    const T L = std::is_same_v<T, float> ? T(1e7) : T(1e15);
    const auto s = sphere(Vec3<T>(0, 0, L), T(1));
    const auto dir = v3<T>(0, 0, 1);
    expect_hit_exact_root(ray(Vec3<T>(T(0.999), 0, 0), dir), s);
    expect_miss(ray(Vec3<T>(T(1.001), 0, 0), dir), s);
    expect_hit(ray(Vec3<T>(T(1), 0, 0), dir), s, L);
    expect_hit(ray(Vec3<T>(T(0), 0, 0), dir), s, L - T(1));
    // One ULP either side of the tangent offset.
    expect_hit_exact_root(ray(Vec3<T>(down(T(1)), 0, 0), dir), s);
    expect_miss(ray(Vec3<T>(up(T(1)), 0, 0), dir), s);
    // The same in the y direction and mirrored.
    expect_hit(ray(Vec3<T>(0, T(-1), 0), dir), s, L);
    expect_miss(ray(Vec3<T>(0, -up(T(1)), 0), dir), s);
    // Looking back from beyond the sphere.
    expect_hit(ray(Vec3<T>(T(1), 0, 2 * L), -dir), s, L);
}

TEMPLATE_TEST_CASE("certified: grazing by one ULP around exact tangency", "[certified][tangent]",
                   float, double)
{
    using T = TestType;
    const auto dir = v3<T>(0, 0, 1);
    // Unit sphere, origin (1, 0, -5): tangent at t = 5.
    const auto unit = sphere(v3<T>(0, 0, 0), T(1));
    expect_hit(ray(v3<T>(1, 0, -5), dir), unit, T(5));
    expect_hit_exact_root(ray(Vec3<T>(down(T(1)), 0, -5), dir), unit);
    expect_miss(ray(Vec3<T>(up(T(1)), 0, -5), dir), unit);
    expect_hit(ray(v3<T>(-1, 0, -5), dir), unit, T(5));
    expect_miss(ray(Vec3<T>(-up(T(1)), 0, -5), dir), unit);
    // Radius 5, offset (3, 4): 3^2 + 4^2 = 25 exactly.
    const auto five = sphere(v3<T>(0, 0, 0), T(5));
    expect_hit(ray(v3<T>(3, 4, -20), dir), five, T(20));
    expect_hit_exact_root(ray(Vec3<T>(down(T(3)), 4, -20), dir), five);
    expect_miss(ray(Vec3<T>(up(T(3)), 4, -20), dir), five);
    expect_miss(ray(Vec3<T>(3, up(T(4)), -20), dir), five);
    // Radius nudged instead of the origin.
    expect_hit_exact_root(ray(v3<T>(3, 4, -20), dir), sphere(v3<T>(0, 0, 0), up(T(5))));
    expect_miss(ray(v3<T>(3, 4, -20), dir), sphere(v3<T>(0, 0, 0), down(T(5))));
    // A diagonal direction (|d| = 3) tangent to radius 3 at the origin: the offset w = (2, -2, 1)
    // has |w| = 3 and w . d = 0, so e = w - 4 d touches the sphere at t = 4.
    const auto d3 = v3<T>(1, 2, 2);
    const auto three = sphere(v3<T>(0, 0, 0), T(3));
    expect_hit(ray(v3<T>(-2, -10, -7), d3), three, T(4));
    expect_miss(ray(v3<T>(-2, -10, -7), d3), sphere(v3<T>(0, 0, 0), down(T(3))));
}

TEMPLATE_TEST_CASE("certified: tangency and roots at the interval ends", "[certified][interval]",
                   float, double)
{
    using T = TestType;
    const auto unit = sphere(v3<T>(0, 0, 0), T(1));
    const auto tangent = ray(v3<T>(1, 0, -5), v3<T>(0, 0, 1));
    auto with = [](Ray<T> r, T lo, T hi) { r.t_min = lo; r.t_max = hi; return r; };
    expect_hit(with(tangent, T(0), T(5)), unit, T(5));   // touch at t_max: included
    expect_miss(with(tangent, T(0), down(T(5))), unit);  // just before
    expect_miss(with(tangent, T(5), T(10)), unit);       // touch at t_min: excluded
    expect_hit(with(tangent, down(T(5)), T(10)), unit, T(5));
    // Head-on roots 4 and 6 on the ends of the window.
    const auto head = ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1));
    expect_hit(with(head, T(4), T(6)), unit, T(6));
    expect_miss(with(head, T(4), down(T(6))), unit);
    expect_miss(with(head, T(6), T(100)), unit);
    expect_hit(with(head, -T(100), T(4)), unit, T(4));
}

TEMPLATE_TEST_CASE("certified: origin exactly on the surface with t_min = 0", "[certified][surface]",
                   float, double)
{
    using T = TestType;
    const auto unit = sphere(v3<T>(0, 0, 0), T(1));
    // (0, 0, -1) moving +z: the root at 0 is excluded, the far root 2 is reported.
    expect_hit(ray(v3<T>(0, 0, -1), v3<T>(0, 0, 1)), unit, T(2));
    {
        const auto h = rayproof::intersect(ray(v3<T>(0, 0, -1), v3<T>(0, 0, 1)), unit, cert);
        REQUIRE(h);
        CHECK(exact_outcome(ray(v3<T>(0, 0, -1), v3<T>(0, 0, 1)), unit) ==
              rayproof::detail::SphereOutcome::hit_far);
        CHECK_THAT(h->normal.z, WithinULP(T(1), 1));
    }
    // Moving -z: leaves immediately, miss.
    expect_miss(ray(v3<T>(0, 0, -1), v3<T>(0, 0, -1)), unit);
    // Moving along the tangent plane: double root at 0, excluded: miss.
    expect_miss(ray(v3<T>(0, 0, -1), v3<T>(1, 0, 0)), unit);
    // A non-axis point on the radius-5 sphere: (3, 4, 0).
    const auto five = sphere(v3<T>(0, 0, 0), T(5));
    expect_hit(ray(v3<T>(3, 4, 0), v3<T>(-3, -4, 0)), five, T(2));
    expect_hit(ray(v3<T>(3, 4, 0), v3<T>(-6, -8, 0)), five, T(1));
    expect_miss(ray(v3<T>(3, 4, 0), v3<T>(3, 4, 0)), five);
    expect_miss(ray(v3<T>(3, 4, 0), v3<T>(0, 0, 1)), five);
    // With t_min = -inf the root at 0 (near) is the first one.
    expect_hit(ray(v3<T>(3, 4, 0), v3<T>(-3, -4, 0), -std::numeric_limits<T>::infinity()), five, T(0));
    // The origin one ULP inside / outside the surface: hits the far root / the near root just ahead.
    expect_hit_exact_root(ray(Vec3<T>(0, 0, up(T(-1))), v3<T>(0, 0, 1)), unit);
    expect_hit_exact_root(ray(Vec3<T>(0, 0, down(T(-1))), v3<T>(0, 0, 1)), unit);
    {
        const auto h = rayproof::intersect(ray(Vec3<T>(0, 0, down(T(-1))), v3<T>(0, 0, 1)), unit, cert);
        REQUIRE(h);
        CHECK(h->t < T(1e-3)); // the near root, a few ULP ahead, not the far one
    }
}

TEMPLATE_TEST_CASE("certified: extreme magnitudes", "[certified][range]", float, double)
{
    using T = TestType;
    // The head-on case scaled by 2^k: centre (3, -2, 7) 2^k, radius 2^k, origin 5 2^k before it;
    // direction 2^j (j in a few values): t = 4 2^(k - j) exactly.
    const int k_lo = std::is_same_v<T, float> ? -140 : -1000;
    const int k_hi = std::is_same_v<T, float> ? 120 : 1000;
    const int min_exp = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits; // denorm_min = 2^min_exp
    const int max_exp = std::numeric_limits<T>::max_exponent - 1;
    int checked = 0;
    for (int k = k_lo; k <= k_hi; ++k) {
        for (int j : {0, -7, 5, -60, 40}) {
            const int tk = k - j + 2; // t = 2^tk
            if (tk < min_exp || tk > max_exp - 1) continue;
            if (j < min_exp + 4 || j > max_exp) continue;
            const T p = std::ldexp(T(1), k);
            const auto s = sphere(Vec3<T>(3 * p, -2 * p, 7 * p), p);
            const auto r = ray(Vec3<T>(3 * p, -2 * p, 2 * p), Vec3<T>(0, 0, std::ldexp(T(1), j)));
            CAPTURE(k, j);
            const T t_exact = std::ldexp(T(1), tk);
            expect_hit(r, s, t_exact, 2);
            // From inside (the centre): the far root at 2^(k - j).
            const auto ri = ray(s.center, r.direction);
            const int tf = k - j;
            if (tf >= min_exp) expect_hit(ri, s, std::ldexp(T(1), tf), 2);
            ++checked;
        }
    }
    CHECK(checked > 500);
}

TEMPLATE_TEST_CASE("certified: random cases scaled by powers of two", "[certified][range]", float,
                   double)
{
    using T = TestType;
    // Scaling positions and radius by 2^k and the direction by 2^j (t by 2^(k - j)) keeps the
    // geometry; the exact stage decides the scaled inputs as given (subnormal rounding included).
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 13);
    const int k_lo = std::is_same_v<T, float> ? -140 : -1100;
    const int k_hi = std::is_same_v<T, float> ? 100 : 1000;
    int checked = 0, hits = 0, failures = 0;
    for (int i = 0; i < 40000; ++i) {
        const auto [r0, s0] = random_case<T>(rng);
        const int k = rng.integer(k_lo, k_hi), j = rng.integer(-40, 40);
        const auto sc = [](const Vec3<T>& v, int e) {
            return Vec3<T>(std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e));
        };
        const Ray<T> r{sc(r0.origin, k), sc(r0.direction, j), std::ldexp(r0.t_min, k - j),
                       std::ldexp(r0.t_max, k - j)};
        const Sphere<T> s{sc(s0.center, k), std::ldexp(s0.radius, k)};
        if (!expected_valid(r, s)) continue;
        ++checked;
        const auto h = rayproof::intersect(r, s, cert);
        hits += h.has_value();
        if (!certified_hit_is_exact(r, s, h) || rayproof::occluded(r, s, cert) != h.has_value()) {
            if (++failures <= 10) { // report the first few only
                INFO("case " << i << " k " << k << " j " << j << " exact "
                             << outcome_name(exact_outcome(r, s)) << " certified "
                             << (h ? "hit" : "miss") << "  " << describe(r, s));
                CHECK(false);
            }
        }
    }
    CAPTURE(checked, hits, failures);
    CHECK(failures == 0);
    CHECK(hits > 5000);
}

TEST_CASE("certified: double inputs whose stage-0 products underflow", "[certified][range][underflow]")
{
    // The head-on case scaled by 2^-539, direction 2^5 (t = 2^-542 exactly). In double, |Δp|^2 =
    // 25 2^-1078 and R^2 = 2^-1078 underflow, so the naive discriminant of stage 0 evaluates to
    // -7 2^-1068 while the exact one is +2^-1068. Stage 0's underflow term
    // underflow_eta<double>() * (...) must cover this; underflow_eta<double>() is
    // denorm_min / 2, which rounds to 0.
    const double p = std::ldexp(1.0, -539);
    const auto s = sphere(Vec3<double>(3 * p, -2 * p, 7 * p), p);
    const auto r = ray(Vec3<double>(3 * p, -2 * p, 2 * p), Vec3<double>(0, 0, 32));
    INFO(describe(r, s));
    REQUIRE(exact_outcome(r, s) == rayproof::detail::SphereOutcome::hit_near);
    CHECK(rayproof::detail::underflow_eta<double>() > 0); // documented as 2^-1075
    const auto q = rayproof::detail::make_query<double>(r, s);
    CHECK_FALSE(rayproof::detail::certainly_misses_line<double, true>(q.e, q.d, q.c, q.radius));
    expect_hit(r, s, std::ldexp(1.0, -542));
    CHECK(rayproof::may_intersect(r, s)); // conservative guard: must not reject a hit
}
