// lib/tests/test_triangle_certified.cpp — the certified ray–triangle method against an
// independent ExactFloat reference (orientations of the vertex vectors): random, near-edge,
// through-vertex/edge, small-integer (exact ties), far tiny and interval-end cases, extreme
// magnitudes; the t_error contract; interval ends at t exactly and one ULP off.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "test_triangle_support.hpp"

using namespace rayproof_tri_test;
namespace tmethod = rayproof::triangle_method;

namespace {

// The certified answer is the exact one: same classification; for hits a finite t in
// [t_min, t_max] whose t_error encloses the exact t and is <= 2^-45|t| + the rounding to T.
template <class T>
void check_certified(const Ray<T>& r, const Triangle<T>& tri)
{
    INFO(describe(r, tri));
    const auto h = rayproof::intersect(r, tri, tmethod::certified);
    CHECK(h.has_value() == rayproof::occluded(r, tri, tmethod::certified));
    if (!valid_inputs(r, tri)) {
        CHECK_FALSE(h.has_value());
        return;
    }
    const ExactTriangle x(r, tri);
    REQUIRE(h.has_value() == x.hit(r));
    if (!h) return;
    CHECK(std::abs(h->t) <= std::numeric_limits<T>::max());
    CHECK(h->t >= r.t_min);
    CHECK(h->t <= r.t_max);
    CHECK(x.encloses(double(h->t), double(h->t_error)));
    const double at = std::abs(double(h->t));
    CHECK(double(h->t_error) <= std::ldexp(at, -45) + std::ldexp(at, -std::numeric_limits<T>::digits) +
                                    double(std::numeric_limits<T>::denorm_min()));
    // Barycentrics: the exact w_1/M, w_2/M up to the stated accuracy, about 16 u_W·|d||p||E|/|M|
    // (W = double here; p = vertex - origin, E = edge) plus the rounding to T.
    const double u = ExactTriangle::ratio(x.w[1], x.m), v = ExactTriangle::ratio(x.w[2], x.m);
    const auto len = [](const Vec3<T>& a) { return glm::length(Vec3<long double>(a)); };
    const long double pmax = std::max({len(tri.v0 - r.origin), len(tri.v1 - r.origin), len(tri.v2 - r.origin)});
    const long double emax = std::max({len(tri.v1 - tri.v0), len(tri.v2 - tri.v1), len(tri.v0 - tri.v2)});
    long double em;
    const long double cond = len(r.direction) * pmax * emax / std::abs(x.m.to<long double>(em));
    const double tol = double(64 * std::ldexp(1.0L, -53) * cond) + 4 * double(std::numeric_limits<T>::epsilon());
    CHECK(std::abs(double(h->u) - std::min(std::max(u, 0.0), 1.0)) <= tol);
    CHECK(std::abs(double(h->v) - std::min(std::max(v, 0.0), 1.0)) <= tol);
    CHECK(std::abs(glm::length(widen<double>(h->normal)) - 1.0) < 1e-6);
}

} // namespace

TEMPLATE_TEST_CASE("certified triangle: agrees with the exact reference on random cases", "[triangle][certified]",
                   float, double)
{
    using T = TestType;
    const std::uint64_t seed = rayproof_test::test_seed();
    CAPTURE(seed);
    Rng rng(seed, 41);
    for (int k = 0; k < 20000; ++k) {
        const auto [r, tri] = random_triangle_case<T>(rng);
        check_certified(r, tri);
    }
}

TEMPLATE_TEST_CASE("certified triangle: extreme magnitudes", "[triangle][certified][range]", float, double)
{
    using T = TestType;
    // Random cases scaled by 2^k (positions and t), and directions scaled by 2^j independently:
    // double cases leave the filter's domain [2^-300, 2^300] and take the long double path.
    Rng rng(rayproof_test::test_seed(), 42);
    constexpr bool is_float = std::is_same_v<T, float>;
    const int kmax = is_float ? 120 : 1000;
    for (int n = 0; n < 6000; ++n) {
        auto [r, tri] = random_triangle_case<T>(rng);
        const int k = rng.integer(-kmax, kmax), j = rng.integer(-kmax / 2, kmax / 2);
        const auto sc = [&](const Vec3<T>& v, int e) {
            return Vec3<T>(std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e));
        };
        tri = Triangle<T>{sc(tri.v0, k), sc(tri.v1, k), sc(tri.v2, k)};
        r.origin = sc(r.origin, k);
        r.direction = sc(r.direction, j);
        r.t_min = std::ldexp(r.t_min, k - j);
        r.t_max = std::ldexp(r.t_max, k - j);
        check_certified(r, tri);
    }
}

