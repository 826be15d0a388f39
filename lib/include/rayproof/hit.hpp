// rayproof/hit.hpp — what an intersection routine reports.
#pragma once

#include <cstdint>
#include <limits>

#include "rayproof/vec.hpp"

namespace rayproof {

/// Primitive id of a hit against a single shape (no aggregate has named it yet).
inline constexpr std::uint32_t no_primitive = ~std::uint32_t(0);

/// A ray–surface hit.
///
/// - `t` is finite and lies in the ray's (t_min, t_max] up to the method's stated error (a hit
///   whose exact parameter is within rounding of t_min may report t == t_min).
/// - `normal` is the unit geometric normal at the hit point, pointing out of the solid.
/// - `primitive` is the index an aggregate assigned (no_primitive for a single shape).
/// - `t_error` bounds |t - t_exact| where the method provides a proof of it (the certified
///   methods do); it is +inf when the method gives no bound. t_exact is the exact parameter of
///   the reported root for exactly the float/double inputs the routine received.
/// - `u`, `v` are surface parameters where the shape defines them (triangle: the barycentric
///   weights of v1 and v2, so the point is (1-u-v) v0 + u v1 + v v2); NaN otherwise.
template <class T>
struct Hit {
    T t = std::numeric_limits<T>::quiet_NaN();
    Vec3<T> normal{};
    std::uint32_t primitive = no_primitive;
    T t_error = std::numeric_limits<T>::infinity();
    T u = std::numeric_limits<T>::quiet_NaN();
    T v = std::numeric_limits<T>::quiet_NaN();
};

} // namespace rayproof
