// rayproof/detail/poly_eval.hpp — evaluating a real polynomial with Horner's rule and a running
// error bound; derivatives of coefficient arrays.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"

namespace rayproof::detail {

/// Coefficients of p(x) = Σ c[i] x^i, i = 0..N, in increasing degree (the order of Yuksel 2022
/// and cyPolynomial).
template <class T, int N>
using PolyCoeffs = std::array<T, static_cast<std::size_t>(N) + 1>;

/// A computed value p̂(x) and a bound on its rounding error.
template <class T>
struct PolyValue {
    T value; ///< fl(p(x)) by Horner's rule
    T bound; ///< |value - p(x)| <= bound to first order in u (inf or NaN once anything overflowed)
};

// ---- Horner's rule with a running error bound (Higham, "Accuracy and Stability of Numerical
// Algorithms", 2nd ed., §5.1, Algorithm 5.1) ------------------------------------------------------
/// p̂(x) and Higham's running error bound
///     y_n = c_n, μ = |y_n|/2;  y_i = fl(x y_{i+1} + c_i), μ = |x| μ + |y_i|;  bound = u (2μ - |y_0|),
/// which bounds |p̂(x) - p(x)| up to O(u²) terms (Higham eq. (5.7)). u is taken as γ_1 (a hair
/// larger) and underflowing products add the granularity η per step, propagated like the values
/// (Σ η |x|^k). A fused multiply-add contracted by the compiler only removes roundings, so the
/// bound still holds. The bound is a tolerance for stopping and tangency tests, not a certificate.
template <class T, std::size_t M>
RAYPROOF_INLINE PolyValue<T> horner_bounded(const std::array<T, M>& c, T x) noexcept
{
    static_assert(M >= 1, "a polynomial has at least one coefficient");
    const T ax = std::abs(x);
    T y = c[M - 1];
    T mu = std::abs(y) / T(2);
    T eta = T(0);
    for (std::size_t i = M - 1; i-- > 0;) {
        y = y * x + c[i];
        mu = mu * ax + std::abs(y);
        eta = eta * ax + underflow_eta<T>();
    }
    return {y, gamma<T>(1) * (T(2) * mu - std::abs(y)) + eta};
}

/// p̂(x) by Horner's rule (no bound).
template <class T, std::size_t M>
RAYPROOF_INLINE T horner(const std::array<T, M>& c, T x) noexcept
{
    static_assert(M >= 1, "a polynomial has at least one coefficient");
    T y = c[M - 1];
    for (std::size_t i = M - 1; i-- > 0;) y = y * x + c[i];
    return y;
}

/// Σ e[i] |x|^i for non-negative e (the effect of absolute coefficient errors e[i] on p(x)),
/// inflated by γ_M for its own rounding.
template <class T, std::size_t M>
RAYPROOF_INLINE T horner_magnitude(const std::array<T, M>& e, T x) noexcept
{
    const T ax = std::abs(x);
    T y = e[M - 1];
    for (std::size_t i = M - 1; i-- > 0;) y = y * ax + e[i];
    return y * (T(1) + gamma<T>(static_cast<int>(M)));
}

/// Coefficients of p'(x): d[i] = (i + 1) c[i + 1].
template <class T, std::size_t M>
RAYPROOF_INLINE std::array<T, M - 1> derivative(const std::array<T, M>& c) noexcept
{
    static_assert(M >= 2, "the derivative of a constant has no coefficients");
    std::array<T, M - 1> d{};
    for (std::size_t i = 0; i + 1 < M; ++i) d[i] = T(i + 1) * c[i + 1];
    return d;
}

/// Absolute error bounds of derivative(c) given bounds e of c: (i + 1) e[i + 1] plus the
/// rounding of the product (i + 1) c[i + 1] (exact for i + 1 a power of two; bounded by u|d[i]|
/// otherwise, γ_1 used).
template <class T, std::size_t M>
RAYPROOF_INLINE std::array<T, M - 1> derivative_error(const std::array<T, M>& c, const std::array<T, M>& e) noexcept
{
    static_assert(M >= 2, "the derivative of a constant has no coefficients");
    std::array<T, M - 1> d{};
    for (std::size_t i = 0; i + 1 < M; ++i)
        d[i] = (T(i + 1) * e[i + 1] + gamma<T>(1) * std::abs(T(i + 1) * c[i + 1])) * (T(1) + gamma<T>(2));
    return d;
}

/// Sorts x[0..n) ascending (insertion sort: the arrays here hold at most 6 values, and GCC 12
/// at -O3 reports a false -Warray-bounds inside std::sort on arrays shorter than its threshold).
template <class T, std::size_t M>
RAYPROOF_INLINE void sort_ascending(std::array<T, M>& x, int n) noexcept
{
    for (int i = 1; i < n; ++i) {
        const T v = x[static_cast<std::size_t>(i)];
        int j = i;
        for (; j > 0 && v < x[static_cast<std::size_t>(j - 1)]; --j)
            x[static_cast<std::size_t>(j)] = x[static_cast<std::size_t>(j - 1)];
        x[static_cast<std::size_t>(j)] = v;
    }
}

} // namespace rayproof::detail
