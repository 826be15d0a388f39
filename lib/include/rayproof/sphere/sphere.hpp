// rayproof/sphere/sphere.hpp — the sphere |p - center| = radius and the validity rules every
// ray–sphere method shares.
#pragma once

#include <limits>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

/// A sphere |p - center| = radius. A radius <= 0 (including -0) or NaN makes it empty; a
/// non-finite center or radius makes it invalid: every method reports a miss for both.
template <class T>
struct Sphere {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> center{};
    T radius = T(0);
};

/// True when the sphere is non-empty: finite center, finite radius > 0.
template <class T>
inline bool is_valid(const Sphere<T>& s) noexcept
{
    using detail::is_finite;
    return is_finite(s.center.x) && is_finite(s.center.y) && is_finite(s.center.z) &&
           s.radius > T(0) && is_finite(s.radius);
}

} // namespace rayproof
