// rayproof/mesh/intersect.hpp — brute-force ray traversal of a triangle mesh: closest hit, any
// hit, every hit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "rayproof/detail/prepared_ray.hpp"
#include "rayproof/mesh/access.hpp"
#include "rayproof/mesh/triangle_mesh.hpp"
#include "rayproof/triangle/intersect.hpp"

namespace rayproof {

// Every traversal below prepares the ray once (Method::prepare, where the method has a per-ray
// form: watertight's permutation and shear) and tests each triangle through it; the prepared
// calls return exactly what the unprepared ones would (each method's contract), so the results
// are those of intersect(ray, triangle, method) per triangle.

/// Closest hit of the ray with the mesh's triangles by the given triangle method, testing every
/// triangle (no acceleration structure). "Closest" is by the reported Hit::t; equal reported t
/// go to the lowest triangle index (the interval shrinks to (t_min, best t] as hits are found, and
/// a later hit replaces the best only when its reported t is strictly smaller; for
/// moller_trumbore and watertight this is exactly the minimum over all triangles tested against
/// the full interval, for certified up to triangles whose exact t differ by less than their
/// t_error). Hit::primitive is the
/// triangle's index; the rest is the method's Hit (normal of that triangle, its barycentrics,
/// its t_error). A triangle with an out-of-range index is never hit (no UB); see is_valid(mesh).
/// The method's contract carries over per triangle: with certified, the answer is the exact
/// closest triangle up to ties within the rounding of t.
template <class T, class Method = triangle_method::Default>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const TriangleMesh<T>& mesh, Method = {}) noexcept
{
    std::optional<Hit<T>> best;
    auto q = detail::prepare_ray<Method>(ray);
    Ray<T>& r = detail::query_ray(q);
    const std::size_t n = mesh.triangles.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::optional<Triangle<T>> tri = mesh_triangle(mesh, i);
        if (!tri) continue;
        const std::optional<Hit<T>> h = Method::intersect(q, *tri);
        if (h && (!best || h->t < best->t)) {
            best = h;
            best->primitive = static_cast<std::uint32_t>(i);
            if (best->t > r.t_min) r.t_max = best->t; // a hit at t == t_min cannot be beaten
        }
    }
    return best;
}

/// Whether any triangle of the mesh is hit in (t_min, t_max]; equal to
/// intersect(ray, mesh, method).has_value() (stops at the first hit).
template <class T, class Method = triangle_method::Default>
inline bool occluded(const Ray<T>& ray, const TriangleMesh<T>& mesh, Method = {}) noexcept
{
    const auto q = detail::prepare_ray<Method>(ray);
    const std::size_t n = mesh.triangles.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::optional<Triangle<T>> tri = mesh_triangle(mesh, i);
        if (tri && Method::occluded(q, *tri)) return true;
    }
    return false;
}

/// Calls f(index, hit) for every triangle the ray hits in (t_min, t_max], in index order, with
/// Hit::primitive set; returns the number of hits. For watertightness and duplicate-hit
/// statistics (a ray through a shared edge may hit both triangles, or — with a method that has
/// cracks — neither).
template <class T, class Method, class F>
inline std::size_t for_each_hit(const Ray<T>& ray, const TriangleMesh<T>& mesh, Method, F&& f)
{
    const auto q = detail::prepare_ray<Method>(ray);
    std::size_t count = 0;
    const std::size_t n = mesh.triangles.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::optional<Triangle<T>> tri = mesh_triangle(mesh, i);
        if (!tri) continue;
        std::optional<Hit<T>> h = Method::intersect(q, *tri);
        if (!h) continue;
        h->primitive = static_cast<std::uint32_t>(i);
        ++count;
        f(static_cast<std::uint32_t>(i), *h);
    }
    return count;
}

} // namespace rayproof
