// lib/tests/test_torus.cpp — ray–torus methods: exactly known hits (coordinate rays through
// axis-aligned tori with dyadic radii), rays along the axis and through the hole, tangent rays,
// thin and far tori against a long double reference, normals, invalid inputs, the window, and
// occluded == intersect().has_value().
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <tuple>
#include <vector>

#include "test_torus_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_test;
namespace tmeth = rayproof::torus_method;

namespace {

template <class T>
constexpr T inf_v()
{
    return std::numeric_limits<T>::infinity();
}

/// Roots of the method, as doubles.
template <class T, class M>
std::vector<double> roots_of(const Ray<T>& r, const Torus<T>& t, M m)
{
    const auto rr = rayproof::torus_roots(r, t, m);
    std::vector<double> out;
    for (int i = 0; i < rr.count; ++i) out.push_back(double(rr.t[std::size_t(i)]));
    return out;
}

/// An exact configuration: the torus is axis-aligned with dyadic centre and radii, the ray runs
/// along a coordinate axis perpendicular to the torus axis through the centre; the hits are at
/// distance R ± r either side of the centre.
template <class T>
struct AxisCase {
    Ray<T> ray;
    Torus<T> torus;
    std::vector<double> t; // expected roots
};

template <class T>
std::vector<AxisCase<T>> axis_cases()
{
    std::vector<AxisCase<T>> out;
    const double radii[][2] = {{4, 1}, {2, 0.5}, {1, 0.25}, {8, 3}, {0.5, 0.375}};
    const Vec3<double> centres[] = {{0, 0, 0}, {1.5, -2.25, 3}, {-64, 32, 0.125}};
    const double axis_len[] = {1, 3, 0.5};
    for (const auto& rr : radii)
        for (const auto& c : centres)
            for (int axis = 0; axis < 3; ++axis)
                for (int sign : {1, -1})
                    for (int dir_axis = 0; dir_axis < 3; ++dir_axis) {
                        if (dir_axis == axis) continue;
                        const double R = rr[0], r = rr[1];
                        Vec3<double> a(0, 0, 0);
                        a[axis] = sign * axis_len[(axis + dir_axis) % 3];
                        Vec3<double> e = c, d(0, 0, 0);
                        const double start = 2 * (R + r);
                        e[dir_axis] -= start;
                        d[dir_axis] = 1;
                        AxisCase<T> k{Ray<T>{Vec3<T>(e), Vec3<T>(d), T(0), inf_v<T>()}, Torus<T>{Vec3<T>(c), Vec3<T>(a), T(R), T(r)},
                                      {start - R - r, start - R + r, start + R - r, start + R + r}};
                        out.push_back(k);
                    }
    return out;
}

} // namespace

TEMPLATE_TEST_CASE("torus: exactly known hits along coordinate axes", "[torus]", float, double)
{
    using T = TestType;
    for (const auto& k : axis_cases<T>()) {
        INFO(describe(k.ray, k.torus));
        // yuksel and polished: the local frame and quartic are exact here, so are the roots.
        for_each_torus_method([&](auto m) {
            using M = decltype(m);
            INFO("method " << M::name);
            const auto got = roots_of(k.ray, k.torus, m);
            REQUIRE(got.size() == 4);
            if constexpr (std::is_same_v<M, tmeth::Naive>) {
                // Symmetric roots make the depressed quartic biquadratic (q = 0): Ferrari's
                // u = sqrt(z² - r) then cancels and the roots lose half their digits.
                const double tol = 32 * std::sqrt(double(std::numeric_limits<T>::epsilon()));
                for (int i = 0; i < 4; ++i)
                    CHECK(std::abs(got[std::size_t(i)] - k.t[std::size_t(i)]) <= tol * k.t[std::size_t(i)]);
            } else {
                for (int i = 0; i < 4; ++i) CHECK_THAT(T(got[std::size_t(i)]), WithinULP(T(k.t[std::size_t(i)]), 2));
            }
            const auto h = rayproof::intersect(k.ray, k.torus, m);
            REQUIRE(h.has_value());
            CHECK(h->t == T(got[0]));
            CHECK(h->primitive == rayproof::no_primitive);
            CHECK(std::isinf(h->t_error));
            // Entering the outer equator: the normal opposes the ray.
            CHECK(glm::dot(h->normal, k.ray.direction) == Approx(-1).margin(1e-4));
            CHECK(rayproof::occluded(k.ray, k.torus, m));
        });
    }
}

