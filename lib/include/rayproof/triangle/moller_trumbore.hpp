// rayproof/triangle/moller_trumbore.hpp — the Möller–Trumbore ray–triangle test as engines ship it.
#pragma once

#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/triangle_normal.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::triangle_method {

/// moller_trumbore — T. Möller and B. Trumbore, "Fast, Minimum Storage Ray/Triangle
/// Intersection", JGT 2(1), 1997, non-culling form, all arithmetic in T:
///   e1 = v1 - v0, e2 = v2 - v0, p = d × e2, det = e1·p; det == 0 -> miss (no other epsilon);
///   s = e - v0, u = (s·p)/det; u < 0 || u > 1 -> miss; q = s × e1, v = (d·q)/det;
///   v < 0 || u + v > 1 -> miss; t = (e2·q)/det, hit iff t_min < t <= t_max.
/// (The quotients are formed with one reciprocal 1/det, as in the paper.)
///
/// Numerics contract: none claimed — measured. Each of u, v, u + v and t is rounded
/// independently, so a ray through an edge shared by two triangles can be rejected by both
/// (a crack: the computed u + v of one and the computed u or v of the other disagree by rounding),
/// and a ray through a shared vertex can miss the whole fan; conversely both may report it
/// (double hits). A triangle that is degenerate exactly may still be hit when rounding makes det
/// non-zero (its normal is then the fallback -unit(d)), and an edge-on ray can hit for the same
/// reason. No error bound on t (Hit::t_error = +inf).
/// Inputs: NaN/Inf anywhere, zero direction, t_min >= t_max: miss (validated on the hit path).
/// Never a NaN or infinite t. Hit::normal = unit((v1-v0)×(v2-v0)) (not flipped toward the ray),
/// Hit::u, v = the computed barycentric weights of v1, v2.
struct MollerTrumbore {
    static constexpr const char* name = "moller_trumbore";

    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri) noexcept
    {
        T t, u, v;
        if (!test(ray, tri, t, u, v)) return std::nullopt;
        Hit<T> h;
        h.t = t;
        h.u = u;
        h.v = v;
        h.normal = detail::triangle_unit_normal(tri, detail::triangle_fallback_normal(ray.direction));
        return h;
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Triangle<T>& tri) noexcept
    {
        T t, u, v;
        return test(ray, tri, t, u, v);
    }

private:
    template <class T>
    static RAYPROOF_INLINE bool test(const Ray<T>& ray, const Triangle<T>& tri, T& t, T& u, T& v) noexcept
    {
        // Möller & Trumbore 1997, §2: Cramer's rule on [-d, e1, e2] (t, u, v)^T = s.
        const Vec3<T>& d = ray.direction;
        const Vec3<T> e1 = tri.v1 - tri.v0;
        const Vec3<T> e2 = tri.v2 - tri.v0;
        const Vec3<T> p = glm::cross(d, e2);
        const T det = glm::dot(e1, p);
        if (det == T(0)) return false; // parallel (or degenerate as computed)
        const T inv_det = T(1) / det;
        const Vec3<T> s = ray.origin - tri.v0;
        u = glm::dot(s, p) * inv_det;
        if (u < T(0) || u > T(1)) return false;
        const Vec3<T> q = glm::cross(s, e1);
        v = glm::dot(d, q) * inv_det;
        if (v < T(0) || u + v > T(1)) return false;
        t = glm::dot(e2, q) * inv_det;
        if (!(t > ray.t_min && t <= ray.t_max)) return false;
        // Hit path only: invalid inputs (NaN/Inf, which the comparisons above do not all catch).
        return is_valid(ray) && is_valid(tri) && detail::is_finite(t);
    }
};

inline constexpr MollerTrumbore moller_trumbore{};

} // namespace rayproof::triangle_method
