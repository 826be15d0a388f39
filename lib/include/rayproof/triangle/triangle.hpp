// rayproof/triangle/triangle.hpp — the triangle (v0, v1, v2).
#pragma once

#include <limits>

#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The closed triangle with vertices v0, v1, v2 (edges and vertices belong to it). Its geometric
/// normal is (v1 - v0) × (v2 - v0): counter-clockwise vertices seen from the front. In the exact
/// answer (the certified method, the oracle) a degenerate triangle (collinear or coincident
/// vertices, exactly) is never hit; the approximate methods may hit one when rounding makes it
/// non-degenerate (see their contracts). A triangle with a non-finite vertex is never hit by any
/// method.
template <class T>
struct Triangle {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Vec3<T> v0{}, v1{}, v2{};
};

/// True when every vertex coordinate is finite (no NaN, no ±inf). Degeneracy (exact zero area) is
/// not tested here: it is a property each method decides on its own (see the methods' contracts;
/// the certified method decides it exactly, on the hit path only).
template <class T>
inline bool is_valid(const Triangle<T>& t) noexcept
{
    using detail::is_finite;
    return is_finite(t.v0.x) && is_finite(t.v0.y) && is_finite(t.v0.z) && is_finite(t.v1.x) &&
           is_finite(t.v1.y) && is_finite(t.v1.z) && is_finite(t.v2.x) && is_finite(t.v2.y) &&
           is_finite(t.v2.z);
}

} // namespace rayproof
