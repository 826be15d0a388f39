// conformance/oracle/tests/test_bezier_oracle.cpp — the certified ray–patch reference against
// closed forms: linearly parametrised flat patches, the degree-elevated hyperbolic paraboloid
// z = xy, a degree-elevated plane with a non-linear parametrisation, a patch against its exact
// halves, interval ends, tangent rays, invalid input, the point-distance enclosure.
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <CGAL/Gmpq.h>

#include "bezier_oracle.hpp"

namespace o = rayproof::oracle;
using o::BezierOutcome;
using o::BezierPatchInput;
using o::Precision;
using o::RayInput;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

RayInput ray(double ex, double ey, double ez, double dx, double dy, double dz, double t0 = 0, double t1 = inf)
{
    return RayInput{{ex, ey, ez}, {dx, dy, dz}, t0, t1};
}

/// P_ij = f(i, j) for integer i, j.
template <class F>
BezierPatchInput net(F f)
{
    BezierPatchInput p{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const std::array<double, 3> q = f(i, j);
            for (int k = 0; k < 3; ++k) p.P[i][j][k] = q[k];
        }
    return p;
}

/// Exactly: lo <= q <= hi for the doubles lo, hi.
bool encloses(double lo, double hi, const CGAL::Gmpq& q) { return CGAL::Gmpq(lo) <= q && q <= CGAL::Gmpq(hi); }

/// De Casteljau at 1/2 in u, exact for small integer nets (every value a multiple of 1/8).
void halves_u(const BezierPatchInput& p, BezierPatchInput& a, BezierPatchInput& b)
{
    for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) {
            const double x0 = p.P[0][j][k], x1 = p.P[1][j][k], x2 = p.P[2][j][k], x3 = p.P[3][j][k];
            const double m01 = (x0 + x1) / 2, m12 = (x1 + x2) / 2, m23 = (x2 + x3) / 2;
            const double m012 = (m01 + m12) / 2, m123 = (m12 + m23) / 2, m = (m012 + m123) / 2;
            const double l[4] = {x0, m01, m012, m}, r[4] = {m, m123, m23, x3};
            for (int i = 0; i < 4; ++i) {
                a.P[i][j][k] = l[i];
                b.P[i][j][k] = r[i];
            }
        }
}

} // namespace

TEST_CASE("bezier oracle: flat linearly parametrised patch, exact t and (u, v)", "[oracle][bezier]")
{
    // S(u, v) = (3u, 3v, 0)·(1/2): the square [0, 1.5]² in z = 0, u = x/1.5, v = y/1.5.
    const BezierPatchInput p = net([](int i, int j) { return std::array<double, 3>{i * 0.5, j * 0.5, 0}; });
    std::mt19937_64 g(7);
    std::uniform_int_distribution<int> cell(-40, 240);
    for (int n = 0; n < 200; ++n) {
        const double x = cell(g) / 128.0, y = cell(g) / 128.0; // hit point (exact)
        const double dx = (cell(g) - 100) / 256.0, dy = (cell(g) - 100) / 256.0;
        // origin at z = 4 above (x, y) minus 4·(dx, dy): t = 4 exactly at (x, y, 0)
        const RayInput r = ray(x - 4 * dx, y - 4 * dy, 4, dx, dy, -1);
        const o::BezierAnswer a = o::solve_bezier(r, p, Precision::float64);
        const bool in = x >= 0 && x <= 1.5 && y >= 0 && y <= 1.5;
        const bool interior = x > 0 && x < 1.5 && y > 0 && y < 1.5;
        if (interior) {
            REQUIRE(a.outcome == BezierOutcome::hit);
            CHECK(encloses(a.t_lo, a.t_hi, CGAL::Gmpq(4)));
            CHECK(a.t_hi - a.t_lo <= 1e-13);
            CHECK(encloses(a.u_lo, a.u_hi, CGAL::Gmpq(x) / CGAL::Gmpq(1.5)));
            CHECK(encloses(a.v_lo, a.v_hi, CGAL::Gmpq(y) / CGAL::Gmpq(1.5)));
        } else if (!in) {
            CHECK(a.outcome == BezierOutcome::miss);
        } else {
            CHECK(a.outcome != BezierOutcome::miss); // exactly on the boundary: hit or undecided
        }
    }
}

