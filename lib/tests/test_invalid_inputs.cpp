// lib/tests/test_invalid_inputs.cpp — the validity rules (ray.hpp, sphere/sphere.hpp): every
// invalid input is a miss for every method, and no method ever reports a NaN or infinite t, over
// special values (NaN, ±inf, ±0, subnormals, huge) in every field.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace rayproof_test;

namespace {

// Field k of a case: 0-2 origin, 3-5 direction, 6-8 centre, 9 radius, 10 t_min, 11 t_max.
template <class T>
T& field(Ray<T>& r, Sphere<T>& s, int k)
{
    switch (k) {
    case 0: return r.origin.x;
    case 1: return r.origin.y;
    case 2: return r.origin.z;
    case 3: return r.direction.x;
    case 4: return r.direction.y;
    case 5: return r.direction.z;
    case 6: return s.center.x;
    case 7: return s.center.y;
    case 8: return s.center.z;
    case 9: return s.radius;
    case 10: return r.t_min;
    default: return r.t_max;
    }
}

template <class T>
std::vector<T> special_values()
{
    using L = std::numeric_limits<T>;
    return {L::quiet_NaN(), -L::quiet_NaN(), L::infinity(), -L::infinity(), T(0), -T(0),
            L::denorm_min(), -L::denorm_min(), L::min(), -L::min(), T(3) * L::denorm_min(),
            L::max(), -L::max(), L::max() / T(4), std::sqrt(L::max()), -std::sqrt(L::max()),
            std::sqrt(L::min()), L::epsilon(), T(1), T(-1), T(0.5), T(2), T(-5), T(5), T(1e-3), T(7)};
}

// Base cases that hit with valid inputs, so that invalidating a single field is what decides.
template <class T>
std::vector<std::pair<Ray<T>, Sphere<T>>> hitting_bases()
{
    return {
        {ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1)), sphere(v3<T>(0, 0, 0), T(1))},  // head-on
        {ray(v3<T>(0, 0, 0), v3<T>(0, 0, 1)), sphere(v3<T>(0, 0, 0), T(1))},   // inside
        {ray(v3<T>(1, 0, -5), v3<T>(0, 0, 1)), sphere(v3<T>(0, 0, 0), T(1))},  // tangent
        {ray(v3<T>(0, 0, -1), v3<T>(0, 0, 1)), sphere(v3<T>(0, 0, 0), T(1))},  // on the surface
        {ray(v3<T>(0.25, 0, 0), v3<T>(0, 0, 1)), sphere(v3<T>(0, 0, 1e6), T(1))},
    };
}

template <class T, class M>
bool check_case(const Ray<T>& r, const Sphere<T>& s, M m)
{
    const auto h = rayproof::intersect(r, s, m);
    const bool occ = rayproof::occluded(r, s, m);
    bool ok = occ == h.has_value();
    if (h) ok = ok && finite(h->t) && !std::isnan(h->t_error);
    if (!expected_valid(r, s)) ok = ok && !h && !occ;
    return ok;
}

} // namespace

TEMPLATE_TEST_CASE("validity rules of the library match the documented ones", "[invalid]", float,
                   double)
{
    using T = TestType;
    const auto values = special_values<T>();
    for (const auto& [r0, s0] : hitting_bases<T>()) {
        for (int k = 0; k < 12; ++k) {
            for (T v : values) {
                Ray<T> r = r0;
                Sphere<T> s = s0;
                field(r, s, k) = v;
                INFO("field " << k << " = " << v << "  " << describe(r, s));
                CHECK((rayproof::is_valid(r) && rayproof::is_valid(s)) == expected_valid(r, s));
            }
        }
    }
}