TEMPLATE_TEST_CASE("torus: the half-open window t_min < t <= t_max and the inner-equator normal", "[torus]", float, double)
{
    using T = TestType;
    const auto t = torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), T(1));
    const Vec3<T> e = v3<T>(-8, 0, 0), d = v3<T>(1, 0, 0);
    for_each_torus_method([&](auto m) {
        using M = decltype(m);
        INFO("method " << M::name);
        if constexpr (!std::is_same_v<M, tmeth::Naive>) {
            const auto h3 = rayproof::intersect(ray(e, d, T(0), T(3)), t, m); // t_max included
            REQUIRE(h3);
            CHECK(h3->t == T(3));
            const auto h5 = rayproof::intersect(ray(e, d, T(3), inf_v<T>()), t, m); // t_min excluded
            REQUIRE(h5);
            CHECK(h5->t == T(5));
            CHECK_FALSE(rayproof::occluded(ray(e, d, T(0), std::nextafter(T(3), T(0))), t, m));
            CHECK_FALSE(rayproof::intersect(ray(e, d, T(13), inf_v<T>()), t, m).has_value());
            CHECK(roots_of(ray(e, d, T(4), T(12)), t, m) == std::vector<double>{5, 11});
            // Leaving the tube into the hole at x = -3: the outward normal points along +x.
            const auto h = rayproof::intersect(ray(e, d, T(4), inf_v<T>()), t, m);
            REQUIRE(h);
            CHECK(h->t == T(5));
            CHECK(h->normal.x == Approx(1).margin(1e-6));
            CHECK(std::abs(h->normal.y) <= T(1e-6));
            CHECK(std::abs(h->normal.z) <= T(1e-6));
        }
        // Negative t_min sees roots behind the origin.
        CHECK(roots_of(ray(e, d, -inf_v<T>(), T(0)), t, m).empty());
        CHECK(roots_of(ray(v3<T>(8, 0, 0), d, -inf_v<T>(), T(0)), t, m).size() == 4);
    });
}

TEMPLATE_TEST_CASE("torus: rays along the axis and through the hole", "[torus]", float, double)
{
    using T = TestType;
    const auto ring = torus(v3<T>(1, 2, 3), v3<T>(0, 0, 2), T(4), T(1));
    for_each_torus_method([&](auto m) {
        INFO("method " << decltype(m)::name);
        // Along the axis: never meets a ring torus.
        CHECK_FALSE(rayproof::occluded(ray(v3<T>(1, 2, -20), v3<T>(0, 0, 1)), ring, m));
        CHECK_FALSE(rayproof::occluded(ray(v3<T>(1, 2, 20), v3<T>(0, 0, -0.25)), ring, m));
        // Parallel to the axis through the hole (ρ = 2.5 < R - r).
        CHECK_FALSE(rayproof::occluded(ray(v3<T>(3.5, 2, -20), v3<T>(0, 0, 1)), ring, m));
        // Parallel to the axis through the tube's centre circle (ρ = R): hits at z = 3 ∓ 1.
        const auto h = rayproof::intersect(ray(v3<T>(5, 2, -20), v3<T>(0, 0, 1)), ring, m);
        REQUIRE(h);
        CHECK_THAT(h->t, WithinULP(T(22), 4));
        CHECK(h->normal.z == Approx(-1).margin(1e-5));
        // Diagonal through the hole: from (1,2,3) + (-3,0,-3) through the centre to (+3,0,+3): the
        // closest approach to the core circle is at the centre, ρ = 0 < R - r.
        CHECK_FALSE(rayproof::occluded(ray(v3<T>(-2, 2, 0), v3<T>(1, 0, 1)), ring, m));
    });
    // A spindle torus (r > R) meets its axis at h = ±sqrt(r² - R²): R = 3, r = 5, h = ±4 —
    // singular points where F has a double zero; yuksel and polished report them.
    const auto spindle = torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(3), T(5));
    for (auto m : {0, 1}) {
        const auto r = ray(v3<T>(0, 0, -10), v3<T>(0, 0, 1));
        const auto h = m == 0 ? rayproof::intersect(r, spindle, tmeth::yuksel) : rayproof::intersect(r, spindle, tmeth::polished);
        REQUIRE(h);
        CHECK(double(h->t) == Approx(6).epsilon(1e-3));
        CHECK(glm::length(h->normal) == Approx(1).epsilon(1e-5)); // ∇F = 0 there: the fallback, unit
    }
}

