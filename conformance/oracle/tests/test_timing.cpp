// conformance/oracle/tests/test_timing.cpp — hidden timing checks ([.timing]; run by hand:
// rayproof_oracle_tests "[.timing]" -s). They report averages and check the stated targets.
#include <chrono>
#include <cstdio>

#include <catch2/catch.hpp>

#include <rayproof/scene/sphereflake.hpp>

#include "oracle_test_util.hpp"
#include "sphere_cases.hpp"

using namespace oracle_test;
using Clock = std::chrono::steady_clock;

namespace {

double micros_since(Clock::time_point start, std::size_t n)
{
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count() / double(n);
}

template <class T, class Cases>
std::vector<SphereInput> inputs(const Cases& cases)
{
    std::vector<SphereInput> out;
    for (const auto& k : cases) out.push_back(from_case(k.ray, k.sphere));
    return out;
}

// solve() per family, then solve/classify/ulp_error over the mixture.
template <class T>
void time_single(Precision p, const char* name)
{
    namespace c = rayproof::cases;
    const std::pair<const char*, std::vector<SphereInput>> families[] = {
        {"random", inputs<T>(c::random_cases<T>(40000, 1))},
        {"grazing", inputs<T>(c::grazing<T>(10000, 2))},
        {"surface", inputs<T>(c::surface_origin<T>(10000, 3))},
        {"far_tiny", inputs<T>(c::far_tiny<T>(10000, 4))},
        {"degenerate", inputs<T>(c::degenerate<T>(10000, 5))},
    };
    std::vector<SphereInput> in;
    for (const auto& f : families) {
        const auto start = Clock::now();
        std::size_t hits = 0;
        for (const SphereInput& k : f.second) hits += rayproof::oracle::solve(k, p).verdict >= Verdict::hit_near;
        std::printf("[%s] %-10s %6zu cases, %5zu hits: solve %.2f us\n", name, f.first, f.second.size(), hits,
                    micros_since(start, f.second.size()));
        in.insert(in.end(), f.second.begin(), f.second.end());
    }
    std::vector<rayproof::oracle::SphereAnswer> answers;
    answers.reserve(in.size());
    auto start = Clock::now();
    for (const SphereInput& k : in) answers.push_back(rayproof::oracle::solve(k, p));
    const double solve_us = micros_since(start, in.size());
    start = Clock::now();
    std::size_t hits = 0;
    for (const SphereInput& k : in) hits += rayproof::oracle::classify(k, p) >= Verdict::hit_near;
    const double classify_us = micros_since(start, in.size());
    std::vector<std::pair<const ExactRoot*, double>> roots;
    for (const auto& a : answers)
        if (a.verdict == Verdict::hit_near || a.verdict == Verdict::hit_far)
            roots.emplace_back(&a.root, double(static_cast<T>(rayproof::oracle::to_double(a.root))));
    start = Clock::now();
    double sum = 0;
    for (const auto& r : roots) sum += rayproof::oracle::ulp_error(*r.first, up(r.second), p);
    const double ulp_us = micros_since(start, roots.size());
    std::printf("[%s] all %zu cases (%zu hits): solve %.2f us, classify %.2f us, ulp_error %.2f us (sum %.3g)\n",
                name, in.size(), roots.size(), solve_us, classify_us, ulp_us, sum);
    CHECK(solve_us < 20);
    CHECK(ulp_us < 20);
    CHECK(hits == roots.size());
}

} // namespace

TEST_CASE("timing: solve, classify and ulp_error", "[.timing]")
{
    time_single<double>(Precision::float64, "double");
    time_single<float>(Precision::float32, "float");
}

TEST_CASE("timing: closest on the level-5 sphereflake", "[.timing]")
{
    const rayproof::SphereFlake<double> f = rayproof::make_sphereflake<double>(5);
    rayproof::oracle::SphereSet s;
    for (const auto& sp : f.spheres) {
        s.cx.push_back(sp.center.x);
        s.cy.push_back(sp.center.y);
        s.cz.push_back(sp.center.z);
        s.r.push_back(sp.radius);
    }
    s.subtree_end = f.subtree_end;
    auto start = Clock::now();
    const rayproof::oracle::SphereIndex index(std::move(s));
    const double build_ms = micros_since(start, 1) / 1000;
    const auto rays = rayproof::cases::flake_primary_rays<double>(f.view, 128, 128);
    start = Clock::now();
    std::size_t hits = 0, ties = 0;
    for (const auto& ray : rays) {
        const double e[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
        const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
        const auto a = rayproof::oracle::closest(e, d, ray.t_min, ray.t_max, index, Precision::float64);
        hits += a.index >= 0;
        ties += a.tie;
    }
    const double per_ray = micros_since(start, rays.size());
    std::printf("[flake 5] %zu spheres, index %.1f ms; %zu rays (%zu hits, %zu ties): closest %.1f us/ray\n",
                index.size(), build_ms, rays.size(), hits, ties, per_ray);
    CHECK(per_ray < 200);

    // Spot check against brute force (no hierarchy) on every 97th ray.
    rayproof::oracle::SphereSet flat = index.set();
    flat.subtree_end.clear();
    const rayproof::oracle::SphereIndex brute(std::move(flat));
    for (std::size_t k = 0; k < rays.size(); k += 97) {
        const auto& ray = rays[k];
        const double e[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
        const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
        const auto a = rayproof::oracle::closest(e, d, ray.t_min, ray.t_max, index, Precision::float64);
        const auto b = rayproof::oracle::closest(e, d, ray.t_min, ray.t_max, brute, Precision::float64);
        REQUIRE(a.index == b.index);
        REQUIRE(a.tie == b.tie);
        if (a.index >= 0) REQUIRE(rayproof::oracle::compare(a.root, b.root) == 0);
    }
}
