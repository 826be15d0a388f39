// rayproof/plane/lecture.hpp — the lecture's ray–plane form, in floating point.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/planar_normal.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/plane/plane.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)

namespace rayproof::plane_method {

/// lecture — the form of the lecture's ray–polyhedron slide (Purgathofer, Ray Tracing): with the plane
/// A x + B y + C z + D = 0, n = (A, B, C), n·(e + t d) = -D gives
///   t = -(D + n·e) / (n·d),
/// evaluated in T as written. n·d == 0 (parallel) is a miss; with `faces = Faces::front` only
/// front faces count (the lecture's "locate front faces d·n < 0", tested on the computed n·d).
///
/// Numerics contract: none claimed — measured only. The classification of t against t_min/t_max
/// and the front-face test use rounded values: rays within rounding of the plane's edge-on
/// direction or origins within rounding of the plane can be misclassified, and the relative error
/// of t grows with the cancellation in D + n·e and in n·d. Hit::t_error = +inf (no proof).
/// Hit::normal = the unit plane normal facing the ray's origin; u, v = NaN.
/// Inputs: NaN anywhere, infinite origin/direction/plane, zero direction, zero plane normal,
/// !(t_min < t_max): miss (validated on the hit path). Never a NaN or infinite t.
struct Lecture {
    static constexpr const char* name = "lecture";
    Faces faces = Faces::both;

    template <class T>
    RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Plane<T>& plane) const noexcept
    {
        T nd;
        const T t = parameter(ray, plane, nd);
        if (t != t) return std::nullopt;
        Hit<T> h;
        h.t = t;
        const Vec3<T> n = detail::plane_unit_normal(plane);
        h.normal = nd < T(0) ? n : -n;
        return h;
    }

    template <class T>
    RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Plane<T>& plane) const noexcept
    {
        T nd;
        const T t = parameter(ray, plane, nd);
        return t == t;
    }

    /// The accepted t, or NaN for a miss; nd receives the computed n·d.
    template <class T>
    RAYPROOF_INLINE T parameter(const Ray<T>& ray, const Plane<T>& plane, T& nd) const noexcept
    {
        constexpr T nan = std::numeric_limits<T>::quiet_NaN();
        nd = glm::dot(plane.normal, ray.direction);
        if (nd == T(0) || (faces == Faces::front && !(nd < T(0)))) return nan;
        const T t = -(plane.d + glm::dot(plane.normal, ray.origin)) / nd;
        // NaN fails every comparison; |t| <= max rejects ±inf.
        if (!(t > ray.t_min && t <= ray.t_max && std::abs(t) <= std::numeric_limits<T>::max())) return nan;
        if (RAYPROOF_UNLIKELY(!is_valid(ray) || !is_valid(plane))) return nan;
        return t;
    }
};

inline constexpr Lecture lecture{};

} // namespace rayproof::plane_method
