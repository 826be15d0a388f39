// lib/tests/test_quadric.cpp — the quadric shapes (Quadric, Cylinder, Cone, Ellipsoid) under
// every method: closed-form cases with exactly known roots, normals, the finite-extent rules,
// A = 0 (linear) cases, rays along the axis, invalid inputs, occluded == intersect, the roots API
// for CSG, the far-tiny case, and the measured accuracy that picks the default method.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "test_quadric_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_quadric_test;
namespace qm = rayproof::quadric_method;

namespace {

template <class T>
Ray<T> ray(const Vec3<T>& o, const Vec3<T>& d, T t_min = T(0), T t_max = std::numeric_limits<T>::infinity())
{
    return Ray<T>{o, d, t_min, t_max};
}

template <class T, class S, class M>
void check_hit(const Ray<T>& r, const S& s, M m, T expected_t, std::uint64_t ulps)
{
    INFO("method " << M::name << "  " << describe(r) << "  " << describe(s));
    const auto h = rayproof::intersect(r, s, m);
    REQUIRE(h.has_value());
    CHECK_THAT(h->t, WithinULP(expected_t, ulps));
    CHECK(rayproof::occluded(r, s, m));
    CHECK(h->primitive == rayproof::no_primitive);
    CHECK(std::isinf(h->t_error));
}

template <class T, class S, class M>
void check_normal(const Ray<T>& r, const S& s, M m, const Vec3<T>& n, std::uint64_t ulps)
{
    INFO("method " << M::name << "  " << describe(r) << "  " << describe(s));
    const auto h = rayproof::intersect(r, s, m);
    REQUIRE(h.has_value());
    CHECK_THAT(h->normal.x, WithinULP(n.x, ulps));
    CHECK_THAT(h->normal.y, WithinULP(n.y, ulps));
    CHECK_THAT(h->normal.z, WithinULP(n.z, ulps));
}

template <class T, class S, class M>
void check_miss(const Ray<T>& r, const S& s, M m)
{
    INFO("method " << M::name << "  " << describe(r) << "  " << describe(s));
    CHECK_FALSE(rayproof::intersect(r, s, m).has_value());
    CHECK_FALSE(rayproof::occluded(r, s, m));
}

/// Loose tolerances (in units of T's epsilon), not error bounds: the normal of a hit on an oblique
/// shape carries the error of t (a few ULP for these well-conditioned cases) and of the
/// normalisation; unit_vector's result is unit within a few ULP (detail/unit_vector.hpp).
constexpr int normal_direction_eps = 64;
constexpr int unit_length_eps = 8;

template <class T>
T inv_sqrt2()
{
    return static_cast<T>(0.70710678118654752440L);
}

} // namespace

// ---- validity -----------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("quadric shapes: validity rules", "[quadric]", float, double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const Vec3<T> z(0, 0, 1), o(0, 0, 0);
    CHECK(is_valid(Cylinder<T>{o, z, T(1), false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, z, T(0), false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, z, -T(0), true}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, z, T(-1), false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, z, nan, false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, z, inf, false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, o, T(1), false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, Vec3<T>(0, 0, nan), T(1), false}));
    CHECK_FALSE(is_valid(Cylinder<T>{Vec3<T>(inf, 0, 0), z, T(1), false}));
    // |axis|² below the normal range (or overflowing) cannot serve as the divisor of s.
    const T tiny = std::sqrt(std::numeric_limits<T>::min()) / T(4);
    CHECK_FALSE(is_valid(Cylinder<T>{o, Vec3<T>(tiny, 0, 0), T(1), false}));
    CHECK_FALSE(is_valid(Cylinder<T>{o, Vec3<T>(std::numeric_limits<T>::max(), 0, 0), T(1), false}));

    CHECK(is_valid(Cone<T>{o, T(1), z, T(0)}));
    CHECK(is_valid(Cone<T>{o, T(0), z, T(1)}));
    CHECK(is_valid(Cone<T>{o, T(1), z, T(1)})); // equal radii: a finite cylinder
    CHECK_FALSE(is_valid(Cone<T>{o, T(0), z, T(0)}));
    CHECK_FALSE(is_valid(Cone<T>{o, T(-1), z, T(1)}));
    CHECK_FALSE(is_valid(Cone<T>{o, T(1), z, nan}));
    CHECK_FALSE(is_valid(Cone<T>{z, T(1), z, T(1)})); // apex == base
    CHECK_FALSE(is_valid(Cone<T>{Vec3<T>(-std::numeric_limits<T>::max(), 0, 0), T(1),
                                 Vec3<T>(std::numeric_limits<T>::max(), 0, 0), T(1)})); // apex - base overflows

    CHECK(is_valid(Ellipsoid<T>{o, Vec3<T>(1, 2, 3)}));
    CHECK_FALSE(is_valid(Ellipsoid<T>{o, Vec3<T>(1, 0, 3)}));
    CHECK_FALSE(is_valid(Ellipsoid<T>{o, Vec3<T>(1, -2, 3)}));
    CHECK_FALSE(is_valid(Ellipsoid<T>{o, Vec3<T>(1, nan, 3)}));
    CHECK_FALSE(is_valid(Ellipsoid<T>{Vec3<T>(0, inf, 0), Vec3<T>(1, 1, 1)}));

    CHECK(is_valid(Quadric<T>{1, 1, 1, 0, 0, 0, o, -1}));
    CHECK(is_valid(Quadric<T>{0, 0, 0, 0, 0, 0, z, -1})); // a plane
    CHECK_FALSE(is_valid(Quadric<T>{0, 0, 0, 0, 0, 0, o, -1})); // constant f
    CHECK_FALSE(is_valid(Quadric<T>{1, 1, nan, 0, 0, 0, o, -1}));
    CHECK_FALSE(is_valid(Quadric<T>{1, 1, 1, 0, 0, 0, o, inf}));
}

