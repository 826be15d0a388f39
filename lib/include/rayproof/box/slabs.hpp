// rayproof/box/slabs.hpp — a ray prepared for slab tests against many boxes.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "rayproof/box/box.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)

namespace rayproof {

/// A ray precomputed once for slab tests (Williams, Barrus, Morley, Shirley, "An Efficient and
/// Robust Ray-Box Intersection Algorithm", JGT 10(1), 2005): the origin, the inverse direction
/// with 1/(+0) = +inf and 1/(-0) = -inf (IEEE division, no special case), the sign bit of each
/// inverse component (1 for negative, -0 included: the near slab plane is then hi, the far lo),
/// and the ray interval with t_max = +inf replaced by the largest finite T (t_min likewise).
/// An invalid ray (NaN, infinite origin/direction, zero direction, !(t_min < t_max)) gets the empty
/// interval t_min = +inf, t_max = -inf, which every slab test reports as a miss.
template <class T>
struct RaySlabs {
    Vec3<T> origin{};
    Vec3<T> inv_direction{};
    std::array<std::uint8_t, 3> negative{}; // signbit(inv_direction[i])
    T t_min = std::numeric_limits<T>::infinity();
    T t_max = -std::numeric_limits<T>::infinity();
};

template <class T>
inline RaySlabs<T> make_ray_slabs(const Ray<T>& ray) noexcept
{
    RaySlabs<T> s;
    if (!is_valid(ray)) return s;
    const T big = std::numeric_limits<T>::max();
    s.origin = ray.origin;
    s.inv_direction = Vec3<T>(T(1) / ray.direction.x, T(1) / ray.direction.y, T(1) / ray.direction.z);
    for (int i = 0; i < 3; ++i) s.negative[i] = std::signbit(s.inv_direction[i]) ? 1 : 0;
    s.t_min = ray.t_min < -big ? -big : ray.t_min;
    s.t_max = ray.t_max > big ? big : ray.t_max;
    return s;
}

/// The parameter interval [t_near, t_far] of a ray inside a box, clipped to the ray interval;
/// empty (t_near > t_far, or a NaN) when the ray misses. What the bounds mean depends on the
/// method (naive: the computed values; robust: a proven enclosure — see box_method).
template <class T>
struct SlabInterval {
    T t_near = std::numeric_limits<T>::infinity();
    T t_far = -std::numeric_limits<T>::infinity();
    bool nonempty() const noexcept { return t_near <= t_far; }
};

} // namespace rayproof