TEMPLATE_TEST_CASE("every method: invalid inputs miss and t is never NaN or infinite",
                   "[invalid][sphere]", float, double)
{
    using T = TestType;
    using L = std::numeric_limits<T>;
    const auto values = special_values<T>();
    // 1. One special value in one field of a hitting case.
    for (const auto& [r0, s0] : hitting_bases<T>()) {
        for (int k = 0; k < 12; ++k) {
            for (T v : values) {
                Ray<T> r = r0;
                Sphere<T> s = s0;
                field(r, s, k) = v;
                for_each_method([&](auto m) {
                    if (!check_case(r, s, m)) {
                        INFO("method " << decltype(m)::name << " field " << k << "  " << describe(r, s));
                        CHECK(false);
                    }
                });
            }
        }
    }
    // 2. The named degenerate inputs, each applied to every base case.
    const std::array<Vec3<T>, 4> zero_dirs = {Vec3<T>(0, 0, 0), Vec3<T>(-T(0), -T(0), -T(0)),
                                              Vec3<T>(T(0), -T(0), T(0)), Vec3<T>(-T(0), T(0), T(0))};
    const std::array<T, 5> bad_radii = {T(0), -T(0), T(-1), -L::denorm_min(), -L::infinity()};
    const std::array<std::pair<T, T>, 6> bad_windows = {{{T(1), T(1)},
                                                         {T(5), T(2)},
                                                         {L::infinity(), L::infinity()},
                                                         {-L::infinity(), -L::infinity()},
                                                         {L::quiet_NaN(), T(10)},
                                                         {T(0), L::quiet_NaN()}}};
    for (const auto& [r0, s0] : hitting_bases<T>()) {
        for_each_method([&, &r0 = r0, &s0 = s0](auto m) {
            INFO("method " << decltype(m)::name << "  base " << describe(r0, s0));
            for (const auto& d : zero_dirs) {
                Ray<T> r = r0;
                r.direction = d;
                CHECK_FALSE(rayproof::intersect(r, s0, m).has_value());
                CHECK_FALSE(rayproof::occluded(r, s0, m));
            }
            for (T radius : bad_radii) {
                Sphere<T> s = s0;
                s.radius = radius;
                CHECK_FALSE(rayproof::intersect(r0, s, m).has_value());
                CHECK_FALSE(rayproof::occluded(r0, s, m));
            }
            for (const auto& [lo, hi] : bad_windows) {
                Ray<T> r = r0;
                r.t_min = lo;
                r.t_max = hi;
                CHECK_FALSE(rayproof::intersect(r, s0, m).has_value());
                CHECK_FALSE(rayproof::occluded(r, s0, m));
            }
        });
    }
    // Sanity: the unmodified bases all hit, so the misses above come from the invalid field.
    for (const auto& [r0, s0] : hitting_bases<T>())
        CHECK(rayproof::intersect(r0, s0, rayproof::sphere_method::certified).has_value());
}

TEMPLATE_TEST_CASE("every method: random special values in all fields", "[invalid][sphere]", float,
                   double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 5);
    const auto values = special_values<T>();
    int valid = 0, certified_hits = 0;
    for (int i = 0; i < 30000; ++i) {
        Ray<T> r = ray(v3<T>(0, 0, -5), v3<T>(0, 0, 1));
        Sphere<T> s = sphere(v3<T>(0, 0, 0), T(1));
        // Replace a random subset of fields by special values (or random finite ones).
        for (int k = 0; k < 12; ++k) {
            const std::uint64_t pick = rng.below(4);
            if (pick == 0) continue;
            if (pick == 1) field(r, s, k) = T(rng.uniform(-10, 10));
            else field(r, s, k) = values[rng.below(values.size())];
        }
        for_each_method([&](auto m) {
            if (!check_case(r, s, m)) {
                INFO("case " << i << " method " << decltype(m)::name << "  " << describe(r, s));
                CHECK(false);
            }
        });
        if (!expected_valid(r, s)) continue;
        ++valid;
        // Valid extreme inputs: certified is still exact (the exact stage has no range limit).
        const auto h = rayproof::intersect(r, s, rayproof::sphere_method::certified);
        certified_hits += h.has_value();
        if (!certified_hit_is_exact(r, s, h)) {
            INFO("case " << i << " exact " << outcome_name(exact_outcome(r, s)) << " certified "
                         << (h ? "hit" : "miss") << "  " << describe(r, s));
            CHECK(false);
        }
    }
    CAPTURE(valid, certified_hits);
    CHECK(valid > 1000);
    CHECK(certified_hits > 100);
}
