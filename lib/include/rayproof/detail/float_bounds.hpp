// rayproof/detail/float_bounds.hpp — the constants of floating-point error analysis.
//
// Notation follows Higham, "Accuracy and Stability of Numerical Algorithms" (2nd ed., §2-3) and
// pbrt-v4 §6.8: with round-to-nearest, fl(a op b) = (a op b)(1 + δ) + η, |δ| <= u,
// u = 2^-p (p = 24 for float, 53 for double), and η = 0 except when a product or quotient
// underflows, where |η| <= 2^(emin - p) (half the smallest subnormal; rayproof uses the
// smallest subnormal, see underflow_eta). Sums and
// differences never round on underflow. A product of n such factors (1 + δ_i)^±1 lies in
// 1 ± γ_n with γ_n = n u / (1 - n u).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "rayproof/config.hpp"

namespace rayproof::detail {

/// Unit roundoff u = 2^-p of T.
template <class T>
constexpr T unit_roundoff() noexcept
{
    return std::numeric_limits<T>::epsilon() / T(2);
}

/// γ_n = n u / (1 - n u) (Higham, Lemma 3.1), valid for n u < 1.
template <class T>
constexpr T gamma(int n) noexcept
{
    return (T(n) * unit_roundoff<T>()) / (T(1) - T(n) * unit_roundoff<T>());
}

/// Bound on the absolute error one underflowing product or quotient can add. The exact bound
/// is half the smallest subnormal, which is not representable (it would round to 0), so the
/// smallest subnormal itself is returned: twice the exact bound, still rigorous. (Regression:
/// denorm_min()/2 evaluated to 0 and stage 0 of certified proved false misses for double inputs
/// near 2^-540 — lib/tests test "certified: double inputs whose stage-0 products underflow".)
template <class T>
constexpr T underflow_eta() noexcept
{
    return std::numeric_limits<T>::denorm_min();
}

/// Next representable value toward +inf (pbrt-v4's NextFloatUp; leaves +inf and NaN alone).
template <class T>
inline T next_up(T x) noexcept
{
    return std::nextafter(x, std::numeric_limits<T>::infinity());
}

/// Next representable value toward -inf.
template <class T>
inline T next_down(T x) noexcept
{
    return std::nextafter(x, -std::numeric_limits<T>::infinity());
}

/// Convert a non-negative bound held in W to T, rounding up, so that the result still bounds.
/// (Bit-level successor for finite positive values: no libm call on the hot path.)
template <class T, class W>
inline T round_bound_up(W bound) noexcept
{
    // Converting a value beyond T's range is undefined behaviour: saturate first.
    if (!(bound <= static_cast<W>(std::numeric_limits<T>::max()))) return std::numeric_limits<T>::infinity();
    T r = static_cast<T>(bound);
    RAYPROOF_FP_BARRIER(r); // keep the narrowing (see config.hpp)
    if (static_cast<W>(r) < bound && r < std::numeric_limits<T>::max()) {
        if (r <= T(0)) return std::numeric_limits<T>::denorm_min();
        using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
        Bits b;
        std::memcpy(&b, &r, sizeof(T));
        ++b;
        std::memcpy(&r, &b, sizeof(T));
    } else if (static_cast<W>(r) < bound) {
        r = std::numeric_limits<T>::infinity();
    }
    return r;
}

/// Round x (held in W) to T and return the rounding error |x - T(x)| exactly when T is
/// narrower than W (the difference of a value and its nearest neighbour is exact).
template <class T, class W>
inline T narrow(W x, W& rounding_error) noexcept
{
    // Beyond T's range the conversion is undefined: saturate to the largest finite T.
    const W big = static_cast<W>(std::numeric_limits<T>::max());
    if (!(std::abs(x) <= big)) {
        rounding_error = x == x ? std::abs(x) - big : x;
        return x == x ? std::copysign(std::numeric_limits<T>::max(), static_cast<T>(x > 0 ? 1 : -1)) : static_cast<T>(x);
    }
    T r = static_cast<T>(x);
    RAYPROOF_FP_BARRIER(r); // keep the narrowing (see config.hpp)
    rounding_error = std::abs(x - static_cast<W>(r));
    return r;
}

/// |x| <= largest finite: excludes inf and NaN.
template <class T>
inline bool is_finite(T x) noexcept
{
    return std::abs(x) <= std::numeric_limits<T>::max();
}

} // namespace rayproof::detail