TEMPLATE_TEST_CASE("quadric shapes: normal and axial_parameter and evaluate at given points", "[quadric][normal]", float, double)
{
    using T = TestType;
    const Vec3<T> fb(0, 1, 0); // a recognisable fallback
    const Cylinder<T> cyl{v3<T>(1, 1, 0), v3<T>(0, 0, 4), T(2), true};
    CHECK(rayproof::normal(cyl, v3<T>(3, 1, 2), fb) == v3<T>(1, 0, 0));
    CHECK(rayproof::normal(cyl, v3<T>(1, 1, 7), fb) == fb); // on the axis: no normal
    CHECK(rayproof::axial_parameter(cyl, v3<T>(3, 1, 1)) == T(0.25));
    CHECK(rayproof::axial_parameter(cyl, v3<T>(3, 1, -4)) == T(-1));
    // Cone tips: the outward axis direction, whichever end the tip is at.
    const Cone<T> up{v3<T>(0, 0, 0), T(1), v3<T>(0, 0, 2), T(0)};
    const Cone<T> down{v3<T>(0, 0, 2), T(0), v3<T>(0, 0, 0), T(1)};
    CHECK(rayproof::normal(up, v3<T>(0, 0, 2), fb) == v3<T>(0, 0, 1));
    CHECK(rayproof::normal(down, v3<T>(0, 0, 2), fb) == v3<T>(0, 0, 1));
    CHECK(rayproof::axial_parameter(down, v3<T>(5, 0, 0.5)) == T(0.75));
    // Equal radii: the cylinder's normal; slant: (2, 0, 1)/√5 for radius 1 - z/2 at any point of
    // the azimuth x > 0 (the normal does not depend on the distance from the axis).
    const Cone<T> tube{v3<T>(0, 0, 0), T(1), v3<T>(0, 0, 2), T(1)};
    CHECK(rayproof::normal(tube, v3<T>(0, -1, 1), fb) == v3<T>(0, -1, 0));
    const T r5 = static_cast<T>(1.0L / std::sqrt(5.0L));
    for (const T x : {T(0.5), T(1), T(3)}) {
        const Vec3<T> n = rayproof::normal(up, Vec3<T>(x, 0, 1), fb);
        CHECK_THAT(n.x, WithinULP(T(2) * r5, 2));
        CHECK(n.y == T(0));
        CHECK_THAT(n.z, WithinULP(r5, 2));
    }
    // Ellipsoid: the centre has no normal; tiny and huge radii do not overflow.
    const Ellipsoid<T> el{v3<T>(0, 0, 0), v3<T>(2, 4, 0.5)};
    CHECK(rayproof::normal(el, v3<T>(0, 0, 0), fb) == fb);
    CHECK(rayproof::normal(el, v3<T>(0, 0, 0.5), fb) == v3<T>(0, 0, 1));
    const T lo = std::numeric_limits<T>::min() * T(16), hi = std::numeric_limits<T>::max() / T(16);
    const Ellipsoid<T> wild{v3<T>(0, 0, 0), Vec3<T>(lo, hi, T(1))};
    const Vec3<T> nw = rayproof::normal(wild, Vec3<T>(lo / T(2), hi / T(2), T(0.5)), fb);
    CHECK(std::isfinite(nw.x));
    CHECK(std::isfinite(nw.y));
    CHECK(std::isfinite(nw.z));
    CHECK(std::abs(glm::length(Vec3<double>(nw)) - 1.0) < unit_length_eps * double(std::numeric_limits<T>::epsilon()));
    // General quadric: the double cone x² + y² - z² = 0 is singular at its apex.
    const Quadric<T> dc{1, 1, -1, 0, 0, 0, v3<T>(0, 0, 0), 0};
    CHECK(rayproof::normal(dc, v3<T>(0, 0, 0), fb) == fb);
    CHECK(rayproof::evaluate(dc, v3<T>(1, 0, 2)) == T(-3)); // inside (f < 0)
    CHECK(rayproof::evaluate(dc, v3<T>(3, 0, 2)) == T(5));
}

// ---- closed-form roots and normals -----------------------------------------------------------

TEMPLATE_TEST_CASE("cylinder: axis-aligned closed-form roots and normals", "[quadric][cylinder]", float, double)
{
    using T = TestType;
    const Cylinder<T> unit{v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(1), false};
    const Cylinder<T> big{v3<T>(0, 0, 0), v3<T>(0, 0, -4), T(5), false}; // non-unit, negative axis
    for_each_quadric_method([&](auto m) {
        check_hit(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0)), unit, m, T(4), 0);
        check_normal(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0)), unit, m, v3<T>(-1, 0, 0), 0);
        check_hit(ray(v3<T>(-5, 0, 7), v3<T>(2, 0, 0)), unit, m, T(2), 0); // |d| = 2 halves t
        // 3-4-5: the ray y = 3 crosses x = ±4.
        check_hit(ray(v3<T>(-10, 3, 7), v3<T>(1, 0, 0)), big, m, T(6), 0);
        check_normal(ray(v3<T>(-10, 3, 7), v3<T>(1, 0, 0)), big, m, v3<T>(-0.8, 0.6, 0), 2);
        // Origin inside: the far root, normal outward (along the ray: not flipped).
        check_hit(ray(v3<T>(0, 3, 0), v3<T>(1, 0, 0)), big, m, T(4), 0);
        check_normal(ray(v3<T>(0, 3, 0), v3<T>(1, 0, 0)), big, m, v3<T>(0.8, 0.6, 0), 2);
        // The interval: t_max before the hit, t_min after it, t_max exactly at it (closed).
        check_miss(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0), T(0), T(3.5)), unit, m);
        check_hit(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0), T(4.5)), unit, m, T(6), 0);
        check_hit(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0), T(0), T(4)), unit, m, T(4), 0);
        check_hit(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0), T(4)), unit, m, T(6), 0); // t_min excluded
        // Pointing away, and a line missing the tube.
        check_miss(ray(v3<T>(-5, 0, 0), v3<T>(-1, 0, 0)), unit, m);
        check_miss(ray(v3<T>(-5, 2, 0), v3<T>(1, 0, 0)), unit, m);
    });
}

TEMPLATE_TEST_CASE("cylinder: oblique axis against the exact reference", "[quadric][cylinder]", float, double)
{
    using T = TestType;
    const Cylinder<T> c{v3<T>(1, -2, 0.5), v3<T>(1, 1, 0.5), T(0.75), false};
    const Ray<T> r = ray(v3<T>(-4, 3, 2), v3<T>(1, -0.75, -0.25));
    const RefRoots ref = reference_roots(r, c);
    REQUIRE(ref.count == 2);
    REQUIRE(ref.t0 > 0);
    for_each_quadric_method([&](auto m) {
        check_hit(r, c, m, static_cast<T>(ref.t0), 16);
        const auto h = rayproof::intersect(r, c, m);
        REQUIRE(h);
        // The normal is perpendicular to the axis and faces the incoming ray at the entry point.
        const long double ax = 1, ay = 1, az = 0.5, al = std::sqrt(ax * ax + ay * ay + az * az);
        CHECK(std::abs((h->normal.x * ax + h->normal.y * ay + h->normal.z * az) / al) < normal_direction_eps * std::numeric_limits<T>::epsilon());
        CHECK(glm::dot(h->normal, r.direction) < T(0));
    });
}

