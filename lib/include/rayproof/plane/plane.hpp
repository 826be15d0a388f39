// rayproof/plane/plane.hpp — the plane A x + B y + C z + D = 0 (the lecture's form).
#pragma once

#include <limits>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The plane {p : normal·p + d = 0}, normal = (A, B, C) need not be unit length. Its front side is
/// the side the normal points to: a ray meets the front face when direction·normal < 0.
/// A zero or non-finite normal, or a non-finite d, make the plane invalid: never hit.
template <class T>
struct Plane {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> normal{};
    T d = T(0);
};

/// Which faces a planar routine reports: both sides, or only front faces (d·n < 0, the lecture's
/// "locate front faces" for closed B-reps).
enum class Faces : unsigned char { both, front };

template <class T>
inline bool is_valid(const Plane<T>& p) noexcept
{
    using detail::is_finite;
    const bool finite = is_finite(p.normal.x) && is_finite(p.normal.y) && is_finite(p.normal.z) && is_finite(p.d);
    const bool nonzero = p.normal.x != T(0) || p.normal.y != T(0) || p.normal.z != T(0);
    return finite && nonzero;
}

} // namespace rayproof
