// rayproof/detail/triangle_normal.hpp — the unit geometric normal of a triangle, shared by every
// triangle method.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::detail {

/// Whether long double can hold every product of up to four doubles without over- or underflow
/// (x87 80-bit, IEEE quad): then it serves as the wide type of double inputs.
inline constexpr bool long_double_is_wide =
    std::numeric_limits<long double>::max_exponent >= 16384 && std::numeric_limits<long double>::digits >= 64;

/// The wide type of T: double for float (exact conversion, no product of a few floats leaves
/// the normal range), long double for double where it is wide, else double.
template <class T>
using triangle_wide_t =
    std::conditional_t<std::is_same_v<T, float>, double, std::conditional_t<long_double_is_wide, long double, double>>;

template <class W, class T>
RAYPROOF_INLINE Vec3<W> triangle_cross_in(const Triangle<T>& tri) noexcept
{
    const Vec3<W> p0 = widen<W>(tri.v0);
    return glm::cross(widen<W>(tri.v1) - p0, widen<W>(tri.v2) - p0);
}

/// unit((v1 - v0) × (v2 - v0)), not flipped toward any ray. Computed in double for float inputs;
/// for double inputs in double when every component of the cross product is finite, at most 2^900,
/// and the largest at least 2^-900, else in the wide type (no over/underflow for any finite vertices). Accuracy:
/// each component of the cross product is within γ_4·(|e1|×|e2|)_i (e1, e2 the edge vectors,
/// rounded) of the exact one, so the direction is accurate to a few ULP unless the triangle is
/// nearly degenerate (|n| ≪ |e1||e2|). A zero (degenerate) or non-finite cross product gives
/// `fallback` (assumed unit).
template <class T>
RAYPROOF_INLINE Vec3<T> triangle_unit_normal(const Triangle<T>& tri, const Vec3<T>& fallback) noexcept
{
    if constexpr (std::is_same_v<T, float>) {
        const Vec3<double> n = unit_vector(triangle_cross_in<double>(tri), widen<double>(fallback));
        return Vec3<T>(static_cast<T>(n.x), static_cast<T>(n.y), static_cast<T>(n.z));
    } else {
        const Vec3<double> n = triangle_cross_in<double>(tri);
        // Every component in range (a NaN — inf - inf in the cross product — fails the test and
        // takes the wide path; std::fmax would have ignored it: regression "NaN normal of a
        // double triangle whose cross product overflows").
        const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
        const double m = std::max(std::max(ax, ay), az);
        if (RAYPROOF_LIKELY(ax <= 0x1p900 && ay <= 0x1p900 && az <= 0x1p900 && m >= 0x1p-900))
            return unit_vector(n, fallback);
        using W = triangle_wide_t<T>;
        const Vec3<W> nw = unit_vector(triangle_cross_in<W>(tri), widen<W>(fallback));
        return Vec3<T>(static_cast<T>(nw.x), static_cast<T>(nw.y), static_cast<T>(nw.z));
    }
}

/// The fallback normal of a degenerate hit: -unit(direction) (facing the ray), +z if that fails.
template <class T>
RAYPROOF_INLINE Vec3<T> triangle_fallback_normal(const Vec3<T>& direction) noexcept
{
    return -unit_vector(direction, Vec3<T>(0, 0, -1));
}

} // namespace rayproof::detail
