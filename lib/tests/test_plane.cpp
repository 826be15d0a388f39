// lib/tests/test_plane.cpp — ray–plane methods: exact t on constructed cases, parallel rays,
// the front-face option, tiny n·d, non-unit directions, interval ends, invalid inputs, and the
// certified method against an exact reference on random and near-degenerate cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "test_planar_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_test;
namespace pm = rayproof::plane_method;

namespace {

template <class T>
Plane<T> plane(double a, double b, double c, double d)
{
    return Plane<T>{v3<T>(a, b, c), T(d)};
}

// Both methods agree with a known exact t; certified's t_error encloses it; occluded agrees.
template <class T, class M>
void expect_hit(const Ray<T>& r, const Plane<T>& p, T t_exact, M method, bool certified)
{
    INFO(describe(r) << " plane " << describe(p) << " method " << M::name);
    const auto h = rayproof::intersect(r, p, method);
    REQUIRE(h.has_value());
    CHECK(rayproof::occluded(r, p, method));
    CHECK_THAT(h->t, WithinULP(t_exact, 1));
    CHECK(h->primitive == rayproof::no_primitive);
    CHECK(std::isnan(h->u));
    CHECK(std::isnan(h->v));
    // Normal: unit, facing the origin (against the direction).
    CHECK(std::abs(glm::dot(widen<double>(h->normal), widen<double>(h->normal)) - 1) < 1e-6);
    CHECK(exact_dot_sign(h->normal, r.direction) < 0);
    if (certified) {
        CHECK(finite(h->t_error));
        CHECK(h->t_error <=
              std::ldexp(std::abs(h->t), -45) + std::ldexp(std::abs(h->t), -std::numeric_limits<T>::digits));
        CHECK(encloses_plane_t(r, p, h->t, h->t_error));
    } else {
        CHECK(std::isinf(h->t_error));
    }
}

template <class T, class M>
void expect_miss(const Ray<T>& r, const Plane<T>& p, M method)
{
    INFO(describe(r) << " plane " << describe(p) << " method " << M::name);
    CHECK_FALSE(rayproof::intersect(r, p, method).has_value());
    CHECK_FALSE(rayproof::occluded(r, p, method));
}

template <class T>
T up(T x) { return std::nextafter(x, std::numeric_limits<T>::infinity()); }
template <class T>
T down(T x) { return std::nextafter(x, -std::numeric_limits<T>::infinity()); }

} // namespace

TEMPLATE_TEST_CASE("plane: exact t for axis and oblique planes", "[plane]", float, double)
{
    using T = TestType;
    auto both = [](const Ray<T>& r, const Plane<T>& p, T t) {
        expect_hit(r, p, t, pm::lecture, false);
        expect_hit(r, p, t, pm::certified, true);
    };
    // z = 3 from the origin along +z: t = 3; direction of length 2: t = 1.5 (t in units of |d|).
    both(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1)), plane<T>(0, 0, 1, -3), T(3));
    both(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 2)), plane<T>(0, 0, 1, -3), T(1.5));
    both(ray(v3<T>(1, 2, 0), v3<T>(0.25, -1, 0.5)), plane<T>(0, 0, 1, -3), T(6));
    // Back side: the normal is flipped toward the origin.
    both(ray(v3<T>(0, 0, 10), v3<T>(0, 0, -1)), plane<T>(0, 0, 1, -3), T(7));
    // Non-unit normal and oblique plane x + y + z = 6 (n = (2,2,2), D = -12), from (0,0,0) along (1,1,1): t = 2.
    both(ray(v3<T>(0, 0, 0), v3<T>(1, 1, 1)), plane<T>(2, 2, 2, -12), T(2));
    // x = -5 plane, ray along -x.
    both(ray(v3<T>(3, 1, 1), v3<T>(-4, 0, 0)), plane<T>(1, 0, 0, 5), T(2));
    // Huge and tiny magnitudes (exact in float): plane z = 2^60, direction 2^-20.
    both(ray(v3<T>(0, 0, 0), v3<T>(0, 0, std::ldexp(1.0, -20))), plane<T>(0, 0, 1, -std::ldexp(1.0, 60)),
         T(std::ldexp(1.0, 80)));
}

TEMPLATE_TEST_CASE("plane: normal orientation and value", "[plane]", float, double)
{
    using T = TestType;
    const Plane<T> p = plane<T>(0, 0, 4, -8); // z = 2, normal +z (length 4)
    const auto front = rayproof::intersect(ray(v3<T>(0, 0, 5), v3<T>(0, 0, -1)), p);
    const auto back = rayproof::intersect(ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1)), p);
    REQUIRE(front);
    REQUIRE(back);
    CHECK(front->normal == v3<T>(0, 0, 1));
    CHECK(back->normal == v3<T>(0, 0, -1));
}

