// conformance/oracle/tests/test_cell_oracle.cpp — the exact cell-sequence oracle on hand-worked
// cases (corners, edges, rays along planes, ±0, outside origins, one-point touches, t bounds
// inside cells) and against an independent rational reference (all crossings sorted in Gmpq,
// the cell located at the midpoint of every event interval).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cfenv>
#include <vector>

#include <CGAL/Gmpq.h>

#include "cell_oracle.hpp"
#include "test_planar_util.hpp"

using planar_test::inf;
using planar_test::make_ray;
using planar_test::qnan;
using rayproof::oracle::CellIndex;
using rayproof::oracle::CellOracle;
using rayproof::oracle::CellOracleStats;
using rayproof::oracle::exact_cell_sequence;
using rayproof::oracle::exact_segment_meets_box;
using rayproof::oracle::GridPlanes;
using rayproof::oracle::RayInput;
using CGAL::Gmpq;
using Seq = std::vector<CellIndex>;

namespace {

GridPlanes cube2() { return {{{0, 1, 2}, {0, 1, 2}, {0, 1, 2}}}; }

Seq seq(const GridPlanes& g, const RayInput& r, CellOracleStats* s = nullptr) { return CellOracle(g).sequence(r, s); }

// ---- the independent reference --------------------------------------------------------------

// Extended rational: inf = ±1 for ±infinity.
struct XQ {
    int inf = 0;
    Gmpq q;
};
XQ xq(double t)
{
    XQ x;
    if (std::isinf(t)) x.inf = t > 0 ? 1 : -1;
    else x.q = Gmpq(t);
    return x;
}
bool less(const XQ& a, const XQ& b)
{
    if (a.inf != 0 || b.inf != 0) return a.inf < b.inf;
    return a.q < b.q;
}

// The right-limit cell of one axis at the exact position x (moving with sign s), clamped.
std::uint32_t locate(const std::vector<double>& b, const Gmpq& x, int s)
{
    const std::size_t n = b.size() - 1;
    std::ptrdiff_t c = 0;
    if (s < 0) { // smallest m with x <= b_m, c = m - 1
        std::size_t m = 0;
        while (m <= n && !(x <= Gmpq(b[m]))) ++m;
        c = std::ptrdiff_t(m) - 1;
    } else { // largest m with b_m <= x
        std::ptrdiff_t m = -1;
        for (std::size_t k = 0; k <= n; ++k)
            if (Gmpq(b[k]) <= x) m = std::ptrdiff_t(k);
        c = m;
    }
    return std::uint32_t(std::clamp<std::ptrdiff_t>(c, 0, std::ptrdiff_t(n) - 1));
}

Seq reference(const GridPlanes& g, const RayInput& r)
{
    Seq out;
    bool nonzero = false;
    for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(r.origin[k]) || !std::isfinite(r.direction[k])) return out;
        nonzero = nonzero || r.direction[k] != 0;
    }
    if (!nonzero || !(r.t_min < r.t_max)) return out;
    Gmpq enter, exit;
    bool have = false;
    std::vector<Gmpq> events;
    for (int k = 0; k < 3; ++k) {
        const double d = r.direction[k];
        if (d == 0) {
            if (!(g[k].front() <= r.origin[k] && r.origin[k] <= g[k].back())) return out;
            continue;
        }
        const Gmpq a = (Gmpq(g[k].front()) - Gmpq(r.origin[k])) / Gmpq(d);
        const Gmpq b = (Gmpq(g[k].back()) - Gmpq(r.origin[k])) / Gmpq(d);
        const Gmpq nr = std::min(a, b), fr = std::max(a, b);
        if (!have || nr > enter) enter = nr;
        if (!have || fr < exit) exit = fr;
        have = true;
        for (double p : g[k]) events.push_back((Gmpq(p) - Gmpq(r.origin[k])) / Gmpq(d));
    }
    const XQ tmin = xq(r.t_min), tmax = xq(r.t_max);
    XQ en{0, enter}, ex{0, exit};
    if (exit < enter || less(ex, tmin) || less(tmax, en)) return out;
    const Gmpq t0 = less(tmin, en) ? enter : tmin.q;
    const Gmpq t1 = less(ex, tmax) ? exit : tmax.q;
    auto cell_at = [&](const Gmpq& t, bool strict_inside) {
        CellIndex c;
        for (int k = 0; k < 3; ++k) {
            const double d = r.direction[k];
            const Gmpq x = Gmpq(r.origin[k]) + t * Gmpq(d);
            // strictly inside a cell for moving axes: either rule gives the same cell
            c[k] = locate(g[k], x, d < 0 && !strict_inside ? -1 : 1);
        }
        return c;
    };
    if (t0 == t1) {
        out.push_back(cell_at(t0, false));
        return out;
    }
    std::vector<Gmpq> cuts{t0, t1};
    for (const Gmpq& e : events)
        if (t0 < e && e < t1) cuts.push_back(e);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const CellIndex c = cell_at((cuts[i] + cuts[i + 1]) / 2, true);
        if (out.empty() || out.back() != c) out.push_back(c);
    }
    return out;
}

} // namespace