TEMPLATE_TEST_CASE("torus: rays tangent to the tube are hits", "[torus]", float, double)
{
    using T = TestType;
    const auto t = torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), T(1));
    // Over the top of the tube (z = r): F = (x - 4)²(x + 4)², double roots at x = ±4.
    const auto top = ray(v3<T>(-8, 0, 1), v3<T>(1, 0, 0));
    // Along the inner equator's tangent x = R - r: F = y²(y² - 16): crossings at y = ±4 and a
    // touch at y = 0 from inside the tube.
    const auto inner = ray(v3<T>(3, -8, 0), v3<T>(0, 1, 0));
    auto check = [&](auto m) {
        INFO("method " << decltype(m)::name);
        const auto h = rayproof::intersect(top, t, m);
        REQUIRE(h);
        CHECK(h->t == T(4));
        CHECK(h->normal.z == Approx(1).margin(1e-6));
        CHECK(roots_of(top, t, m) == std::vector<double>{4, 4, 12, 12}); // double roots twice
        CHECK(roots_of(inner, t, m) == std::vector<double>{4, 8, 8, 12});
        const auto touch = rayproof::intersect(ray(v3<T>(3, -8, 0), v3<T>(0, 1, 0), T(5), inf_v<T>()), t, m);
        REQUIRE(touch);
        CHECK(touch->t == T(8)); // a tangent root inside the interval is a hit
        CHECK(touch->normal.x == Approx(-1).margin(1e-6));
        // Just above the top: a miss.
        CHECK_FALSE(rayproof::occluded(ray(v3<T>(-8, 0, 1.0625), v3<T>(1, 0, 0)), t, m));
        // Just below: four crossings close to x = ±4.
        CHECK(roots_of(ray(v3<T>(-8, 0, 0.9375), v3<T>(1, 0, 0)), t, m).size() == 4);
    };
    check(tmeth::yuksel);
    check(tmeth::polished);
}

TEMPLATE_TEST_CASE("torus: thin tori (r = R 2^-10) are hit where expected", "[torus]", float, double)
{
    using T = TestType;
    const T R = T(2), r = R / T(1024);
    // Exact: a coordinate ray through the tube at distance R from the centre.
    const auto t = torus(v3<T>(0.5, 0.25, -1), v3<T>(0, 1, 0), R, r);
    const auto x_ray = ray(v3<T>(-3.5, 0.25, -1), v3<T>(1, 0, 0)); // centre.x - 4
    const double exp[] = {4 - 2 - 1.0 / 512, 4 - 2 + 1.0 / 512, 4 + 2 - 1.0 / 512, 4 + 2 + 1.0 / 512};
    for_each_torus_method([&](auto m) {
        using M = decltype(m);
        INFO("method " << M::name);
        const auto got = roots_of(x_ray, t, m);
        REQUIRE(got.size() == 4);
        // yuksel's quartic loses ~R/r: float t within 2^-12 r, double far better; polished exact.
        const double tol = std::is_same_v<M, tmeth::Polished> ? 0 : (std::is_same_v<T, float> ? double(r) / 64 : 1e-12);
        for (int i = 0; i < 4; ++i) CHECK(std::abs(got[std::size_t(i)] - exp[i]) <= tol);
    });

    // Random transversal rays from about 3R against the long double reference.
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 61);
    int yuksel_found = 0, polished_found = 0, n = 0;
    double worst_polished = 0;
    for (int k = 0; k < 60; ++k) {
        const auto [ra, to] = aimed_case<T>(rng, 3, 1.0 / 1024);
        const auto ref = reference_roots(ra, to, 1 << 15);
        if (ref.empty()) continue; // the rounded ray grazed past the tube
        ++n;
        INFO(describe(ra, to));
        const auto hy = rayproof::intersect(ra, to, tmeth::yuksel);
        const auto hp = rayproof::intersect(ra, to, tmeth::polished);
        if (hy && std::abs(double(hy->t - ref[0])) <= 0.25 * double(to.minor) / glm::length(Vec3<double>(ra.direction)))
            ++yuksel_found;
        if (hp) {
            ++polished_found;
            worst_polished = std::max(worst_polished, ulp_error(hp->t, ref[0]));
        }
    }
    CAPTURE(n, yuksel_found, polished_found, worst_polished);
    CHECK(n >= 40);
    CHECK(yuksel_found == n);
    CHECK(polished_found == n);
    CHECK(worst_polished <= 1.0);
}

