// lib/tests/test_quadric_dop.cpp — the error bounds of detail/difference_of_products.hpp, checked
// exactly (ExactFloat) on random and adversarial (cancelling) inputs: Kahan's FMA algorithm, Dot2
// on Dekker's TwoProduct, the float path through double, and the dispatching function.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include <rayproof/detail/difference_of_products.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/detail/float_bounds.hpp>

#include "test_quadric_support.hpp"

using namespace rayproof_quadric_test;
namespace rd = rayproof::detail;

namespace {

struct Quad {
    double a, b, c, d;
};

/// A random double with significand uniform in [1, 2), exponent in [lo, hi], random sign.
double random_double(Rng& rng, int lo, int hi)
{
    const double m = 1.0 + rng.uniform();
    const double sign = rng.coin() ? -1.0 : 1.0;
    return sign * std::ldexp(m, rng.integer(lo, hi));
}

/// Inputs of one of several families: independent random values; c·d within a few ULP of a·b
/// (heavy cancellation); discriminant-like B² - A·C with C ≈ B²/A; exactly equal products;
/// products whose low parts (rounding errors) decide the result. Exponents are chosen so that
/// every product stays inside [2^-800, 2^800] (the bound's range conditions, see the header).
template <class T>
Quad random_quad(Rng& rng)
{
    const int e = std::is_same_v<T, float> ? 30 : 380;
    const auto next = [](T x, int k) {
        for (; k > 0; --k) x = std::nextafter(x, std::numeric_limits<T>::infinity());
        for (; k < 0; ++k) x = std::nextafter(x, -std::numeric_limits<T>::infinity());
        return x;
    };
    const auto r = [&](int lo, int hi) { return narrowed<T>(random_double(rng, lo, hi)); };
    // Every T value is materialised before it is widened into the Quad (GCC 12 SLP would otherwise
    // pass the unrounded double: the reference would judge other inputs than the algorithm got).
    const auto quad = [](T a, T b, T c, T d) {
        RAYPROOF_FP_BARRIER(a);
        RAYPROOF_FP_BARRIER(b);
        RAYPROOF_FP_BARRIER(c);
        RAYPROOF_FP_BARRIER(d);
        return Quad{double(a), double(b), double(c), double(d)};
    };
    switch (rng.below(5)) {
    case 0: {
        const T a = r(-e, e), b = r(-e, e), c = r(-e, e), d = r(-e, e);
        return quad(a, b, c, d);
    }
    case 1: { // c·d ≈ a·b
        const T a = r(-e, e), b = r(-e, e);
        const T scale = narrowed<T>(rng.uniform(0.5, 2.0));
        const T c = next(a * scale, rng.integer(-3, 3));
        const T d = next((a * b) / c, rng.integer(-4, 4));
        return quad(a, b, c, d);
    }
    case 2: { // discriminant B² - A·C with C ≈ B²/A
        const T bb = r(-e / 2, e / 2), aa = r(-e / 2, e / 2);
        const T cc = next((bb * bb) / aa, rng.integer(-4, 4));
        return quad(bb, bb, aa, cc);
    }
    case 3: { // exactly equal products: a·b == (2a)·(b/2) or a·b == b·a
        const T a = r(-e, e), b = r(-e, e);
        if (rng.coin()) return quad(a, b, b, a);
        return quad(a, b, a * T(2), b / T(2));
    }
    default: { // near-ties: a = 1 + k·2^-m style significands, so the low parts matter
        const int m = std::numeric_limits<T>::digits;
        const T a = T(1) + std::ldexp(T(rng.integer(1, 7)), -m / 2);
        const T b = T(1) + std::ldexp(T(rng.integer(1, 7)), -m / 2 - 1);
        const T c = T(1) + std::ldexp(T(rng.integer(1, 7)), -m / 2);
        const T d = next((a * b) / c, rng.integer(-2, 2));
        const T s = std::ldexp(T(1), rng.integer(-e / 2, e / 2));
        return quad(a * s, b, c * s, d);
    }
    }
}

X exact_dop(const Quad& q) { return X(q.a) * X(q.b) - X(q.c) * X(q.d); }

/// |r - x| <= bound, decided exactly.
bool within(double r, const X& x, const X& bound) { return (bound - xabs(X(r) - x)).sign() >= 0; }

/// floor(log2 |x|) for a non-zero exact x, decided exactly.
int exact_exponent(const X& x)
{
    const X ax = xabs(x);
    int k = 0;
    std::frexp(ax.approx(), &k); // |approx| in [2^(k-1), 2^k), approx within 3u of x
    int e = k - 1;
    while ((ax - X(std::ldexp(1.0, e))).sign() < 0) --e;
    while ((ax - X(std::ldexp(1.0, e + 1))).sign() >= 0) ++e;
    return e;
}

/// A double >= γ_2² of T (upward-rounded: gamma() itself is rounded).
template <class T>
double gamma2_squared_up()
{
    const double g = rd::next_up(double(rd::gamma<T>(2)));
    return rd::next_up(rd::next_up(g * g));
}

constexpr int n_cases = 20000;

} // namespace

