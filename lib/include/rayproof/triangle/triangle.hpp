// rayproof/triangle/triangle.hpp — the triangle (v0, v1, v2).
#pragma once

#include <limits>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The closed triangle with vertices v0, v1, v2 (edges and vertices belong to it). Its geometric
/// normal is (v1 - v0) × (v2 - v0): counter-clockwise vertices seen from the front. A degenerate
/// triangle (collinear or coincident vertices, exactly) or one with a non-finite vertex is never
/// hit by any method.
template <class T>
struct Triangle {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> v0{}, v1{}, v2{};
};

} // namespace rayproof
