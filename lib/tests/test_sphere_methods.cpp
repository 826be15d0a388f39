// lib/tests/test_sphere_methods.cpp — the basic geometry every sphere method must get right:
// head-on hits, inside origins, misses, non-unit directions, the (t_min, t_max] window and the
// normal. All constructed cases have exactly representable roots.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_test;

namespace {

template <class T, class M>
void check_hit(const Ray<T>& r, const Sphere<T>& s, M m, T expected_t, std::uint64_t ulps)
{
    INFO("method " << M::name << "  " << describe(r, s));
    const auto h = rayproof::intersect(r, s, m);
    REQUIRE(h.has_value());
    CHECK_THAT(h->t, WithinULP(expected_t, ulps));
    CHECK(rayproof::occluded(r, s, m));
    CHECK(h->primitive == rayproof::no_primitive);
}

template <class T, class M>
void check_miss(const Ray<T>& r, const Sphere<T>& s, M m)
{
    INFO("method " << M::name << "  " << describe(r, s));
    CHECK_FALSE(rayproof::intersect(r, s, m).has_value());
    CHECK_FALSE(rayproof::occluded(r, s, m));
}

} // namespace

TEMPLATE_TEST_CASE("sphere methods: head-on hit from outside", "[sphere]", float, double)
{
    using T = TestType;
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    const auto r = ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1));
    for_each_method([&](auto m) {
        check_hit(r, s, m, T(4), 0);
        const auto h = rayproof::intersect(r, s, m);
        REQUIRE(h);
        CHECK(h->t == T(4)); // every form computes this root exactly
        CHECK_THAT(h->normal.x, WithinULP(T(0), 0));
        CHECK_THAT(h->normal.y, WithinULP(T(0), 0));
        CHECK_THAT(h->normal.z, WithinULP(T(-1), 0));
    });
    // An off-centre sphere: centre (3, -2, 7), radius 2, ray along +x through its centre.
    const auto s2 = sphere(v3<T>(3, -2, 7), T(2));
    const auto r2 = ray(v3<T>(-10, -2, 7), v3<T>(1, 0, 0));
    for_each_method([&](auto m) { check_hit(r2, s2, m, T(11), 0); });
}

TEMPLATE_TEST_CASE("sphere methods: origin inside reports the far root", "[sphere]", float, double)
{
    using T = TestType;
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    for_each_method([&](auto m) {
        check_hit(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1)), s, m, T(1), 0);
        check_hit(ray(v3<T>(0, 0, -0.5), v3<T>(0, 0, 1)), s, m, T(1.5), 0);
        check_hit(ray(v3<T>(0, 0, 0.5), v3<T>(0, 0, -1)), s, m, T(1.5), 0);
        const auto h = rayproof::intersect(ray(v3<T>(0, 0, -0.5), v3<T>(0, 0, 1)), s, m);
        REQUIRE(h);
        CHECK(h->normal.z > T(0)); // leaving: the outward normal faces along the ray
        CHECK(glm::dot(h->normal, v3<T>(0, 0, 1)) > T(0));
    });
}

TEMPLATE_TEST_CASE("sphere methods: ray pointing away misses", "[sphere]", float, double)
{
    using T = TestType;
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    for_each_method([&](auto m) {
        check_miss(ray(v3<T>(0, 0, -5), v3<T>(0, 0, -1)), s, m);
        check_miss(ray(v3<T>(0, 0, 5), v3<T>(0, 0, 1)), s, m);
        check_miss(ray(v3<T>(3, 3, 3), v3<T>(1, 1, 1)), s, m);
        // The line misses entirely.
        check_miss(ray(v3<T>(2, 0, -5), v3<T>(0, 0, 1)), s, m);
    });
}

TEMPLATE_TEST_CASE("sphere methods: exactly tangent ray", "[sphere][tangent]", float, double)
{
    using T = TestType;
    // origin (1, 0, -5), direction +z, unit sphere: the exact discriminant is 0, touch at t = 5.
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    const auto r = ray(v3<T>(1, 0, -5), v3<T>(0, 0, 1));

    const auto h = rayproof::intersect(r, s, rayproof::sphere_method::certified);
    REQUIRE(h.has_value());
    CHECK(std::abs(double(h->t) - 5.0) <= double(h->t_error));
    CHECK_THAT(h->t, WithinULP(T(5), 0));
    CHECK(rayproof::occluded(r, s, rayproof::sphere_method::certified));

    // The plain forms have no contract here. Documented behaviour (observed, not asserted): with
    // these exactly representable inputs all of naive, geometric, press and geometric_press compute
    // a discriminant of exactly 0 and report the double root t = 5 as a hit. CHECK_NOFAIL records a
    // change without failing.
    for_each_method([&](auto m) {
        const auto hm = rayproof::intersect(r, s, m);
        INFO("method " << decltype(m)::name << (hm ? " hits" : " misses"));
        CHECK_NOFAIL(hm.has_value());
        if (hm) {
            CHECK_NOFAIL(hm->t == T(5));
            CHECK(finite(hm->t));
        }
        CHECK(rayproof::occluded(r, s, m) == hm.has_value());
    });
}