TEST_CASE("cell oracle: axis-parallel rays, from outside and inside", "[cell]")
{
    const GridPlanes g = cube2();
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0})) == Seq{{0, 0, 0}, {1, 0, 0}});
    CHECK(seq(g, make_ray({3, 1.5, 0.5}, {-2, 0, 0})) == Seq{{1, 1, 0}, {0, 1, 0}});
    CHECK(seq(g, make_ray({0.5, 0.5, 1.5}, {0, 0, -0.25})) == Seq{{0, 0, 1}, {0, 0, 0}});
    // A miss beside the box, and a ray pointing away from it.
    CHECK(seq(g, make_ray({-1, 3, 0.5}, {1, 0, 0})).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {-1, 0, 0})).empty());
    // One cell: the whole grid.
    const GridPlanes one{{{0, 4}, {-1, 1}, {2, 3}}};
    CHECK(seq(one, make_ray({-5, 0, 2.5}, {1, 0.01, 0})) == Seq{{0, 0, 0}});
}

TEST_CASE("cell oracle: through corners and edges the ray moves diagonally", "[cell]")
{
    const GridPlanes g = cube2();
    // The main diagonal: enters at corner (0,0,0), crosses corner (1,1,1).
    CHECK(seq(g, make_ray({-1, -1, -1}, {1, 1, 1})) == Seq{{0, 0, 0}, {1, 1, 1}});
    CHECK(seq(g, make_ray({3, 3, 3}, {-1, -1, -1})) == Seq{{1, 1, 1}, {0, 0, 0}});
    // Through the edge x = y = 1 (z free): two indices at once.
    CHECK(seq(g, make_ray({-1, -1, 0.5}, {1, 1, 0})) == Seq{{0, 0, 0}, {1, 1, 0}});
    CHECK(seq(g, make_ray({-1, 3, 0.5}, {1, -1, 0})) == Seq{{0, 1, 0}, {1, 0, 0}});
    // Non-dyadic tie: x = 1 and y = 2 both at t = 1/3 (d = (3, 6)); enclosures of 1/3 overlap,
    // the exact fallback proves the tie.
    const GridPlanes h{{{0, 1, 2}, {0, 2, 4}, {0, 1}}};
    CellOracleStats st;
    CHECK(seq(h, make_ray({0, 0, 0.5}, {3, 6, 0}), &st) == Seq{{0, 0, 0}, {1, 1, 0}});
    CHECK(st.exact > 0);
    // No tie: d = (3, 2) crosses x = 1 (t 1/3), y = 1 (t 1/2), x = 2 (t 2/3), exits at corner (3, 2).
    const GridPlanes k{{{0, 1, 2, 3}, {0, 1, 2}, {0, 1}}};
    CHECK(seq(k, make_ray({0, 0, 0.5}, {3, 2, 0})) == Seq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}});
    // Nearly a tie: x = 1 at t = 1, y = 1 at t = 1/(1 + 2^-52) < 1: y first.
    CHECK(seq(g, make_ray({0, 0, 0.5}, {1, 1 + 0x1p-52, 0})) == Seq{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    CHECK(seq(g, make_ray({0, 0, 0.5}, {1 + 0x1p-52, 1, 0})) == Seq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
}

TEST_CASE("cell oracle: rays along planes, with +0 and -0 components", "[cell]")
{
    const GridPlanes g = cube2();
    // In the plane y = 1: cell 1 on y for either sign of zero.
    CHECK(seq(g, make_ray({-1, 1, 0.5}, {1, 0, 0})) == Seq{{0, 1, 0}, {1, 1, 0}});
    CHECK(seq(g, make_ray({-1, 1, 0.5}, {1, -0.0, 0})) == Seq{{0, 1, 0}, {1, 1, 0}});
    // In the top face y = 2: the last cell (closed). In the bottom face y = 0: cell 0.
    CHECK(seq(g, make_ray({-1, 2, 0.5}, {1, -0.0, 0})) == Seq{{0, 1, 0}, {1, 1, 0}});
    CHECK(seq(g, make_ray({-1, 0, 0.5}, {1, 0, -0.0})) == Seq{{0, 0, 0}, {1, 0, 0}});
    // Along the edge y = z = 1.
    CHECK(seq(g, make_ray({2.5, 1, 1}, {-1, 0, 0})) == Seq{{1, 1, 1}, {0, 1, 1}});
    // Just outside a face with a zero component: miss.
    CHECK(seq(g, make_ray({-1, std::nextafter(2.0, 3.0), 0.5}, {1, 0, 0})).empty());
    // Origin components -0 and +0 on the face x = 0.
    CHECK(seq(g, make_ray({-0.0, 0.5, 0.5}, {1, 0, 0})) == Seq{{0, 0, 0}, {1, 0, 0}});
    // Pointing out of the face x = 0 from it: t0 = t1 = 0, the one cell c(0) (x index -1 clamped
    // to 0); from t_min = -inf the whole chord behind.
    CHECK(seq(g, make_ray({-0.0, 0.5, 0.5}, {-1, 0, 0})) == Seq{{0, 0, 0}});
    CHECK(seq(g, make_ray({-0.25, 0.5, 0.5}, {-1, 0, 0})).empty());
    CHECK(seq(g, make_ray({-0.0, 0.5, 0.5}, {-1, 0, 0}, -inf)) == Seq{{1, 0, 0}, {0, 0, 0}});
}

TEST_CASE("cell oracle: origins on interior planes take the right limit", "[cell]")
{
    const GridPlanes g = cube2();
    // x = 1 exactly at t0 = 0: d > 0 -> cell 1, d < 0 -> cell 0.
    CHECK(seq(g, make_ray({1, 0.5, 0.5}, {1, 0, 0})) == Seq{{1, 0, 0}});
    CHECK(seq(g, make_ray({1, 0.5, 0.5}, {-1, 0, 0})) == Seq{{0, 0, 0}});
    // On the vertex (1,1,1) moving to (-,+,-): cells (0,1,0) first.
    CHECK(seq(g, make_ray({1, 1, 1}, {-1, 1, -1})) == Seq{{0, 1, 0}});
    // On the vertex (1,1,1) along (+1, 0, -1): the ray lies in y = 1 (cell 1), crosses nothing.
    CHECK(seq(g, make_ray({1, 1, 1}, {1, 0, -1})) == Seq{{1, 1, 0}});
}

TEST_CASE("cell oracle: segments touching the box in one point", "[cell]")
{
    const GridPlanes g = cube2();
    // Touching the corner (2,2,2) from outside at t = 1: the right-limit cell, clamped.
    CHECK(seq(g, make_ray({3, 3, 1}, {-1, -1, 1})) == Seq{{1, 1, 1}});
    // Touching the corner (0,0,0) at t = 1 (z leaves downward: index -1 clamped to 0).
    CHECK(seq(g, make_ray({-1, -1, 1}, {1, 1, -1})) == Seq{{0, 0, 0}});
    // Touching the edge x = 2, y = 0 at t = 1 (z = 1.5 inside): x index 2 clamped to 1.
    CHECK(seq(g, make_ray({1, -1, 1.5}, {1, 1, 0})) == Seq{{1, 0, 1}});
    // Entering through that edge instead (the other diagonal) crosses the box.
    CHECK(seq(g, make_ray({3, -1, 1.5}, {-1, 1, 0})) == Seq{{1, 0, 1}, {0, 1, 1}});
    // t_max exactly at the entry: one point, x = 0 with d > 0 -> cell 0.
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, 0, 1)) == Seq{{0, 0, 0}});
    // t_min exactly at the exit: t0 == t1, the one cell c(t_min) (x index 2 clamped to 1), as
    // the library's exact traversals read the rule; just after the exit: empty.
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, 3, inf)) == Seq{{1, 0, 0}});
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, std::nextafter(3.0, 4.0), inf)).empty());
    // Regression (first conformance run): origin exactly on the hi face, pointing out, t_min = 0.
    CHECK(seq(g, make_ray({2, 0.5, 1.5}, {0.25, -1, 3}, 0, inf)) == Seq{{1, 0, 1}});
    // Entering through the top-face edge x = 1, y = 2 at t = 2: the right limit is (1, 1).
    CHECK(seq(g, make_ray({-1, 3, 0.5}, {1, -0.5, 0})) == Seq{{1, 1, 0}});
}

