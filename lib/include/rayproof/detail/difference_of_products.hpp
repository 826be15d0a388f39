// rayproof/detail/difference_of_products.hpp — a·b − c·d with (nearly) a single rounding: the
// discriminant B² − A·C of the quadric methods without the cancellation of the plain formula.
//
// Three algorithms, one per situation, each with a proven bound (derivations in
// docs/numerics_quadric.md, checked against ExactFloat in lib/tests/test_quadric_dop.cpp):
//
//   float  — widened:  the products of two floats are exact in double; one rounding in double,
//            one to float:            |r − x| <= (u_f + u_d (1 + u_f)) |x|   (just over ½ ulp).
//   double with hardware FMA (FP_FAST_FMA or __FMA__) — Kahan's algorithm:
//                                     |r − x| <= 2 u |x|, and <= 1.5 ulp(x)
//            (Jeannerod, Louvet & Muller, "Further analysis of Kahan's algorithm for the accurate
//            computation of 2×2 determinants", Math. Comp. 82, 2013: (β+1)/2 ulp and 2u).
//   double without it (the baseline x86-64 build: std::fma would be a slow library call) —
//            Dot2 of Ogita, Rump & Oishi ("Accurate sum and dot product", SIAM J. Sci. Comput.
//            26(6), 2005; its error bound for vectors of length n = 2) on Dekker's TwoProduct with
//            Veltkamp's splitting (Dekker, "A floating-point technique for extending the
//            available precision", Numer. Math. 18, 1971):
//                                     |r − x| <= u |x| + γ_2² (|a b| + |c d|)
//            i.e. as if evaluated in twice the working precision and then rounded.
//
// x = a·b − c·d exactly, u = unit roundoff of the result type. All three bounds assume no
// overflow anywhere and, for the double algorithms, no underflow of the products' rounding errors
// (every non-zero product |a·b|, |c·d| >= 2^-969, and for Dot2 |a|, |b|, |c|, |d| < 2^996 so that
// the splitting cannot overflow). Outside that range the result is measured only; a product that
// overflows gives ±inf or NaN, never a finite wrong value from the error terms alone.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "rayproof/config.hpp"

