// rayproof/triangle/intersect.hpp — intersect() and occluded() for triangles, one pair of entry
// points for every method (the method is a tag argument).
#pragma once

#include <optional>

#include "rayproof/triangle/certified.hpp"
#include "rayproof/triangle/moller_trumbore.hpp"
#include "rayproof/triangle/watertight.hpp"

namespace rayproof {

namespace triangle_method {
/// The shipped default: exact classification.
using Default = Certified;
} // namespace triangle_method

/// First (the only) hit of the ray with the triangle in (t_min, t_max], by the given method (see
/// each method's numerics contract). Hit::primitive is no_primitive; Hit::normal is the unit
/// geometric normal (v1-v0)×(v2-v0), not flipped toward the ray; Hit::u, v are the barycentric
/// weights of v1, v2.
template <class T, class Method = triangle_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Triangle<T>& triangle, Method = {}) noexcept
{
    return Method::intersect(ray, triangle);
}

/// Whether the ray hits the triangle in (t_min, t_max]; always equal to
/// intersect(ray, triangle, method).has_value().
template <class T, class Method = triangle_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Triangle<T>& triangle, Method = {}) noexcept
{
    return Method::occluded(ray, triangle);
}

} // namespace rayproof
