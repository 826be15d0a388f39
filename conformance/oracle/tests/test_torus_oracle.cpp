// conformance/oracle/tests/test_torus_oracle.cpp — solve_torus / torus_roots on tori with
// closed-form roots (axis-aligned, along coordinate axes; parallel to the axis: quadratic
// irrationals), tangent rays (double roots, a quadruple root), rays through the hole, thin and
// spindle tori, scaled copies at 2^±100, every invalid-input rule; the reference's own checks:
// Sturm count vs isolated roots, sign-change certificates re-evaluated independently, agreement
// with brute-force MPFR sampling of the geometric definition, certified ULP errors.
#include <chrono>
#include <ctime>
#include <cstdio>

#include <catch2/catch.hpp>
#include <mpfr.h>

#include "detail/curved_poly.hpp"
#include "test_planar_util.hpp"
#include "torus_oracle.hpp"

using namespace planar_test;
namespace o = rayproof::oracle;
using o::CurvedVerdict;
using o::RootEnclosure;
using o::TorusAnswer;
using o::TorusInput;

namespace {

TorusInput torus(Point3 c, Point3 axis, double major, double minor)
{
    return TorusInput{{c[0], c[1], c[2]}, {axis[0], axis[1], axis[2]}, major, minor};
}

const TorusInput ring = torus({0, 0, 0}, {0, 0, 1}, 2, 0.5);

Gmpq pow2(long k)
{
    Gmpq q(1);
    if (k >= 0)
        mpq_mul_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(k));
    else
        mpq_div_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(-k));
    return q;
}

bool exactly(const RootEnclosure& r, const Gmpq& q)
{
    return r.is_exact() && r.lower() == q && compare(r, q) == 0;
}

ExactRoot quad(const Gmpq& x, int s, const Gmpq& r)
{
    return ExactRoot::quadratic(x, s, r);
}

// g(t) from torus_quartic's coefficients, exactly.
Gmpq g_at(const std::array<Gmpq, 5>& g, const Gmpq& t)
{
    Gmpq acc(0);
    for (int i = 4; i >= 0; --i) acc = acc * t + g[static_cast<std::size_t>(i)];
    return acc;
}

int sgnq(const Gmpq& q)
{
    return mpq_sgn(q.mpq());
}

// floor(log2 |x|) by exact comparisons with powers of two (test-side, independent).
long floor_log2_test(const Gmpq& x)
{
    const Gmpq ax = x < Gmpq(0) ? -x : x;
    long k = 0;
    while (pow2(k) > ax) --k;
    while (pow2(k + 1) <= ax) ++k;
    return k;
}

// The geometric definition (|q|² + R² - r²)² - 4R²(|q|² - (q·a)²/(a·a)) at the exact point e + t d,
// in MPFR at `prec` bits; returns its sign when |value| exceeds a rigorous bound on the rounding
// error (2^(24 - prec) times a bound on the terms' magnitudes), else 2 (uncertain).
int definition_sign(const RayInput& ray, const TorusInput& s, const Gmpq& t, mpfr_prec_t prec = 1024)
{
    struct M {
        mpfr_t v;
        explicit M(mpfr_prec_t p) { mpfr_init2(v, p); }
        ~M() { mpfr_clear(v); }
    };
    M tt(prec), q[3] = {M(prec), M(prec), M(prec)}, qq(prec), qa(prec), aa(prec), tmp(prec), a(prec), bigR(prec),
                smallr(prec), val(prec), mag(prec);
    mpfr_set_q(tt.v, t.mpq(), MPFR_RNDN);
    mpfr_set_ui(qq.v, 0, MPFR_RNDN);
    mpfr_set_ui(qa.v, 0, MPFR_RNDN);
    mpfr_set_ui(aa.v, 0, MPFR_RNDN);
    for (int k = 0; k < 3; ++k) {
        mpfr_set_d(tmp.v, ray.direction[k], MPFR_RNDN);
        mpfr_mul(q[k].v, tmp.v, tt.v, MPFR_RNDN);
        mpfr_set_d(tmp.v, ray.origin[k], MPFR_RNDN);
        mpfr_add(q[k].v, q[k].v, tmp.v, MPFR_RNDN);
        mpfr_set_d(tmp.v, s.center[k], MPFR_RNDN);
        mpfr_sub(q[k].v, q[k].v, tmp.v, MPFR_RNDN);
        mpfr_set_d(a.v, s.axis[k], MPFR_RNDN);
        mpfr_fma(qq.v, q[k].v, q[k].v, qq.v, MPFR_RNDN);
        mpfr_fma(qa.v, q[k].v, a.v, qa.v, MPFR_RNDN);
        mpfr_fma(aa.v, a.v, a.v, aa.v, MPFR_RNDN);
    }
    mpfr_set_d(bigR.v, s.major, MPFR_RNDN);
    mpfr_set_d(smallr.v, s.minor, MPFR_RNDN);
    mpfr_sqr(bigR.v, bigR.v, MPFR_RNDN);     // R²
    mpfr_sqr(smallr.v, smallr.v, MPFR_RNDN); // r²
    // P = |q|² + R² - r²; val = P² - 4R²(|q|² - (q·a)²/(a·a))
    mpfr_add(val.v, qq.v, bigR.v, MPFR_RNDN);
    mpfr_sub(val.v, val.v, smallr.v, MPFR_RNDN);
    mpfr_sqr(val.v, val.v, MPFR_RNDN);
    mpfr_sqr(tmp.v, qa.v, MPFR_RNDN);
    mpfr_div(tmp.v, tmp.v, aa.v, MPFR_RNDN);
    mpfr_sub(tmp.v, qq.v, tmp.v, MPFR_RNDN);
    mpfr_mul(tmp.v, tmp.v, bigR.v, MPFR_RNDN);
    mpfr_mul_2ui(tmp.v, tmp.v, 2, MPFR_RNDN);
    mpfr_sub(val.v, val.v, tmp.v, MPFR_RNDN);
    // Magnitude bound: (|q|² + R² + r²)² + 8R²|q|².
    mpfr_add(mag.v, qq.v, bigR.v, MPFR_RNDU);
    mpfr_add(mag.v, mag.v, smallr.v, MPFR_RNDU);
    mpfr_sqr(mag.v, mag.v, MPFR_RNDU);
    mpfr_mul(tmp.v, qq.v, bigR.v, MPFR_RNDU);
    mpfr_mul_2ui(tmp.v, tmp.v, 3, MPFR_RNDU);
    mpfr_add(mag.v, mag.v, tmp.v, MPFR_RNDU);
    mpfr_mul_2si(mag.v, mag.v, 24 - static_cast<long>(prec), MPFR_RNDU);
    if (mpfr_cmpabs(val.v, mag.v) <= 0) return 2;
    return mpfr_sgn(val.v);
}

