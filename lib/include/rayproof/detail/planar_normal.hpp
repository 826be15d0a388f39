// rayproof/detail/planar_normal.hpp — the unit normal every planar hit reports.
#pragma once

#include "rayproof/config.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/plane/plane.hpp"

namespace rayproof::detail {

/// The unit normal of the plane, rounded to T: normalised in double without overflow or underflow
/// (detail::unit_vector), so unit within a few ULP and exactly antisymmetric (the plane -n gives
/// -result). A valid plane has a non-zero normal; for a zero or non-finite one, +z is returned.
template <class T>
RAYPROOF_INLINE Vec3<T> plane_unit_normal(const Plane<T>& plane) noexcept
{
    const Vec3<double> n = unit_vector(widen<double>(plane.normal), Vec3<double>(0, 0, 1));
    return Vec3<T>(static_cast<T>(n.x), static_cast<T>(n.y), static_cast<T>(n.z));
}

} // namespace rayproof::detail