TEMPLATE_TEST_CASE("cone: pieces of x^2 + y^2 = z^2 and an NFF truncated cone", "[quadric][cone]", float, double)
{
    using T = TestType;
    const Cone<T> upper{v3<T>(0, 0, 0), T(0), v3<T>(0, 0, 1), T(1)};  // z in [0, 1], tip at the base
    const Cone<T> lower{v3<T>(0, 0, -1), T(1), v3<T>(0, 0, 0), T(0)}; // z in [-1, 0], tip at the apex
    const Cone<T> nff{v3<T>(0, 0, 0), T(2), v3<T>(0, 0, 1), T(1)};    // radius 2 - z
    const T h = inv_sqrt2<T>();
    for_each_quadric_method([&](auto m) {
        // Horizontal ray at z = 0.5: x = ±0.5 on the upper piece, nothing on the lower one.
        const auto rx = ray(v3<T>(-2, 0, 0.5), v3<T>(1, 0, 0));
        check_hit(rx, upper, m, T(1.5), 0);
        check_normal(rx, upper, m, Vec3<T>(-h, 0, -h), 2);
        check_miss(rx, lower, m);
        // Vertical ray at x = 0.5 crosses the double cone at z = -0.5 and z = 0.5: each piece keeps
        // only its own nappe's root.
        const auto rz = ray(v3<T>(0.5, 0, -2), v3<T>(0, 0, 1));
        check_hit(rz, upper, m, T(2.5), 0);
        check_normal(rz, upper, m, Vec3<T>(h, 0, -h), 2);
        check_hit(rz, lower, m, T(1.5), 0);
        check_normal(rz, lower, m, Vec3<T>(h, 0, h), 2);
        // Below the upper piece only the mirrored nappe is crossed: a miss; the lower piece hits.
        const auto rb = ray(v3<T>(-2, 0, -0.5), v3<T>(1, 0, 0));
        check_miss(rb, upper, m);
        check_hit(rb, lower, m, T(1.5), 0);
        // NFF truncated cone: radius 1.5 at z = 0.5.
        check_hit(ray(v3<T>(-4, 0, 0.5), v3<T>(1, 0, 0)), nff, m, T(2.5), 0);
        check_hit(ray(v3<T>(0, 0, 0.5), v3<T>(1, 0, 0)), nff, m, T(1.5), 0); // inside
        // Tangent to the upper piece: y = z = 0.5 touches x = 0 (double root) — a hit.
        check_hit(ray(v3<T>(-2, 0.5, 0.5), v3<T>(1, 0, 0)), upper, m, T(2), 0);
        check_miss(ray(v3<T>(-2, 0.5, 0.5), v3<T>(1, 0, 0), T(0), T(1.75)), upper, m);
    });
}

TEMPLATE_TEST_CASE("ellipsoid: dyadic radii", "[quadric][ellipsoid]", float, double)
{
    using T = TestType;
    const Ellipsoid<T> el{v3<T>(1, -1, 3), v3<T>(2, 4, 0.5)};
    for_each_quadric_method([&](auto m) {
        check_hit(ray(v3<T>(-9, -1, 3), v3<T>(1, 0, 0)), el, m, T(8), 0);
        check_normal(ray(v3<T>(-9, -1, 3), v3<T>(1, 0, 0)), el, m, v3<T>(-1, 0, 0), 0);
        check_hit(ray(v3<T>(1, -11, 3), v3<T>(0, 2, 0)), el, m, T(3), 0);
        check_normal(ray(v3<T>(1, -11, 3), v3<T>(0, 2, 0)), el, m, v3<T>(0, -1, 0), 0);
        check_hit(ray(v3<T>(1, -1, 0), v3<T>(0, 0, 1)), el, m, T(2.5), 0);
        check_normal(ray(v3<T>(1, -1, 0), v3<T>(0, 0, 1)), el, m, v3<T>(0, 0, -1), 0);
        check_hit(ray(v3<T>(1, -1, 3), v3<T>(0, 0, -1)), el, m, T(0.5), 0); // from the centre
        // Tangent: the line y = 3 touches the ellipsoid at (1, 3, 3).
        check_hit(ray(v3<T>(-9, 3, 3), v3<T>(1, 0, 0)), el, m, T(10), 0);
        check_miss(ray(v3<T>(-9, 3.25, 3), v3<T>(1, 0, 0)), el, m);
    });
    // An oblique ray against the exact reference, and its normal against ∇f.
    const Ray<T> r = ray(v3<T>(-3, 2, 4), v3<T>(1, -0.75, -0.25));
    const RefRoots ref = reference_roots(r, el);
    REQUIRE(ref.count == 2);
    for_each_quadric_method([&](auto m) {
        check_hit(r, el, m, static_cast<T>(ref.t0), 8);
        const auto h = rayproof::intersect(r, el, m);
        REQUIRE(h);
        const long double t = ref.t0;
        const long double px = -3 + t, py = 2 - 0.75L * t, pz = 4 - 0.25L * t;
        long double g[3] = {(px - 1) / 4, (py + 1) / 16, (pz - 3) / 0.25L};
        const long double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        for (int i = 0; i < 3; ++i) CHECK(std::abs(h->normal[i] - g[i] / gl) < normal_direction_eps * std::numeric_limits<T>::epsilon());
    });
}

TEMPLATE_TEST_CASE("general quadric: hyperboloids and a sphere and a hyperbolic cylinder", "[quadric][general]", float, double)
{
    using T = TestType;
    const Vec3<T> o(0, 0, 0);
    const Quadric<T> one_sheet{1, 1, -1, 0, 0, 0, o, -1};  // x² + y² - z² = 1
    const Quadric<T> two_sheets{-1, -1, 1, 0, 0, 0, o, -1}; // z² - x² - y² = 1
    const Quadric<T> sphere{1, 1, 1, 0, 0, 0, v3<T>(-0.5, 0, 0), T(-0.75)}; // |p - (0.5,0,0)|² = 1
    const Quadric<T> rotated{0, 0, 0, 0.5, 0, 0, o, -1};                    // x·y = 1 (a hyperbolic cylinder)
    for_each_quadric_method([&](auto m) {
        // x² = 1 + z² = 1.5625 at z = 0.75: x = ±1.25.
        check_hit(ray(v3<T>(-5, 0, 0.75), v3<T>(1, 0, 0)), one_sheet, m, T(3.75), 0);
        // Normal ∇f ∝ (x, y, -z) = (-1.25, 0, -0.75) at the entry point.
        const T n = static_cast<T>(1.0L / std::sqrt(1.5625L + 0.5625L));
        check_normal(ray(v3<T>(-5, 0, 0.75), v3<T>(1, 0, 0)), one_sheet, m, Vec3<T>(T(-1.25) * n, 0, T(-0.75) * n), 4);
        // Along z at x = 1.25: z = ±0.75.
        check_hit(ray(v3<T>(1.25, 0, -5), v3<T>(0, 0, 1)), one_sheet, m, T(4.25), 0);
        // Two sheets: z² = 1 + 0.5625 at x = 0.75: z = ±1.25; from between the sheets (inside, f < 0).
        check_hit(ray(v3<T>(0.75, 0, -5), v3<T>(0, 0, 1)), two_sheets, m, T(3.75), 0);
        check_hit(ray(v3<T>(0.75, 0, 0), v3<T>(0, 0, 1)), two_sheets, m, T(1.25), 0);
        check_normal(ray(v3<T>(0.75, 0, 0), v3<T>(0, 0, 1)), two_sheets, m,
                     Vec3<T>(T(-0.75) * n, 0, T(1.25) * n), 4);
        check_hit(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0)), sphere, m, T(4.5), 0);
        check_normal(ray(v3<T>(-5, 0, 0), v3<T>(1, 0, 0)), sphere, m, v3<T>(-1, 0, 0), 0);
        // x·y = 1 along the diagonal x = y: t = ±1 (A = 2 qxy = 1), normal (1, 1, 0)/√2.
        check_hit(ray(v3<T>(0, 0, 0), v3<T>(1, 1, 0)), rotated, m, T(1), 0);
        check_normal(ray(v3<T>(0, 0, 0), v3<T>(1, 1, 0)), rotated, m, Vec3<T>(inv_sqrt2<T>(), inv_sqrt2<T>(), 0), 2);
    });
}