TEMPLATE_TEST_CASE("plane: parallel rays miss", "[plane]", float, double)
{
    using T = TestType;
    const Plane<T> p = plane<T>(1, 1, 0, -1);
    // n·d == 0 exactly: beside the plane, and lying in it.
    expect_miss(ray(v3<T>(0, 0, 0), v3<T>(1, -1, 5)), p, pm::lecture);
    expect_miss(ray(v3<T>(0, 0, 0), v3<T>(1, -1, 5)), p, pm::certified);
    expect_miss(ray(v3<T>(1, 0, 0), v3<T>(1, -1, 0)), p, pm::lecture);
    expect_miss(ray(v3<T>(1, 0, 0), v3<T>(1, -1, 0)), p, pm::certified);
    // Exactly parallel with non-trivial terms: n = (1, 1, 1), d = (2^-20, 1, -(1 + 2^-20)).
    const Plane<T> q = plane<T>(1, 1, 1, -1);
    const T a = T(1), b = T(std::ldexp(1.0, -20)), c = -(a + b); // a + b exact in float and double
    expect_miss(ray(v3<T>(0, 0, 0), Vec3<T>(b, a, c)), q, pm::certified);
}

TEMPLATE_TEST_CASE("plane: front-face option", "[plane]", float, double)
{
    using T = TestType;
    const Plane<T> p = plane<T>(0, 0, 1, 0); // z = 0, front side z > 0
    const auto down_ray = ray(v3<T>(0, 0, 2), v3<T>(0, 0, -1));
    const auto up_ray = ray(v3<T>(0, 0, -2), v3<T>(0, 0, 1));
    expect_hit(down_ray, p, T(2), pm::Lecture{Faces::front}, false);
    expect_hit(down_ray, p, T(2), pm::Certified{Faces::front}, true);
    expect_miss(up_ray, p, pm::Lecture{Faces::front});
    expect_miss(up_ray, p, pm::Certified{Faces::front});
    expect_hit(up_ray, p, T(2), pm::Lecture{Faces::both}, false);
    expect_hit(up_ray, p, T(2), pm::Certified{Faces::both}, true);
    // Front face by an exact sign the rounded dot product gets wrong: n = (1, 1, 1),
    // d = (1, 2^-30, -1) - fl(n·d) = 0 (or tiny) while n·d = 2^-30 exactly (a back face).
    const Plane<T> q = plane<T>(1, 1, 1, -1);
    const auto r = ray(v3<T>(0, 0, 0), v3<T>(1, std::ldexp(1.0, -30), -1));
    CHECK_FALSE(rayproof::occluded(r, q, pm::Certified{Faces::front}));
    CHECK(rayproof::occluded(r, q, pm::Certified{Faces::both}));
}

TEMPLATE_TEST_CASE("plane: tiny n.d", "[plane]", float, double)
{
    using T = TestType;
    // n·d = 2^-30 exactly, lost by rounding in T (1 + 2^-30 rounds to 1 in float; in double it is
    // exact, so the lecture form is checked only in float). t = N/M = 1/2^-30 = 2^30.
    const Plane<T> q = plane<T>(1, 1, 1, -1);
    const auto r = ray(v3<T>(0, 0, 0), v3<T>(1, std::ldexp(1.0, -30), -1));
    expect_hit(r, q, T(std::ldexp(1.0, 30)), pm::certified, true);
    if (std::is_same_v<T, float>) expect_miss(r, q, pm::lecture); // the lecture sees a parallel ray
    // n·d = 2^-60: lost even in double (the filter cannot decide the side; the exact stage does).
    const auto r60 = ray(v3<T>(0, 0, 0), v3<T>(1, std::ldexp(1.0, -60), -1));
    expect_hit(r60, q, T(std::ldexp(1.0, 60)), pm::certified, true);
    expect_miss(r60, q, pm::lecture);
    expect_miss(r60, q, pm::Certified{Faces::front}); // a back face, exactly
    expect_hit(ray(v3<T>(0, 0, 2), v3<T>(-1, -std::ldexp(1.0, -60), 1)), q, T(std::ldexp(1.0, 60)),
               pm::Certified{Faces::front}, true);
    // Grazing: n = (0, 0, 1), d = (1, 0, 2^-100): t = 3·2^100 (in float range).
    const auto g = ray(v3<T>(0, 0, 0), v3<T>(1, 0, std::ldexp(1.0, -100)));
    expect_hit(g, plane<T>(0, 0, 1, -3), T(3 * std::ldexp(1.0, 100)), pm::certified, true);
    // ... and beyond t_max.
    auto gm = g;
    gm.t_max = T(std::ldexp(1.0, 100));
    expect_miss(gm, plane<T>(0, 0, 1, -3), pm::certified);
    // t beyond the largest finite T is a miss even with t_max = +inf: N/M = 2^100 / 2^-100 (float:
    // 2^200 > FLT_MAX; double: in range).
    const auto far = ray(v3<T>(0, 0, 0), v3<T>(1, 0, std::ldexp(1.0, -100)));
    const Plane<T> pf = plane<T>(0, 0, 1, -std::ldexp(1.0, 100));
    if (std::is_same_v<T, float>) {
        expect_miss(far, pf, pm::certified);
        expect_miss(far, pf, pm::lecture);
    } else {
        expect_hit(far, pf, T(std::ldexp(1.0, 200)), pm::certified, true);
    }
}

