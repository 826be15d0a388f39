// rayproof/detail/unit_vector.hpp — normalisation that cannot overflow, underflow or divide by 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/vec.hpp"

namespace rayproof::detail {

/// v / |v|, computed as (v / max|v_i|) / |v / max|v_i||, so that no intermediate over- or
/// underflows for any finite v, subnormal included (regression: scaling by 1/max|v_i| overflowed
/// for max|v_i| = 2^-141 in float — test "normal of a hit on a subnormal-radius sphere") (the classic scaled 2-norm, e.g. LAPACK's dnrm2). The result is
/// unit within a few ULP. If v is zero or not finite, returns `fallback` (assumed unit).
template <class T>
RAYPROOF_INLINE Vec3<T> unit_vector(const Vec3<T>& v, const Vec3<T>& fallback) noexcept
{
    // Each component checked on its own: std::max drops a NaN in its second operand
    // (regression "NaN normal of a double triangle whose cross product overflows").
    const T ax = std::fabs(v.x), ay = std::fabs(v.y), az = std::fabs(v.z);
    constexpr T big = std::numeric_limits<T>::max();
    if (RAYPROOF_UNLIKELY(!(ax <= big && ay <= big && az <= big))) return fallback;
    const T m = std::max(std::max(ax, ay), az);
    if (RAYPROOF_UNLIKELY(!(m > T(0)))) return fallback;
    const Vec3<T> w = v / m; // components in [-1, 1], one of them ±1 (1/m could overflow)
    return w * (T(1) / std::sqrt(glm::dot(w, w)));
}

} // namespace rayproof::detail