// ---- finite extents -----------------------------------------------------------------------------

TEMPLATE_TEST_CASE("finite cylinder: open ends and inside wall and inclusive rims", "[quadric][cylinder][extent]", float, double)
{
    using T = TestType;
    const Cylinder<T> tube{v3<T>(0, 0, 0), v3<T>(0, 0, 2), T(1), true}; // z in [0, 2]
    Cylinder<T> infinite = tube;
    infinite.finite = false;
    for_each_quadric_method([&](auto m) {
        // Through the open top (z = 2 at x = 0.5) onto the inside wall at (1, 0, 1): t = 1; the
        // normal is outward (along the ray: it is leaving the solid).
        const auto down = ray(v3<T>(0, 0, 3), v3<T>(1, 0, -2));
        check_hit(down, tube, m, T(1), 0);
        check_normal(down, tube, m, v3<T>(1, 0, 0), 0);
        // The near root at z = 2.5 lies above the tube: the far side (1, 0, 1.5) at t = 2 wins.
        const auto over = ray(v3<T>(-3, 0, 3.5), v3<T>(2, 0, -1));
        check_hit(over, tube, m, T(2), 0);
        check_hit(over, infinite, m, T(1), 0);
        // Rims are inclusive: hits exactly at s = 1 and s = 0.
        check_hit(ray(v3<T>(-3, 0, 4), v3<T>(1, 0, -1)), tube, m, T(2), 0);
        check_hit(ray(v3<T>(-3, 0, -2), v3<T>(1, 0, 1)), tube, m, T(2), 0);
        // Just above the rim: the near root (-1, 0, 2.25) is outside, the far one (1, 0, 0.25) inside.
        check_hit(ray(v3<T>(-3, 0, 4.25), v3<T>(1, 0, -1)), tube, m, T(4), 0);
        // Both roots above the tube: a miss for the finite, a hit for the infinite cylinder.
        check_miss(ray(v3<T>(-3, 0, 5), v3<T>(1, 0, 0)), tube, m);
        check_hit(ray(v3<T>(-3, 0, 5), v3<T>(1, 0, 0)), infinite, m, T(2), 0);
        // Straight through the tube along the axis, from below and from inside: never a wall.
        check_miss(ray(v3<T>(0, 0, -1), v3<T>(0, 0, 1)), tube, m);
        check_miss(ray(v3<T>(0.5, 0, 1), v3<T>(0, 0, -1)), tube, m);
    });
}

// ---- A = 0: linear equations --------------------------------------------------------------------

TEMPLATE_TEST_CASE("A = 0: rays parallel to a cone generator or a paraboloid axis or against a plane", "[quadric][linear]", float, double)
{
    using T = TestType;
    const Cone<T> upper{v3<T>(0, 0, 0), T(0), v3<T>(0, 0, 1), T(1)};
    const Quadric<T> paraboloid{1, 1, 0, 0, 0, 0, v3<T>(0, 0, -0.5), 0}; // z = x² + y²
    const Quadric<T> plane{0, 0, 0, 0, 0, 0, v3<T>(0, 0, 0.5), -1};      // z = 1
    const auto generator = ray(v3<T>(-1, 0, 0), v3<T>(1, 0, 1)); // parallel to x = z: f = 1 - 2t
    const auto axis = ray(v3<T>(0.5, 0, -5), v3<T>(0, 0, 1));    // f = 0.25 - z: t = 5.25
    const auto up = ray(v3<T>(0, 0, 0), v3<T>(0, 0, 2));         // z = 1 at t = 0.5
    const auto stable = [&](auto m) {
        check_hit(generator, upper, m, T(0.5), 0);
        check_normal(generator, upper, m, Vec3<T>(-inv_sqrt2<T>(), 0, -inv_sqrt2<T>()), 2);
        check_hit(axis, paraboloid, m, T(5.25), 0);
        check_hit(up, plane, m, T(0.5), 0);
        check_normal(up, plane, m, v3<T>(0, 0, 1), 0);
        const QuadricRoots<T> qr = rayproof::quadric_roots(generator, upper, m);
        CHECK(qr.count == 1);
        CHECK(qr.t0 == T(0.5));
        CHECK(qr.t1 == T(0.5));
        CHECK(qr.a == T(0));
    };
    stable(qm::press);
    stable(qm::geometric);
    // naive divides by A = 0 as written: the linear root is lost (documented failure).
    check_miss(generator, upper, qm::naive);
    check_miss(axis, paraboloid, qm::naive);
    check_miss(up, plane, qm::naive);
}

TEMPLATE_TEST_CASE("quadric: rays along the axis", "[quadric][axis]", float, double)
{
    using T = TestType;
    const Cylinder<T> cyl{v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(1), false};
    const Cone<T> tip_up{v3<T>(0, 0, 0), T(1), v3<T>(0, 0, 1), T(0)};    // tip at (0, 0, 1)
    const Cone<T> tip_down{v3<T>(0, 0, 1), T(0), v3<T>(0, 0, 0), T(1)};  // the same cone, base and apex swapped
    const Cone<T> truncated{v3<T>(0, 0, 0), T(2), v3<T>(0, 0, 1), T(1)}; // radius 2 - z
    for_each_quadric_method([&](auto m) {
        // Parallel to a cylinder's axis (A = B = 0): inside or outside forever — never a crossing;
        // in the surface (f ≡ 0) — no first root: a miss too.
        check_miss(ray(v3<T>(0.5, 0, -5), v3<T>(0, 0, 1)), cyl, m);
        check_miss(ray(v3<T>(3, 0, -5), v3<T>(0, 0, -1)), cyl, m);
        check_miss(ray(v3<T>(1, 0, -5), v3<T>(0, 0, 1)), cyl, m);
        CHECK(rayproof::quadric_roots(ray(v3<T>(0.5, 0, -5), v3<T>(0, 0, 1)), cyl, m).count == 0);
        // Up the axis of a cone into its tip: the double root at the tip (D = 0 exactly here).
        // The normal there is the tip's outward axis direction.
        const auto up = ray(v3<T>(0, 0, -1), v3<T>(0, 0, 1));
        check_hit(up, tip_up, m, T(2), 0);
        check_normal(up, tip_up, m, v3<T>(0, 0, 1), 0);
        check_hit(up, tip_down, m, T(2), 0);
        check_normal(up, tip_down, m, v3<T>(0, 0, 1), 0);
        // From beyond the tip, away from it: behind the origin — a miss.
        check_miss(ray(v3<T>(0, 0, 2), v3<T>(0, 0, 1)), tip_up, m);
        // The truncated cone's full apex (s = 2) lies outside the extent: the axis never meets it.
        check_miss(up, truncated, m);
        // Parallel to the axis off the axis: one crossing (radius 2 - z = 1.25 at z = 0.75).
        check_hit(ray(v3<T>(1.25, 0, -1), v3<T>(0, 0, 1)), truncated, m, T(1.75), 0);
        check_miss(ray(v3<T>(0.5, 0, -1), v3<T>(0, 0, 1)), truncated, m); // would need z = 1.5
    });
}

