// lib/tests/test_exact_float.cpp — detail::ExactFloat: exact sums and products of doubles over
// the whole exponent range, signs, zero and negation.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "test_support.hpp"

using rayproof::detail::ExactFloat;
using X = ExactFloat;
using namespace rayproof_test;

namespace {

bool equal(const X& a, const X& b) { return (a - b).sign() == 0; }

// A random double with a mantissa of at most `bits` bits and exponent in [lo, hi], random sign.
double small_double(Rng& rng, int bits, int lo, int hi)
{
    const auto m = static_cast<double>(rng.bits() >> (64 - bits));
    const double v = std::ldexp(m, rng.integer(lo, hi));
    return rng.coin() ? -v : v;
}

// x as an exact sum of two doubles (x has at most 64 significant bits).
X from_long_double(long double x)
{
    const double hi = static_cast<double>(x);
    const double lo = static_cast<double>(x - hi);
    REQUIRE((long double)hi + (long double)lo == x);
    return X(hi) + X(lo);
}

} // namespace

TEST_CASE("ExactFloat: zero and sign", "[exact_float]")
{
    CHECK(X().sign() == 0);
    CHECK(X(0.0).sign() == 0);
    CHECK(X(-0.0).sign() == 0);
    CHECK((-X(0.0)).sign() == 0);
    CHECK((-X(-0.0)).sign() == 0);
    CHECK(X(1.0).sign() == 1);
    CHECK(X(-1.0).sign() == -1);
    CHECK(X(std::numeric_limits<double>::denorm_min()).sign() == 1);
    CHECK(X(-std::numeric_limits<double>::denorm_min()).sign() == -1);
    CHECK(X(std::numeric_limits<double>::max()).sign() == 1);
    CHECK((X(3.0) - X(3.0)).sign() == 0);
    CHECK((X(3.0) + X(-3.0)).sign() == 0);
    CHECK((X(0.0) * X(5.0)).sign() == 0);
    CHECK((X(-5.0) * X(0.0)).sign() == 0);
    CHECK((X(0.0) - X(2.0)).sign() == -1);
    CHECK((X(2.0) - X(0.0)).sign() == 1);
    CHECK(X(0.0).approx() == 0.0);
    // Non-finite inputs are documented as zero.
    CHECK(X(std::numeric_limits<double>::infinity()).sign() == 0);
    CHECK(X(std::numeric_limits<double>::quiet_NaN()).sign() == 0);
}

TEST_CASE("ExactFloat: negation", "[exact_float]")
{
    for (double x : {1.0, -2.5, 1e300, -1e-300, std::numeric_limits<double>::denorm_min(), 0x1p-1022,
                     std::numeric_limits<double>::max()}) {
        INFO(x);
        CHECK((-X(x)).sign() == -X(x).sign());
        CHECK(equal(-X(x), X(-x)));
        CHECK(equal(-(-X(x)), X(x)));
        CHECK((X(x) + (-X(x))).sign() == 0);
        CHECK((-X(x)).approx() == -x);
    }
}

TEST_CASE("ExactFloat: sums across the exponent range are exact", "[exact_float]")
{
    const double big = 1e300, tiny = 1e-300;
    CHECK(equal((X(big) + X(tiny)) - X(big), X(tiny)));
    CHECK(((X(big) + X(tiny)) - X(big)).approx() == tiny);
    CHECK(((X(big) + X(tiny)) - X(big) - X(tiny)).sign() == 0);
    CHECK(((X(big) - X(tiny)) - X(big)).sign() == -1);
    const double dm = std::numeric_limits<double>::denorm_min(), mx = std::numeric_limits<double>::max();
    CHECK(equal((X(mx) + X(dm)) - X(mx), X(dm)));
    CHECK(((X(mx) + X(mx)) - X(mx) - X(mx)).sign() == 0); // 2 max overflows in double, not here
    CHECK((X(1.0) + X(0x1p-60) - X(1.0)).approx() == 0x1p-60);
    // Limb boundaries: exponents at and around multiples of 32.
    for (int e = -1100; e <= 1000; e += 13) {
        const double a = std::ldexp(1.0, e < -1074 ? -1074 : e);
        const double b = std::ldexp(3.0, (e < -1074 ? -1074 : e) / 2);
        INFO(e);
        CHECK(equal(X(a) + X(b) - X(b), X(a)));
        CHECK(equal(X(a) + X(a), X(2 * a)));
    }
}