TEST_CASE("difference of products: Dot2 (double) within u|x| + gamma_2^2 (|ab| + |cd|)", "[quadric][dop]")
{
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 401);
    const X u(std::ldexp(1.0, -53)), g2(gamma2_squared_up<double>());
    for (int i = 0; i < n_cases; ++i) {
        const Quad q = random_quad<double>(rng);
        const double r = rd::difference_of_products_dot2(q.a, q.b, q.c, q.d);
        const X x = exact_dop(q);
        const X bound = u * xabs(x) + g2 * (xabs(X(q.a) * X(q.b)) + xabs(X(q.c) * X(q.d)));
        INFO("a=" << q.a << " b=" << q.b << " c=" << q.c << " d=" << q.d << " r=" << r << " x~" << x.approx());
        REQUIRE(within(r, x, bound));
        if (x.sign() == 0) REQUIRE(r == 0.0); // exactly equal products give exactly 0
    }
}

TEST_CASE("difference of products: Kahan with std::fma within 2u|x| and 1.5 ulp(x)", "[quadric][dop]")
{
    // std::fma is exact (correctly rounded) on every platform — a library call without hardware
    // FMA, so this checks the algorithm even where difference_of_products does not select it.
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 402);
    const X two_u(std::ldexp(1.0, -52));
    for (int i = 0; i < n_cases; ++i) {
        const Quad q = random_quad<double>(rng);
        const double r = rd::difference_of_products_kahan(q.a, q.b, q.c, q.d);
        const X x = exact_dop(q);
        INFO("a=" << q.a << " b=" << q.b << " c=" << q.c << " d=" << q.d << " r=" << r << " x~" << x.approx());
        if (x.sign() == 0) {
            REQUIRE(r == 0.0);
            continue;
        }
        REQUIRE(within(r, x, two_u * xabs(x)));
        const int e = exact_exponent(x);
        REQUIRE(within(r, x, X(1.5) * X(std::ldexp(1.0, e - 52)))); // 1.5 ulp(x), x normal here
    }
}

TEST_CASE("difference of products: float through double within (u_f + u_d(1 + u_f))|x|", "[quadric][dop]")
{
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 403);
    const X rel = X(std::ldexp(1.0, -24)) + X(std::ldexp(1.0, -53)) + X(std::ldexp(1.0, -77));
    const X sub(std::ldexp(1.0, -150)); // half the smallest float subnormal
    std::uint64_t worst_half_ulps = 0;
    for (int i = 0; i < n_cases; ++i) {
        const Quad q = random_quad<float>(rng);
        const float r = rd::difference_of_products(float(q.a), float(q.b), float(q.c), float(q.d));
        const X x = exact_dop(q);
        INFO("a=" << q.a << " b=" << q.b << " c=" << q.c << " d=" << q.d << " r=" << r << " x~" << x.approx());
        REQUIRE(within(double(r), x, rel * xabs(x) + sub));
        if (x.sign() == 0) REQUIRE(r == 0.0f);
        // The float result is the correctly rounded value except at double-rounding ties.
        const float rounded = static_cast<float>(x.approx());
        worst_half_ulps = std::max(worst_half_ulps, ulp_distance(r, rounded));
    }
    CHECK(worst_half_ulps <= 1);
}