// ---- invalid inputs -----------------------------------------------------------------------------

namespace {

/// For a hitting base case, every corruption of the ray or the shape must give a miss, occluded
/// false, and quadric_roots count 0.
template <class T, class S, class M>
void check_invalid_family(const Ray<T>& good, const S& shape, const std::vector<S>& bad_shapes, M m)
{
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    REQUIRE(rayproof::intersect(good, shape, m).has_value());
    std::vector<Ray<T>> bad_rays;
    for (int i = 0; i < 3; ++i) {
        Ray<T> r = good;
        r.origin[i] = nan;
        bad_rays.push_back(r);
        r = good;
        r.origin[i] = inf;
        bad_rays.push_back(r);
        r = good;
        r.direction[i] = nan;
        bad_rays.push_back(r);
        r = good;
        r.direction[i] = -inf;
        bad_rays.push_back(r);
    }
    Ray<T> r = good;
    r.direction = Vec3<T>(0, 0, 0);
    bad_rays.push_back(r);
    r.direction = Vec3<T>(-T(0), T(0), -T(0));
    bad_rays.push_back(r);
    r = good;
    r.t_min = nan;
    bad_rays.push_back(r);
    r = good;
    r.t_max = nan;
    bad_rays.push_back(r);
    r = good;
    r.t_min = r.t_max = T(1);
    bad_rays.push_back(r);
    r = good;
    r.t_min = T(2);
    r.t_max = T(1);
    bad_rays.push_back(r);
    for (const Ray<T>& b : bad_rays) {
        INFO("method " << M::name << "  " << describe(b) << "  " << describe(shape));
        CHECK_FALSE(rayproof::intersect(b, shape, m).has_value());
        CHECK_FALSE(rayproof::occluded(b, shape, m));
        CHECK(rayproof::quadric_roots(b, shape, m).count == 0);
    }
    for (const S& s : bad_shapes) {
        INFO("method " << M::name << "  " << describe(good) << "  " << describe(s));
        CHECK_FALSE(is_valid(s));
        CHECK_FALSE(rayproof::intersect(good, s, m).has_value());
        CHECK_FALSE(rayproof::occluded(good, s, m));
        const QuadricRoots<T> qr = rayproof::quadric_roots(good, s, m);
        CHECK(qr.count == 0);
        CHECK(std::isnan(qr.t0));
    }
}

} // namespace

TEMPLATE_TEST_CASE("quadric invalid inputs: NaN and Inf and zero direction and empty interval and degenerate shapes",
                   "[quadric][invalid]", float, double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const T tiny = std::sqrt(std::numeric_limits<T>::min()) / T(4);
    const Vec3<T> o(0, 0, 0), z(0, 0, 1);
    const Ray<T> good = ray(v3<T>(-5, 0, 0.5), v3<T>(1, 0, 0));
    for_each_quadric_method([&](auto m) {
        const Cylinder<T> cyl{o, z, T(1), true};
        check_invalid_family(good, cyl,
                             {Cylinder<T>{o, z, T(0), true}, Cylinder<T>{o, z, T(-1), true}, Cylinder<T>{o, z, nan, true},
                              Cylinder<T>{o, z, inf, true}, Cylinder<T>{o, o, T(1), true},
                              Cylinder<T>{o, Vec3<T>(0, 0, tiny), T(1), true}, Cylinder<T>{o, Vec3<T>(0, nan, 1), T(1), true},
                              Cylinder<T>{Vec3<T>(0, 0, inf), z, T(1), true}},
                             m);
        const Cone<T> cone{o, T(1), z, T(0.5)};
        check_invalid_family(good, cone,
                             {Cone<T>{o, T(0), z, T(0)}, Cone<T>{o, T(-1), z, T(1)}, Cone<T>{o, T(1), z, nan},
                              Cone<T>{o, inf, z, T(1)}, Cone<T>{z, T(1), z, T(0.5)}, Cone<T>{o, T(1), Vec3<T>(0, 0, tiny), T(0.5)},
                              Cone<T>{Vec3<T>(nan, 0, 0), T(1), z, T(0.5)}},
                             m);
        const Ellipsoid<T> el{o, Vec3<T>(2, 1, 1)};
        check_invalid_family(good, el,
                             {Ellipsoid<T>{o, Vec3<T>(2, 0, 1)}, Ellipsoid<T>{o, Vec3<T>(2, -1, 1)},
                              Ellipsoid<T>{o, Vec3<T>(2, 1, nan)}, Ellipsoid<T>{o, Vec3<T>(inf, 1, 1)},
                              Ellipsoid<T>{Vec3<T>(0, inf, 0), Vec3<T>(2, 1, 1)}},
                             m);
        const Quadric<T> q{1, 1, 1, 0, 0, 0, o, -1};
        check_invalid_family(good, q,
                             {Quadric<T>{0, 0, 0, 0, 0, 0, o, -1}, Quadric<T>{0, 0, 0, 0, 0, 0, o, 0},
                              Quadric<T>{1, 1, nan, 0, 0, 0, o, -1}, Quadric<T>{1, 1, 1, inf, 0, 0, o, -1},
                              Quadric<T>{1, 1, 1, 0, 0, 0, Vec3<T>(0, nan, 0), -1}, Quadric<T>{1, 1, 1, 0, 0, 0, o, -inf}},
                             m);
    });
}

// ---- random rays: occluded == intersect, sane hits ---------------------------------------------