TEMPLATE_TEST_CASE("torus: far tori (1e4 R): naive float degrades, yuksel does not", "[torus]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 62);
    int n = 0, naive_bad = 0, yuksel_bad = 0, polished_bad = 0;
    double worst_yuksel = 0, worst_polished = 0;
    for (int k = 0; k < 80; ++k) {
        const auto [ra, to] = aimed_case<T>(rng, 1e4, 0.25);
        const auto ref = reference_roots(ra, to);
        if (ref.empty()) continue;
        ++n;
        // A hit is "good" when it is the reference's first root within 2^-10 r (in t units) or
        // 4 ULP of t, whichever is larger.
        const double tol = std::max(double(to.minor) / 1024 / glm::length(Vec3<double>(ra.direction)),
                                    4 * double(std::numeric_limits<T>::epsilon()) * double(ref[0]));
        const auto good = [&](const auto& h) { return h && std::abs(double(h->t - ref[0])) <= tol; };
        const auto hn = rayproof::intersect(ra, to, tmeth::naive);
        const auto hy = rayproof::intersect(ra, to, tmeth::yuksel);
        const auto hp = rayproof::intersect(ra, to, tmeth::polished);
        naive_bad += !good(hn);
        yuksel_bad += !good(hy);
        polished_bad += !good(hp);
        if (hy) worst_yuksel = std::max(worst_yuksel, ulp_error(hy->t, ref[0]));
        if (hp) worst_polished = std::max(worst_polished, ulp_error(hp->t, ref[0]));
    }
    CAPTURE(n, naive_bad, yuksel_bad, polished_bad, worst_yuksel, worst_polished);
    CHECK(n >= 60);
    CHECK(yuksel_bad == 0);
    CHECK(polished_bad == 0);
    CHECK(worst_polished <= 1.0);
    CHECK(worst_yuksel <= 16.0); // the shift costs the rounding of e - c and of the shifted origin (measured <= 6.4)
    if constexpr (std::is_same_v<T, float>) CHECK(naive_bad >= n / 2); // the expanded quartic fails
}

