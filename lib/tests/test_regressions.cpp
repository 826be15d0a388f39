// lib/tests/test_regressions.cpp — every bug found so far, as a named test with literal inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/rayproof.hpp>

#include "test_support.hpp"

using namespace rayproof;

// Bug 1: underflow_eta<double>() was denorm_min()/2, which rounds to 0, so stage 0 of certified
// "proved" misses whose discriminant error came from underflowing products (and may_intersect,
// which shares stage 0, rejected real hits). Found by the unit tests (random cases scaled by 2^k).
TEST_CASE("regression: certified double false miss when stage-0 products underflow", "[regression]")
{
    REQUIRE(detail::underflow_eta<double>() > 0.0);
    REQUIRE(detail::underflow_eta<float>() > 0.0f);
    const double p = 0x1p-539;
    const Sphere<double> s{{3 * p, -2 * p, 7 * p}, p};
    const Ray<double> r{{3 * p, -2 * p, 2 * p}, {0, 0, 32}};
    const auto h = intersect(r, s, sphere_method::certified);
    REQUIRE(h.has_value());
    CHECK(std::abs(h->t - 0x1p-542) <= h->t_error); // exact root (7p - R - 2p)/32 = 4p/32
    CHECK(occluded(r, s, sphere_method::certified));
    CHECK(may_intersect(r, s));
}

// Bug 2: the plain methods' normal (p - c)·(1/R) was inf/NaN for a sphere of subnormal radius
// (1/R overflows), and the first fix — scaling by 1/max|p - c| — overflowed too (max = 2^-141).
// Found by the conformance suite (family "degenerate", contract "no non-finite hit").
TEMPLATE_TEST_CASE("regression: normal of a hit on a subnormal-radius sphere", "[regression]", float, double)
{
    using T = TestType;
    const Sphere<T> s{{T(0), T(0), T(0)}, std::ldexp(T(1), -140)};
    const Ray<T> r{{std::ldexp(T(1), -142), -std::ldexp(T(1), -141), T(-5) * std::ldexp(T(1), -140)}, {0, 0, 1}};
    rayproof_test::for_each_method([&](auto m) {
        const auto h = intersect(r, s, m);
        if (!h) return; // only the normal of a reported hit is checked
        INFO(decltype(m)::name);
        CHECK(std::isfinite(h->normal.x));
        CHECK(std::isfinite(h->normal.y));
        CHECK(std::isfinite(h->normal.z));
        CHECK(std::abs(glm::dot(h->normal, h->normal) - T(1)) <= T(8) * std::numeric_limits<T>::epsilon());
    });
}

namespace {
// The shape GCC 12.2's SLP vectoriser miscompiles at -O2: adjacent double(float(x)) round trips
// become plain double code (the narrowing is dropped).
struct V3 {
    double x, y, z;
};
inline float keep(float f)
{
    RAYPROOF_FP_BARRIER(f); // without it GCC 12.2 -O2 passes v.x and v.y below unrounded
    return f;
}
RAYPROOF_NOINLINE void copy_out(const double* e, double* out)
{
    for (int i = 0; i < 3; ++i) out[i] = e[i];
}
RAYPROOF_NOINLINE void narrow_three(V3 a, V3 b, double* out)
{
    const V3 v{a.x * b.x, a.y * b.y, a.z * b.z};
    const double e[3] = {double(keep(float(v.x))), double(keep(float(v.y))), double(keep(float(v.z)))};
    copy_out(e, out);
}
} // namespace

