// rayproof/detail/prepared_ray.hpp — a triangle method's per-ray prepared form, where it offers one
// (triangle_method::Watertight::prepare), for the generic traversals: one preparation per ray,
// then every primitive through it.
#pragma once

#include <type_traits>
#include <utility>

#include "rayproof/config.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// Whether Method has `static P prepare(const Ray<T>&)` for a per-ray form P with Method::intersect(
/// const P&, prim) and Method::occluded(const P&, prim) equal to the unprepared calls (each
/// method's contract), and a member `ray` whose t_max a traversal may lower.
template <class Method, class T, class = void>
struct has_prepare : std::false_type {};

template <class Method, class T>
struct has_prepare<Method, T, std::void_t<decltype(Method::prepare(std::declval<const Ray<T>&>()))>>
    : std::true_type {};

template <class Method, class T>
inline constexpr bool has_prepare_v = has_prepare<Method, T>::value;

/// Method::prepare(ray) when the method offers it, else a copy of the ray: either way the first
/// argument of Method::intersect / Method::occluded.
template <class Method, class T>
RAYPROOF_INLINE auto prepare_ray(const Ray<T>& ray) noexcept
{
    if constexpr (has_prepare_v<Method, T>)
        return Method::prepare(ray);
    else
        return ray;
}

/// The ray inside a query made by prepare_ray (its t_max may be lowered between calls).
template <class T>
RAYPROOF_INLINE Ray<T>& query_ray(Ray<T>& ray) noexcept
{
    return ray;
}

template <class Prepared>
RAYPROOF_INLINE auto& query_ray(Prepared& prepared) noexcept
{
    return prepared.ray;
}

} // namespace rayproof::detail