TEMPLATE_TEST_CASE("torus: normals are unit, outward, and match the reference gradient", "[torus]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 63);
    for (int k = 0; k < 100; ++k) {
        const auto [ra, to] = aimed_case<T>(rng, rng.uniform(1.5, 6), rng.uniform(0.05, 0.6));
        const ReferenceTorus f(ra, to);
        for_each_torus_method([&, &ra = ra, &to = to](auto m) {
            using M = decltype(m);
            const auto h = rayproof::intersect(ra, to, m);
            if (!h) return;
            INFO("method " << M::name << " " << describe(ra, to));
            CHECK(double(glm::length(h->normal)) == Approx(1).epsilon(1e-5));
            Vec3<LD> g = f.gradient(f.point(LD(h->t)));
            g /= std::sqrt(glm::dot(g, g));
            const double tol = std::is_same_v<M, tmeth::Naive> ? 0.05 : (std::is_same_v<T, float> ? 1e-4 : 1e-9);
            CHECK(double(glm::dot(Vec3<LD>(h->normal), g)) >= 1 - tol);
        });
        // rayproof::normal at the reference hit point points to growing F.
        const auto ref = reference_roots(ra, to);
        if (ref.empty()) continue;
        const Vec3<LD> p = Vec3<LD>(ra.origin) + ref[0] * Vec3<LD>(ra.direction);
        const Vec3<T> n = rayproof::normal(to, Vec3<T>(p));
        const LD step = LD(to.minor) * 1e-3L;
        const Vec3<LD> q = p - Vec3<LD>(to.center);
        CHECK(f.at_point(q + step * Vec3<LD>(n)) > f.at_point(q - step * Vec3<LD>(n)));
    }
}

TEMPLATE_TEST_CASE("torus: invalid inputs are misses", "[torus]", float, double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = inf_v<T>();
    const auto good_t = torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), T(1));
    const auto good_r = ray(v3<T>(-8, 0, 0), v3<T>(1, 0, 0));
    std::vector<Ray<T>> rays = {
        ray(v3<T>(nan, 0, 0), v3<T>(1, 0, 0)), ray(v3<T>(-inf, 0, 0), v3<T>(1, 0, 0)),
        ray(v3<T>(-8, 0, 0), v3<T>(nan, 0, 0)), ray(v3<T>(-8, 0, 0), v3<T>(inf, 0, 0)),
        ray(v3<T>(-8, 0, 0), v3<T>(0, 0, 0)), ray(v3<T>(-8, 0, 0), v3<T>(1, 0, 0), nan, inf),
        ray(v3<T>(-8, 0, 0), v3<T>(1, 0, 0), T(0), nan), ray(v3<T>(-8, 0, 0), v3<T>(1, 0, 0), T(5), T(5)),
        ray(v3<T>(-8, 0, 0), v3<T>(1, 0, 0), T(6), T(5)),
    };
    std::vector<Torus<T>> tori = {
        torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(0), T(1)),  torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(-4), T(1)),
        torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(-0.0), T(1)), torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), T(0)),
        torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), T(-1)), torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), nan, T(1)),
        torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), nan),   torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), inf, T(1)),
        torus(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(4), inf),   torus(v3<T>(0, 0, 0), v3<T>(0, 0, 0), T(4), T(1)),
        torus(v3<T>(0, 0, 0), v3<T>(nan, 0, 1), T(4), T(1)), torus(v3<T>(0, 0, 0), v3<T>(inf, 0, 1), T(4), T(1)),
        torus(v3<T>(nan, 0, 0), v3<T>(0, 0, 1), T(4), T(1)), torus(v3<T>(inf, 0, 0), v3<T>(0, 0, 1), T(4), T(1)),
    };
    CHECK(rayproof::is_valid(good_t));
    for (const auto& t : tori) CHECK_FALSE(rayproof::is_valid(t));
    for_each_torus_method([&](auto m) {
        INFO("method " << decltype(m)::name);
        REQUIRE(rayproof::occluded(good_r, good_t, m));
        for (const auto& r : rays) {
            INFO(describe(r, good_t));
            CHECK_FALSE(rayproof::intersect(r, good_t, m).has_value());
            CHECK_FALSE(rayproof::occluded(r, good_t, m));
            CHECK(rayproof::torus_roots(r, good_t, m).count == 0);
        }
        for (const auto& t : tori) {
            INFO(describe(good_r, t));
            CHECK_FALSE(rayproof::intersect(good_r, t, m).has_value());
            CHECK_FALSE(rayproof::occluded(good_r, t, m));
            CHECK(rayproof::torus_roots(good_r, t, m).count == 0);
        }
    });
    // A subnormal axis is still a valid, non-zero axis.
    const auto tiny_axis = torus(v3<T>(0, 0, 0), Vec3<T>(0, 0, std::numeric_limits<T>::denorm_min()), T(4), T(1));
    const auto ht = rayproof::intersect(good_r, tiny_axis, tmeth::polished);
    REQUIRE(ht);
    CHECK(ht->t == T(3));
}

