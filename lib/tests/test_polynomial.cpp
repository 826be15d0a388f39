// lib/tests/test_polynomial.cpp — the real-root finder of detail/polynomial.hpp (Yuksel, HPG
// 2022) and the closed forms of detail/poly_closed_form.hpp: known roots (products of (x - r_i)
// with dyadic r_i, exact in float and double), clusters, double roots, degrees 2..6, interval
// restriction, termination on NaN/Inf/huge coefficients.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <rayproof/detail/poly_closed_form.hpp>
#include <rayproof/detail/polynomial.hpp>

#include "test_support.hpp"

using namespace rayproof_test;
using rayproof::detail::PolyStats;
using rayproof::detail::polynomial_roots;

namespace {

/// Coefficients (increasing degree) of Π (x - r_i), computed in double. With r_i = k/4, |k| <= 8
/// and at most 6 factors every coefficient is an integer multiple of 2^-12 below 2^23 in
/// magnitude: exact in float and double.
template <class T, std::size_t M>
std::array<T, M> from_roots(const std::vector<double>& roots)
{
    std::array<double, M> c{};
    c[0] = 1;
    int deg = 0;
    for (double r : roots) {
        for (int i = deg + 1; i > 0; --i) c[std::size_t(i)] = c[std::size_t(i - 1)] - r * c[std::size_t(i)];
        c[0] = -r * c[0];
        ++deg;
    }
    std::array<T, M> out{};
    for (std::size_t i = 0; i < M; ++i) {
        out[i] = static_cast<T>(c[i]);
        REQUIRE(double(out[i]) == c[i]); // exact
    }
    return out;
}

/// Tolerance for a computed simple root near r: 4 γ_{2N} Σ|c_i||r|^i / |p'(r)| (the backward
/// error of Horner's rule times the condition number) plus 2 ULP.
template <class T, std::size_t M>
double root_tolerance(const std::array<T, M>& c, double r)
{
    double mag = 0, dp = 0;
    for (std::size_t i = M; i-- > 0;) mag = mag * std::abs(r) + std::abs(double(c[i]));
    for (std::size_t i = M; i-- > 1;) dp = dp * r + double(i) * double(c[i]);
    const double g = rayproof::detail::gamma<double>(2 * int(M)) * (double(std::numeric_limits<T>::epsilon()) /
                                                                    std::numeric_limits<double>::epsilon());
    return 4 * g * mag / std::abs(dp) + 2 * double(std::numeric_limits<T>::epsilon()) * std::max(1.0, std::abs(r));
}

template <class T, std::size_t M>
void check_known_roots(const std::vector<double>& roots, T x0, T x1, PolyStats* stats = nullptr)
{
    const auto c = from_roots<T, M>(roots);
    std::vector<double> expected;
    for (double r : roots)
        if (r >= double(x0) && r <= double(x1)) expected.push_back(r);
    std::sort(expected.begin(), expected.end());
    const auto got = polynomial_roots(c, x0, x1, static_cast<const std::array<T, M>*>(nullptr), stats);
    std::string roots_str;
    for (int i = 0; i < got.count; ++i) roots_str += std::to_string(double(got.x[std::size_t(i)])) + " ";
    INFO("degree " << M - 1 << " interval [" << double(x0) << ", " << double(x1) << "] got " << roots_str);
    REQUIRE(got.count == int(expected.size()));
    for (int i = 0; i < got.count; ++i) {
        const T x = got.x[std::size_t(i)];
        CHECK(x >= x0);
        CHECK(x <= x1);
        if (i > 0) CHECK(got.x[std::size_t(i - 1)] <= x);
        CHECK(std::abs(double(x) - expected[std::size_t(i)]) <= root_tolerance(c, expected[std::size_t(i)]));
    }
}

template <class T, std::size_t M>
void random_known_roots(Rng& rng, PolyStats& stats)
{
    // Distinct roots k/4, |k| <= 8, at least 1/2 apart (well separated at degree 6 in float).
    std::vector<double> roots;
    for (int attempts = 0; roots.size() < M - 1; ++attempts) {
        if (attempts == 200) { // greedy placement got stuck: start over
            roots.clear();
            attempts = 0;
        }
        const double r = rng.integer(-8, 8) / 4.0;
        bool ok = true;
        for (double s : roots) ok = ok && std::abs(s - r) >= 0.5;
        if (ok) roots.push_back(r);
    }
    // Whole range, and an interval whose ends lie strictly between the roots.
    check_known_roots<T, M>(roots, T(-4), T(4), &stats);
    const T a = T(rng.integer(-17, 17) / 8.0 + 1.0 / 16), b = T(rng.integer(-17, 17) / 8.0 + 1.0 / 16);
    check_known_roots<T, M>(roots, std::min(a, b), std::max(a, b), &stats);
}

} // namespace