TEMPLATE_TEST_CASE("sphere methods: non-unit directions scale t", "[sphere]", float, double)
{
    using T = TestType;
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    for_each_method([&](auto m) {
        const std::uint64_t ulps = std::is_same_v<decltype(m), const rayproof::sphere_method::Certified> ? 1 : 4;
        // |d| = 2: t halves (exact).
        check_hit(ray(v3<T>(0, 0, -5), v3<T>(0, 0, 2)), s, m, T(2), 0);
        // |d| = 1e-3: t = 4 / fl(1e-3), about 4000, correctly rounded from long double.
        const T small = T(1e-3);
        const T expected = static_cast<T>(4.0L / static_cast<long double>(small));
        check_hit(ray(v3<T>(0, 0, -5), Vec3<T>(0, 0, small)), s, m, expected, ulps);
        // A power of two far from 1 in both directions (exact).
        check_hit(ray(v3<T>(0, 0, -5), Vec3<T>(0, 0, std::ldexp(T(1), -20))), s, m, std::ldexp(T(4), 20), 0);
        check_hit(ray(v3<T>(0, 0, -5), Vec3<T>(0, 0, std::ldexp(T(1), 20))), s, m, std::ldexp(T(4), -20), 0);
        // A diagonal direction of length 3: d = (1, 2, 2), from -5 * d / 3... use integer points:
        // origin (-3, -6, -6) = -3 * (1, 2, 2), sphere radius 3 at the origin: |o| = 9, t = 2.
        check_hit(ray(v3<T>(-3, -6, -6), v3<T>(1, 2, 2)), sphere(v3<T>(0, 0, 0), T(3)), m, T(2), ulps);
    });
}

TEMPLATE_TEST_CASE("sphere methods: t_min excluded and t_max included", "[sphere][interval]", float,
                   double)
{
    using T = TestType;
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    const auto o = v3<T>(0, 0, -5);
    const auto d = v3<T>(0, 0, 1);
    const T inf = std::numeric_limits<T>::infinity();
    const auto below = [](T x) { return std::nextafter(x, -std::numeric_limits<T>::infinity()); };
    const auto above = [](T x) { return std::nextafter(x, std::numeric_limits<T>::infinity()); };
    for_each_method([&](auto m) {
        check_hit(ray(o, d, T(0), T(4)), s, m, T(4), 0);           // t exactly at t_max: included
        check_miss(ray(o, d, T(0), below(T(4))), s, m);             // just before the surface
        check_hit(ray(o, d, T(4), inf), s, m, T(6), 0);             // t_min = near root: far root
        check_miss(ray(o, d, T(4), T(5)), s, m);                    // (4, 5] holds no root
        check_hit(ray(o, d, below(T(4)), T(5)), s, m, T(4), 0);     // near root just inside
        check_hit(ray(o, d, T(4), T(6)), s, m, T(6), 0);            // far root at t_max
        check_miss(ray(o, d, T(6), inf), s, m);                     // both roots at or before t_min
        check_hit(ray(o, d, below(T(6)), inf), s, m, T(6), 0);
        check_miss(ray(o, d, T(4), below(T(6))), s, m);
        check_hit(ray(o, d, -inf, inf), s, m, T(4), 0);             // infinite bounds allowed
        check_hit(ray(o, d, -inf, T(4)), s, m, T(4), 0);
        check_miss(ray(o, d, -inf, T(3)), s, m);
        check_hit(ray(o, d, T(-100), above(T(4))), s, m, T(4), 0);
        // Negative t: the ray extends backwards when t_min < 0.
        check_hit(ray(v3<T>(0, 0, 5), d, T(-10), T(0)), s, m, T(-6), 0);
    });
}

TEMPLATE_TEST_CASE("sphere methods: normal is unit and outward", "[sphere][normal]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 1);
    const double tol = std::is_same_v<T, float> ? 1e-4 : 1e-10;
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3<double> c = rng.in_ball(10);
        const double radius = rng.uniform(0.5, 3);
        // Aim at a point inside the sphere from a moderate distance (no far-sphere cancellation).
        const Vec3<double> target = c + rng.in_ball(radius * 0.95);
        const Vec3<double> e = c + rng.unit_vector() * rng.uniform(radius * 1.1, radius * 8);
        const Vec3<double> dir = (target - e) * rng.uniform(0.25, 4);
        const Ray<T> r = ray(Vec3<T>(e), Vec3<T>(dir));
        const Sphere<T> s = sphere(Vec3<T>(c), T(radius));
        for_each_method([&](auto m) {
            INFO("method " << decltype(m)::name << "  " << describe(r, s));
            const auto h = rayproof::intersect(r, s, m);
            REQUIRE(h.has_value());
            ++hits;
            const long double len = std::sqrt((long double)h->normal.x * h->normal.x +
                                              (long double)h->normal.y * h->normal.y +
                                              (long double)h->normal.z * h->normal.z);
            CHECK(std::abs(double(len) - 1.0) <= tol);
            // Entering from outside: the normal faces the ray and points from centre to hit point.
            CHECK(glm::dot(widen<double>(h->normal), widen<double>(r.direction)) < 0);
            const Vec3<double> p = widen<double>(r.origin) + double(h->t) * widen<double>(r.direction);
            CHECK(glm::dot(widen<double>(h->normal), p - widen<double>(s.center)) > 0);
        });
    }
    CHECK(hits == 2000 * 5);
}
