// conformance/oracle/tests/test_roots.cpp — ExactRoot: compare, within, rounding, ulp_error.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "oracle_test_util.hpp"

using namespace oracle_test;
using rayproof::oracle::compare;
using rayproof::oracle::solve;
using rayproof::oracle::to_double;
using rayproof::oracle::to_float;
using rayproof::oracle::ulp_error;
using rayproof::oracle::within;
using CGAL::Gmpq;

namespace {

Gmpq pow2(int k) // exact for every k (2^-1075 is not a double)
{
    Gmpq q(1);
    if (k >= 0) mpq_mul_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(k));
    else mpq_div_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(-k));
    return q;
}
const ExactRoot five_minus_sqrt2 = ExactRoot::quadratic(Gmpq(5), -1, Gmpq(2));
constexpr double y52 = 0x1.cafb0ccc0621ap+1; // 5 - sqrt 2 correctly rounded to double

} // namespace

TEST_CASE("perfect squares fold into rationals", "[roots]")
{
    const ExactRoot r = ExactRoot::quadratic(Gmpq(1), 1, Gmpq(9, 4));
    CHECK(r.is_rational());
    CHECK(compare(r, 2.5) == 0);
    CHECK(ExactRoot::quadratic(Gmpq(1), -1, Gmpq(0)).is_rational());
    CHECK_FALSE(five_minus_sqrt2.is_rational());
    CHECK(five_minus_sqrt2.lower() <= y52);
    CHECK(five_minus_sqrt2.upper() >= down(y52));
    CHECK_THROWS(ExactRoot::quadratic(Gmpq(1), 1, Gmpq(-1)));
}

TEST_CASE("compare of an irrational root against rationals on both sides", "[roots]")
{
    CHECK(compare(five_minus_sqrt2, y52) < 0); // 3.58578643762690495119... < y52
    CHECK(compare(five_minus_sqrt2, down(y52)) > 0);
    // Rationals far closer than a double ULP u = 2^-51: 5 - sqrt 2 = y52 - 0.28231...u.
    const Gmpq lo = Gmpq(y52) - Gmpq(2824, 10000) * pow2(-51);
    const Gmpq hi = Gmpq(y52) - Gmpq(2823, 10000) * pow2(-51);
    CHECK(compare(five_minus_sqrt2, ExactRoot(lo)) > 0);
    CHECK(compare(five_minus_sqrt2, ExactRoot(hi)) < 0);
    CHECK(compare(five_minus_sqrt2, five_minus_sqrt2) == 0);
    // Irrational against irrational: 5 - sqrt 2 (3.5858) vs 2 + sqrt(2.5) (3.5811) vs 3 + sqrt(0.343) (3.5857).
    CHECK(compare(five_minus_sqrt2, ExactRoot::quadratic(Gmpq(2), 1, Gmpq(5, 2))) > 0);
    CHECK(compare(five_minus_sqrt2, ExactRoot::quadratic(Gmpq(3), 1, Gmpq(343, 1000))) > 0);
    CHECK(compare(ExactRoot::quadratic(Gmpq(3), 1, Gmpq(3434, 10000)), five_minus_sqrt2) > 0);
    // 1 + sqrt 8 and 1 + sqrt 8.0000001: the radicands differ by 1e-7.
    CHECK(compare(ExactRoot::quadratic(Gmpq(1), 1, Gmpq(8)), ExactRoot::quadratic(Gmpq(1), 1, Gmpq(80000001, 10000000))) < 0);
    // sqrt 2 - sqrt 3 < 0 < sqrt 3 - sqrt 2, via two different radicands.
    CHECK(compare(ExactRoot::quadratic(Gmpq(0), 1, Gmpq(2)), ExactRoot::quadratic(Gmpq(0), 1, Gmpq(3))) < 0);
    CHECK(compare(ExactRoot::quadratic(Gmpq(1), 1, Gmpq(2)), ExactRoot::quadratic(Gmpq(0), 1, Gmpq(3))) > 0);
}