// Bug 3 (compiler): GCC 12.2 -O2 dropped double(float(x)) round trips in vectorised code, which
// would lose the float rounding from certified's t_error. detail::narrow and round_bound_up now
// pass the narrowed value through RAYPROOF_FP_BARRIER. Found by the oracle's tests.
TEST_CASE("regression: narrowing is not optimised away (GCC 12 SLP)", "[regression]")
{
    double n[3];
    volatile double three = 3; // runtime values: constant folding would hide the miscompile
    const V3 a{0.1, 0.2, 0.3}, b{three, three, three};
    narrow_three(a, b, n);
    const double x[3] = {0.1 * three, 0.2 * three, 0.3 * three};
    for (int i = 0; i < 3; ++i) {
        volatile float f = static_cast<float>(x[i]);
        CHECK(n[i] == double(f)); // the value really was narrowed
    }
    // The library's own narrowing goes through the same barrier.
    double err = 0;
    const float t = detail::narrow<float>(x[0], err);
    CHECK(err == std::abs(x[0] - double(t)));
    CHECK(err != 0.0); // 0.30000000000000004 is not a float
    const float up = detail::round_bound_up<float>(0x1.0000001p0);
    CHECK(double(up) >= 0x1.0000001p0);
}

// Bug 4: exact_root_enclosure rounded the exact discriminant to double before its square root;
// for a subnormal centre offset (exact D = 2^-32·(2ε - ε²), ε ≈ 5e-321) D underflowed to 0, its
// relative error was then taken as 0, and the root ~1.3e-155 came out as t = 0 with t_error =
// 4.9e-324. Fixed by working on mantissa/exponent pairs (ExactFloat::split). Found by the CI
// fuzzing run (fuzz_sphere, seed 20261214; input in fuzz/regressions/sphere/).
TEST_CASE("regression: certified double: subnormal centre, origin on the surface", "[regression]")
{
    const double eps = 0x0.000003fdp-1022;
    const Sphere<double> s{{0, eps, 0}, 1};
    const Ray<double> r{{0, 1, 0}, {0, 0, 0x1p-16}};
    const auto h = intersect(r, s, sphere_method::certified);
    REQUIRE(h.has_value());
    // Exact far root: t^2·2^-32 = 1 - (1 - ε)^2 = ε(2 - ε), t = 2^16·sqrt(ε(2 - ε)).
    const long double exact = std::ldexp(std::sqrt(static_cast<long double>(eps) * (2.0L - eps)), 16);
    CHECK(h->t > 0);
    CHECK(std::abs(static_cast<long double>(h->t) - exact) <= static_cast<long double>(h->t_error));
    CHECK(h->t_error <= 0x1p-44 * h->t);
    // The exact split itself: no under- or overflow for magnitudes outside double's range.
    const detail::ExactFloat tiny = detail::ExactFloat(eps) * detail::ExactFloat(eps);
    int e = 0;
    const double m = tiny.split<double>(e);
    CHECK((std::abs(m) >= 0.5 && std::abs(m) < 1.0));
    CHECK(std::abs(std::ldexp(static_cast<long double>(m), e) - static_cast<long double>(eps) * eps) <=
          0x1p-50L * static_cast<long double>(eps) * eps);
}

// Bug 5: the double triangle normal took the double path when its cross product had an
// inf - inf = NaN component (std::fmax ignores NaN, so the range test passed), and unit_vector's
// guard (std::max) let a NaN in y or z through: Möller–Trumbore and watertight reported hits with
// a NaN normal on a valid triangle. Found by fuzz_triangle (fuzz/regressions/triangle/).
TEST_CASE("regression: NaN normal of a double triangle whose cross product overflows", "[regression]")
{
    const Triangle<double> tri{{0, 0, 0}, {0x1p600, 0x1p600, 1}, {0x1p600, 0x1p601, 0}};
    const Ray<double> r{{0x1.8p599, 0x1p600, -0x1.4p3}, {0, 0, 1}};
    auto check = [&](auto method, bool must_hit) {
        INFO(decltype(method)::name);
        const auto h = intersect(r, tri, method);
        if (!must_hit && !h) return; // Möller–Trumbore's own products overflow here: a miss is allowed
        REQUIRE(h.has_value());
        CHECK(h->t == 10.5);
        CHECK(std::isfinite(h->normal.x));
        CHECK(std::isfinite(h->normal.y));
        CHECK(std::isfinite(h->normal.z));
        // Exact direction of (v1 - v0) × (v2 - v0) = (-2^601, 2^600, 2^1200): +z up to 2^-600.
        CHECK(h->normal.z == 1.0);
    };
    check(triangle_method::moller_trumbore, false);
    check(triangle_method::watertight, true);
    check(triangle_method::certified, true);
    // unit_vector itself: a NaN in any component gives the fallback.
    const Vec3<double> fb(0, 0, 1);
    for (int i = 0; i < 3; ++i) {
        Vec3<double> v(1, 2, 3);
        v[i] = std::numeric_limits<double>::quiet_NaN();
        CHECK(detail::unit_vector(v, fb) == fb);
    }
}

