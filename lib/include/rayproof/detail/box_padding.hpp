// rayproof/detail/box_padding.hpp — the outward rounding of the robust slab test (after Ize,
// "Robust BVH Ray Traversal", JCGT 2(2), 2013), with constants derived for both signs and for
// underflow (derivation: docs/numerics_triangle_box.md, "robust slab test").
//
// Error model: a computed slab distance t~ = fl(fl(b - o)·fl(1/d)) satisfies
//   t(1-u)^3 - η <= t~ <= t(1+u)^3 + η   (t >= 0; mirrored for t < 0),
// whenever 1/d is finite and normal and b - o does not overflow. pad_down / pad_up map such a t~
// (or the max / min of several, or t_min / t_max themselves) to a proven lower / upper bound of
// the exact t.
#pragma once

#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"

namespace rayproof::detail {

/// 1 + 6u: Ize's 1 + 2γ_3 as rounded to T (exactly representable). (1-u)^4 (1 + 6u) > 1.
template <class T>
constexpr T box_grow() noexcept
{
    return T(1) + T(6) * unit_roundoff<T>();
}

/// 1 - 5u (exactly representable). (1+u)^4 (1 - 5u) < 1.
template <class T>
constexpr T box_shrink() noexcept
{
    return T(1) - T(5) * unit_roundoff<T>();
}

/// A value <= the exact t of which x is a computed slab distance (see the error model above);
/// ±inf stay ±inf, NaN stays NaN.
template <class T>
RAYPROOF_INLINE T box_pad_down(T x) noexcept
{
    const T scaled = x * (x >= T(0) ? box_shrink<T>() : box_grow<T>());
    return scaled - T(4) * underflow_eta<T>();
}

/// A value >= the exact t of which x is a computed slab distance.
template <class T>
RAYPROOF_INLINE T box_pad_up(T x) noexcept
{
    const T scaled = x * (x >= T(0) ? box_grow<T>() : box_shrink<T>());
    return scaled + T(4) * underflow_eta<T>();
}

/// Bound on |x - t| for a computed slab distance x of the exact t: γ_5|x| + 4η >= γ_4|x| + 2η.
template <class T>
RAYPROOF_INLINE T box_t_error(T x) noexcept
{
    return std::abs(x) * gamma<T>(5) + T(4) * underflow_eta<T>();
}

} // namespace rayproof::detail
