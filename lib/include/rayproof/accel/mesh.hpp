// rayproof/accel/mesh.hpp — a triangle mesh behind an acceleration structure: intersect and
// occluded with a triangle method, the ray prepared once (as mesh/intersect.hpp does).
#pragma once

#include <cstdint>
#include <optional>

#include "rayproof/accel/query.hpp"
#include "rayproof/detail/prepared_ray.hpp"
#include "rayproof/mesh/access.hpp"
#include "rayproof/mesh/triangle_mesh.hpp"
#include "rayproof/triangle/intersect.hpp"

namespace rayproof {

/// Closest hit of the ray with the mesh's triangles offered by the structure (any S speaking the
/// accel/query.hpp protocol: Bvh, Grid, Octree, ...), by the given triangle method. The ray is
/// prepared once (Method::prepare where the method has a per-ray form, e.g. watertight's shear)
/// and every offered triangle is tested through it; the prepared ray's t_max is lowered to the
/// best hit so far, which the structure prunes against.
///
/// Contract: exactly intersect(ray, mesh, method) of mesh/intersect.hpp (brute force over every
/// triangle) — the same triangle and the same Hit — because the structure offers every triangle
/// whose box the segment meets (no false misses) and the tie rule is closest_hit's: smallest
/// reported t, equal t to the lowest triangle index. Triangles with out-of-range indices are
/// never hit; an invalid ray hits nothing. Hit::primitive is the triangle index.
template <class T, class S, class Method = triangle_method::Default>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const Accelerated<S, TriangleMesh<T>>& a, Method = {})
{
    std::optional<Hit<T>> best;
    if (!is_valid(ray)) return best;
    const TriangleMesh<T>& mesh = *a.primitives;
    auto q = detail::prepare_ray<Method>(ray);
    Ray<T>& r = detail::query_ray(q);
    auto leaf = [&](std::uint32_t i, Ray<T>& cur) -> bool {
        const std::optional<Triangle<T>> tri = mesh_triangle(mesh, i);
        if (!tri) return false;
        const std::optional<Hit<T>> h = Method::intersect(q, *tri);
        if (h && (!best || h->t < best->t || (h->t == best->t && i < best->primitive))) {
            best = h;
            best->primitive = i;
            if (h->t > cur.t_min) cur.t_max = h->t; // inclusive t_max: equal-t hits still arrive
        }
        return false;
    };
    traverse(*a.structure, r, leaf, NoVisitor{});
    return best;
}

/// Whether some triangle offered by the structure is hit in (t_min, t_max] (stops at the first);
/// equal to occluded(ray, mesh, method) (brute force) and to intersect(...).has_value().
template <class T, class S, class Method = triangle_method::Default>
inline bool occluded(const Ray<T>& ray, const Accelerated<S, TriangleMesh<T>>& a, Method = {})
{
    if (!is_valid(ray)) return false;
    const TriangleMesh<T>& mesh = *a.primitives;
    auto q = detail::prepare_ray<Method>(ray);
    Ray<T>& r = detail::query_ray(q);
    bool found = false;
    auto leaf = [&](std::uint32_t i, Ray<T>&) -> bool {
        const std::optional<Triangle<T>> tri = mesh_triangle(mesh, i);
        found = tri && Method::occluded(q, *tri);
        return found;
    };
    traverse(*a.structure, r, leaf, NoVisitor{});
    return found;
}

} // namespace rayproof
