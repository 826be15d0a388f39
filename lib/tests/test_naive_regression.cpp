// lib/tests/test_naive_regression.cpp — documents the known failure of the naive form (its
// discriminant cancels when R^2 << |Δp|^2) against certified, whose answer is known exactly by
// construction.
#include <catch2/catch.hpp>

#include <cmath>

#include "test_support.hpp"

using namespace rayproof_test;

TEST_CASE("naive float misclassifies far tiny spheres where certified is exact", "[naive][regression]")
{
    // Unit sphere at distance L = 1e5 (ratio far above u^(-1/2) ~ 4e3 in float); rays from
    // (x, 0, 0) along +z with x in [0.99, 1.01]. The exact answer is "hit iff x <= 1" because
    // x^2 <= 1 <=> x <= 1 for these non-negative float x.
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 6);
    const auto s = sphere(Vec3<float>(0, 0, 1e5f), 1.0f);
    int disagreements = 0, false_hits = 0, false_misses = 0;
    for (int i = 0; i < 2000; ++i) {
        const float x = static_cast<float>(rng.uniform(0.99, 1.01));
        const auto r = ray(Vec3<float>(x, 0, 0), Vec3<float>(0, 0, 1));
        const bool exact = x <= 1.0f;
        const bool cert = rayproof::occluded(r, s, rayproof::sphere_method::certified);
        const bool naive = rayproof::occluded(r, s, rayproof::sphere_method::naive);
        INFO("x = " << x);
        REQUIRE(cert == exact);
        if (naive != cert) {
            ++disagreements;
            (naive ? false_hits : false_misses)++;
        }
    }
    CAPTURE(disagreements, false_hits, false_misses);
    // The documented failure: naive<float> gets some of these wrong (in practice many).
    CHECK(disagreements > 0);
}

TEST_CASE("naive double misclassifies far tiny spheres where certified is exact", "[naive][regression]")
{
    // Same construction in double at distance 1e10 (ratio above u^(-1/2) ~ 1e8).
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 7);
    const auto s = sphere(Vec3<double>(0, 0, 1e10), 1.0);
    int disagreements = 0;
    for (int i = 0; i < 2000; ++i) {
        const double x = rng.uniform(1 - 1e-4, 1 + 1e-4);
        const auto r = ray(Vec3<double>(x, 0, 0), Vec3<double>(0, 0, 1));
        const bool cert = rayproof::occluded(r, s, rayproof::sphere_method::certified);
        INFO("x = " << x);
        REQUIRE(cert == (x <= 1.0));
        disagreements += rayproof::occluded(r, s, rayproof::sphere_method::naive) != cert;
    }
    CAPTURE(disagreements);
    CHECK(disagreements > 0);
}