TEMPLATE_TEST_CASE("polynomial: known dyadic roots, degrees 2 to 6", "[polynomial]", float, double)
{
    using T = TestType;
    check_known_roots<T, 3>({-1.5, 0.25}, T(-4), T(4));
    check_known_roots<T, 4>({-1, 0.5, 2}, T(-4), T(4));
    check_known_roots<T, 5>({1, 2, 3, 4}, T(0), T(5));
    check_known_roots<T, 6>({-2, -1, 0, 1, 2}, T(-3), T(3));
    check_known_roots<T, 7>({-1.75, -1, -0.25, 0.5, 1.25, 2}, T(-4), T(4));
    // Exactly representable roots are found exactly when p̂ vanishes there.
    const auto c = from_roots<T, 5>({-2, -1, 1, 2});
    const auto got = polynomial_roots(c, T(-4), T(4));
    REQUIRE(got.count == 4);
    CHECK(got.x[0] == T(-2));
    CHECK(got.x[3] == T(2));
}

TEMPLATE_TEST_CASE("polynomial: random dyadic roots and sub-intervals", "[polynomial]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 41);
    PolyStats stats;
    for (int k = 0; k < 100; ++k) {
        random_known_roots<T, 3>(rng, stats);
        random_known_roots<T, 4>(rng, stats);
        random_known_roots<T, 5>(rng, stats);
        random_known_roots<T, 6>(rng, stats);
        random_known_roots<T, 7>(rng, stats);
    }
    CAPTURE(stats.max_iterations, stats.brackets);
    CHECK(stats.capped == 0);
    CHECK(stats.max_iterations <= rayproof::detail::poly_max_iterations<T>() / 2);
}

TEMPLATE_TEST_CASE("polynomial: never a root outside the interval x0..x1, sorted, terminates", "[polynomial]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 42);
    PolyStats stats;
    for (int k = 0; k < 2000; ++k) {
        std::array<T, 7> c{};
        for (auto& x : c) x = T(rng.uniform(-1, 1) * std::pow(10.0, rng.uniform(-3, 3)));
        const T a = T(rng.uniform(-10, 10)), b = T(rng.uniform(-10, 10));
        const T x0 = std::min(a, b), x1 = std::max(a, b);
        const auto got = polynomial_roots(c, x0, x1, static_cast<const std::array<T, 7>*>(nullptr), &stats);
        REQUIRE(got.count <= 6);
        for (int i = 0; i < got.count; ++i) {
            CHECK(got.x[std::size_t(i)] >= x0);
            CHECK(got.x[std::size_t(i)] <= x1);
            if (i > 0) CHECK(got.x[std::size_t(i - 1)] <= got.x[std::size_t(i)]);
        }
        // Every reported simple root is a sign change or a pseudo-root of p̂.
    }
    CAPTURE(stats.max_iterations);
    CHECK(stats.capped == 0);
}

TEMPLATE_TEST_CASE("polynomial: clustered roots", "[polynomial]", float, double)
{
    using T = TestType;
    // (x - 1)(x - 1 - 2^-k)(x + 1/2): two roots 2^-k apart. Resolved when the dip between them,
    // 2^(-2k-2)·1.5, exceeds the evaluation error (double: k = 20; float: not) — otherwise
    // reported as a double root at the critical point. Either way two values near 1.
    for (int k : {6, 12, 20}) {
        const double eps = std::ldexp(1.0, -k);
        const double r2 = 1 + eps;
        // Coefficients of (x^2 - (2 + eps) x + (1 + eps))(x + 1/2), exact in double.
        const std::array<double, 4> cd{0.5 * (1 + eps), (1 + eps) - 0.5 * (2 + eps), 0.5 - (2 + eps), 1};
        std::array<T, 4> c{};
        for (std::size_t i = 0; i < 4; ++i) c[i] = T(cd[i]);
        const auto got = polynomial_roots(c, T(-4), T(4));
        CAPTURE(k, got.count);
        REQUIRE(got.count == 3);
        CHECK(got.x[0] == Approx(-0.5).margin(1e-6));
        const double tol = std::sqrt(double(std::numeric_limits<T>::epsilon())) * 4;
        CHECK(double(got.x[1]) >= 1 - tol);
        CHECK(double(got.x[2]) <= r2 + tol);
        if (std::is_same_v<T, double> || k <= 6) { // resolvable: two distinct simple roots
            CHECK(got.x[1] < got.x[2]);
            CHECK(std::abs(double(got.x[1]) - 1) <= eps / 8);
            CHECK(std::abs(double(got.x[2]) - r2) <= eps / 8);
        }
    }
}