// The certificates of one enclosure, re-checked from outside: exact roots are roots of g (own
// Horner on torus_quartic); otherwise g(lo), g(hi) are non-zero with the sign pattern of the
// multiplicity, the definition (MPFR) agrees where certain, width <= 2^-200 relative, one binade.
void check_certificate(const RayInput& ray, const TorusInput& s, const RootEnclosure& r)
{
    INFO(o::describe(r));
    const std::array<Gmpq, 5> g = o::torus_quartic(ray, s);
    if (r.is_exact()) {
        CHECK(sgnq(g_at(g, r.lower())) == 0);
        return;
    }
    REQUIRE(r.lower() < r.upper());
    const int sl = sgnq(g_at(g, r.lower())), sh = sgnq(g_at(g, r.upper()));
    REQUIRE(sl != 0);
    REQUIRE(sh != 0);
    CHECK(sl * sh == (r.multiplicity() % 2 == 1 ? -1 : 1));
    const int dl = definition_sign(ray, s, r.lower()), dh = definition_sign(ray, s, r.upper());
    if (dl != 2) CHECK(dl == sl);
    if (dh != 2) CHECK(dh == sh);
    const Gmpq w = r.upper() - r.lower();
    const Gmpq m = r.lower() > Gmpq(0) ? r.lower() : -r.upper();
    CHECK(m > Gmpq(0));
    CHECK(w * pow2(200) <= m);
    // One binade: floor(log2|x|) of lower and upper differ only if upper (or lower, for negative
    // roots) is itself the power of two.
    const long kl = floor_log2_test(r.lower()), kh = floor_log2_test(r.upper());
    if (kl != kh) {
        const Gmpq edge = r.lower() > Gmpq(0) ? r.upper() : -r.lower();
        CHECK(edge == pow2(std::max(kl, kh)));
    }
    CHECK(r.lower_double() <= CGAL::to_double(r.lower()));
    CHECK(r.upper_double() >= CGAL::to_double(r.upper()));
}

// All roots: as many as the Sturm count, ascending and disjoint, each certified; the first is
// solve_torus's root.
std::vector<RootEnclosure> check_all(const RayInput& ray, const TorusInput& s, Precision p = f64)
{
    const TorusAnswer a = o::solve_torus(ray, s, p);
    const std::vector<RootEnclosure> roots = o::torus_roots(ray, s, p);
    REQUIRE(o::classify_torus(ray, s, p) == a.verdict);
    if (a.verdict == CurvedVerdict::invalid) {
        REQUIRE(roots.empty());
        return roots;
    }
    REQUIRE(int(roots.size()) == a.roots_in_range);
    REQUIRE((a.verdict == CurvedVerdict::hit) == !roots.empty());
    if (a.real_roots >= 0) CHECK(a.real_roots >= a.roots_in_range);
    for (std::size_t i = 0; i < roots.size(); ++i) {
        check_certificate(ray, s, roots[i]);
        if (i > 0) CHECK(roots[i - 1].upper() <= roots[i].lower());
    }
    if (!roots.empty()) {
        CHECK(a.t.lower() == roots[0].lower());
        CHECK(a.t.upper() == roots[0].upper());
        CHECK(a.t.multiplicity() == roots[0].multiplicity());
        CHECK(a.tangent == (roots[0].multiplicity() % 2 == 0));
    }
    return roots;
}

void check_exact_roots(const RayInput& ray, const TorusInput& s, const std::vector<Gmpq>& want, Precision p = f64)
{
    const std::vector<RootEnclosure> roots = check_all(ray, s, p);
    REQUIRE(roots.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        INFO("root " << i << ": " << o::describe(roots[i]));
        CHECK(exactly(roots[i], want[i]));
    }
}

} // namespace

// ---- closed forms -------------------------------------------------------------------------------

