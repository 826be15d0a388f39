// conformance/oracle/tests/test_closest.cpp — closest(): hierarchy vs brute force vs solve().
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include <rayproof/scene/sphereflake.hpp>

#include "oracle_test_util.hpp"
#include "rng.hpp"
#include "sphere_cases.hpp"

using namespace oracle_test;
using rayproof::oracle::closest;
using rayproof::oracle::ClosestAnswer;
using rayproof::oracle::compare;
using rayproof::oracle::SphereIndex;
using rayproof::oracle::SphereSet;

namespace {

template <class T>
SphereSet flake_set(int level, bool hierarchy)
{
    const rayproof::SphereFlake<T> f = rayproof::make_sphereflake<T>(level);
    SphereSet s;
    for (const auto& sp : f.spheres) {
        s.cx.push_back(double(sp.center.x));
        s.cy.push_back(double(sp.center.y));
        s.cz.push_back(double(sp.center.z));
        s.r.push_back(double(sp.radius));
    }
    if (hierarchy) s.subtree_end = f.subtree_end;
    return s;
}

// Independent reference: solve() per sphere, smallest root, lowest index on ties.
ClosestAnswer by_solve(const double e[3], const double d[3], double t_min, double t_max, const SphereSet& s,
                       Precision p)
{
    ClosestAnswer best;
    for (std::size_t i = 0; i < s.r.size(); ++i) {
        const auto a = rayproof::oracle::solve(
            make_input({e[0], e[1], e[2]}, {d[0], d[1], d[2]}, {s.cx[i], s.cy[i], s.cz[i]}, s.r[i], t_min, t_max), p);
        if (a.verdict != Verdict::hit_near && a.verdict != Verdict::hit_far) continue;
        const int c = best.index < 0 ? -1 : compare(a.root, best.root);
        if (c < 0) {
            best.index = int(i);
            best.root = a.root;
            best.tie = false;
        } else if (c == 0) {
            best.tie = true;
        }
    }
    return best;
}

void require_same(const ClosestAnswer& a, const ClosestAnswer& b)
{
    REQUIRE(a.index == b.index);
    REQUIRE(a.tie == b.tie);
    if (a.index >= 0) REQUIRE(compare(a.root, b.root) == 0);
}

template <class T>
void random_rays_agree(Precision p, int count)
{
    const SphereIndex tree(flake_set<T>(2, true));
    const SphereIndex flat(flake_set<T>(2, false));
    rayproof::cases::Rng rng(42);
    int hits = 0;
    for (int k = 0; k < count; ++k) {
        // Origins around the flake, aimed at points near it; some start inside spheres, some
        // have finite windows.
        const rayproof::Vec3<double> eo = rng.coin() ? 3.0 * rng.unit_vector() : rng.in_ball(1.2);
        const rayproof::Vec3<double> aim = rng.in_ball(1.3);
        const rayproof::Vec3<double> dir = glm::normalize(aim - eo) * (rng.below(4) == 0 ? 0.01 : 1.0);
        const double e[3] = {rounded<T>(eo.x), rounded<T>(eo.y), rounded<T>(eo.z)};
        const double d[3] = {rounded<T>(dir.x), rounded<T>(dir.y), rounded<T>(dir.z)};
        double t_min = 0, t_max = inf;
        if (rng.below(3) == 0) {
            t_min = rounded<T>(rng.uniform(-2, 2));
            t_max = rounded<T>(t_min + rng.uniform(0.1, 4));
        }
        const ClosestAnswer a = closest(e, d, t_min, t_max, tree, p);
        const ClosestAnswer b = closest(e, d, t_min, t_max, flat, p);
        require_same(a, b);
        require_same(a, by_solve(e, d, t_min, t_max, flat.set(), p));
        hits += a.index >= 0;
    }
    CHECK(hits > count / 4);
}

} // namespace

TEST_CASE("closest: bounding balls contain their subtrees", "[closest]")
{
    const SphereIndex tree(flake_set<double>(2, true));
    const SphereSet& s = tree.set();
    for (std::size_t i = 0; i < tree.size(); ++i) {
        if (s.subtree_end[i] == i + 1) continue;
        REQUIRE(std::isfinite(tree.bound_radius(i)));
        // The SPD flake reaches at most 4r/3·(1 + 1/3 + ...) = 2r from a centre; the rigorous
        // bound is the exact reach rounded up, so it stays within rounding of that.
        CHECK(tree.bound_radius(i) <= 2 * s.r[i] * (1 + 1e-12));
        CHECK(tree.bound_radius(i) >= s.r[i]);
    }
}

TEST_CASE("closest: hierarchy, brute force and per-sphere solve agree (double flake)", "[closest]")
{
    random_rays_agree<double>(Precision::float64, 400);
}

TEST_CASE("closest: hierarchy, brute force and per-sphere solve agree (float flake)", "[closest]")
{
    random_rays_agree<float>(Precision::float32, 300);
}

TEST_CASE("closest: primary rays of the SPD view (level 3)", "[closest]")
{
    const rayproof::SphereFlake<double> f = rayproof::make_sphereflake<double>(3);
    const SphereIndex tree(flake_set<double>(3, true));
    const SphereIndex flat(flake_set<double>(3, false));
    int hits = 0;
    for (const auto& ray : rayproof::cases::flake_primary_rays<double>(f.view, 32, 32)) {
        const double e[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
        const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
        const ClosestAnswer a = closest(e, d, ray.t_min, ray.t_max, tree, Precision::float64);
        require_same(a, closest(e, d, ray.t_min, ray.t_max, flat, Precision::float64));
        hits += a.index >= 0;
    }
    CHECK(hits > 200);
}

TEST_CASE("closest: exact ties, invalid rays and spheres", "[closest]")
{
    const double e[3] = {0, 0, -5}, d[3] = {0, 0, 1};
    SphereSet s;
    // 0: far sphere; 1: unit sphere (root 4); 2: radius 2 at z = 1 (root 4, tie); 3: invalid.
    s.cx = {0, 0, 0, 0};
    s.cy = {0, 0, 0, 0};
    s.cz = {5, 0, 1, 0};
    s.r = {1, 1, 2, -1};
    ClosestAnswer a = closest(e, d, 0, inf, s, Precision::float64);
    CHECK(a.index == 1);
    CHECK(a.tie);
    CHECK(compare(a.root, 4.0) == 0);
    a = closest(e, d, 4, inf, s, Precision::float64); // t_min at the tie: far roots 6 (1) and 8 (2), 9 (0)
    CHECK(a.index == 1);
    CHECK_FALSE(a.tie);
    CHECK(compare(a.root, 6.0) == 0);
    s.r[3] = 3; // now valid: root 2, no tie
    a = closest(e, d, 0, inf, s, Precision::float64);
    CHECK(a.index == 3);
    CHECK_FALSE(a.tie);
    const double zero[3] = {0, 0, 0};
    CHECK(closest(e, zero, 0, inf, s, Precision::float64).index == -1);
    CHECK(closest(e, d, 1, 1, s, Precision::float64).index == -1);
    CHECK(closest(e, d, qnan, inf, s, Precision::float64).index == -1);
    CHECK(closest(e, d, 0, 1, s, Precision::float64).index == -1); // nothing before t = 1
    SphereSet bad = s;
    bad.subtree_end = {4, 3, 4, 4}; // sphere 2's range [3, 4) leaks out of its parent's [2, 3)
    CHECK_THROWS_AS(SphereIndex(bad), std::invalid_argument);
    bad.r.pop_back();
    CHECK_THROWS_AS(SphereIndex(bad), std::invalid_argument);
}