namespace {

// Generators: every RNG call is its own statement (the order of evaluation of function arguments
// and operands is unspecified: GCC and clang would otherwise draw different cases from one seed),
// and every value narrowed to T goes through narrowed() (GCC 12 SLP, see the support header).
template <class T>
Vec3<T> tv(const Vec3<double>& v)
{
    return Vec3<T>(narrowed<T>(v.x), narrowed<T>(v.y), narrowed<T>(v.z));
}

template <class T>
Cylinder<T> random_cylinder(Rng& g)
{
    const Vec3<double> base = g.in_ball(1);
    const Vec3<double> u = g.unit_vector();
    const double len = g.uniform(0.5, 2);
    const double radius = std::pow(10.0, g.uniform(-1, 0.3));
    const bool finite = g.coin();
    return Cylinder<T>{tv<T>(base), tv<T>(u * len), narrowed<T>(radius), finite};
}
template <class T>
Cone<T> random_cone(Rng& g)
{
    const Vec3<double> b = g.in_ball(1);
    const double rb = g.uniform(0.1, 1.5);
    const Vec3<double> u = g.unit_vector();
    const double len = g.uniform(0.5, 2);
    const double ra = g.coin() ? 0.0 : g.uniform(0.1, 1.5);
    return Cone<T>{tv<T>(b), narrowed<T>(rb), tv<T>(b + u * len), narrowed<T>(ra)};
}
template <class T>
Ellipsoid<T> random_ellipsoid(Rng& g)
{
    const Vec3<double> c = g.in_ball(1);
    double r[3];
    for (double& ri : r) ri = std::pow(10.0, g.uniform(-1, 0.3));
    return Ellipsoid<T>{tv<T>(c), tv<T>(Vec3<double>(r[0], r[1], r[2]))};
}
/// f(p) = (p - c)ᵀ R diag(λ) Rᵀ (p - c) - 1 with a random rotation R, λ of either sign on the
/// last axis (ellipsoids and hyperboloids of one or two sheets).
template <class T>
Quadric<T> random_quadric(Rng& g)
{
    const Vec3<double> u = g.unit_vector(), v = perpendicular(u, g), w = glm::cross(u, v);
    const Vec3<double> ax[3] = {u, v, w};
    double l[3];
    for (int i = 0; i < 3; ++i) {
        const double sign = i == 2 && g.coin() ? -1 : 1;
        l[i] = sign * std::pow(10.0, g.uniform(-0.5, 1));
    }
    double q[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            q[i][j] = 0;
            for (int k = 0; k < 3; ++k) q[i][j] += l[k] * ax[k][i] * ax[k][j];
        }
    const Vec3<double> c = g.in_ball(1);
    const Vec3<double> qc(q[0][0] * c.x + q[0][1] * c.y + q[0][2] * c.z, q[1][0] * c.x + q[1][1] * c.y + q[1][2] * c.z,
                          q[2][0] * c.x + q[2][1] * c.y + q[2][2] * c.z);
    return Quadric<T>{narrowed<T>(q[0][0]), narrowed<T>(q[1][1]), narrowed<T>(q[2][2]), narrowed<T>(q[0][1]),
                      narrowed<T>(q[0][2]),  narrowed<T>(q[1][2]), tv<T>(-qc),          narrowed<T>(glm::dot(c, qc) - 1)};
}

template <class T>
Vec3<double> centre(const Cylinder<T>& c)
{
    return Vec3<double>(c.base) + 0.5 * Vec3<double>(c.axis);
}
template <class T>
Vec3<double> centre(const Cone<T>& c)
{
    return 0.5 * (Vec3<double>(c.base) + Vec3<double>(c.apex));
}
template <class T>
Vec3<double> centre(const Ellipsoid<T>& c)
{
    return Vec3<double>(c.center);
}
template <class T>
Vec3<double> centre(const Quadric<T>&)
{
    return Vec3<double>(0);
}

/// Ray families: 0 generic (origin within 3 of the shape), 1 far (distance 10^[lo, hi], aimed
/// within 1 of the shape's centre), 2 origin on the surface (a computed root), 3 nearly parallel
/// to a cone's generator (cones only; other shapes get a generic ray).
template <class T, class Shape>
Ray<T> random_ray(Rng& g, const Shape& s, int family, double lo = 1, double hi = 2)
{
    const Vec3<double> c = centre(s);
    if (family == 1) {
        const double dist = std::pow(10.0, g.uniform(lo, hi));
        const Vec3<double> e = c + dist * g.unit_vector();
        const Vec3<double> aim = c + g.in_ball(1.0);
        const double len = std::pow(10.0, g.uniform(-1, 1));
        return Ray<T>{tv<T>(e), tv<T>(glm::normalize(aim - e) * len), T(0), std::numeric_limits<T>::infinity()};
    }
    if (family == 2) {
        const Ray<T> probe{tv<T>(c + 3.0 * g.unit_vector()), tv<T>(g.unit_vector()), T(0), std::numeric_limits<T>::infinity()};
        const RefRoots r0 = reference_roots(probe, s);
        if (r0.count == 2) {
            const Vec3<double> p = Vec3<double>(probe.origin) + double(r0.t0) * Vec3<double>(probe.direction);
            return Ray<T>{tv<T>(p), tv<T>(g.unit_vector()), T(0), std::numeric_limits<T>::infinity()};
        }
    }
    if constexpr (std::is_same_v<Shape, Cone<T>>) {
        if (family == 3) {
            const Vec3<double> a = Vec3<double>(s.apex) - Vec3<double>(s.base);
            const Vec3<double> u = perpendicular(glm::normalize(a), g);
            const Vec3<double> gen = a + (double(s.apex_radius) - double(s.base_radius)) * u;
            const double eps = std::pow(10.0, g.uniform(-8, -2));
            const Vec3<double> dir = glm::normalize(gen) + eps * g.unit_vector();
            const Vec3<double> e = Vec3<double>(s.base) + double(s.base_radius) * u + g.in_ball(0.5) - 2.0 * dir;
            return Ray<T>{tv<T>(e), tv<T>(dir), T(0), std::numeric_limits<T>::infinity()};
        }
    }
    const Vec3<double> e = c + g.in_ball(3);
    const Vec3<double> u = g.unit_vector();
    const double len = std::pow(10.0, g.uniform(-1, 1));
    Ray<T> r{tv<T>(e), tv<T>(u * len), T(0), std::numeric_limits<T>::infinity()};
    if (g.below(4) == 0) { // a random interval
        r.t_min = narrowed<T>(g.uniform(-2, 1));
        r.t_max = r.t_min + narrowed<T>(g.uniform(0.1, 5));
    }
    return r;
}

template <class T, class Shape, class M>
void check_consistency(const Ray<T>& r, const Shape& s, M m)
{
    INFO("method " << M::name << "  " << describe(r) << "  " << describe(s));
    const auto h = rayproof::intersect(r, s, m);
    REQUIRE(rayproof::occluded(r, s, m) == h.has_value());
    const QuadricRoots<T> qr = rayproof::quadric_roots(r, s, m);
    if (!h) return;
    REQUIRE(std::isfinite(h->t));
    CHECK(h->t > r.t_min);
    CHECK(h->t <= r.t_max);
    REQUIRE(std::isfinite(h->normal.x));
    REQUIRE(std::isfinite(h->normal.y));
    REQUIRE(std::isfinite(h->normal.z));
    CHECK(std::abs(glm::length(Vec3<double>(h->normal)) - 1.0) < unit_length_eps * double(std::numeric_limits<T>::epsilon()));
    // The hit is one of the unrestricted roots, and quadric_roots reports them sorted.
    REQUIRE(qr.count >= 1);
    CHECK((h->t == qr.t0 || h->t == qr.t1));
    CHECK(qr.t0 <= qr.t1);
}

template <class T, class F>
void for_each_random_case(Rng& g, int n, F&& f)
{
    for (int i = 0; i < n; ++i) {
        const int family = static_cast<int>(g.below(4));
        const Cylinder<T> cyl = random_cylinder<T>(g);
        f(random_ray<T>(g, cyl, family), cyl);
        const Cone<T> cone = random_cone<T>(g);
        f(random_ray<T>(g, cone, family), cone);
        const Ellipsoid<T> el = random_ellipsoid<T>(g);
        f(random_ray<T>(g, el, family), el);
        const Quadric<T> q = random_quadric<T>(g);
        f(random_ray<T>(g, q, family), q);
    }
}

} // namespace

