// rayproof/detail/enclosure.hpp — a value known to lie within a proven distance of an exact
// one, and the comparisons a filter makes with it (shared by every certified method).
#pragma once

#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"

namespace rayproof::detail {

/// A root estimate t with a proven bound |t - t_exact| <= err.
template <class W>
struct Enclosure {
    W t = W(0);
    W err = std::numeric_limits<W>::infinity();
};

/// Absorbs the rounding of evaluating a bound (each is a sum of non-negative terms of a few dozen
/// operations, so its computed value is within γ_32 of the exact one).
template <class W>
RAYPROOF_INLINE W inflate(W bound) noexcept
{
    return bound * (W(1) + gamma<W>(32));
}

/// +1 if x > 0 with proof, -1 if x < 0 with proof, 0 otherwise (x known as x~ ± err).
template <class W>
RAYPROOF_INLINE int proven_sign(W x, W err) noexcept
{
    return x > err ? 1 : (x < -err ? -1 : 0);
}

/// +1 if x > y with proof, -1 if x <= y with proof, 0 otherwise (x known as t ± err).
template <class W>
RAYPROOF_INLINE int compare_enclosure(const Enclosure<W>& x, W y) noexcept
{
    // fl(t - y) is within u|t - y| of t - y; the factor (1 - γ_4) absorbs that and its own rounding.
    const W diff = x.t - y;
    if (diff * (W(1) - gamma<W>(4)) > x.err) return 1;
    if (-diff * (W(1) - gamma<W>(4)) >= x.err) return -1;
    return 0;
}

} // namespace rayproof::detail
