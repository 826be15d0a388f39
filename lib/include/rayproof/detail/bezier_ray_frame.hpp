// rayproof/detail/bezier_ray_frame.hpp — the ray as the intersection of two planes (Kajiya 1982;
// Martin, Cohen, Fish, Shirley, "Practical Ray Tracing of Trimmed NURBS Surfaces", JGT 5(1), 2000,
// §3.2) and the object-space tolerance shared by the ray–patch methods.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/vec.hpp"

#include <glm/vec2.hpp>

namespace rayproof::detail {

/// tol = bezier_tolerance_factor·u·(M + ‖o‖∞) + bezier_tolerance_factor·η (M = the patch's
/// largest |coordinate|, o the ray origin). The rounding it covers — evaluation γ_18·M per
/// coordinate, the plane distances γ_4(√3M + √3‖o‖), the rounding of the plane normals — is about
/// 45u(M + ‖o‖∞) at worst; measured on 200 000 random teapot points and rays through them, the
/// computed plane distances stayed below 4u(M + ‖o‖∞). See docs/numerics_bezier.md.
inline constexpr int bezier_tolerance_factor = 64;

/// The ray o + t d as {p : n1·p + d1 = 0, n2·p + d2 = 0}: n1, n2 unit, orthogonal to each other
/// and to d (up to rounding), so (n1·p + d1, n2·p + d2) are the coordinates of p's offset from
/// the ray line in the plane orthogonal to d, and max of their magnitudes is within √2 of p's
/// distance to the line.
template <class T>
struct BezierRayFrame {
    Vec3<T> n1{}, n2{};
    T d1 = T(0), d2 = T(0);
    Vec3<T> origin{};
    Vec3<T> unit_direction{};
    T length = T(0);   // |d|
    T tol = T(0);      // object-space tolerance (see bezier_tolerance_factor)
    T t_min = T(0), t_max = T(0); // the ray interval, infinite ends replaced by ±largest finite
    bool valid = false;
};

/// Martin et al.'s planes: n1 = (d_y, -d_x, 0) if |d_x| dominates, else (0, d_z, -d_y); n2 = n1 × d
/// (both normalised). `scale` is the patch's largest |coordinate|. Invalid ray, or a tolerance
/// that is not finite (coordinates near the overflow threshold): valid = false.
template <class T>
inline BezierRayFrame<T> make_bezier_ray_frame(const Ray<T>& ray, T scale) noexcept
{
    BezierRayFrame<T> f;
    if (!is_valid(ray) || !is_finite(scale)) return f;
    const Vec3<T>& d = ray.direction;
    const T m = std::max(std::max(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z));
    const Vec3<T> ds = d / m; // |ds|∞ = 1: no overflow or underflow below
    f.length = m * std::sqrt(glm::dot(ds, ds));
    f.unit_direction = unit_vector(d, Vec3<T>(0, 0, 1));
    const Vec3<T>& w = f.unit_direction;
    const Vec3<T> a = (std::fabs(w.x) > std::fabs(w.y) && std::fabs(w.x) > std::fabs(w.z)) ? Vec3<T>(w.y, -w.x, 0)
                                                                                          : Vec3<T>(0, w.z, -w.y);
    f.n1 = unit_vector(a, Vec3<T>(1, 0, 0));
    f.n2 = unit_vector(glm::cross(f.n1, w), Vec3<T>(0, 1, 0));
    f.origin = ray.origin;
    f.d1 = -glm::dot(f.n1, ray.origin);
    f.d2 = -glm::dot(f.n2, ray.origin);
    const T om = std::max(std::max(std::fabs(ray.origin.x), std::fabs(ray.origin.y)), std::fabs(ray.origin.z));
    f.tol = T(bezier_tolerance_factor) * (unit_roundoff<T>() * (scale + om) + underflow_eta<T>());
    const T big = std::numeric_limits<T>::max();
    f.t_min = ray.t_min < -big ? -big : ray.t_min;
    f.t_max = ray.t_max > big ? big : ray.t_max;
    f.valid = is_finite(f.tol) && is_finite(f.length) && f.length > T(0);
    return f;
}

/// The offset of p from the ray line in the (n1, n2) frame.
template <class T>
RAYPROOF_INLINE glm::vec<2, T, glm::defaultp> bezier_project(const BezierRayFrame<T>& f, const Vec3<T>& p) noexcept
{
    return {glm::dot(f.n1, p) + f.d1, glm::dot(f.n2, p) + f.d2};
}

/// The ray parameter of p's orthogonal projection onto the ray line: (p - o)·d̂ / |d|.
template <class T>
RAYPROOF_INLINE T bezier_ray_parameter(const BezierRayFrame<T>& f, const Vec3<T>& p) noexcept
{
    return glm::dot(p - f.origin, f.unit_direction) / f.length;
}

} // namespace rayproof::detail