TEMPLATE_TEST_CASE("quadric random rays: occluded equals intersect and hits are finite and in the interval",
                   "[quadric][random]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng g(seed, 410);
    for_each_random_case<T>(g, 1500, [&](const auto& r, const auto& s) {
        for_each_quadric_method([&](auto m) { check_consistency(r, s, m); });
    });
}

// ---- quadric_roots: the CSG interface -----------------------------------------------------------

TEMPLATE_TEST_CASE("quadric_roots: both roots sorted and unrestricted and none flagged", "[quadric][roots]", float, double)
{
    using T = TestType;
    const Cylinder<T> tube{v3<T>(0, 0, 0), v3<T>(0, 0, 2), T(1), true};
    const Ellipsoid<T> el{v3<T>(0, 0, 0), v3<T>(2, 1, 1)};
    for_each_quadric_method([&](auto m) {
        // Both roots behind the origin, and beyond t_max: reported all the same.
        const QuadricRoots<T> behind = rayproof::quadric_roots(ray(v3<T>(5, 0, 0), v3<T>(1, 0, 0)), el, m);
        CHECK(behind.count == 2);
        CHECK(behind.t0 == T(-7));
        CHECK(behind.t1 == T(-3));
        CHECK(behind.a > T(0));
        CHECK(behind.c > T(0)); // origin outside
        const QuadricRoots<T> ahead = rayproof::quadric_roots(ray(v3<T>(-5, 0, 0), v3<T>(-1, 0, 0), T(0), T(1)), el, m);
        CHECK(ahead.count == 2);
        CHECK(ahead.t0 == T(-7));
        CHECK(ahead.t1 == T(-3));
        // Inside: roots on both sides, c < 0.
        const QuadricRoots<T> inside = rayproof::quadric_roots(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1)), el, m);
        CHECK(inside.count == 2);
        CHECK(inside.t0 == T(-1));
        CHECK(inside.t1 == T(1));
        CHECK(inside.c < T(0));
        // The finite extent is not applied: both wall crossings of the infinite tube, although
        // z = 5 lies above the finite one (intersect misses).
        const auto above = ray(v3<T>(-3, 0, 5), v3<T>(1, 0, 0));
        const QuadricRoots<T> tr = rayproof::quadric_roots(above, tube, m);
        CHECK(tr.count == 2);
        CHECK(tr.t0 == T(2));
        CHECK(tr.t1 == T(4));
        CHECK_FALSE(rayproof::intersect(above, tube, m).has_value());
        // No real root: flagged, NaN values.
        const QuadricRoots<T> none = rayproof::quadric_roots(ray(v3<T>(-5, 3, 0), v3<T>(1, 0, 0)), el, m);
        CHECK(none.count == 0);
        CHECK(std::isnan(none.t0));
        CHECK(std::isnan(none.t1));
        CHECK(none.a > T(0));
        // A tangent: a double root.
        const QuadricRoots<T> touch = rayproof::quadric_roots(ray(v3<T>(-5, 1, 0), v3<T>(1, 0, 0)), el, m);
        CHECK(touch.count == 2);
        CHECK(touch.t0 == T(5));
        CHECK(touch.t1 == T(5));
    });
    // The default method is the documented one.
    CHECK(std::is_same_v<qm::Default, qm::Geometric>);
}

// ---- far tiny shapes: where naive fails -------------------------------------------------------

TEMPLATE_TEST_CASE("far tiny shape: naive misses the root while press and geometric get it exactly",
                   "[quadric][far]", float, double)
{
    using T = TestType;
    // X = 2^(m/2) + 1 with m = 24 (float) or 54 (double): X² needs one bit more than T has, so
    // fl(X²) = X² - 1 exactly (round to even), and the expanded C = |w|² - r² rounds to X² - 1,
    // its exact value. The exact discriminant is X² - (X² - 1) = 1: roots X ± 1. naive computes
    // fl(B²) - A·C = 0 — a false tangency at t = X, ~2^(m/2) ULP off — while the difference of
    // products gives D = 1 exactly.
    const T x = std::is_same_v<T, float> ? T(4097) : T(134217729);
    const Ray<T> r = ray(Vec3<T>(x, 0, 0), v3<T>(-1, 0, 0));
    const Cylinder<T> cyl{v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(1), false};
    const Ellipsoid<T> el{v3<T>(0, 0, 0), v3<T>(1, 1, 1)};
    const Quadric<T> sph{1, 1, 1, 0, 0, 0, v3<T>(0, 0, 0), -1};
    const auto check_shape = [&](const auto& s) {
        const RefRoots ref = reference_roots(r, s);
        REQUIRE(ref.count == 2);
        const T near = static_cast<T>(ref.t0), far = static_cast<T>(ref.t1);
        REQUIRE(near == x - T(1));
        INFO(describe(s));
        const auto hn = rayproof::intersect(r, s, qm::naive);
        REQUIRE(hn);
        CHECK_THAT(hn->t, !WithinULP(near, 1000));
        CHECK(hn->t == x); // the false tangency
        for (const auto& h : {rayproof::intersect(r, s, qm::press), rayproof::intersect(r, s, qm::geometric)}) {
            REQUIRE(h);
            CHECK_THAT(h->t, WithinULP(near, 0));
        }
        CHECK_THAT(rayproof::quadric_roots(r, s, qm::press).t1, WithinULP(far, 0));
        CHECK_THAT(rayproof::quadric_roots(r, s, qm::geometric).t1, WithinULP(far, 0));
    };
    check_shape(cyl);
    check_shape(el);
    check_shape(sph);
}

