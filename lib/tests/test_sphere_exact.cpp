// lib/tests/test_sphere_exact.cpp — detail::sphere_exact_outcome (the certified method's exact
// stage) against analytically known cases, and against the full certified method on random cases.
#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace rayproof_test;
using rayproof::detail::SphereOutcome;

namespace {

template <class T>
struct Known {
    Ray<T> r;
    Sphere<T> s;
    SphereOutcome expected;
};

template <class T>
std::vector<Known<T>> known_cases()
{
    const T inf = std::numeric_limits<T>::infinity();
    const auto unit = sphere(v3<T>(0, 0, 0), T(1));
    const auto z = v3<T>(0, 0, 1);
    const auto below = [](T x) { return std::nextafter(x, -std::numeric_limits<T>::infinity()); };
    const auto above = [](T x) { return std::nextafter(x, std::numeric_limits<T>::infinity()); };
    return {
        {ray(v3<T>(0, 0, -5), z), unit, SphereOutcome::hit_near},             // roots 4, 6
        {ray(v3<T>(0, 0, -5), z, T(4), inf), unit, SphereOutcome::hit_far},     // 4 excluded
        {ray(v3<T>(0, 0, -5), z, T(6), inf), unit, SphereOutcome::miss},        // both excluded
        {ray(v3<T>(0, 0, -5), z, T(0), T(4)), unit, SphereOutcome::hit_near},   // t_max included
        {ray(v3<T>(0, 0, -5), z, T(0), below(T(4))), unit, SphereOutcome::miss},
        {ray(v3<T>(0, 0, -5), z, T(5), T(6)), unit, SphereOutcome::hit_far},
        {ray(v3<T>(0, 0, -5), z, T(5), below(T(6))), unit, SphereOutcome::miss},
        {ray(v3<T>(0, 0, -5), -z), unit, SphereOutcome::miss},                 // behind
        {ray(v3<T>(0, 0, -5), -z, -inf, inf), unit, SphereOutcome::hit_near},  // roots -6, -4
        {ray(v3<T>(0, 0, 0), z), unit, SphereOutcome::hit_far},                 // inside
        {ray(v3<T>(0, 0, -1), z), unit, SphereOutcome::hit_far},                // on surface, in
        {ray(v3<T>(0, 0, -1), -z), unit, SphereOutcome::miss},                  // on surface, out
        {ray(v3<T>(0, 0, -1), v3<T>(1, 0, 0)), unit, SphereOutcome::miss},      // tangent at t_min
        {ray(v3<T>(0, 0, -1), v3<T>(1, 0, 0), T(-1), T(1)), unit, SphereOutcome::hit_near},
        {ray(v3<T>(1, 0, -5), z), unit, SphereOutcome::hit_near},               // tangent at 5
        {ray(v3<T>(1, 0, -5), z, T(5), inf), unit, SphereOutcome::miss},
        {ray(v3<T>(1, 0, -5), z, below(T(5)), T(5)), unit, SphereOutcome::hit_near},
        {ray(Vec3<T>(above(T(1)), 0, -5), z), unit, SphereOutcome::miss},       // one ULP off
        {ray(Vec3<T>(below(T(1)), 0, -5), z), unit, SphereOutcome::hit_near},
        {ray(v3<T>(3, 4, -20), z), sphere(v3<T>(0, 0, 0), T(5)), SphereOutcome::hit_near},
        {ray(v3<T>(3, 4, -20), z), sphere(v3<T>(0, 0, 0), below(T(5))), SphereOutcome::miss},
        {ray(v3<T>(0, 0, -5), v3<T>(0, 0, 2), T(0), T(2)), unit, SphereOutcome::hit_near},
        {ray(v3<T>(0, 0, -5), v3<T>(0, 0, 2), T(0), below(T(2))), unit, SphereOutcome::miss},
        {ray(v3<T>(2, 0, -5), z), unit, SphereOutcome::miss},                   // line misses
    };
}

} // namespace

TEMPLATE_TEST_CASE("sphere_exact_outcome on analytically known cases", "[sphere_exact]", float, double)
{
    using T = TestType;
    int index = 0;
    for (const auto& k : known_cases<T>()) {
        INFO("case " << index++ << " expected " << outcome_name(k.expected) << "  " << describe(k.r, k.s));
        CHECK(exact_outcome(k.r, k.s) == k.expected);
        CHECK(rayproof::sphere_method::Certified::outcome(k.r, k.s) == k.expected);
        CHECK(rayproof::occluded(k.r, k.s, rayproof::sphere_method::certified) ==
              (k.expected != SphereOutcome::miss));
    }
}

TEMPLATE_TEST_CASE("sphere_exact_outcome agrees with the certified method on random cases",
                   "[sphere_exact][certified]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 9);
    int counts[4] = {0, 0, 0, 0};
    for (int i = 0; i < 30000; ++i) {
        const auto [r, s] = random_case<T>(rng);
        const SphereOutcome exact = exact_outcome(r, s);
        const SphereOutcome cert = rayproof::sphere_method::Certified::outcome(r, s);
        const bool hit = rayproof::intersect(r, s, rayproof::sphere_method::certified).has_value();
        ++counts[static_cast<int>(exact)];
        if (exact != cert || hit != (exact != SphereOutcome::miss)) {
            INFO("case " << i << " exact " << outcome_name(exact) << " certified " << outcome_name(cert)
                         << " intersect " << hit << "  " << describe(r, s));
            CHECK(false);
        }
    }
    CAPTURE(counts[0], counts[1], counts[2]);
    CHECK(counts[0] > 1000);
    CHECK(counts[1] > 1000);
    CHECK(counts[2] > 100);
    CHECK(counts[3] == 0); // the exact stage never says undecided
}