TEMPLATE_TEST_CASE("polynomial: double and triple roots", "[polynomial]", float, double)
{
    using T = TestType;
    const double tol = std::sqrt(double(std::numeric_limits<T>::epsilon())) * 8;
    {
        // (x - 1/2)^2 (x + 1/4)(x - 3/2): the double root is reported twice.
        const auto c = from_roots<T, 5>({0.5, 0.5, -0.25, 1.5});
        const auto got = polynomial_roots(c, T(-4), T(4));
        REQUIRE(got.count == 4);
        CHECK(got.x[0] == Approx(-0.25));
        CHECK(got.x[1] == got.x[2]);
        CHECK(std::abs(double(got.x[1]) - 0.5) <= tol);
        CHECK(got.x[3] == Approx(1.5));
    }
    {
        // (x + 1)^2 (x - 1)^2 (x - 2): two double roots.
        const auto c = from_roots<T, 6>({-1, -1, 1, 1, 2});
        const auto got = polynomial_roots(c, T(-3), T(3));
        REQUIRE(got.count == 5);
        CHECK(got.x[0] == got.x[1]);
        CHECK(got.x[2] == got.x[3]);
        CHECK(std::abs(double(got.x[0]) + 1) <= tol);
        CHECK(std::abs(double(got.x[2]) - 1) <= tol);
        CHECK(got.x[4] == Approx(2));
    }
    {
        // (x - 1)^3 (x + 1): a triple root has a sign change: reported once.
        const auto c = from_roots<T, 5>({1, 1, 1, -1});
        const auto got = polynomial_roots(c, T(-3), T(3));
        REQUIRE(got.count == 2);
        CHECK(got.x[0] == Approx(-1));
        CHECK(std::abs(double(got.x[1]) - 1) <= std::cbrt(double(std::numeric_limits<T>::epsilon())) * 8);
    }
    {
        // (x - 1)^2 + delta: no sign change. Missed without coefficient errors, a double root
        // when the caller's error bound on c[0] covers delta.
        const T delta = T(1) / T(1 << 12);
        const std::array<T, 3> c{T(1) + delta, T(-2), T(1)};
        CHECK(polynomial_roots(c, T(-3), T(3)).count == 0);
        const std::array<T, 3> err{delta, T(0), T(0)};
        const auto got = polynomial_roots(c, T(-3), T(3), &err);
        REQUIRE(got.count == 2);
        CHECK(got.x[0] == T(1));
        CHECK(got.x[1] == T(1));
    }
}

TEMPLATE_TEST_CASE("polynomial: leading zeros, roots at the ends, degenerate intervals", "[polynomial]", float, double)
{
    using T = TestType;
    // A cubic stored as degree 5 (c4 = c5 = 0).
    const std::array<T, 6> c{T(-6), T(11), T(-6), T(1), T(0), T(0)}; // (x-1)(x-2)(x-3)
    const auto got = polynomial_roots(c, T(0), T(4));
    REQUIRE(got.count == 3);
    CHECK(got.x[0] == Approx(1));
    CHECK(got.x[1] == Approx(2));
    CHECK(got.x[2] == Approx(3));
    // Roots exactly at the interval ends are included (closed interval).
    const auto ends = polynomial_roots(c, T(1), T(3));
    REQUIRE(ends.count == 3);
    CHECK(ends.x[0] == T(1));
    CHECK(ends.x[2] == T(3));
    // x0 == x1: a root there, or none.
    CHECK(polynomial_roots(c, T(2), T(2)).count == 1);
    CHECK(polynomial_roots(c, T(2.5), T(2.5)).count == 0);
    // A linear polynomial.
    const std::array<T, 2> lin{T(-3), T(4)};
    const auto l = polynomial_roots(lin, T(-10), T(10));
    REQUIRE(l.count == 1);
    CHECK(l.x[0] == T(0.75));
}