TEST_CASE("compare of two different spheres' roots, including an exact tie", "[roots]")
{
    const auto root = [](const SphereInput& in) { return solve(in, Precision::float64).root; };
    // Unit sphere at 0 and the radius-2 sphere at (0,0,1) are tangent at (0,0,-1): both first
    // roots are exactly 4 from (0,0,-5) along +z.
    const ExactRoot a = root(make_input({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1));
    const ExactRoot b = root(make_input({0, 0, -5}, {0, 0, 1}, {0, 0, 1}, 2));
    CHECK(compare(a, b) == 0);
    // Irrational tie: mirrored spheres give the same 5 - sqrt 2; a direction scaled by 2 halves it.
    const ExactRoot c = root(make_input({0, 0, 0}, {0, 0, 1}, {1, 1, 5}, 2));
    const ExactRoot d = root(make_input({0, 0, 0}, {0, 0, 1}, {-1, -1, 5}, 2));
    const ExactRoot e = root(make_input({0, 0, 0}, {0, 0, 2}, {1, 1, 5}, 2));
    CHECK(compare(c, d) == 0);
    CHECK(compare(e, c) < 0);
    CHECK(compare(e, ExactRoot::quadratic(Gmpq(5, 2), -1, Gmpq(1, 2))) == 0);
    CHECK(compare(c, a) < 0); // 3.58 < 4
}

TEST_CASE("correct rounding, the Gmpq::to_double truncation trap", "[roots]")
{
    // Roots 5/3 and 7/3 of (3t - 6)^2 = 1; 5/3 = 1.1010...b rounds up, truncation rounds down.
    const auto a = solve(make_input({0, 0, -6}, {0, 0, 3}, {0, 0, 0}, 1), Precision::float64);
    REQUIRE(a.verdict == Verdict::hit_near);
    REQUIRE(compare(a.root, ExactRoot(Gmpq(5, 3))) == 0);
    const double rounded = 5.0 / 3.0; // IEEE division is correctly rounded
    CHECK(to_double(a.root) == rounded);
    CHECK(a.root.rational_part().to_double() == down(rounded)); // the trap: mpq_get_d truncates
    CHECK(to_float(a.root) == 5.0f / 3.0f);
    CHECK(ulp_error(a.root, rounded, Precision::float64) == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(ulp_error(a.root, down(rounded), Precision::float64) == Approx(2.0 / 3.0).epsilon(1e-15));
    CHECK(ulp_error(a.root, double(5.0f / 3.0f), Precision::float32) < 0.5);
}

TEST_CASE("to_double and to_float: ties to even, overflow, subnormals", "[roots]")
{
    CHECK(to_double(ExactRoot(Gmpq(1) + pow2(-53))) == 1.0);                    // tie, 1 is even
    CHECK(to_double(ExactRoot(Gmpq(1) + Gmpq(3) * pow2(-53))) == 1 + 0x1p-51);  // tie, up to even
    CHECK(to_double(ExactRoot(-(Gmpq(1) + Gmpq(3) * pow2(-53)))) == -(1 + 0x1p-51));
    const Gmpq max(std::numeric_limits<double>::max());
    CHECK(to_double(ExactRoot(max + pow2(969))) == std::numeric_limits<double>::max());
    CHECK(to_double(ExactRoot(max + pow2(970))) == inf); // the tie at 2^1024 - 2^970 overflows
    CHECK(to_double(ExactRoot(-(max + pow2(970)))) == -inf);
    CHECK(to_double(ExactRoot(Gmpq(3) * pow2(-1076))) == std::numeric_limits<double>::denorm_min());
    CHECK(to_double(ExactRoot(pow2(-1075))) == 0.0); // tie between 0 and denorm_min
    CHECK(to_double(ExactRoot(Gmpq(3) * pow2(-1075))) == 2 * std::numeric_limits<double>::denorm_min());
    CHECK(to_double(five_minus_sqrt2) == y52);
    CHECK(to_float(five_minus_sqrt2) == 0x1.cafb0cp+1f);
    CHECK(to_float(ExactRoot(Gmpq(1) + pow2(-24))) == 1.0f);
    const Gmpq fmax(static_cast<double>(std::numeric_limits<float>::max()));
    CHECK(to_float(ExactRoot(fmax + pow2(102))) == std::numeric_limits<float>::max());
    CHECK(std::isinf(to_float(ExactRoot(fmax + pow2(103)))));
    CHECK(to_float(ExactRoot(Gmpq(3) * pow2(-151))) == std::numeric_limits<float>::denorm_min());
    // Irrational just below a power of two: 4 - 2^-100.5.
    CHECK(to_double(ExactRoot::quadratic(Gmpq(4), -1, pow2(-201))) == 4.0);
}

TEST_CASE("ulp_error: irrational root vs its correctly rounded double and neighbours", "[roots]")
{
    // Reference values (80-digit decimal arithmetic): |y - (5 - sqrt 2)| / 2^-51.
    CHECK(ulp_error(five_minus_sqrt2, y52, Precision::float64) == Approx(0.28231190717926087).epsilon(1e-15));
    CHECK(ulp_error(five_minus_sqrt2, down(y52), Precision::float64) == Approx(0.71768809282073913).epsilon(1e-15));
    CHECK(ulp_error(five_minus_sqrt2, up(y52), Precision::float64) == Approx(1.2823119071792609).epsilon(1e-15));
    // Float: ulp 2^-22.
    const float yf = 0x1.cafb0cp+1f;
    CHECK(ulp_error(five_minus_sqrt2, yf, Precision::float32) == Approx(0.39848427794443088).epsilon(1e-15));
    CHECK(ulp_error(five_minus_sqrt2, std::nextafter(yf, 0.0f), Precision::float32) ==
          Approx(1.3984842779444309).epsilon(1e-15));
    CHECK(ulp_error(five_minus_sqrt2, std::nextafter(yf, 9.0f), Precision::float32) ==
          Approx(0.60151572205556912).epsilon(1e-15));
}

TEST_CASE("ulp_error: exact roots, powers of two, subnormals, zero", "[roots]")
{
    const ExactRoot four(4.0);
    CHECK(ulp_error(four, 4.0, Precision::float64) == 0.0);
    CHECK(ulp_error(four, down(4.0), Precision::float64) == 0.5); // ulp(4) = 2^-50
    CHECK(ulp_error(four, up(4.0), Precision::float64) == 1.0);
    CHECK(ulp_error(four, std::nextafter(4.0f, 0.0f), Precision::float32) == 0.5);
    CHECK(ulp_error(four, 5.0, Precision::float32) == 0x1p21);
    const double dmin = std::numeric_limits<double>::denorm_min();
    CHECK(ulp_error(ExactRoot(3 * dmin), 4 * dmin, Precision::float64) == 1.0);
    CHECK(ulp_error(ExactRoot(0.0), dmin, Precision::float64) == 1.0);
    CHECK(ulp_error(ExactRoot(0.0), double(std::numeric_limits<float>::denorm_min()), Precision::float32) == 1.0);
    CHECK(ulp_error(ExactRoot(0.0), 0.0, Precision::float32) == 0.0);
    // Smallest normal: its ulp is the subnormal spacing.
    const double nmin = std::numeric_limits<double>::min();
    CHECK(ulp_error(ExactRoot(nmin), nmin + dmin, Precision::float64) == 1.0);
    CHECK(ulp_error(ExactRoot(nmin), nmin - dmin, Precision::float64) == 1.0);
    // Irrational roots straddling 4: binade decided exactly.
    const ExactRoot below = ExactRoot::quadratic(Gmpq(4), -1, pow2(-201)); // 4 - 2^-100.5
    const ExactRoot above = ExactRoot::quadratic(Gmpq(4), 1, pow2(-201));  // 4 + 2^-100.5
    CHECK(ulp_error(below, 4.0, Precision::float64) == Approx(std::pow(2.0, -49.5)).epsilon(1e-15));
    CHECK(ulp_error(above, 4.0, Precision::float64) == Approx(std::pow(2.0, -50.5)).epsilon(1e-15));
    CHECK(ulp_error(below, 4.0, Precision::float64) > 0.0);
    // Huge error overflows to +inf; non-finite candidates are infinitely wrong.
    CHECK(ulp_error(ExactRoot(0.0), 1e300, Precision::float64) == inf);
    CHECK(ulp_error(four, qnan, Precision::float64) == inf);
    CHECK(ulp_error(four, inf, Precision::float64) == inf);
}

TEST_CASE("within is exact", "[roots]")
{
    const ExactRoot four(4.0);
    CHECK(within(four, 4.0, 0.0));
    CHECK_FALSE(within(four, up(4.0), 0.0));
    CHECK(within(four, up(4.0), 0x1p-50));
    CHECK_FALSE(within(four, up(4.0), down(0x1p-50)));
    CHECK(within(four, 1e300, inf));
    CHECK_FALSE(within(four, qnan, inf));
    CHECK_FALSE(within(four, 4.0, qnan));
    CHECK_FALSE(within(four, 4.0, -1.0));
    CHECK_FALSE(within(four, inf, 1e300));
    // 5 - sqrt 2 is 0.28231190717926087 ULP (2^-51) below y52.
    CHECK(within(five_minus_sqrt2, y52, 0.2824 * 0x1p-51));
    CHECK_FALSE(within(five_minus_sqrt2, y52, 0.2823 * 0x1p-51));
    CHECK(within(five_minus_sqrt2, down(y52), 0.7177 * 0x1p-51));
    CHECK_FALSE(within(five_minus_sqrt2, down(y52), 0.7176 * 0x1p-51));
}

TEST_CASE("describe shows the exact form and a long approximation", "[roots]")
{
    const std::string text = rayproof::oracle::describe(five_minus_sqrt2);
    CHECK(text.find("5 - sqrt(2)") != std::string::npos);
    CHECK(text.find("3.58578643762690495119831127579") != std::string::npos);
    CHECK(rayproof::oracle::describe(ExactRoot(Gmpq(5, 3))).find("5/3") != std::string::npos);
}