TEST_CASE("cell oracle: t_min and t_max inside cells", "[cell]")
{
    const GridPlanes g = cube2();
    const double o[3] = {-1, 0.5, 0.5}, d[3] = {1, 0, 0};
    CHECK(exact_cell_sequence(g, o, d, 0, 1.5) == Seq{{0, 0, 0}});
    CHECK(exact_cell_sequence(g, o, d, 0, 2) == Seq{{0, 0, 0}});  // ends on x = 1: no new cell
    CHECK(exact_cell_sequence(g, o, d, 0, 2.25) == Seq{{0, 0, 0}, {1, 0, 0}});
    CHECK(exact_cell_sequence(g, o, d, 1.5, inf) == Seq{{0, 0, 0}, {1, 0, 0}});
    CHECK(exact_cell_sequence(g, o, d, 2, inf) == Seq{{1, 0, 0}}); // starts on x = 1: right limit
    CHECK(exact_cell_sequence(g, o, d, 2.5, 2.75) == Seq{{1, 0, 0}});
    CHECK(exact_cell_sequence(g, o, d, -inf, 0.5).empty());
    CHECK(exact_cell_sequence(g, o, d, -inf, inf) == Seq{{0, 0, 0}, {1, 0, 0}});
}

TEST_CASE("cell oracle: invalid rays give the empty sequence", "[cell]")
{
    const GridPlanes g = cube2();
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {0, 0, 0})).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {-0.0, 0, -0.0})).empty());
    CHECK(seq(g, make_ray({qnan, 0.5, 0.5}, {1, 0, 0})).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, qnan, 0})).empty());
    CHECK(seq(g, make_ray({-inf, 0.5, 0.5}, {1, 0, 0})).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {inf, 0, 0})).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, 1, 1)).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, qnan, 1)).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, 0, qnan)).empty());
    CHECK(seq(g, make_ray({-1, 0.5, 0.5}, {1, 0, 0}, inf, inf)).empty());
    CHECK_THROWS(CellOracle(GridPlanes{{{0, 1}, {0}, {0, 1}}}));
    CHECK_THROWS(CellOracle(GridPlanes{{{0, 1}, {0, 0}, {0, 1}}}));
    CHECK_THROWS(CellOracle(GridPlanes{{{0, 1}, {0, inf}, {0, 1}}}));
}

