// rayproof/plane/intersect.hpp — intersect() and occluded() for planes, one pair of entry points
// for every method (the method is a tag argument, optionally carrying a Faces option).
#pragma once

#include <optional>

#include "rayproof/plane/certified.hpp"
#include "rayproof/plane/lecture.hpp"

namespace rayproof {

namespace plane_method {
/// The shipped default: exact classification.
using Default = Certified;
} // namespace plane_method

/// The hit of the ray with the plane in (t_min, t_max], by the given method (see each method's
/// numerics contract; e.g. plane_method::Certified{Faces::front} for front faces only).
/// Hit::primitive is no_primitive; Hit::normal faces the ray's origin.
template <class T, class Method = plane_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Plane<T>& plane, Method method = {}) noexcept
{
    return method.intersect(ray, plane);
}

/// Whether the ray hits the plane in (t_min, t_max]; always equal to
/// intersect(ray, plane, method).has_value().
template <class T, class Method = plane_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Plane<T>& plane, Method method = {}) noexcept
{
    return method.occluded(ray, plane);
}

} // namespace rayproof
