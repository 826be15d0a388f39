// rayproof/sphere/intersect.hpp — intersect() and occluded() for spheres, one pair of entry
// points for every method (the method is a tag argument).
#pragma once

#include <optional>
#include <type_traits>

#include "rayproof/sphere/certified.hpp"
#include "rayproof/sphere/geometric.hpp"
#include "rayproof/sphere/geometric_press.hpp"
#include "rayproof/sphere/naive.hpp"
#include "rayproof/sphere/press.hpp"

namespace rayproof {

namespace sphere_method {
/// The shipped default: exact classification.
using Default = Certified;
} // namespace sphere_method

namespace detail {
template <class M, class T, class = void>
struct has_own_intersect : std::false_type {};
template <class M, class T>
struct has_own_intersect<M, T, std::void_t<decltype(M::intersect(std::declval<const Ray<T>&>(),
                                                                  std::declval<const Sphere<T>&>()))>>
    : std::true_type {};
} // namespace detail

/// First hit of the ray with the sphere in (t_min, t_max], by the given method (see each method's
/// numerics contract). Hit::primitive is no_primitive.
template <class T, class Method = sphere_method::Default>
RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Sphere<T>& sphere,
                                                Method = {}) noexcept
{
    if constexpr (detail::has_own_intersect<Method, T>::value) {
        return Method::intersect(ray, sphere);
    } else {
        const T t = detail::accept_root(ray, sphere, Method::roots(ray, sphere));
        if (t != t) return std::nullopt;
        Hit<T> h;
        h.t = t;
        h.normal = detail::sphere_normal(ray, sphere, t);
        return h;
    }
}

/// Whether the ray hits the sphere in (t_min, t_max]; always equal to
/// intersect(ray, sphere, method).has_value().
template <class T, class Method = sphere_method::Default>
RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Sphere<T>& sphere, Method = {}) noexcept
{
    if constexpr (detail::has_own_intersect<Method, T>::value) {
        return Method::occluded(ray, sphere);
    } else {
        const T t = detail::accept_root(ray, sphere, Method::roots(ray, sphere));
        return t == t;
    }
}

} // namespace rayproof