TEMPLATE_TEST_CASE("plane: interval ends", "[plane]", float, double)
{
    using T = TestType;
    const Plane<T> p = plane<T>(0, 0, 1, -3);
    for (auto method_certified : {false, true}) {
        auto check = [&](T t_min, T t_max, bool hit) {
            auto r = ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1), t_min, t_max);
            if (method_certified) {
                if (hit) expect_hit(r, p, T(3), pm::certified, true);
                else expect_miss(r, p, pm::certified);
            } else {
                if (hit) expect_hit(r, p, T(3), pm::lecture, false);
                else expect_miss(r, p, pm::lecture);
            }
        };
        check(T(0), T(3), true);        // t_max included
        check(T(3), T(4), false);       // t_min excluded
        check(down(T(3)), T(3), true);
        check(T(0), down(T(3)), false);
        check(-std::numeric_limits<T>::infinity(), T(3), true);
        check(T(4), std::numeric_limits<T>::infinity(), false);
    }
    // An origin exactly on the plane: t = 0, a hit only for t_min < 0.
    const auto on = ray(v3<T>(5, -7, 3), v3<T>(1, 1, 1), T(-1));
    expect_hit(on, p, T(0), pm::certified, true);
    const auto h = rayproof::intersect(on, p);
    REQUIRE(h);
    CHECK(h->t == T(0));
    CHECK(h->t_error == T(0));
    expect_miss(ray(v3<T>(5, -7, 3), v3<T>(1, 1, 1)), p, pm::certified);
}

TEMPLATE_TEST_CASE("plane: origin within rounding of the plane", "[plane]", float, double)
{
    using T = TestType;
    // Plane z = 1 + 2^-k·... : origins one ULP above/below the plane decide the sign of t exactly.
    const T one = T(1);
    const Plane<T> p = plane<T>(0, 0, 1, -1);
    expect_hit(ray(v3<T>(0, 0, up(one)), v3<T>(0, 0, -1)), p, up(one) - one, pm::certified, true);
    expect_miss(ray(v3<T>(0, 0, down(one)), v3<T>(0, 0, -1)), p, pm::certified);
    // A large tilted plane whose D + n·e cancels: n = (3, 5, 7), D = -(3a + 5b + 7c) for a point
    // (a, b, c) on it; origin = that point + one ULP in z.
    const T a = T(1234.5), b = T(-777.25), c = T(31.125);
    const Plane<T> q{v3<T>(3, 5, 7), -(T(3) * a + T(5) * b + T(7) * c)};
    for (T z : {down(c), up(c), c}) {
        const auto r = ray(Vec3<T>(a, b, z), v3<T>(0, 0, -1), T(-1));
        const auto h = rayproof::intersect(r, q);
        CHECK(h.has_value() == reference_plane_hit(r, q));
        if (h) {
            CHECK(encloses_plane_t(r, q, h->t, h->t_error));
            CHECK(h->t_error <=
                  std::ldexp(std::abs(h->t), -45) + std::ldexp(std::abs(h->t), -std::numeric_limits<T>::digits));
        }
    }
}