TEST_CASE("bezier oracle: degree-elevated hyperbolic paraboloid z = xy", "[oracle][bezier]")
{
    // P_ij = (i, j, i·j) is the bilinear patch S = (3u, 3v, 9uv) elevated to bicubic: z = xy.
    const BezierPatchInput p = net([](int i, int j) { return std::array<double, 3>{double(i), double(j), double(i * j)}; });
    std::mt19937_64 g(11);
    std::uniform_int_distribution<int> cell(1, 3 * 1024 - 1);
    for (int n = 0; n < 300; ++n) {
        const double x = cell(g) / 1024.0, y = cell(g) / 1024.0;
        const double z0 = 20;
        for (const Precision prec : {Precision::float64, Precision::float32}) {
            const o::BezierAnswer a = o::solve_bezier(ray(x, y, z0, 0, 0, -1), p, prec);
            REQUIRE(a.outcome == BezierOutcome::hit);
            const CGAL::Gmpq t = CGAL::Gmpq(z0) - CGAL::Gmpq(x) * CGAL::Gmpq(y);
            CHECK(encloses(a.t_lo, a.t_hi, t));
            CHECK(a.t_hi - a.t_lo <= 1e-13);
            // from below (direction +z, origin at z = -5): t = 5 + xy; same point
            const o::BezierAnswer b = o::solve_bezier(ray(x, y, -5, 0, 0, 1), p, prec);
            REQUIRE(b.outcome == BezierOutcome::hit);
            CHECK(encloses(b.t_lo, b.t_hi, CGAL::Gmpq(5) + CGAL::Gmpq(x) * CGAL::Gmpq(y)));
        }
        // the interval ends: one ulp from the root is within the reference's resolution
        // (undecided, never the wrong certain answer); 1e-9 away decides
        const double t = z0 - x * y; // exact: x, y have at most 12 significant bits
        const auto at = [&](double t0, double t1) {
            return o::solve_bezier(ray(x, y, z0, 0, 0, -1, t0, t1), p, Precision::float64).outcome;
        };
        CHECK(at(0, std::nextafter(t, 0.0)) != BezierOutcome::hit);
        CHECK(at(std::nextafter(t, 0.0), inf) != BezierOutcome::miss);
        CHECK(at(t, inf) != BezierOutcome::hit);
        CHECK(at(0, t - 1e-9) == BezierOutcome::miss);
        CHECK(at(t - 1e-9, inf) == BezierOutcome::hit);
        CHECK(at(t + 1e-9, inf) == BezierOutcome::miss);
    }
    // beside the patch (x > 3): a miss
    CHECK(o::solve_bezier(ray(3.25, 1, 20, 0, 0, -1), p, Precision::float64).outcome == BezierOutcome::miss);
}

TEST_CASE("bezier oracle: degree-elevated plane with a non-linear parametrisation", "[oracle][bezier]")
{
    // Control points moved within the plane z = x/4 - y/8 + 1 (dyadic grid jitter): the patch is a
    // piece of that plane, so every hit is at the plane's exact t.
    std::mt19937_64 g(3);
    std::uniform_int_distribution<int> jit(-3, 3);
    int hits = 0;
    for (int rep = 0; rep < 20; ++rep) {
        const BezierPatchInput p = net([&](int i, int j) {
            const double x = i + jit(g) / 16.0, y = j + jit(g) / 16.0;
            return std::array<double, 3>{x, y, x / 4 - y / 8 + 1};
        });
        std::uniform_int_distribution<int> cell(-256, 4 * 256);
        for (int n = 0; n < 40; ++n) {
            const double ex = cell(g) / 256.0, ey = cell(g) / 256.0, dx = cell(g) / 4096.0, dy = cell(g) / 4096.0;
            const RayInput r = ray(ex, ey, 10, dx, dy, -1);
            const o::BezierAnswer a = o::solve_bezier(r, p, Precision::float64);
            REQUIRE(a.outcome != BezierOutcome::invalid);
            if (a.outcome != BezierOutcome::hit) continue;
            ++hits;
            // plane: z - x/4 + y/8 - 1 = 0 along e + t d: t = (1 + ex/4 - ey/8 - 10)/(-1 - dx/4 + dy/8)
            const CGAL::Gmpq num = CGAL::Gmpq(1) + CGAL::Gmpq(ex) / 4 - CGAL::Gmpq(ey) / 8 - CGAL::Gmpq(10);
            const CGAL::Gmpq den = CGAL::Gmpq(-1) - CGAL::Gmpq(dx) / 4 + CGAL::Gmpq(dy) / 8;
            CHECK(encloses(a.t_lo, a.t_hi, num / den));
            CHECK(a.t_hi - a.t_lo <= 1e-12);
        }
    }
    CHECK(hits > 200);
}