TEST_CASE("difference of products: Kahan in float within 2u|x|", "[quadric][dop]")
{
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 404);
    const X two_u(std::ldexp(1.0, -23));
    for (int i = 0; i < n_cases; ++i) {
        const Quad q = random_quad<float>(rng);
        const float r = rd::difference_of_products_kahan(float(q.a), float(q.b), float(q.c), float(q.d));
        const X x = exact_dop(q);
        INFO("a=" << q.a << " b=" << q.b << " c=" << q.c << " d=" << q.d << " r=" << r);
        const int e = x.sign() == 0 ? 0 : exact_exponent(x);
        if (x.sign() == 0 || e < -126) continue; // the bound excludes underflow
        REQUIRE(within(double(r), x, two_u * xabs(x)));
    }
}

TEST_CASE("difference of products: the dispatcher picks the documented algorithm", "[quadric][dop]")
{
    Rng rng(test_seed(), 405);
    for (int i = 0; i < 1000; ++i) {
        const Quad q = random_quad<double>(rng);
        const double r = rd::difference_of_products(q.a, q.b, q.c, q.d);
#if defined(FP_FAST_FMA) || defined(__FMA__)
        REQUIRE(r == rd::difference_of_products_kahan(q.a, q.b, q.c, q.d));
#else
        REQUIRE(r == rd::difference_of_products_dot2(q.a, q.b, q.c, q.d));
#endif
    }
}

TEST_CASE("difference of products: adversarial cases where the plain formula fails", "[quadric][dop]")
{
    // (2^27 + 1)^2 - (2^54 + 2^28) = 1, but fl((2^27 + 1)^2) = 2^54 + 2^28: the plain formula
    // gives 0 (a tangent instead of two roots, as for a far sphere).
    volatile double b = 134217729.0; // volatile: no constant folding
    const double c = 18014398777917440.0; // 2^54 + 2^28
    CHECK(b * b - 1.0 * c == 0.0);
    CHECK(rd::difference_of_products(double(b), double(b), 1.0, c) == 1.0);
    CHECK(rd::difference_of_products_dot2(double(b), double(b), 1.0, c) == 1.0);
    CHECK(rd::difference_of_products_kahan(double(b), double(b), 1.0, c) == 1.0);
    // float: 4097^2 - (2^24 + 2^13) = 1.
    volatile float bf = 4097.0f;
    const float cf = 16785408.0f;
    CHECK(bf * bf - 1.0f * cf == 0.0f);
    CHECK(rd::difference_of_products(float(bf), float(bf), 1.0f, cf) == 1.0f);
    // Error-free transformations themselves.
    const rd::TwoTerm<double> p = rd::two_product_dekker(double(b), double(b));
    CHECK(p.hi == c);
    CHECK(p.lo == 1.0);
    const rd::TwoTerm<double> s = rd::two_sum(1.0, std::ldexp(1.0, -60));
    CHECK(s.hi == 1.0);
    CHECK(s.lo == std::ldexp(1.0, -60));
}

TEST_CASE("difference of products: non-finite inputs give non-finite results", "[quadric][dop]")
{
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(std::isnan(rd::difference_of_products(nan, 1.0, 1.0, 1.0)));
    CHECK_FALSE(std::isfinite(rd::difference_of_products(inf, 1.0, 1.0, 1.0)));
    CHECK_FALSE(std::isfinite(rd::difference_of_products(1e300, 1e300, 1.0, 1.0)));
    const float finf = std::numeric_limits<float>::infinity();
    CHECK_FALSE(std::isfinite(rd::difference_of_products(finf, 1.0f, 1.0f, 1.0f)));
    CHECK(rd::difference_of_products(3e38f, 3e38f, 1.0f, 1.0f) == finf); // beyond float's range
    CHECK(rd::difference_of_products(-3e38f, 3e38f, 1.0f, 1.0f) == -finf);
}