TEST_CASE("axis-aligned torus hit along a coordinate axis: exact rational roots", "[torus]")
{
    const RayInput ray = make_ray({-5, 0, 0}, {1, 0, 0});
    check_exact_roots(ray, ring, {Gmpq(5, 2), Gmpq(7, 2), Gmpq(13, 2), Gmpq(15, 2)});
    TorusAnswer a = o::solve_torus(ray, ring, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(exactly(a.t, Gmpq(5, 2)));
    CHECK(a.t.multiplicity() == 1);
    CHECK_FALSE(a.tangent);
    CHECK(a.roots_in_range == 4);
    CHECK(a.real_roots == 4);
    CHECK(o::solve_torus(ray, ring, f32).verdict == CurvedVerdict::hit);
    // t_min / t_max at the roots: half-open (t_min, t_max].
    RayInput r = ray;
    r.t_min = 2.5;
    a = o::solve_torus(r, ring, f64);
    CHECK(exactly(a.t, Gmpq(7, 2)));
    CHECK(a.roots_in_range == 3);
    r.t_min = 7.5;
    CHECK(o::solve_torus(r, ring, f64).verdict == CurvedVerdict::miss);
    r.t_min = down(7.5);
    CHECK(exactly(o::solve_torus(r, ring, f64).t, Gmpq(15, 2)));
    r = ray;
    r.t_max = 2.5;
    CHECK(exactly(o::solve_torus(r, ring, f64).t, Gmpq(5, 2)));
    r.t_max = down(2.5);
    CHECK(o::solve_torus(r, ring, f64).verdict == CurvedVerdict::miss);
    // Non-unit direction 3: rational non-dyadic roots 5/6, 7/6, 13/6, 5/2 (found exactly as the
    // simplest rationals of their enclosures). Axis length and sign play no part.
    check_exact_roots(make_ray({-5, 0, 0}, {3, 0, 0}), torus({0, 0, 0}, {0, 0, -7}, 2, 0.5),
                      {Gmpq(5, 6), Gmpq(7, 6), Gmpq(13, 6), Gmpq(5, 2)});
    // Other axes, an offset centre, a ray along -y.
    check_exact_roots(make_ray({1, 9, -2}, {0, -2, 0}), torus({1, 2, 3 - 5}, {1, 0, 0}, 2, 0.5),
                      {Gmpq(9, 4), Gmpq(11, 4), Gmpq(17, 4), Gmpq(19, 4)});
    // Origin inside the tube (on its centre circle): x = -1.5, 1.5, 2.5 -> t = 0.5, 3.5, 4.5.
    check_exact_roots(make_ray({-2, 0, 0}, {1, 0, 0}), ring, {Gmpq(1, 2), Gmpq(7, 2), Gmpq(9, 2)});
    // Origin on the surface with t_min = 0: the root 0 is excluded.
    check_exact_roots(make_ray({-2.5, 0, 0}, {1, 0, 0}), ring, {Gmpq(1), Gmpq(4), Gmpq(5)});
    check_exact_roots(make_ray({-2.5, 0, 0}, {1, 0, 0}, -inf), ring, {Gmpq(0), Gmpq(1), Gmpq(4), Gmpq(5)});
}

TEST_CASE("rays parallel to the axis: quadratic irrational roots compared exactly", "[torus]")
{
    const RayInput ray = make_ray({1.75, 0, -5}, {0, 0, 1});
    const TorusAnswer a = o::solve_torus(ray, ring, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(a.roots_in_range == 2);
    CHECK_FALSE(a.t.is_exact());
    const ExactRoot near = quad(Gmpq(5), -1, Gmpq(3, 16)), far = quad(Gmpq(5), 1, Gmpq(3, 16));
    CHECK(compare(a.t, near) == 0);
    CHECK(compare(a.t, far) < 0);
    CHECK(compare(a.t, quad(Gmpq(5), -1, Gmpq(3, 16) + pow2(-300))) > 0);
    CHECK(compare(a.t, quad(Gmpq(5), -1, Gmpq(3, 16) - pow2(-300))) < 0);
    CHECK(o::to_double(a.t) == o::to_double(near));
    CHECK(o::to_float(a.t) == o::to_float(near));
    CHECK(compare(a.t, o::to_double(near)) == compare(near, o::to_double(near)));
    const std::vector<RootEnclosure> roots = check_all(ray, ring);
    REQUIRE(roots.size() == 2);
    CHECK(compare(roots[1], far) == 0);
    CHECK_FALSE(roots[1].is_exact());
    // The same torus with its axis along x (axis vector (-3, 0, 0)), direction 2: t = 5/2 ∓ sqrt(3)/8.
    const TorusAnswer b = o::solve_torus(make_ray({-5, 1.75, 0}, {2, 0, 0}), torus({0, 0, 0}, {-3, 0, 0}, 2, 0.5), f64);
    REQUIRE(b.verdict == CurvedVerdict::hit);
    CHECK(compare(b.t, quad(Gmpq(5, 2), -1, Gmpq(3, 64))) == 0);
    // Through the tube centre circle (ρ = R): t = 5 ± r exactly.
    check_exact_roots(make_ray({0, -2, -5}, {0, 0, 1}), ring, {Gmpq(9, 2), Gmpq(11, 2)});
}

TEST_CASE("tangent rays: double roots are found and flagged", "[torus]")
{
    // Parallel to the axis at ρ = R + r: z² = 0, a double root at t = 5.
    TorusAnswer a = o::solve_torus(make_ray({2.5, 0, -5}, {0, 0, 1}), ring, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(exactly(a.t, Gmpq(5)));
    CHECK(a.t.multiplicity() == 2);
    CHECK(a.tangent);
    CHECK(a.roots_in_range == 1);
    CHECK(o::solve_torus(make_ray({up(2.5), 0, -5}, {0, 0, 1}), ring, f64).verdict == CurvedVerdict::miss);
    // One ulp inside: two simple roots 5 ∓ sqrt(ε - ε²), ε = 2^-51.
    a = o::solve_torus(make_ray({down(2.5), 0, -5}, {0, 0, 1}), ring, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK_FALSE(a.tangent);
    CHECK(a.roots_in_range == 2);
    const Gmpq eps = pow2(-51);
    CHECK(compare(a.t, quad(Gmpq(5), -1, eps - eps * eps)) == 0);
    check_all(make_ray({down(2.5), 0, -5}, {0, 0, 1}), ring);
    // Along x in the plane z = r (the top circle of the tube): (x² - 4)² = 0, double roots ±2.
    const std::vector<RootEnclosure> top = check_all(make_ray({-5, 0, 0.5}, {1, 0, 0}), ring);
    REQUIRE(top.size() == 2);
    CHECK(exactly(top[0], Gmpq(3)));
    CHECK(exactly(top[1], Gmpq(7)));
    CHECK(top[0].multiplicity() == 2);
    CHECK(top[1].multiplicity() == 2);
    // Tangent to the outer equator (y = 2.5) and to the inner equator (y = 1.5).
    a = o::solve_torus(make_ray({-5, 2.5, 0}, {1, 0, 0}), ring, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(exactly(a.t, Gmpq(5)));
    CHECK(a.t.multiplicity() == 2);
    const std::vector<RootEnclosure> inner = check_all(make_ray({-5, 1.5, 0}, {1, 0, 0}), ring);
    REQUIRE(inner.size() == 3);
    CHECK(exactly(inner[0], Gmpq(3)));
    CHECK(exactly(inner[1], Gmpq(5)));
    CHECK(exactly(inner[2], Gmpq(7)));
    CHECK(inner[0].multiplicity() == 1);
    CHECK(inner[1].multiplicity() == 2);
    CHECK(inner[2].multiplicity() == 1);
    RayInput from3 = make_ray({-5, 1.5, 0}, {1, 0, 0});
    from3.t_min = 3; // the first root is now the tangent one
    a = o::solve_torus(from3, ring, f64);
    CHECK(a.tangent);
    CHECK(exactly(a.t, Gmpq(5)));
    // Tangent, irrational: in the plane z = r along x at y = 1: (x² + 5)² - 16(x² + 1) = (x² - 3)²,
    // double roots x = ±sqrt 3: t = 5 ∓ sqrt 3.
    a = o::solve_torus(make_ray({-5, 1, 0.5}, {1, 0, 0}), ring, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(compare(a.t, quad(Gmpq(5), -1, Gmpq(3))) == 0);
    CHECK(a.t.multiplicity() == 2);
    CHECK_FALSE(a.t.is_exact());
    check_all(make_ray({-5, 1, 0.5}, {1, 0, 0}), ring);
}

TEST_CASE("through the hole along the axis; spindle and horn tori", "[torus]")
{
    // Ring torus (r < R): the axis misses.
    TorusAnswer a = o::solve_torus(make_ray({0, 0, -5}, {0, 0, 1}), ring, f64);
    CHECK(a.verdict == CurvedVerdict::miss);
    CHECK(a.real_roots == 0);
    CHECK(o::torus_roots(make_ray({0, 0, -5}, {0, 0, 1}), ring, f64).empty());
    // Spindle torus (r = 3 > R = 2) touches its axis: (z² - 5)² = 0, double roots ±sqrt 5.
    const TorusInput spindle = torus({0, 0, 0}, {0, 0, 1}, 2, 3);
    a = o::solve_torus(make_ray({0, 0, -5}, {0, 0, 1}), spindle, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(compare(a.t, quad(Gmpq(5), -1, Gmpq(5))) == 0);
    CHECK(a.t.multiplicity() == 2);
    CHECK(a.tangent);
    check_all(make_ray({0, 0, -5}, {0, 0, 1}), spindle);
    // Spindle along x: x = ±(R + r) = ±5 and the inner apple ±(r - R) = ±1.
    check_exact_roots(make_ray({-6, 0, 0}, {1, 0, 0}), spindle, {Gmpq(1), Gmpq(5), Gmpq(7), Gmpq(11)});
    // Horn torus (r = R): the axis meets it at the centre with multiplicity 4.
    const TorusInput horn = torus({0, 0, 0}, {0, 0, 1}, 2, 2);
    a = o::solve_torus(make_ray({0, 0, -5}, {0, 0, 1}), horn, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(exactly(a.t, Gmpq(5)));
    CHECK(a.t.multiplicity() == 4);
    CHECK(a.tangent);
    // Far away: the bounding-ball filter decides without building g.
    a = o::solve_torus(make_ray({0, 10, -5}, {0, 0, 1}), ring, f64);
    CHECK(a.verdict == CurvedVerdict::miss);
    CHECK(a.real_roots == -1);
    a = o::solve_torus(make_ray({-5, 0, 0}, {-1, 0, 0}), ring, f64); // pointing away
    CHECK(a.verdict == CurvedVerdict::miss);
}

TEST_CASE("thin tori: roots 2^-59 apart", "[torus]")
{
    for (int k : {30, 45, 60}) {
        const Gmpq r = pow2(-k);
        const TorusInput thin = torus({0, 0, 0}, {0, 0, 1}, 1, std::ldexp(1.0, -k));
        check_exact_roots(make_ray({-5, 0, 0}, {1, 0, 0}), thin, {Gmpq(4) - r, Gmpq(4) + r, Gmpq(6) - r, Gmpq(6) + r});
        // Parallel to the axis through the tube centre: t = 5 ± r.
        check_exact_roots(make_ray({0, 1, -5}, {0, 0, 1}), thin, {Gmpq(5) - r, Gmpq(5) + r});
    }
    // ρ = 1 + r/2 for r = 2^-30: z = ±(sqrt 3 / 2)·r, irrational.
    const TorusInput thin = torus({0, 0, 0}, {0, 0, 1}, 1, 0x1p-30);
    const TorusAnswer a = o::solve_torus(make_ray({1 + 0x1p-31, 0, -5}, {0, 0, 1}), thin, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(compare(a.t, quad(Gmpq(5), -1, Gmpq(3, 4) * pow2(-60))) == 0);
    check_all(make_ray({1 + 0x1p-31, 0, -5}, {0, 0, 1}), thin);
    // A fat ring: r close to R.
    check_exact_roots(make_ray({-5, 0, 0}, {1, 0, 0}), torus({0, 0, 0}, {0, 0, 1}, 1, 0.875),
                      {Gmpq(25, 8), Gmpq(39, 8), Gmpq(41, 8), Gmpq(55, 8)});
}

TEST_CASE("scaled copies at 2^±100 give the same answers scaled", "[torus]")
{
    for (int k : {-100, -60, 0, 60, 100}) {
        const double s = std::ldexp(1.0, k);
        const Gmpq gs(s);
        const TorusInput sc = torus({0, 0, 0}, {0, 0, 1}, 2 * s, 0.5 * s);
        // Positions scaled, direction unchanged: roots · s.
        check_exact_roots(make_ray({-5 * s, 0, 0}, {1, 0, 0}), sc,
                          {Gmpq(5, 2) * gs, Gmpq(7, 2) * gs, Gmpq(13, 2) * gs, Gmpq(15, 2) * gs});
        TorusAnswer a = o::solve_torus(make_ray({1.75 * s, 0, -5 * s}, {0, 0, 1}), sc, f64);
        REQUIRE(a.verdict == CurvedVerdict::hit);
        CHECK(compare(a.t, quad(Gmpq(5) * gs, -1, Gmpq(3, 16) * gs * gs)) == 0);
        CHECK(a.roots_in_range == 2);
        a = o::solve_torus(make_ray({2.5 * s, 0, -5 * s}, {0, 0, 1}), sc, f64);
        CHECK(exactly(a.t, Gmpq(5) * gs));
        CHECK(a.tangent);
        // Positions unchanged, direction scaled by s: roots / s.
        a = o::solve_torus(make_ray({1.75, 0, -5}, {0, 0, s}), ring, f64);
        REQUIRE(a.verdict == CurvedVerdict::hit);
        CHECK(compare(a.t, quad(Gmpq(5) / gs, -1, Gmpq(3, 16) / (gs * gs))) == 0);
        check_all(make_ray({1.75, 0, -5}, {0, 0, s}), ring);
        check_all(make_ray({1.75 * s, 0, -5 * s}, {0, 0, 1}), sc);
    }
}

// ---- the root finder on its own ---------------------------------------------------------------------

namespace {

namespace d = rayproof::oracle::detail;

// Π (t - r_i) · extra.
d::QPoly from_roots(const std::vector<Gmpq>& roots, d::QPoly extra = {Gmpq(1)})
{
    d::QPoly p = std::move(extra);
    for (const Gmpq& r : roots) {
        d::QPoly q(p.size() + 1, Gmpq(0));
        for (std::size_t i = 0; i < p.size(); ++i) {
            q[i + 1] += p[i];
            q[i] -= r * p[i];
        }
        p = q;
    }
    return p;
}

// Every distinct root in (a, b], refined.
std::vector<d::Refined> all_roots(const d::RealRootFinder& f, const Gmpq& a0, const Gmpq& b)
{
    std::vector<d::Refined> out;
    d::Bracket br;
    Gmpq a = a0;
    while (a < b && f.first_root(a, b, br)) {
        out.push_back(f.refine(br));
        a = br.hi;
    }
    REQUIRE(int(out.size()) == f.count(a0, b));
    return out;
}

bool encloses(const d::Refined& r, const Gmpq& x)
{
    return r.exact ? r.lo == x : (r.lo < x && x < r.hi);
}

} // namespace

TEST_CASE("root finder: close roots, multiplicities, rational, huge and tiny roots", "[torus][poly]")
{
    {
        // Two roots 2^-300 apart (closer than the fast path's certification radius 2^-214):
        // the verified fallback separates them.
        const Gmpq r2 = Gmpq(1) + pow2(-300);
        const d::RealRootFinder f(from_roots({Gmpq(1), r2}, {Gmpq(1), Gmpq(0), Gmpq(1)}));
        CHECK(f.count_all() == 2);
        const std::vector<d::Refined> roots = all_roots(f, Gmpq(0), Gmpq(2));
        REQUIRE(roots.size() == 2);
        CHECK(roots[0].exact);
        CHECK(roots[0].lo == Gmpq(1));
        CHECK(encloses(roots[1], r2));
        CHECK(roots[1].multiplicity == 1);
    }
    {
        // (t - 3)³ (t + 2): multiplicities 1 and 3.
        const d::RealRootFinder f(from_roots({Gmpq(3), Gmpq(3), Gmpq(3), Gmpq(-2)}));
        const std::vector<d::Refined> roots = all_roots(f, Gmpq(-10), Gmpq(10));
        REQUIRE(roots.size() == 2);
        CHECK((roots[0].exact && roots[0].lo == Gmpq(-2) && roots[0].multiplicity == 1));
        CHECK((roots[1].exact && roots[1].lo == Gmpq(3) && roots[1].multiplicity == 3));
    }
    {
        // (t - 1/3)² (t² - 2): a rational double root and two simple irrational roots.
        const d::RealRootFinder f(from_roots({Gmpq(1, 3), Gmpq(1, 3)}, {Gmpq(-2), Gmpq(0), Gmpq(1)}));
        const std::vector<d::Refined> roots = all_roots(f, Gmpq(-10), Gmpq(10));
        REQUIRE(roots.size() == 3);
        CHECK(roots[1].exact);
        CHECK(roots[1].lo == Gmpq(1, 3));
        CHECK(roots[1].multiplicity == 2);
        for (int i : {0, 2}) {
            CHECK_FALSE(roots[i].exact);
            CHECK(roots[i].multiplicity == 1);
            const ExactRoot s2 = quad(Gmpq(0), i == 0 ? -1 : 1, Gmpq(2));
            CHECK(compare(s2, ExactRoot(roots[i].lo)) > 0);
            CHECK(compare(s2, ExactRoot(roots[i].hi)) < 0);
        }
    }
    {
        // Roots of wildly different magnitudes, one at 0 and one at -2^-1000.
        const Gmpq tiny = pow2(-1000), huge = pow2(1000) + Gmpq(1, 7);
        const d::RealRootFinder f(from_roots({Gmpq(0), -tiny, huge, Gmpq(5, 7)}));
        const std::vector<d::Refined> roots = all_roots(f, -pow2(2000), pow2(2000));
        REQUIRE(roots.size() == 4);
        CHECK((roots[0].exact && roots[0].lo == -tiny));
        CHECK((roots[1].exact && roots[1].lo == Gmpq(0)));
        CHECK((roots[2].exact && roots[2].lo == Gmpq(5, 7)));
        CHECK(encloses(roots[3], huge)); // denominator 7, but 1000 bits of numerator: enclosed
    }
    // The simplest rational of an interval (continued fractions).
    Gmpq q;
    REQUIRE(d::simplest_rational(Gmpq(3, 10), Gmpq(34, 100), q));
    CHECK(q == Gmpq(1, 3));
    REQUIRE(d::simplest_rational(Gmpq(5, 2), Gmpq(5, 2), q));
    CHECK(q == Gmpq(5, 2));
    REQUIRE(d::simplest_rational(Gmpq(-34, 100), Gmpq(-3, 10), q));
    CHECK(q == Gmpq(-1, 3));
    CHECK_FALSE(d::simplest_rational(Gmpq(1, 3) - pow2(-300), Gmpq(1, 3) - pow2(-301), q, 64));
    CHECK(d::coarsest_dyadic(Gmpq(19, 64), Gmpq(22, 64)) == Gmpq(5, 16));
    CHECK(d::coarsest_dyadic(Gmpq(-22, 64), Gmpq(-19, 64)) == Gmpq(-5, 16));
    CHECK(d::coarsest_dyadic(Gmpq(3) - pow2(-200), Gmpq(5)) == Gmpq(4));
}

// ---- invalid input, float32 ------------------------------------------------------------------------

TEST_CASE("every invalid-input rule (torus)", "[torus]")
{
    const RayInput ray = make_ray({-5, 0, 0}, {1, 0, 0});
    auto verdict = [](const RayInput& r, const TorusInput& s) { return o::solve_torus(r, s, f64).verdict; };
    REQUIRE(verdict(ray, ring) == CurvedVerdict::hit);
    for (double bad : {qnan, inf, -inf}) {
        for (int k = 0; k < 3; ++k) {
            TorusInput s = ring;
            s.center[k] = bad;
            CHECK(verdict(ray, s) == CurvedVerdict::invalid);
            s = ring;
            s.axis[k] = bad;
            CHECK(verdict(ray, s) == CurvedVerdict::invalid);
            RayInput r = ray;
            r.origin[k] = bad;
            CHECK(verdict(r, ring) == CurvedVerdict::invalid);
            r = ray;
            r.direction[k] = bad;
            CHECK(verdict(r, ring) == CurvedVerdict::invalid);
        }
        TorusInput s = ring;
        s.major = bad;
        CHECK(verdict(ray, s) == CurvedVerdict::invalid);
        s = ring;
        s.minor = bad;
        CHECK(verdict(ray, s) == CurvedVerdict::invalid);
    }
    for (double v : {0.0, -0.0, -1.0, -0x1p-1074}) {
        TorusInput s = ring;
        s.major = v;
        CHECK(verdict(ray, s) == CurvedVerdict::invalid);
        s = ring;
        s.minor = v;
        CHECK(verdict(ray, s) == CurvedVerdict::invalid);
    }
    TorusInput zero_axis = ring;
    zero_axis.axis[0] = zero_axis.axis[1] = zero_axis.axis[2] = -0.0;
    CHECK(verdict(ray, zero_axis) == CurvedVerdict::invalid);
    RayInput r = ray;
    r.direction[0] = r.direction[1] = r.direction[2] = 0.0;
    CHECK(verdict(r, ring) == CurvedVerdict::invalid);
    r = ray;
    r.t_min = qnan;
    CHECK(verdict(r, ring) == CurvedVerdict::invalid);
    r = ray;
    r.t_max = qnan;
    CHECK(verdict(r, ring) == CurvedVerdict::invalid);
    r = ray;
    r.t_min = r.t_max = 3;
    CHECK(verdict(r, ring) == CurvedVerdict::invalid);
    r.t_min = 4;
    CHECK(verdict(r, ring) == CurvedVerdict::invalid);
    r = ray;
    r.t_min = -inf;
    CHECK(verdict(r, ring) == CurvedVerdict::hit);
    r.t_min = std::numeric_limits<double>::max();
    CHECK(verdict(r, ring) == CurvedVerdict::miss);
    CHECK(o::classify_torus(r, zero_axis, f64) == CurvedVerdict::invalid);
    CHECK(o::torus_roots(ray, zero_axis, f64).empty());
    CHECK_THROWS_AS(o::torus_quartic(make_ray({qnan, 0, 0}, {1, 0, 0}), ring), std::invalid_argument);
    // Tiny but valid tori.
    check_exact_roots(make_ray({-5 * 0x1p-1000, 0, 0}, {0x1p-1000, 0, 0}),
                      torus({0, 0, 0}, {0, 0, 0x1p-1074}, 2 * 0x1p-1000, 0.5 * 0x1p-1000),
                      {Gmpq(5, 2), Gmpq(7, 2), Gmpq(13, 2), Gmpq(15, 2)});
}

TEST_CASE("float32: values must be floats; t_max = inf clamps to FLT_MAX (torus)", "[torus]")
{
    CHECK_THROWS_AS(o::solve_torus(make_ray({-5, 0, 0}, {1, 0, 0}), torus({0, 0, 0}, {0, 0, 1}, 2, 0.1), f32),
                    std::invalid_argument);
    CHECK_NOTHROW(o::solve_torus(make_ray({-5, 0, 0}, {1, 0, 0}), torus({0, 0, 0}, {0, 0, 1}, 2, 0.1), f64));
    // Roots (2^100 + x)·2^100, x in {-3, -1, 1, 3}: beyond FLT_MAX.
    const RayInput far = make_ray({-0x1p100, 0, 0}, {0x1p-100, 0, 0});
    const TorusInput t = torus({0, 0, 0}, {0, 0, 1}, 2, 1);
    CHECK(o::solve_torus(far, t, f32).verdict == CurvedVerdict::miss);
    CHECK(o::classify_torus(far, t, f32) == CurvedVerdict::miss);
    const TorusAnswer a = o::solve_torus(far, t, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(exactly(a.t, (Gmpq(0x1p100) - Gmpq(3)) * Gmpq(0x1p100)));
    // float32 case hitting normally.
    const TorusAnswer f = o::solve_torus(make_ray({1.75, 0, -5}, {0, 0, 1}), ring, f32);
    REQUIRE(f.verdict == CurvedVerdict::hit);
    CHECK(compare(f.t, quad(Gmpq(5), -1, Gmpq(3, 16))) == 0);
}

// ---- ULP errors ---------------------------------------------------------------------------------

TEST_CASE("certified ULP errors agree with the closed-form roots' exact ULP errors", "[torus]")
{
    struct Case {
        RayInput ray;
        TorusInput shape;
        ExactRoot root;
    };
    // 8 - (1 - sqrt(1 - 2^-60)) just below 8: the binade [4, 8) must be decided exactly.
    RayInput below8 = make_ray({2 + 0x1p-30, 0, -7}, {0, 0, 1});
    below8.t_min = 7;
    const Case cases[] = {
        {make_ray({1.75, 0, -5}, {0, 0, 1}), ring, quad(Gmpq(5), -1, Gmpq(3, 16))},
        {make_ray({-5, 1, 0.5}, {1, 0, 0}), ring, quad(Gmpq(5), -1, Gmpq(3))},
        {below8, torus({0, 0, 0}, {0, 0, 1}, 2, 1), quad(Gmpq(7), 1, Gmpq(1) - pow2(-60))},
        {make_ray({1.75 * 0x1p-100, 0, -5 * 0x1p-100}, {0, 0, 1}),
         torus({0, 0, 0}, {0, 0, 1}, 2 * 0x1p-100, 0.5 * 0x1p-100),
         quad(Gmpq(5) * pow2(-100), -1, Gmpq(3, 16) * pow2(-200))},
        {make_ray({-5, 0, 0}, {3, 0, 0}), ring, ExactRoot(Gmpq(5, 6))},
    };
    for (const Case& c : cases) {
        const TorusAnswer a = o::solve_torus(c.ray, c.shape, f64);
        REQUIRE(a.verdict == CurvedVerdict::hit);
        REQUIRE(compare(a.t, c.root) == 0);
        for (Precision p : {f64, f32}) {
            const double y = p == f64 ? o::to_double(c.root) : double(o::to_float(c.root));
            CHECK((p == f64 ? o::to_double(a.t) : double(o::to_float(a.t))) == y);
            const double ulp_y =
                p == f64 ? std::nextafter(y, inf) - y : double(std::nextafter(float(y), 1e30f) - float(y));
            for (double cand :
                 {y, std::nextafter(y, -inf), std::nextafter(y, inf), y + 3 * ulp_y, y - 1000 * ulp_y, 0.0}) {
                const double want = o::ulp_error(c.root, cand, p);
                const o::UlpBounds b = o::ulp_error_bounds(a.t, cand, p);
                INFO(o::describe(a.t) << " candidate " << cand << " want " << want << " got [" << b.lower << ", "
                                      << b.value << ", " << b.upper << "]");
                CHECK(b.lower <= b.value);
                CHECK(b.value <= b.upper);
                CHECK(b.lower <= want * (1 + 0x1p-50));
                CHECK(b.upper >= want * (1 - 0x1p-50));
                CHECK(std::abs(b.value - want) <= 0x1p-100 + 0x1p-50 * want);
                CHECK(b.upper - b.lower <= 0x1p-150 + 0x1p-50 * b.upper);
                CHECK(o::ulp_error(a.t, cand, p) == b.value);
                // within() against the exact error in absolute terms.
                const double abs_err = std::abs(cand - y);
                CHECK(o::within(a.t, cand, abs_err + 2 * ulp_y));
            }
        }
    }
    // An exact root: the error of the root itself is exactly 0.
    const TorusAnswer a = o::solve_torus(make_ray({-5, 0, 0}, {1, 0, 0}), ring, f64);
    const o::UlpBounds b = o::ulp_error_bounds(a.t, 2.5, f64);
    CHECK(b.lower == 0);
    CHECK(b.value == 0);
    CHECK(b.upper == 0);
    CHECK(o::ulp_error(a.t, std::nextafter(2.5, 3.0), f64) == 1.0);
    CHECK(o::ulp_error(a.t, inf, f64) == inf);
    CHECK_FALSE(o::within(a.t, 2.375, std::nextafter(0.125, 0.0)));
    CHECK(o::within(a.t, 2.375, 0.125));
}

// ---- reference checks on random cases ------------------------------------------------------------

namespace {

double pick(Rng& rng, bool grid, double lo, double hi)
{
    if (grid) return std::ldexp(double(rng.integer(int(lo * 4), int(hi * 4))), -2); // quarters
    return rng.uniform(lo, hi);
}

struct RandomCase {
    RayInput ray;
    TorusInput shape;
};

RandomCase random_case(Rng& rng, bool grid)
{
    const Point3 c = {pick(rng, grid, -2, 2), pick(rng, grid, -2, 2), pick(rng, grid, -2, 2)};
    Point3 axis = {pick(rng, grid, -1, 1), pick(rng, grid, -1, 1), pick(rng, grid, -1, 1)};
    if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) axis = {0, 0, 1};
    const double major = pick(rng, grid, 0.5, 2);
    double minor = major * pick(rng, grid, 0.25, 1.25);
    if (!(minor > 0)) minor = 0.25;
    const Point3 e = {pick(rng, grid, -6, 6), pick(rng, grid, -6, 6), pick(rng, grid, -6, 6)};
    const double spread = major + minor;
    const Point3 target = {c[0] + pick(rng, grid, -spread, spread), c[1] + pick(rng, grid, -spread, spread),
                           c[2] + pick(rng, grid, -spread, spread)};
    Point3 d = {target[0] - e[0], target[1] - e[1], target[2] - e[2]};
    if (grid && rng.integer(0, 3) == 0) {
        d = {0, 0, 0};
        d[static_cast<std::size_t>(rng.integer(0, 2))] = rng.integer(0, 1) ? 1 : -1;
    }
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) d = {1, 0, 0};
    return {make_ray(e, d), torus(c, axis, major, minor)};
}

// Brute force: sample the definition on (0, T] (T past the bounding ball); wherever two
// consecutive certain samples differ in sign, one of the oracle's odd-multiplicity roots must lie
// between them (so no root is missed before the reported first root, and none is invented
// where the sign is constant). Returns the number of sign changes seen.
int sample_check(const RandomCase& k, const std::vector<RootEnclosure>& roots, int n)
{
    const RayInput& r = k.ray;
    double dist2 = 0, dd = 0;
    for (int i = 0; i < 3; ++i) {
        dist2 += (k.shape.center[i] - r.origin[i]) * (k.shape.center[i] - r.origin[i]);
        dd += r.direction[i] * r.direction[i];
    }
    const double T = 1.01 * (std::sqrt(dist2) + k.shape.major + k.shape.minor) / std::sqrt(dd) + 1;
    int changes = 0, prev_sign = 0;
    Gmpq prev_t(0);
    for (int j = 1; j <= n; ++j) {
        const Gmpq t(T * j / n);
        const int s = definition_sign(r, k.shape, t, 256);
        if (s == 2) continue;
        if (prev_sign != 0 && s != prev_sign) {
            ++changes;
            bool found = false;
            for (const RootEnclosure& root : roots)
                if (root.multiplicity() % 2 == 1 && root.upper() >= prev_t && root.lower() <= t) found = true;
            INFO("sign change in [" << CGAL::to_double(prev_t) << ", " << CGAL::to_double(t) << "]");
            CHECK(found);
        }
        if (s != 0) {
            prev_sign = s;
            prev_t = t;
        }
    }
    return changes;
}

} // namespace

// Exact tangencies at irrational points: lines in the plane h = r (the top of the tube), where
// g = (ρ² - R²)²·(a·a) is a square, and rays parallel to the axis at ρ = R ± r.
RandomCase tangent_case(Rng& rng)
{
    const Point3 c = {pick(rng, true, -2, 2), pick(rng, true, -2, 2), pick(rng, true, -2, 2)};
    const double major = pick(rng, true, 0.5, 2), minor = major * 0.5;
    const double axis_len = std::ldexp(1.0, rng.integer(-3, 3));
    if (rng.integer(0, 1) == 0) {
        const double z = c[2] + (rng.integer(0, 1) ? minor : -minor);
        const Point3 e = {c[0] + rng.uniform(-5, 5), c[1] + rng.uniform(-5, 5), z};
        // Through a point inside the top circle: the line crosses it (double roots of g).
        const Point3 target = {c[0] + 0.7 * major * rng.uniform(-1, 1), c[1] + 0.7 * major * rng.uniform(-1, 1), z};
        return {make_ray(e, {target[0] - e[0], target[1] - e[1], 0}), torus(c, {0, 0, axis_len}, major, minor)};
    }
    const double rho = rng.integer(0, 1) ? major + minor : major - minor;
    // A point at distance ρ from the axis, exactly: offset along x or y.
    const Point3 e = rng.integer(0, 1) ? Point3{c[0] + rho, c[1], c[2] - 5} : Point3{c[0], c[1] - rho, c[2] - 5};
    return {make_ray(e, {0, 0, rng.integer(0, 1) ? 1.0 : 0.75}), torus(c, {0, 0, -axis_len}, major, minor)};
}

TEST_CASE("reference checks: Sturm count = isolated roots, certificates, brute-force MPFR sampling", "[torus]")
{
    Rng rng(seed(53));
    int hits = 0, changes = 0, tangents = 0;
    for (int i = 0; i < 160; ++i) {
        const RandomCase k = random_case(rng, i % 2 == 1);
        INFO("case " << i);
        const std::vector<RootEnclosure> roots = check_all(k.ray, k.shape);
        hits += !roots.empty();
        for (const RootEnclosure& r : roots) tangents += r.multiplicity() % 2 == 0;
        changes += sample_check(k, roots, 300);
    }
    for (int i = 0; i < 60; ++i) {
        const RandomCase k = tangent_case(rng);
        INFO("tangent case " << i);
        const std::vector<RootEnclosure> roots = check_all(k.ray, k.shape);
        REQUIRE(!roots.empty());
        hits += 1;
        for (const RootEnclosure& r : roots) {
            CHECK(r.multiplicity() == 2);
            tangents += 1;
        }
        CHECK(sample_check(k, roots, 200) == 0); // g >= 0 along the whole line
    }
    CHECK(hits > 120);
    CHECK(changes > 100);
    CHECK(tangents >= 60);
    std::printf("  torus reference checks: %d hits, %d sampled sign changes, %d tangent roots\n", hits, changes,
                tangents);
}

// ---- timing (hidden) ------------------------------------------------------------------------------

TEST_CASE("torus oracle timing", "[.timing][torus]")
{
    using Clock = std::chrono::steady_clock;
    Rng rng(seed(59));
    std::vector<RandomCase> cases;
    for (int i = 0; i < 4000; ++i) cases.push_back(random_case(rng, false));
    auto run = [&](const char* name, auto&& f) {
        int hits = 0;
        const auto start = Clock::now();
        const std::clock_t cpu0 = std::clock();
        for (const RandomCase& k : cases) hits += f(k);
        const double cpu = 1e6 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / double(cases.size());
        const double us =
            std::chrono::duration<double, std::micro>(Clock::now() - start).count() / double(cases.size());
        std::printf("  %-22s %6zu cases %6d hits  %8.2f us/case wall  %8.2f us/case CPU  (%.0f cases/s CPU)\n", name,
                    cases.size(), hits, us, cpu, 1e6 / cpu);
    };
    run("classify_torus",
        [](const RandomCase& k) { return o::classify_torus(k.ray, k.shape, f64) == CurvedVerdict::hit; });
    run("solve_torus",
        [](const RandomCase& k) { return o::solve_torus(k.ray, k.shape, f64).verdict == CurvedVerdict::hit; });
    run("solve_torus+ulp", [](const RandomCase& k) {
        const TorusAnswer a = o::solve_torus(k.ray, k.shape, f64);
        if (a.verdict != CurvedVerdict::hit) return false;
        return o::ulp_error(a.t, o::to_double(a.t), f64) <= 0.5;
    });
    run("torus_roots (all)", [](const RandomCase& k) { return !o::torus_roots(k.ray, k.shape, f64).empty(); });
}