TEST_CASE("bezier oracle: a patch and its exact halves give the same answer", "[oracle][bezier]")
{
    std::mt19937_64 g(5);
    std::uniform_int_distribution<int> h(-8, 8);
    int compared = 0;
    for (int rep = 0; rep < 30; ++rep) {
        const BezierPatchInput p = net([&](int i, int j) {
            const int z = h(g);
            return std::array<double, 3>{double(4 * i), double(4 * j), double(z)};
        });
        BezierPatchInput a{}, b{};
        halves_u(p, a, b);
        const std::vector<BezierPatchInput> both{a, b};
        std::uniform_real_distribution<double> pos(0.5, 11.5), dir(-0.3, 0.3);
        for (int n = 0; n < 30; ++n) {
            const double x = pos(g), y = pos(g);
            const RayInput r = ray(x, y, 40, dir(g), dir(g), -1);
            const o::BezierAnswer whole = o::solve_bezier(r, p, Precision::float64);
            const o::BezierAnswer split = o::solve_bezier_set(r, both, Precision::float64);
            if (whole.outcome == BezierOutcome::undecided || split.outcome == BezierOutcome::undecided) continue;
            ++compared;
            REQUIRE(whole.outcome == split.outcome);
            if (whole.outcome == BezierOutcome::hit) {
                CHECK(whole.t_lo <= split.t_hi);
                CHECK(split.t_lo <= whole.t_hi);
                // the halves' u maps to u/2 resp. (1 + u)/2 of the whole
                const double s = split.patch == 0 ? 0.0 : 0.5;
                CHECK(s + 0.5 * split.u_lo <= whole.u_hi + 1e-12);
                CHECK(s + 0.5 * split.u_hi >= whole.u_lo - 1e-12);
            }
        }
    }
    CHECK(compared > 700);
}

TEST_CASE("bezier oracle: tangent rays and invalid input", "[oracle][bezier]")
{
    // The paraboloid-like bump P_ij = (i, j, c_i c_j) with c = (0, 1, 1, 0): max z = 9/16 at the
    // centre (S = (3u, 3v, 9 B(u) B(v)), B = u(1-u)... z(1/2, 1/2) = (3/4·1/2)²·... exactly 9/16).
    const double c[4] = {0, 1, 1, 0};
    const BezierPatchInput p = net([&](int i, int j) { return std::array<double, 3>{double(i), double(j), c[i] * c[j]}; });
    // z at the centre: (Σ B_i(1/2) c_i)² = (3/8 + 3/8)² = 9/16. A horizontal ray at that height
    // through the top is tangent: never a certain miss.
    const o::BezierAnswer top = o::solve_bezier(ray(-5, 1.5, 9.0 / 16, 1, 0, 0), p, Precision::float64);
    CHECK(top.outcome != BezierOutcome::miss);
    CHECK(top.outcome != BezierOutcome::invalid);
    // a little higher: a certain miss; a little lower: a certain hit
    CHECK(o::solve_bezier(ray(-5, 1.5, 9.0 / 16 + 1e-6, 1, 0, 0), p, Precision::float64).outcome == BezierOutcome::miss);
    CHECK(o::solve_bezier(ray(-5, 1.5, 9.0 / 16 - 1e-6, 1, 0, 0), p, Precision::float64).outcome == BezierOutcome::hit);
    // invalid
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(o::solve_bezier(ray(nan, 0, 0, 0, 0, 1), p, Precision::float64).outcome == BezierOutcome::invalid);
    CHECK(o::solve_bezier(ray(0, 0, 0, 0, 0, 0), p, Precision::float64).outcome == BezierOutcome::invalid);
    CHECK(o::solve_bezier(ray(1, 1, 5, 0, 0, -1, 2, 1), p, Precision::float64).outcome == BezierOutcome::invalid);
    BezierPatchInput bad = p;
    bad.P[2][1][0] = inf;
    CHECK(o::solve_bezier(ray(1, 1, 5, 0, 0, -1), bad, Precision::float64).outcome == BezierOutcome::invalid);
    // float32 cases must hold floats
    CHECK_THROWS_AS(o::solve_bezier(ray(0.1, 1, 5, 0, 0, -1), p, Precision::float32), std::invalid_argument);
}

TEST_CASE("bezier oracle: point distance enclosure", "[oracle][bezier]")
{
    const BezierPatchInput p = net([](int i, int j) { return std::array<double, 3>{double(i), double(j), double(i * j)}; });
    // S(1/3, 2/3) = (1, 2, 2); the ray point at t = 1 from (1, 2, 5) along -z is (1, 2, 4): distance 2.
    const auto d = o::bezier_ray_point_distance(ray(1, 2, 5, 0, 0, -1), p, 1, 1.0 / 3, 2.0 / 3);
    CHECK(d.first <= 2.0);
    CHECK(d.second >= 2.0);
    CHECK(d.second - d.first < 1e-14);
    const auto z = o::bezier_ray_point_distance(ray(1, 2, 5, 0, 0, -1), p, 3, 1.0 / 3, 2.0 / 3);
    CHECK(z.first == 0.0);
    CHECK(z.second < 1e-14);
}