TEMPLATE_TEST_CASE("plane: invalid inputs are misses", "[plane][invalid]", float, double)
{
    using T = TestType;
    using L = std::numeric_limits<T>;
    const T specials[] = {L::quiet_NaN(), L::infinity(), -L::infinity()};
    const auto base = ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1));
    const Plane<T> bp = plane<T>(0, 0, 1, -3);
    for (int field = 0; field < 12; ++field) {
        for (T s : specials) {
            Ray<T> r = base;
            Plane<T> p = bp;
            if (field < 3) r.origin[field] = s;
            else if (field < 6) r.direction[field - 3] = s;
            else if (field < 9) p.normal[field - 6] = s;
            else if (field == 9) p.d = s;
            else if (field == 10) { if (!std::isnan(s)) continue; r.t_min = s; }
            else { if (!std::isnan(s)) continue; r.t_max = s; }
            INFO("field " << field << " value " << double(s));
            expect_miss(r, p, pm::lecture);
            expect_miss(r, p, pm::certified);
            expect_miss(r, p, pm::Certified{Faces::front});
        }
    }
    expect_miss(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 0)), bp, pm::certified); // zero direction
    expect_miss(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 0)), bp, pm::lecture);
    expect_miss(base, plane<T>(0, 0, 0, -3), pm::certified); // zero normal
    expect_miss(base, plane<T>(0, 0, 0, -3), pm::lecture);
    expect_miss(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(5), T(5)), bp, pm::certified); // empty interval
    expect_miss(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(5), T(1)), bp, pm::certified);
}

TEMPLATE_TEST_CASE("plane: certified equals the exact reference on random cases", "[plane][random]", float,
                   double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 101);
    int hits = 0;
    for (int i = 0; i < 4000; ++i) {
        const int family = static_cast<int>(rng.below(6));
        const double scale = std::pow(10.0, rng.uniform(-6, 6));
        Vec3<double> n = rng.unit_vector() * std::pow(10.0, rng.uniform(-3, 3));
        Vec3<double> e = rng.in_ball(scale), d = rng.unit_vector() * std::pow(10.0, rng.uniform(-3, 3));
        double dd = rng.uniform(-scale, scale);
        if (family == 1) { // grazing: d nearly perpendicular to n
            const Vec3<double> w = glm::cross(n, rng.unit_vector());
            d = w / glm::length(w) + n * std::pow(10.0, rng.uniform(-12, -3)) * (rng.coin() ? 1.0 : -1.0);
        } else if (family == 2) { // origin near the plane
            dd = -glm::dot(n, e) * (1 + rng.uniform(-1e-12, 1e-12));
        } else if (family == 3) { // small integers: exact ties at t_min/t_max, exact parallels
            auto i3 = [&](int lo, int hi) {
                return Vec3<double>(rng.integer(lo, hi), rng.integer(lo, hi), rng.integer(lo, hi));
            };
            n = i3(-2, 2);
            e = i3(-4, 4);
            d = i3(-2, 2);
            dd = rng.integer(-6, 6);
        } else if (family == 4) { // huge/tiny mix (double: beyond the filter domain)
            const double big = std::is_same_v<T, double> ? std::ldexp(1.0, rng.integer(-600, 600))
                                                         : std::ldexp(1.0, rng.integer(-60, 60));
            e *= big;
            dd *= big;
        }
        Ray<T> r{Vec3<T>(e), Vec3<T>(d), T(0), std::numeric_limits<T>::infinity()};
        Plane<T> p{Vec3<T>(n), T(dd)};
        if (family == 5) { // origin on the plane up to the rounding of D = -(n·e) evaluated in T
            p.d = -glm::dot(p.normal, r.origin);
            if (rng.coin()) r.t_min = -std::numeric_limits<T>::infinity();
        }
        if (family == 3) {
            r.t_min = T(rng.integer(-3, 3));
            r.t_max = rng.coin() ? std::numeric_limits<T>::infinity() : r.t_min + T(rng.integer(1, 4));
        }
        if (p.normal == Vec3<T>(0, 0, 0) || r.direction == Vec3<T>(0, 0, 0)) continue;
        const Faces faces = rng.coin() ? Faces::both : Faces::front;
        const auto h = rayproof::intersect(r, p, pm::Certified{faces});
        INFO(describe(r) << " plane " << describe(p) << " family " << family);
        REQUIRE(h.has_value() == reference_plane_hit(r, p, faces));
        CHECK(rayproof::occluded(r, p, pm::Certified{faces}) == h.has_value());
        // The lecture form: occluded == intersect always (no claim on the classification).
        CHECK(rayproof::occluded(r, p, pm::Lecture{faces}) ==
              rayproof::intersect(r, p, pm::Lecture{faces}).has_value());
        if (h) {
            ++hits;
            REQUIRE(finite(h->t));
            CHECK(h->t > r.t_min - h->t_error);
            CHECK(encloses_plane_t(r, p, h->t, h->t_error));
            CHECK(h->t_error <= std::ldexp(std::abs(h->t), -45) +
                                    std::ldexp(std::abs(h->t), -std::numeric_limits<T>::digits) +
                                    std::numeric_limits<T>::denorm_min());
        }
    }
    CHECK(hits > 500);
}
