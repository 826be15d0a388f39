// rayproof/polyhedron/intersect.hpp — intersect() and occluded() for polyhedra (B-reps), one pair
// of entry points; the method is a polyhedron_method::Lecture<PolygonMethod> or simply a polygon
// method.
#pragma once

#include <optional>
#include <type_traits>

#include "rayproof/polygon/intersect.hpp"
#include "rayproof/polyhedron/lecture.hpp"

namespace rayproof {

namespace polyhedron_method {
/// The shipped default: the lecture's procedure, front faces, certified closed polygons.
using Default = Lecture<polygon_method::Certified>;
inline constexpr Lecture<polygon_method::Certified> lecture{};
inline constexpr Lecture<polygon_method::Certified> lecture_certified{};
inline constexpr Lecture<polygon_method::Projected> lecture_projected{};
} // namespace polyhedron_method

namespace detail {
template <class M>
struct is_polyhedron_lecture : std::false_type {};
template <class P>
struct is_polyhedron_lecture<polyhedron_method::Lecture<P>> : std::true_type {};

/// A polyhedron method as given, or a polygon method m as Lecture<M>{Faces::front, m} (closed
/// edges: m's own Faces and Edges options are not used).
template <class M>
constexpr auto as_polyhedron_method(const M& m) noexcept
{
    if constexpr (is_polyhedron_lecture<M>::value)
        return m;
    else
        return polyhedron_method::Lecture<M>{Faces::front, m};
}
} // namespace detail

/// The first hit of the ray with the polyhedron in (t_min, t_max] by the lecture's procedure
/// (polyhedron_method::Lecture). `method` is a Lecture<PolygonMethod> — e.g.
/// polyhedron_method::Lecture<polygon_method::Projected>{Faces::both} — or simply a polygon
/// method (polygon_method::certified, polygon_method::projected), meaning Lecture with that
/// polygon method, Faces::front and Edges::closed (the polygon method's own Faces and Edges
/// options are not used). Half-open faces: e.g.
/// polyhedron_method::Lecture<>{Faces::front, {}, Edges::half_open}.
/// Hit::primitive = the face index.
template <class T, class Method = polyhedron_method::Default>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const Polyhedron<T>& polyhedron,
                                       Method method = {}) noexcept
{
    return detail::as_polyhedron_method(method).intersect(ray, polyhedron);
}

/// Whether the ray hits the polyhedron in (t_min, t_max]; always equal to
/// intersect(ray, polyhedron, method).has_value().
template <class T, class Method = polyhedron_method::Default>
inline bool occluded(const Ray<T>& ray, const Polyhedron<T>& polyhedron, Method method = {}) noexcept
{
    return detail::as_polyhedron_method(method).occluded(ray, polyhedron);
}

} // namespace rayproof