TEMPLATE_TEST_CASE("polynomial: NaN, Inf and huge inputs terminate", "[polynomial]", float, double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const T big = std::numeric_limits<T>::max();
    const std::array<T, 5> good{T(24), T(-50), T(35), T(-10), T(1)};
    for (std::size_t i = 0; i < 5; ++i) {
        for (T bad : {nan, inf, -inf}) {
            auto c = good;
            c[i] = bad;
            CHECK(polynomial_roots(c, T(-10), T(10)).count == 0);
        }
    }
    CHECK(polynomial_roots(good, nan, T(10)).count == 0);
    CHECK(polynomial_roots(good, T(0), nan).count == 0);
    CHECK(polynomial_roots(good, -inf, inf).count == 0);
    CHECK(polynomial_roots(good, T(5), T(0)).count == 0); // x0 > x1
    CHECK(polynomial_roots(std::array<T, 5>{}, T(-1), T(1)).count == 0); // the zero polynomial
    std::array<T, 5> neg_err{T(1), T(1), T(1), T(1), T(1)};
    neg_err[2] = T(-1);
    CHECK(polynomial_roots(good, T(0), T(5), &neg_err).count == 0);

    // The widest finite interval: bisection in the order of the floats still finds the roots.
    PolyStats stats;
    const auto wide = polynomial_roots(good, -big, big, static_cast<const std::array<T, 5>*>(nullptr), &stats);
    CAPTURE(stats.max_iterations);
    CHECK(stats.capped == 0);
    REQUIRE(wide.count == 4);
    for (int i = 0; i < 4; ++i) CHECK(wide.x[std::size_t(i)] == Approx(i + 1).epsilon(1e-4));

    // Huge coefficients: the evaluation overflows to ±inf; the call terminates and stays inside.
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 43);
    PolyStats hs;
    for (int k = 0; k < 500; ++k) {
        std::array<T, 7> c{};
        for (auto& x : c) x = T(rng.uniform(-1, 1)) * (rng.coin() ? big : T(1));
        const T a = rng.coin() ? -big : T(rng.uniform(-1e3, 0)), b = rng.coin() ? big : T(rng.uniform(0, 1e3));
        const auto got = polynomial_roots(c, a, b, static_cast<const std::array<T, 7>*>(nullptr), &hs);
        for (int i = 0; i < got.count; ++i) {
            CHECK(got.x[std::size_t(i)] >= a);
            CHECK(got.x[std::size_t(i)] <= b);
        }
    }
    CHECK(hs.capped == 0);
}

TEMPLATE_TEST_CASE("closed forms: Ferrari and Cardano on known roots", "[polynomial]", float, double)
{
    using T = TestType;
    const auto q = from_roots<T, 5>({-1.5, -0.5, 0.25, 2});
    const auto r = rayproof::detail::quartic_roots_ferrari(q);
    REQUIRE(r.count == 4);
    const double expected[] = {-1.5, -0.5, 0.25, 2};
    for (int i = 0; i < 4; ++i) CHECK(double(r.x[std::size_t(i)]) == Approx(expected[i]).margin(1e-3));
    const auto c = from_roots<T, 4>({-1, 0.5, 3});
    const auto rc = rayproof::detail::cubic_roots_closed_form(c);
    REQUIRE(rc.count == 3);
    CHECK(double(rc.x[0]) == Approx(-1).margin(1e-4));
    CHECK(double(rc.x[1]) == Approx(0.5).margin(1e-4));
    CHECK(double(rc.x[2]) == Approx(3).margin(1e-4));
    // No real roots: x^4 + 1.
    CHECK(rayproof::detail::quartic_roots_ferrari(std::array<T, 5>{T(1), T(0), T(0), T(0), T(1)}).count == 0);
    // NaN coefficients: nothing.
    CHECK(rayproof::detail::quartic_roots_ferrari(std::array<T, 5>{std::numeric_limits<T>::quiet_NaN(), T(0), T(0), T(0), T(1)}).count == 0);
}
