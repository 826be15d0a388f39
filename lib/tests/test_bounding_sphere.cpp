// lib/tests/test_bounding_sphere.cpp — may_intersect is conservative, Bounded<Sphere> answers as
// the bare sphere, and bounding_sphere contains every input sphere.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <rayproof/bounding_sphere.hpp>

#include "test_support.hpp"

using namespace rayproof_test;
using X = rayproof::detail::ExactFloat;

namespace {

// Exact containment of sphere (c_i, r_i) in (c, R): R - r_i >= 0 and (R - r_i)^2 >= |c_i - c|^2.
template <class T>
bool contains_exact(const Sphere<T>& outer, const Sphere<T>& inner)
{
    const X gap = X(double(outer.radius)) - X(double(inner.radius));
    if (gap.sign() < 0) return false;
    const X dx = X(double(inner.center.x)) - X(double(outer.center.x));
    const X dy = X(double(inner.center.y)) - X(double(outer.center.y));
    const X dz = X(double(inner.center.z)) - X(double(outer.center.z));
    return (gap * gap - (dx * dx + dy * dy + dz * dz)).sign() >= 0;
}

template <class T>
bool contains_long_double(const Sphere<T>& outer, const Sphere<T>& inner)
{
    using L = long double;
    const L dx = L(inner.center.x) - L(outer.center.x), dy = L(inner.center.y) - L(outer.center.y),
            dz = L(inner.center.z) - L(outer.center.z);
    return std::sqrt(dx * dx + dy * dy + dz * dz) + L(inner.radius) <= L(outer.radius);
}

// A ball containing s: a random offset centre (rounded to T), a radius from long double with
// slack, raised until containment holds exactly.
template <class T>
Sphere<T> enclosing_ball(Rng& rng, const Sphere<T>& s)
{
    using L = long double;
    Sphere<T> b{Vec3<T>(rayproof::widen<double>(s.center) + rng.in_ball(double(s.radius) * 3)), T(0)};
    const L dx = L(b.center.x) - L(s.center.x), dy = L(b.center.y) - L(s.center.y),
            dz = L(b.center.z) - L(s.center.z);
    b.radius = T((std::sqrt(dx * dx + dy * dy + dz * dz) + L(s.radius)) * (1 + 1e-6L));
    while (!contains_exact(b, s)) b.radius = std::nextafter(b.radius, std::numeric_limits<T>::infinity());
    return b;
}

} // namespace

TEMPLATE_TEST_CASE("may_intersect is conservative", "[bounding_sphere]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 10);
    int hits = 0, rejected = 0;
    for (int i = 0; i < 20000; ++i) {
        const auto [r, s] = random_case<T>(rng);
        const bool hit = rayproof::occluded(r, s, rayproof::sphere_method::certified);
        const bool may = rayproof::may_intersect(r, s);
        rejected += !may;
        if (!hit) continue;
        ++hits;
        const Sphere<T> big = enclosing_ball(rng, s);
        if (!may || !rayproof::may_intersect(r, big)) {
            INFO("case " << i << " may(sphere) " << may << "  " << describe(r, s) << "  ball centre "
                         << str(big.center) << " radius " << big.radius);
            CHECK(false);
        }
    }
    CAPTURE(hits, rejected);
    CHECK(hits > 1000);
    CHECK(rejected > 1000); // the guard does reject (it is not trivially true)
    // Invalid inputs: false.
    const auto s = sphere(v3<T>(0, 0, 0), T(1));
    CHECK_FALSE(rayproof::may_intersect(ray(v3<T>(0, 0, -5), v3<T>(0, 0, 0)), s));
    CHECK_FALSE(rayproof::may_intersect(ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1)), sphere(v3<T>(0, 0, 0), T(0))));
    CHECK_FALSE(rayproof::may_intersect(ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1), T(1), T(1)), s));
    CHECK_FALSE(rayproof::may_intersect(
        ray(v3<T>(0, 0, -5), Vec3<T>(0, 0, std::numeric_limits<T>::quiet_NaN())), s));
    // Origin inside the ball with the segment ending before the surface: the ball is hit.
    CHECK(rayproof::may_intersect(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(0), T(0.5)), s));
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1), T(0), T(0.5)), s));
    // Clear misses are rejected.
    CHECK_FALSE(rayproof::may_intersect(ray(v3<T>(0, 0, -5), v3<T>(0, 0, -1)), s));
    CHECK_FALSE(rayproof::may_intersect(ray(v3<T>(3, 0, -5), v3<T>(0, 0, 1)), s));
    CHECK_FALSE(rayproof::may_intersect(ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1), T(0), T(3)), s));
}