TEST_CASE("cell oracle: extreme values — subnormal directions, 1-ULP cells, huge coordinates", "[cell]")
{
    // A subnormal x component: x moves by ~1e-308 per unit t; the ray crosses y and z planes only.
    const GridPlanes g = cube2();
    CHECK(seq(g, make_ray({0.5, -1, 0.5}, {0x1p-1074, 1, 0})) == Seq{{0, 0, 0}, {0, 1, 0}});
    // Cells one ULP wide around 1.
    const double u = std::nextafter(1.0, 2.0), uu = std::nextafter(u, 2.0);
    const GridPlanes thin{{{0, 1, u, uu, 2}, {0, 1}, {0, 1}}};
    CHECK(seq(thin, make_ray({-1, 0.5, 0.5}, {1, 0, 0})) == Seq{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    CHECK(seq(thin, make_ray({u, 0.5, 0.5}, {-1, 0, 0})) == Seq{{1, 0, 0}, {0, 0, 0}});
    CHECK(seq(thin, make_ray({u, 0.5, 0.5}, {1, 0, 0})) == Seq{{2, 0, 0}, {3, 0, 0}});
    // Huge coordinates: b - o overflows double; the exact path still decides.
    const GridPlanes big{{{-1e308, 0, 1e308}, {-1e308, 1e308}, {-1, 1}}};
    CHECK(seq(big, make_ray({-1.5e308, 0, 0}, {1e308, 1, 0})) == Seq{{0, 0, 0}, {1, 0, 0}});
}

TEST_CASE("cell oracle: exact_segment_meets_box", "[cell]")
{
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    CHECK(exact_segment_meets_box(make_ray({-1, 0.5, 0.5}, {1, 0, 0}), lo, hi));
    CHECK(exact_segment_meets_box(make_ray({-1, -1, -1}, {1, 1, 1}), lo, hi));      // corner
    CHECK(exact_segment_meets_box(make_ray({0, -1, 0.5}, {1, 1, 0}), lo, hi));     // touches the edge (1, 0) at t = 1
    CHECK_FALSE(exact_segment_meets_box(make_ray({0, -1, 0.5}, {1, 1, 0}, 0, 0.5), lo, hi));
    CHECK(exact_segment_meets_box(make_ray({0, -1, 0.5}, {1, 1, 0}, 0, 1), lo, hi)); // t_max at the touch
    CHECK_FALSE(exact_segment_meets_box(make_ray({0, -1, 0.5}, {1, 1, 0}, 1, 5), lo, hi)); // t_min excluded
    CHECK(exact_segment_meets_box(make_ray({0, -1, 0.5}, {1, 1, 0}, 1, 5), lo, hi, true));  // unless closed
    CHECK(exact_segment_meets_box(make_ray({2, -1, 0.5}, {-1, 1, 0}, 1, 5), lo, hi)); // crossing on (1, 2]
    CHECK(exact_segment_meets_box(make_ray({-1, 1, 0.5}, {1, -0.0, 0}), lo, hi));   // in the face plane
    CHECK_FALSE(exact_segment_meets_box(make_ray({-1, std::nextafter(1.0, 2.0), 0.5}, {1, 0, 0}), lo, hi));
    CHECK_FALSE(exact_segment_meets_box(make_ray({-1, 0.5, 0.5}, {0, 0, 0}), lo, hi));
    const double elo[3] = {0, 1, 0}, ehi[3] = {1, 0, 1};
    CHECK_FALSE(exact_segment_meets_box(make_ray({-1, 0.5, 0.5}, {1, 0, 0}), elo, ehi));
    const double ilo[3] = {-inf, 0, 0}, ihi[3] = {inf, 1, 1};
    CHECK(exact_segment_meets_box(make_ray({5, 0.5, 0.5}, {1, 0, 0}), ilo, ihi));
    // Non-dyadic: x = 3t, y = -1 + 3t touches the edge (1, 0) at t = 1/3 only; t_max the
    // doubles just below and above 1/3.
    const double third = 1.0 / 3, below = third < Gmpq(1, 3) ? third : std::nextafter(third, 0.0);
    const double above = std::nextafter(below, 1.0);
    CHECK_FALSE(exact_segment_meets_box(make_ray({0, -1, 0.5}, {3, 3, 0}, 0, below), lo, hi));
    CHECK(exact_segment_meets_box(make_ray({0, -1, 0.5}, {3, 3, 0}, 0, above), lo, hi));
    CHECK(exact_segment_meets_box(make_ray({0, -1, 0.5}, {3, 3, 0}, below, inf), lo, hi));
    CHECK_FALSE(exact_segment_meets_box(make_ray({0, -1, 0.5}, {3, 3, 0}, above, inf), lo, hi));
}

TEST_CASE("cell oracle: equals the rational reference on random lattice and generic rays", "[cell]")
{
    planar_test::Rng rng(planar_test::seed(0xce11));
    std::uint64_t cases = 0, nonempty = 0, ties = 0;
    CellOracleStats st;
    for (int geo = 0; geo < 60; ++geo) {
        GridPlanes g;
        for (int k = 0; k < 3; ++k) {
            const int n = rng.integer(1, 5);
            double x = double(rng.integer(-3, 0));
            g[k].push_back(x);
            for (int i = 0; i < n; ++i) {
                // integer steps (lattice ties) or random doubles (generic crossings)
                x += geo % 3 == 0 ? rng.uniform(0.01, 2.0) : double(rng.integer(1, 3));
                g[k].push_back(x);
            }
        }
        const CellOracle oracle(g);
        for (int i = 0; i < 400; ++i) {
            RayInput r{};
            const bool aimed = rng.integer(0, 9) < 7; // through a plane value (vertex, edge, face) inside
            for (int k = 0; k < 3; ++k) {
                const int kind = rng.integer(0, 9);
                r.origin[k] = kind < 6 ? double(rng.integer(-5, 8)) : rng.uniform(-5, 8);
                const int dk = rng.integer(0, 9);
                if (aimed && dk >= 2) {
                    const auto& p = g[std::size_t(k)];
                    const double target = p[std::size_t(rng.integer(0, int(p.size()) - 1))];
                    r.direction[k] = (target - r.origin[k]) * (rng.integer(0, 1) ? 1 : 0.5);
                } else {
                    r.direction[k] = dk < 2 ? (dk == 0 ? 0.0 : -0.0) : dk < 7 ? double(rng.integer(-3, 3)) : rng.uniform(-3, 3);
                }
            }
            const double tb[] = {-inf, -1, 0, 0.5, 1, 1.0 / 3, 2, 3, inf};
            r.t_min = tb[rng.integer(0, 5)];
            r.t_max = tb[rng.integer(3, 8)];
            Seq got;
            oracle.sequence(r, got, &st);
            const Seq want = reference(g, r);
            INFO("geometry " << geo << " ray " << i);
            REQUIRE(got == want);
            ++cases;
            nonempty += !want.empty();
            std::size_t limit = g[0].size() + g[1].size() + g[2].size() - 5;
            REQUIRE(got.size() <= std::max<std::size_t>(limit, 1));
            for (std::size_t j = 1; j < got.size(); ++j) {
                int moved = 0;
                for (int k = 0; k < 3; ++k) moved += got[j][k] != got[j - 1][k];
                ties += moved > 1;
            }
        }
    }
    CHECK(nonempty > cases / 4);
    CHECK(ties > 100);       // corners and edges really crossed
    CHECK(st.exact > 100);   // the exact fallback really used
}

TEST_CASE("cell oracle: the caller's rounding mode and FTZ/DAZ change nothing", "[cell]")
{
    const GridPlanes g{{{0, 0.1, 0.2, 0.30000000000000004}, {0, 1.0 / 3, 2.0 / 3, 1}, {0, 1}}};
    const RayInput r = make_ray({-0.1, 0.1, 0.5}, {0.7, 0.3, 1e-300});
    const Seq want = seq(g, r);
    const int saved = std::fegetround();
    for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
        std::fesetround(mode);
        const Seq got = seq(g, r);
        std::fesetround(saved);
        CHECK(got == want);
    }
    CHECK(want == reference(g, r));
}