TEST_CASE("ExactFloat: products are exact including subnormals", "[exact_float]")
{
    const double dm = std::numeric_limits<double>::denorm_min(); // 2^-1074
    // dm^2 = 2^-2148 = (2^-1074)^2: check against products of normal powers of two.
    const X dm2 = X(dm) * X(dm);
    CHECK(dm2.sign() == 1);
    CHECK(equal(dm2 * X(0x1p1000) * X(0x1p1000) * X(0x1p148), X(1.0)));
    CHECK(equal((X(3 * dm) * X(5 * dm)), X(15.0) * dm2));
    CHECK(equal(X(-3 * dm) * X(5 * dm), -(X(15.0) * dm2)));
    // Subnormal times huge.
    CHECK(equal(X(dm) * X(0x1p1023), X(0x1p-51)));
    // (1 + 2^-52)^2 = 1 + 2^-51 + 2^-104: the last term survives.
    const double one_up = 1.0 + 0x1p-52;
    CHECK(equal(X(one_up) * X(one_up) - X(1.0) - X(0x1p-51), X(0x1p-104)));
    // Products of huge values beyond the double range.
    const double mx = std::numeric_limits<double>::max();
    CHECK((X(mx) * X(mx) - X(mx) * X(mx)).sign() == 0);
    CHECK((X(mx) * X(mx) - X(mx)).sign() == 1);
}

TEST_CASE("ExactFloat: sign of a*b - c*d where double rounding gets it wrong", "[exact_float]")
{
    // a b = 1 + 2^-25 + 15 2^-56,  c d = 1 + 2^-25 + 12 2^-56: exact difference 3 2^-56 > 0.
    const double a = 1 + 3 * 0x1p-28, b = 1 + 5 * 0x1p-28;
    const double c = 1 + 0x1p-27, d = 1 + 3 * 0x1p-27;
    const X diff = X(a) * X(b) - X(c) * X(d);
    CHECK(diff.sign() == 1);
    CHECK(equal(diff, X(3 * 0x1p-56)));
    // Double: both products round to 1 + 2^-25 + 2^-52, so the plain difference is 0, and the
    // FMA form (what contraction produces) is -2^-56: the wrong sign.
    volatile double ab = a * b, cd = c * d; // volatile: no contraction in this test
    CHECK(ab - cd == 0.0);
    CHECK(std::fma(a, b, -cd) < 0.0);
    CHECK(std::fma(a, b, -cd) == -0x1p-56);
    // Reversed roles: negative exact sign.
    CHECK((X(c) * X(d) - X(a) * X(b)).sign() == -1);
    // A four-term sum where double evaluation flips the sign: (1e16 + 1) - 1e16 - 0.5 = 0.5.
    CHECK((X(1e16) * X(1.0) + X(1.0) * X(1.0) - X(1e16) * X(1.0) - X(0.5) * X(1.0)).sign() == 1);
    volatile double s = 1e16;
    CHECK(((s + 1.0) - s) - 0.5 < 0.0);
}

TEST_CASE("ExactFloat: agrees with exact long double results on small-exponent inputs",
          "[exact_float]")
{
    // Mantissas of 16 bits and exponents in [-4, 4]: values in [2^-4, 2^20), products span bits
    // 2^-8 .. 2^40 and sums of four stay below 2^42, so the long double result is exact and must
    // equal ExactFloat's bit for bit.
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 8);
    REQUIRE(std::numeric_limits<long double>::digits >= 64);
    int zeros = 0;
    for (int i = 0; i < 20000; ++i) {
        double v[8];
        for (double& x : v) x = small_double(rng, 16, -4, 4);
        if (i % 7 == 0) v[6] = v[0], v[7] = -v[1]; // force some cancellation
        const long double ld = (long double)v[0] * v[1] + (long double)v[2] * v[3] -
                               (long double)v[4] * v[5] + (long double)v[6] * v[7];
        const X ex = X(v[0]) * X(v[1]) + X(v[2]) * X(v[3]) - X(v[4]) * X(v[5]) + X(v[6]) * X(v[7]);
        INFO("case " << i);
        CHECK(ex.sign() == (ld > 0) - (ld < 0));
        CHECK(equal(ex, from_long_double(ld)));
        CHECK(ex.approx() == static_cast<double>(ld));
        zeros += ld == 0;
    }
    CAPTURE(zeros);
    // Products of three factors: values below 2^18 with bits >= 2^-2 give a b c within bits
    // 2^-6 .. 2^54; d^2 lies within 2^-8 .. 2^36: the difference needs at most 62 bits.
    for (int i = 0; i < 5000; ++i) {
        const double a = small_double(rng, 16, -2, 2), b = small_double(rng, 16, -2, 2),
                     c = small_double(rng, 16, -2, 2), d = small_double(rng, 14, -4, 4);
        const long double ld = (long double)a * b * c - (long double)d * d;
        CHECK(equal(X(a) * X(b) * X(c) - X(d) * X(d), from_long_double(ld)));
    }
}
