// rayproof/polygon/intersect.hpp — intersect() and occluded() for polygons, one pair of entry
// points for every method (the method is a tag argument, optionally carrying Faces and Edges
// options).
#pragma once

#include <optional>

#include "rayproof/polygon/certified.hpp"
#include "rayproof/polygon/make_polygon.hpp"
#include "rayproof/polygon/projected.hpp"

namespace rayproof {

namespace polygon_method {
/// The shipped default: exact classification.
using Default = Certified;
} // namespace polygon_method

/// The hit of the ray with the polygon in (t_min, t_max], by the given method (see each method's
/// numerics contract; e.g. polygon_method::Certified{Faces::front} for front faces only,
/// polygon_method::Certified{Faces::both, Edges::closed} for a closed polygon, edges included).
/// Hit::primitive is no_primitive; Hit::normal faces the ray's origin.
template <class T, class Method = polygon_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Polygon<T>& polygon,
                                                Method method = {}) noexcept
{
    return method.intersect(ray, polygon);
}

/// Whether the ray hits the polygon in (t_min, t_max]; always equal to
/// intersect(ray, polygon, method).has_value().
template <class T, class Method = polygon_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Polygon<T>& polygon, Method method = {}) noexcept
{
    return method.occluded(ray, polygon);
}

} // namespace rayproof