TEMPLATE_TEST_CASE("torus: occluded equals intersect().has_value() and the first of torus_roots()", "[torus]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 64);
    int hits = 0;
    for (int k = 0; k < 300; ++k) {
        const int family = int(rng.below(4));
        Ray<T> ra;
        Torus<T> to;
        if (family == 0) {
            std::tie(ra, to) = aimed_case<T>(rng, rng.uniform(1.2, 20), rng.uniform(0.01, 1.5), 0.0);
        } else if (family == 1) { // random lines near the torus, random windows
            to = Torus<T>{Vec3<T>(rng.in_ball(5)), Vec3<T>(rng.unit_vector()), T(rng.uniform(0.5, 3)), T(rng.uniform(0.1, 2))};
            ra = Ray<T>{Vec3<T>(rng.in_ball(8)), Vec3<T>(rng.unit_vector() * rng.uniform(0.1, 10)), T(rng.uniform(-2, 1)),
                        rng.coin() ? inf_v<T>() : T(rng.uniform(1, 10))};
        } else if (family == 2) { // small-integer grid: exact ties, tangencies, axis rays
            const auto i = [&](int lo, int hi) { return T(rng.integer(lo, hi)); };
            Vec3<T> d;
            do d = Vec3<T>(i(-1, 1), i(-1, 1), i(-1, 1)); while (d == Vec3<T>(0, 0, 0));
            Vec3<T> a;
            do a = Vec3<T>(i(-1, 1), i(-1, 1), i(-1, 1)); while (a == Vec3<T>(0, 0, 0));
            to = Torus<T>{Vec3<T>(i(-2, 2), i(-2, 2), i(-2, 2)), a, i(1, 4), i(1, 3)};
            ra = Ray<T>{Vec3<T>(i(-6, 6), i(-6, 6), i(-6, 6)), d, i(-3, 2), rng.coin() ? inf_v<T>() : i(3, 12)};
        } else { // far
            std::tie(ra, to) = aimed_case<T>(rng, std::pow(10.0, rng.uniform(2, 5)), rng.uniform(0.1, 0.5), 0.0);
        }
        INFO("family " << family << " " << describe(ra, to));
        for_each_torus_method([&, &ra = ra, &to = to](auto m) {
            INFO("method " << decltype(m)::name);
            const auto h = rayproof::intersect(ra, to, m);
            const auto rr = rayproof::torus_roots(ra, to, m);
            CHECK(rayproof::occluded(ra, to, m) == h.has_value());
            CHECK((rr.count > 0) == h.has_value());
            if (h) {
                ++hits;
                CHECK(h->t == rr.t[0]);
                CHECK(h->t > ra.t_min);
                CHECK(h->t <= ra.t_max);
                CHECK(std::isfinite(h->t));
                CHECK(std::isfinite(h->normal.x));
                CHECK(double(glm::length(h->normal)) == Approx(1).epsilon(1e-5));
            }
            for (int i = 1; i < rr.count; ++i) CHECK(rr.t[std::size_t(i - 1)] <= rr.t[std::size_t(i)]);
        });
    }
    CHECK(hits > 200);
}