// Bug 6: the watertight test decided each edge by the sign of its edge function computed from the
// translated and sheared vertices as rounded in T. At a fold of a closed mesh that rounded
// arrangement can put a ray outside both triangles although it crosses the surface: CGAL's
// elephant (float-snapped), edge-aimed ray 59284 of the conformance mesh family crosses triangle
// 1517 (vertices 1094, 1093, 712) at t ~ 0.9056 within rounding of its edge (712, 1094), where
// the neighbour 5262 (2562, 1094, 712) is seen almost edge-on and folds back; the computed edge
// function of that edge in 1517 was -1.1e-11 (exactly on the original coordinates the ray is
// inside), and the ray hit nothing at its closest contact: a hole. Found by the full conformance
// report (scale 1). Fixed: edge functions within their error bound of 0 are decided exactly.
TEST_CASE("watertight float: elephant fold edge ray 59284", "[regression]")
{
    const Ray<float> r{{0x1.eb629cp-3f, 0x1.620988p-2f, 0x1.6f4ab4p-5f},
                       {-0x1.6f6abp-5f, -0x1.09b1f8p-4f, 0x1.13eea2p-5f}};
    const Vec3<float> v712(0x1.8a0f4ep-3f, 0x1.285942p-2f, 0x1.6889f8p-4f);
    const Vec3<float> v1093(0x1.89c454p-3f, 0x1.37079ep-2f, 0x1.372474p-4f);
    const Vec3<float> v1094(0x1.9f2fdcp-3f, 0x1.24ac2ap-2f, 0x1.1af1a4p-4f);
    const Vec3<float> v2562(0x1.950092p-3f, 0x1.16e0d2p-2f, 0x1.1aaf5ep-4f);
    const Triangle<float> t1517{v1094, v1093, v712}, t5262{v2562, v1094, v712};

    // The mechanism: in the rounded sheared arrangement the edge (712, 1094) of 1517 (opposite
    // v1093 = v1: the weight V) has a negative edge function, the other two positive.
    {
        const auto s = detail::make_watertight_shear(r.direction);
        const auto w = detail::watertight_sheared_vertices(r.origin, t1517, s);
        float e[3];
        detail::watertight_edges(w, e);
        CHECK(e[0] > 0);
        CHECK(e[1] < 0);
        CHECK(e[1] > -2e-11f);
        CHECK(e[2] > 0);
        CHECK(std::abs(e[1]) <= detail::watertight_edge_bound<float>(w, s)); // within rounding of 0
    }
    // The exact answer (certified): 1517 is crossed at t = 0x1.cfa45ap-1.
    const auto c = intersect(r, t1517, triangle_method::certified);
    REQUIRE(c.has_value());
    CHECK(c->t == 0x1.cfa45ap-1f);
    // watertight now hits 1517 there, with a t_error enclosing the exact t.
    const auto h = intersect(r, t1517, triangle_method::watertight);
    REQUIRE(h.has_value());
    CHECK(std::abs(double(h->t) - double(c->t)) <= double(h->t_error) + double(c->t_error));
    CHECK(occluded(r, t1517, triangle_method::watertight));
    // Both triangles of the fold as a mesh: the closest hit is 1517's (index 0 here).
    TriangleMesh<float> m;
    m.vertices = {v1094, v1093, v712, v2562};
    m.triangles = {{0, 1, 2}, {3, 0, 2}};
    const auto mh = intersect(r, m, triangle_method::watertight);
    REQUIRE(mh.has_value());
    CHECK(mh->primitive == 0u);
    CHECK(mh->t == h->t);
    CHECK(intersect(r, t5262, triangle_method::certified).has_value() ==
          intersect(r, t5262, triangle_method::watertight).has_value());
}
