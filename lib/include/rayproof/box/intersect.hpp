// rayproof/box/intersect.hpp — the slab test for traversal (slab_test, slab_interval) and the box
// as a primitive (intersect, occluded), one set of entry points for every method.
#pragma once

#include <optional>

#include "rayproof/box/naive.hpp"
#include "rayproof/box/robust.hpp"
#include "rayproof/box/slabs.hpp"

namespace rayproof {

namespace box_method {
/// The shipped default: conservative.
using Default = Robust;
} // namespace box_method

/// Whether the ray (prepared once by make_ray_slabs) meets the box, by the given method (robust:
/// never a false miss — see box_method::Robust). Always equal to slab_interval(...).nonempty().
template <class T, class Method = box_method::Default>
RAYPROOF_INLINE bool slab_test(const RaySlabs<T>& ray, const Box<T>& box, Method = {}) noexcept
{
    return Method::interval(ray, box).nonempty();
}

/// The ray's parameter interval inside the box, clipped to (t_min, t_max]: for node ordering and
/// culling in traversal (robust: a proven enclosure of the exact interval).
template <class T, class Method = box_method::Default>
RAYPROOF_INLINE SlabInterval<T> slab_interval(const RaySlabs<T>& ray, const Box<T>& box, Method = {}) noexcept
{
    return Method::interval(ray, box);
}

/// The box as a solid's surface: the first boundary point in (t_min, t_max] (the entry when the
/// origin is outside, else the exit; a segment lying entirely inside is a miss). Hit::normal is the
/// outward unit axis normal of that face; Hit::primitive is no_primitive; u, v are NaN.
template <class T, class Method = box_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Box<T>& box, Method = {}) noexcept
{
    return Method::intersect(ray, box);
}

/// Whether intersect(ray, box, method) has a value.
template <class T, class Method = box_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Box<T>& box, Method = {}) noexcept
{
    return Method::occluded(ray, box);
}

} // namespace rayproof