TEMPLATE_TEST_CASE("torus: yuksel and polished agree with the reference on generic rays", "[torus]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 65);
    int n = 0;
    double worst_y = 0, worst_p = 0;
    for (int k = 0; k < 150; ++k) {
        const auto [ra, to] = aimed_case<T>(rng, rng.uniform(1.5, 30), rng.uniform(0.1, 0.9));
        const auto ref = reference_roots(ra, to);
        if (ref.empty()) continue;
        ++n;
        INFO(describe(ra, to));
        const auto hy = rayproof::intersect(ra, to, tmeth::yuksel);
        const auto hp = rayproof::intersect(ra, to, tmeth::polished);
        REQUIRE(hy);
        REQUIRE(hp);
        // yuksel's error is absolute, ~u·(|e - c| + R + r)/|d| (shift and frame rotation): measure
        // it in units of u times that scale plus |t|.
        const double scale = std::abs(double(ref[0])) +
                             (glm::length(Vec3<double>(ra.origin - to.center)) + double(to.major + to.minor)) /
                                 glm::length(Vec3<double>(ra.direction));
        worst_y = std::max(worst_y, std::abs(double(LD(hy->t) - ref[0])) / (double(std::numeric_limits<T>::epsilon()) / 2 * scale));
        worst_p = std::max(worst_p, ulp_error(hp->t, ref[0]));
        // All roots, not only the first (transversal crossings: the same count).
        const auto rp = rayproof::torus_roots(ra, to, tmeth::polished);
        CHECK(rp.count == int(ref.size()));
    }
    CAPTURE(n, worst_y, worst_p);
    CHECK(n > 100);
    CHECK(worst_p <= 1.0);
    CHECK(worst_y <= 64.0); // in units of u·scale (measured: < 20 with R/r <= 10)
}

namespace {

/// Accuracy table of the methods against the long double reference (hidden: run with
/// `rayproof_unit_tests "[torus-measure]"`; the numbers of docs/numerics_torus.md).
bool verbose_outliers = false;

template <class T, class M>
void measure_family(const char* family, double dist_lo, double dist_hi, double rr_lo, double rr_hi, M m, int cases)
{
    Rng rng(test_seed(), 90);
    std::vector<double> errs;
    int n = 0, wrong = 0;
    for (int k = 0; k < cases; ++k) {
        const double dist = std::exp(rng.uniform(std::log(dist_lo), std::log(dist_hi)));
        const auto [ra, to] = aimed_case<T>(rng, dist, rng.uniform(rr_lo, rr_hi));
        const auto ref = reference_roots(ra, to, rr_hi < 0.01 ? 1 << 16 : 1 << 13);
        if (ref.empty()) continue;
        ++n;
        const auto h = rayproof::intersect(ra, to, m);
        const double tol = std::max(double(to.minor) / 64 / glm::length(Vec3<double>(ra.direction)),
                                    64 * double(std::numeric_limits<T>::epsilon()) * double(ref[0]));
        if (!h || std::abs(double(h->t - ref[0])) > tol) {
            ++wrong;
            continue;
        }
        const double e = ulp_error(h->t, ref[0]);
        if (e > 100 && verbose_outliers) std::printf("  outlier %s %.3g ulp cos=%.3g %s\n", M::name, e, incidence_cos(ra, to, ref[0]), describe(ra, to).c_str());
        errs.push_back(e);
    }
    std::sort(errs.begin(), errs.end());
    const auto q = [&](double p) { return errs.empty() ? 0.0 : errs[std::size_t(p * double(errs.size() - 1))]; };
    std::printf("%-14s %-6s %-9s n=%4d wrong=%4d  ulp: median %9.3g  p99 %9.3g  max %9.3g\n", family,
                std::is_same_v<T, float> ? "float" : "double", M::name, n, wrong, q(0.5), q(0.99), q(1.0));
}

template <class T>
void measure_all()
{
    for_each_torus_method([](auto m) {
        measure_family<T>("generic", 1.5, 30, 0.1, 0.9, m, 400);
        measure_family<T>("far 1e2", 1e2, 1e2, 0.25, 0.25, m, 300);
        measure_family<T>("far 1e4", 1e4, 1e4, 0.25, 0.25, m, 300);
        measure_family<T>("far 1e6", 1e6, 1e6, 0.25, 0.25, m, 300);
        measure_family<T>("thin 2^-10", 2, 6, 1.0 / 1024, 1.0 / 1024, m, 200);
        measure_family<T>("thin 2^-6", 2, 6, 1.0 / 64, 1.0 / 64, m, 200);
    });
}

} // namespace

TEST_CASE("torus: accuracy table", "[.][torus-measure]")
{
    verbose_outliers = std::getenv("RAYPROOF_VERBOSE") != nullptr;
    measure_all<float>();
    measure_all<double>();
}