namespace {

struct Tally {
    int cases = 0, wrong_class = 0;
    std::vector<std::uint64_t> ulps; // the first reference root in the interval, where both hit
    std::uint64_t percentile(double p)
    {
        if (ulps.empty()) return 0;
        std::sort(ulps.begin(), ulps.end());
        return ulps[std::min(ulps.size() - 1, static_cast<std::size_t>(p * double(ulps.size())))];
    }
};

/// Compares quadric_roots of a method with the exact reference: the real-root classification and
/// the ULP error of both roots (family 2: absolute error in units of u·max|t|; family 3: only the
/// root of smaller magnitude — the other one runs to infinity with the generator-parallel
/// direction and is ill-conditioned in A).
template <class T, class Shape, class M>
void tally(const Ray<T>& r, const Shape& s, const RefRoots& ref, M m, int family, Tally& out)
{
    const QuadricRoots<T> q = rayproof::quadric_roots(r, s, m);
    ++out.cases;
    if (q.count != ref.count) {
        ++out.wrong_class;
        return;
    }
    if (ref.count != 2) return;
    if (family == 2) {
        // Origin on the surface: one root is ~0, so ULPs of it mean nothing; the error of both
        // roots in units of u·max|t| (the absolute accuracy a secondary ray needs) instead.
        const long double scale = std::numeric_limits<T>::epsilon() / 2 * std::max(std::abs(ref.t0), std::abs(ref.t1));
        const auto units = [&](T t, long double exact) {
            const long double e = std::abs(t - exact) / scale;
            return e < 1e18L ? static_cast<std::uint64_t>(std::llround(e)) : std::numeric_limits<std::uint64_t>::max();
        };
        out.ulps.push_back(units(q.t0, ref.t0));
        out.ulps.push_back(units(q.t1, ref.t1));
        return;
    }
    if (family == 3) {
        // The finite root, matched to whichever computed root is closer (when A's computed sign
        // differs, the huge root changes sides and the sorted order with it).
        const long double finite = std::abs(ref.t0) < std::abs(ref.t1) ? ref.t0 : ref.t1;
        out.ulps.push_back(std::min(root_error_ulp(q.t0, finite), root_error_ulp(q.t1, finite)));
        return;
    }
    out.ulps.push_back(root_error_ulp(q.t0, ref.t0));
    out.ulps.push_back(root_error_ulp(q.t1, ref.t1));
}

template <class T>
void run_family(int family, double lo, double hi, int n, Tally& naive, Tally& press, Tally& geometric)
{
    Rng g(test_seed(), 420 + static_cast<std::uint64_t>(family));
    const auto all = [&](const auto& r, const auto& s) {
        const RefRoots ref = reference_roots(r, s);
        tally(r, s, ref, qm::naive, family, naive);
        tally(r, s, ref, qm::press, family, press);
        tally(r, s, ref, qm::geometric, family, geometric);
    };
    for (int i = 0; i < n; ++i) {
        if (family == 3) {
            const Cone<T> cone = random_cone<T>(g);
            all(random_ray<T>(g, cone, family), cone);
            continue;
        }
        const Cylinder<T> cyl = random_cylinder<T>(g);
        all(random_ray<T>(g, cyl, family, lo, hi), cyl);
        const Cone<T> cone = random_cone<T>(g);
        all(random_ray<T>(g, cone, family, lo, hi), cone);
        const Ellipsoid<T> el = random_ellipsoid<T>(g);
        all(random_ray<T>(g, el, family, lo, hi), el);
        const Quadric<T> q = random_quadric<T>(g);
        all(random_ray<T>(g, q, family, lo, hi), q);
    }
}

} // namespace

TEMPLATE_TEST_CASE("far tiny shapes at random: naive and press misclassify but geometric does not",
                   "[quadric][far]", float, double)
{
    using T = TestType;
    // Distance / size around u^(-1/2): ~1e4 in float, ~1e8 in double.
    const double lo = std::is_same_v<T, float> ? 3.6 : 7.6, hi = lo + 0.8;
    Tally naive, press, geometric;
    run_family<T>(1, lo, hi, 500, naive, press, geometric);
    CAPTURE(test_seed(), naive.wrong_class, press.wrong_class, geometric.wrong_class, naive.cases);
    CHECK(naive.wrong_class * 20 > naive.cases);         // > 5 % misclassified (measured ~10-45 %)
    CHECK(press.wrong_class * 20 > press.cases);         // the discriminant is not the problem
    CHECK(geometric.wrong_class * 200 < geometric.cases); // < 0.5 % (measured ~0)
    CHECK(geometric.percentile(0.99) <= 64);
    CHECK(naive.percentile(0.5) > 100);
}

TEMPLATE_TEST_CASE("quadric accuracy: geometric vs press", "[quadric][accuracy]", float, double)
{
    using T = TestType;
    // Families: generic, far (10^[3, 5]), nearly parallel to a cone's generator. The default
    // (quadric_method::Default = geometric) must be at least as accurate as press in each.
    struct Row {
        int family;
        double lo, hi;
    };
    for (const Row row : {Row{0, 0, 0}, Row{1, 3, 5}, Row{3, 0, 0}}) {
        Tally naive, press, geometric;
        run_family<T>(row.family, row.lo, row.hi, 400, naive, press, geometric);
        CAPTURE(test_seed(), row.family, press.wrong_class, geometric.wrong_class);
        const std::uint64_t p50 = press.percentile(0.5), g50 = geometric.percentile(0.5);
        const std::uint64_t p90 = press.percentile(0.9), g90 = geometric.percentile(0.9);
        CAPTURE(p50, g50, p90, g90);
        CHECK(g50 <= p50);
        CHECK(g90 <= p90);
        if (row.family == 1) CHECK(geometric.wrong_class <= press.wrong_class);
    }
}

TEMPLATE_TEST_CASE("quadric accuracy table printed on request", "[.][quadric][measure]", float, double)
{
    using T = TestType;
    struct Row {
        const char* name;
        int family;
        double lo, hi;
    };
    for (const Row row : {Row{"generic", 0, 0, 0}, Row{"far 1e1-1e2", 1, 1, 2}, Row{"far 1e3-1e5", 1, 3, 5},
                          Row{"far 1e6-1e8", 1, 6, 8}, Row{"on surface", 2, 0, 0}, Row{"near generator", 3, 0, 0}}) {
        Tally t[3];
        run_family<T>(row.family, row.lo, row.hi, 2000, t[0], t[1], t[2]);
        const char* names[3] = {"naive", "press", "geometric"};
        for (int i = 0; i < 3; ++i)
            std::printf("%-7s %-15s %-10s cases %5d misclassified %5d  ulp p50 %10llu p90 %12llu p99 %14llu\n",
                        std::is_same_v<T, float> ? "float" : "double", row.name, names[i], t[i].cases, t[i].wrong_class,
                        (unsigned long long)t[i].percentile(0.5), (unsigned long long)t[i].percentile(0.9),
                        (unsigned long long)t[i].percentile(0.99));
    }
}