TEMPLATE_TEST_CASE("Bounded sphere answers as the bare sphere", "[bounding_sphere]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 11);
    for (int i = 0; i < 10000; ++i) {
        const auto [r, s] = random_case<T>(rng);
        const bool tight = rng.coin();
        const rayproof::Bounded<Sphere<T>, T> b{tight ? s : enclosing_ball(rng, s), s};
        const auto exact = exact_outcome(r, s);
        for_each_method([&, &r = r, &s = s](auto m) {
            const auto bare = rayproof::intersect(r, s, m);
            const auto guarded = rayproof::intersect(r, b, m);
            const bool occ = rayproof::occluded(r, b, m);
            bool ok = occ == guarded.has_value();
            if (std::is_same_v<std::decay_t<decltype(m)>, rayproof::sphere_method::Certified>) {
                // Certified is exact and the guard has no false misses: identical answers.
                ok = ok && guarded.has_value() == bare.has_value();
            } else {
                // A plain form's false hits may be filtered; its true hits never are.
                if (bare && exact != rayproof::detail::SphereOutcome::miss) ok = ok && guarded.has_value();
                if (guarded) ok = ok && bare.has_value();
            }
            if (guarded && bare) ok = ok && guarded->t == bare->t && guarded->normal == bare->normal;
            if (!ok) {
                INFO("case " << i << " method " << decltype(m)::name << " bare " << bare.has_value()
                             << " guarded " << guarded.has_value() << "  " << describe(r, s));
                CHECK(false);
            }
        });
        // Default method (certified) through the wrapper.
        CHECK(rayproof::intersect(r, b).has_value() == rayproof::intersect(r, s).has_value());
    }
}

TEMPLATE_TEST_CASE("bounding_sphere contains every input sphere", "[bounding_sphere]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 12);
    {
        const std::vector<Sphere<T>> none;
        const Sphere<T> b = rayproof::bounding_sphere(none.data(), none.data());
        CHECK(b.radius == T(0));
        CHECK_FALSE(rayproof::is_valid(b));
    }
    for (int i = 0; i < 300; ++i) {
        const int n = 1 + static_cast<int>(rng.below(i < 50 ? 3 : 200));
        const double spread = std::pow(10.0, rng.uniform(-6, 6));
        const Vec3<double> origin = rng.in_ball(std::pow(10.0, rng.uniform(-3, 8)));
        std::vector<Sphere<T>> in;
        for (int k = 0; k < n; ++k)
            in.push_back(Sphere<T>{Vec3<T>(origin + rng.in_ball(spread)),
                                   T(spread * std::pow(10.0, rng.uniform(-8, 0)))});
        const Sphere<T> b = rayproof::bounding_sphere(in.data(), in.data() + in.size());
        REQUIRE(rayproof::is_valid(b));
        for (const Sphere<T>& s : in) {
            INFO("set " << i << " n " << n << " ball " << str(b.center) << " " << b.radius
                        << "  sphere " << str(s.center) << " " << s.radius);
            CHECK(contains_long_double(b, s));
            CHECK(contains_exact(b, s));
        }
    }
    // The sphereflake-like case: identical spheres, and a single sphere.
    const Sphere<T> one{v3<T>(1, 2, 3), T(0.5)};
    const Sphere<T> b1 = rayproof::bounding_sphere(&one, &one + 1);
    CHECK(contains_exact(b1, one));
    CHECK(b1.radius >= one.radius);
    CHECK(double(b1.radius) <= 0.5 * (1 + 1e-6));
}

// Regression: centres ~1e-160 apart, where the squares in the distance are subnormal; the ball
// used to come out smaller than the distance to both spheres (radius 0x1.5b4087a5f49ebp-529).
TEST_CASE("bounding_sphere regression: subnormal squared distances", "[bounding_sphere]")
{
    const std::vector<Sphere<double>> in{
        {{-0x1.7451b6bf739c2p-529, -0x1.8fa5c310a3378p-532, -0x1.ea789fea1b29p-529}, 0.0},
        {{-0x1.315c5468981ccp-530, 0x1.a53b0b4ae64dap-529, -0x1.df32729ba90cp-533}, 0.0}};
    const Sphere<double> b = rayproof::bounding_sphere(in.data(), in.data() + in.size());
    for (const Sphere<double>& s : in) CHECK(contains_long_double(b, s));
}