TEMPLATE_TEST_CASE("certified triangle: interval ends at the exact t and one ULP off", "[triangle][certified]", float,
                   double)
{
    using T = TestType;
    const T inf = std::numeric_limits<T>::infinity();
    Rng rng(rayproof_test::test_seed(), 43);
    for (int n = 0; n < 500; ++n) {
        // Dyadic triangle and ray: the exact t = N/M is rational, usually not representable.
        const auto q = [&] { return T(rng.integer(-64, 64)) / T(8); };
        const Triangle<T> tri{Vec3<T>(q(), q(), 0), Vec3<T>(q(), q(), 1), Vec3<T>(q(), q(), 2)};
        const Vec3<T> target = (tri.v0 + tri.v1 + tri.v2) / T(3);
        const Ray<T> base{Vec3<T>(q(), q(), q()) + Vec3<T>(0, 0, 20), Vec3<T>(0, 0, 0), T(0), inf};
        Ray<T> r = base;
        r.direction = target - base.origin;
        const ExactTriangle x(r, tri);
        if (!x.hit(r)) continue;
        const auto h = rayproof::intersect(r, tri, tmethod::certified);
        REQUIRE(h.has_value());
        // Bracket the exact t by representable values.
        T lo = h->t, hi = h->t;
        while (x.compare_t(double(lo)) <= 0) lo = std::nextafter(lo, -inf); // lo < t
        while (x.compare_t(double(hi)) > 0) hi = std::nextafter(hi, inf);   // hi >= t
        INFO(describe(r, tri) << " lo=" << double(lo) << " hi=" << double(hi));
        Ray<T> s = r;
        s.t_max = hi; // t <= t_max: hit
        CHECK(rayproof::occluded(s, tri, tmethod::certified));
        s.t_max = std::nextafter(hi, -inf); // t > t_max iff t > nextdown(hi)
        CHECK(rayproof::occluded(s, tri, tmethod::certified) == (x.compare_t(double(s.t_max)) <= 0));
        s = r;
        s.t_min = lo; // lo < t: hit
        CHECK(rayproof::occluded(s, tri, tmethod::certified));
        s.t_min = hi; // t <= hi: miss
        CHECK(rayproof::occluded(s, tri, tmethod::certified) == (x.compare_t(double(hi)) > 0));
    }
}

TEMPLATE_TEST_CASE("certified triangle: one ULP inside and outside an edge", "[triangle][certified]", float, double)
{
    using T = TestType;
    const T inf = std::numeric_limits<T>::infinity();
    // Edge x = 0 of the triangle (0,0,0), (0,4,0), (4,0,0) seen along -z; the ray origin one ULP
    // (or one subnormal) either side of the edge, at several heights and slopes.
    const Triangle<T> tri{Vec3<T>(0, 0, 0), Vec3<T>(4, 0, 0), Vec3<T>(0, 4, 0)};
    for (const T x : {T(0), std::numeric_limits<T>::denorm_min(), -std::numeric_limits<T>::denorm_min(),
                      std::numeric_limits<T>::min(), -std::numeric_limits<T>::epsilon(), std::numeric_limits<T>::epsilon()}) {
        for (const T slope : {T(0), T(1e-3), T(-1e-3), T(1) / T(3)}) {
            const Ray<T> r{Vec3<T>(x, T(1), T(7)), Vec3<T>(slope, T(0.125), T(-1)), T(0), inf};
            check_certified(r, tri);
            const Ray<T> v{Vec3<T>(x, x, T(3)), Vec3<T>(slope, slope, T(-1)), T(0), inf}; // at the vertex
            check_certified(v, tri);
        }
    }
}
