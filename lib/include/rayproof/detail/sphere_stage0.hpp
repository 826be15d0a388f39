// rayproof/detail/sphere_stage0.hpp — stage 0 of the certified ray–sphere method: a certain-miss
// test that costs what the naive form costs (Shewchuk-style static filter, bound folded into
// one coefficient; derivation in docs/numerics.md).
#pragma once

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

namespace rayproof::detail {

/// True only if the line e + t d misses the sphere (c, R) with proof, i.e. the exact
/// discriminant D = b^2 - a (s - R^2) is negative (a = d·d, b = d·Δp, s = |Δp|^2, Δp = c - e).
///
/// The test is fl(b~^2) < fl(a~ · fl(fl(s~·κ) - fl(R^2))) with κ = 1 - γ_32: the computed
/// quantities are within γ_10 (b^2, including b's rounding via Cauchy–Schwarz), γ_16 (the s
/// term) and γ_5 (a·s) of their exact values, so the margin γ_32·a·s covers every rounding when
/// the test fires (docs/numerics.md, "stage 0").
/// `CheckRange` guards what the proof needs for double inputs evaluated in double: a~, s~ and the
/// right-hand side in [2^-960, 2^1000], so no underflow can matter and no overflow can fake a
/// large right-hand side. Float inputs evaluated in double need no guard (a product of at most
/// four floats neither underflows nor overflows in double). NaN makes the test false.
/// The terms (Δp, a, b, s = |Δp|^2, R^2) are returned for stage 1, which computes them the same way.
template <class W>
struct LineTerms {
    Vec3<W> dp; // c - e
    W a, b, s, rr;
};

template <class W, bool CheckRange>
RAYPROOF_INLINE bool certainly_misses_line(const Vec3<W>& e, const Vec3<W>& d, const Vec3<W>& c,
                                           W radius, LineTerms<W>& k) noexcept
{
    constexpr W kappa = W(1) - gamma<W>(32);
    k.dp = c - e;
    k.a = glm::dot(d, d);
    k.b = glm::dot(d, k.dp);
    k.s = glm::dot(k.dp, k.dp);
    k.rr = radius * radius;
    const W rhs = k.a * (k.s * kappa - k.rr);
    const bool miss = k.b * k.b < rhs;
    if constexpr (CheckRange) {
        constexpr W lo = W(0x1p-960), hi = W(0x1p1000);
        return miss && rhs <= hi && rhs >= lo && k.a >= lo && k.s >= lo;
    } else {
        return miss;
    }
}

/// As above, discarding the terms.
template <class W, bool CheckRange>
RAYPROOF_INLINE bool certainly_misses_line(const Vec3<W>& e, const Vec3<W>& d, const Vec3<W>& c,
                                           W radius) noexcept
{
    LineTerms<W> k;
    return certainly_misses_line<W, CheckRange>(e, d, c, radius, k);
}

} // namespace rayproof::detail
