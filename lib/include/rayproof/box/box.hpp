// rayproof/box/box.hpp — the axis-aligned box [lo, hi].
#pragma once

#include <limits>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The closed axis-aligned box {p : lo <= p <= hi} (component-wise). lo > hi in any component, or
/// a NaN, makes it empty; infinite bounds are allowed (a slab extending forever).
template <class T>
struct Box {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> lo{std::numeric_limits<T>::infinity()};
    Vec3<T> hi{-std::numeric_limits<T>::infinity()};
};

/// True when the box contains no point: lo > hi in some component, or a NaN bound (the default
/// Box is empty). Every box routine reports a miss for an empty box.
template <class T>
inline bool is_empty(const Box<T>& b) noexcept
{
    return !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z);
}

} // namespace rayproof