namespace rayproof::detail {

/// An unevaluated sum hi + lo (an error-free transformation's result).
template <class T>
struct TwoTerm {
    T hi;
    T lo;
};

/// Knuth's TwoSum (TAOCP vol. 2, §4.2.2): s + e == a + b exactly, s = fl(a + b), for any
/// finite a, b without overflow (no ordering requirement; six flops, no branch).
template <class T>
RAYPROOF_INLINE TwoTerm<T> two_sum(T a, T b) noexcept
{
    const T s = a + b;
    const T bb = s - a;
    const T e = (a - (s - bb)) + (b - bb);
    return {s, e};
}

/// Veltkamp's splitting (Dekker 1971, §5): a == hi + lo exactly, hi and lo with at most
/// ceil(p/2) significant bits each (p = digits of T), for |a| < max / (2^ceil(p/2) + 1).
template <class T>
RAYPROOF_INLINE TwoTerm<T> veltkamp_split(T a) noexcept
{
    constexpr int half = (std::numeric_limits<T>::digits + 1) / 2; // 27 for double, 12 for float
    constexpr T factor = T(static_cast<long long>(1) << half) + T(1);
    // Separate statements: contracting c - a into fma(factor, a, -a) would break the split.
    // Compilers contract at most within one statement in ISO C++ mode (the project's -std=c++17);
    // and contraction needs FMA hardware, where difference_of_products takes the Kahan path.
    const T c = factor * a;
    const T big = c - a;
    const T hi = c - big;
    return {hi, a - hi};
}

/// Dekker's TwoProduct (1971, mul12): hi + lo == a·b exactly, hi = fl(a·b), provided the split
/// does not overflow and the product's rounding error does not underflow (see the file comment).
template <class T>
RAYPROOF_INLINE TwoTerm<T> two_product_dekker(T a, T b) noexcept
{
    // Every product below is exact (Dekker), so an FMA contraction inside this expression cannot
    // change the result.
    const T p = a * b;
    const TwoTerm<T> as = veltkamp_split(a);
    const TwoTerm<T> bs = veltkamp_split(b);
    const T e = ((as.hi * bs.hi - p) + as.hi * bs.lo + as.lo * bs.hi) + as.lo * bs.lo;
    return {p, e};
}

/// a·b − c·d by Kahan's algorithm with std::fma (Jeannerod, Louvet & Muller 2013): w = fl(c d),
/// e = w − c d (exact by the FMA), f = fl(a b − w), result fl(f + e). Error <= 2u|x| and
/// <= 1.5 ulp(x) without under/overflow. Correct on any platform; fast only with hardware FMA.
template <class T>
RAYPROOF_INLINE T difference_of_products_kahan(T a, T b, T c, T d) noexcept
{
    const T w = c * d;
    const T e = std::fma(-c, d, w);
    const T f = std::fma(a, b, -w);
    return f + e;
}

/// a·b − c·d by Ogita–Rump–Oishi's Dot2 (n = 2) on Dekker's TwoProduct: both products split
/// exactly, the leading parts summed by TwoSum, all error terms added in working precision.
/// Error <= u|x| + γ_2²(|ab| + |cd|) (ORO 2005; re-derived for n = 2 in
/// docs/numerics_quadric.md) under the range conditions of the file comment.
template <class T>
RAYPROOF_INLINE T difference_of_products_dot2(T a, T b, T c, T d) noexcept
{
    const TwoTerm<T> ab = two_product_dekker(a, b);
    const TwoTerm<T> cd = two_product_dekker(c, d);
    const TwoTerm<T> s = two_sum(ab.hi, -cd.hi);
    const T tail = ab.lo + (s.lo - cd.lo);
    return s.hi + tail;
}

/// float a·b − c·d through double: each product of two floats is exact in double (48 <= 53
/// bits), their difference is rounded once in double, then once to float (double rounding):
/// |r − x| <= (u_f + u_d(1 + u_f))|x| — correctly rounded except when the double rounding hits a
/// tie. No product can over- or underflow in double; a result beyond float's range becomes ±inf
/// (explicitly: converting an out-of-range double to float is undefined behaviour in C++).
RAYPROOF_INLINE float difference_of_products_widened(float a, float b, float c, float d) noexcept
{
    const double x = static_cast<double>(a) * static_cast<double>(b) - static_cast<double>(c) * static_cast<double>(d);
    if (RAYPROOF_UNLIKELY(!(std::abs(x) <= static_cast<double>(std::numeric_limits<float>::max())))) {
        if (x != x) return std::numeric_limits<float>::quiet_NaN();
        return x > 0 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
    }
    return static_cast<float>(x); // narrowed once, never re-widened (see config.hpp)
}

/// a·b − c·d with the accuracy stated in the file comment: float through double; double by
/// Kahan's FMA algorithm when the platform has a fast FMA (FP_FAST_FMA or __FMA__), else by Dot2.
/// Numerics contract (float): |r − x| <= (u + 2^-53(1 + u))|x|, u = 2^-24, whenever x is within
/// float's normal range (subnormal x: plus 2^-150). Numerics contract (double): FMA path
/// |r − x| <= 1.5 ulp(x); Dot2 path |r − x| <= 2^-53|x| + γ_2²(|ab| + |cd|); both without
/// overflow and with products >= 2^-969 in magnitude (or zero), |inputs| < 2^996.
/// NaN in, NaN out; an overflowing product gives ±inf or NaN.
template <class T>
RAYPROOF_INLINE T difference_of_products(T a, T b, T c, T d) noexcept
{
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
    if constexpr (std::is_same_v<T, float>) {
        return difference_of_products_widened(a, b, c, d);
    } else {
#if defined(FP_FAST_FMA) || defined(__FMA__) // clang 14 sets __FMA__ (x86 FMA3) but not FP_FAST_FMA
        return difference_of_products_kahan(a, b, c, d);
#else
        return difference_of_products_dot2(a, b, c, d);
#endif
    }
}

} // namespace rayproof::detail
