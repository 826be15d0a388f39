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

} // namespace rayproof
