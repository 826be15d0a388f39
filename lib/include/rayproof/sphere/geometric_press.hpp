// rayproof/sphere/geometric_press.hpp — both fixes together.
#pragma once

#include <cmath>

#include "rayproof/sphere/roots.hpp"

namespace rayproof::sphere_method {

/// geometric_press — the final variant of Ray Tracing Gems ch. 7 (Haines et al. 2019): the
/// geometric discriminant disc = a (R^2 - |Δp - (b/a) d|^2) (with 1/a hoisted, as in `geometric`)
/// with the Press root selection
/// q = b + sign(b)·sqrt(disc), roots q/a and c/q, c = |Δp|^2 - R^2.
///
/// Numerics contract: none claimed — measured and charted only. Expected to be the most accurate
/// of the plain floating-point forms at every distance; it still cannot decide rays within the
/// rounding error of the silhouette (grazing) or origins within rounding of the surface.
/// Inputs: NaN/Inf anywhere, zero direction, radius <= 0, t_min >= t_max: miss. Never reports a
/// NaN or infinite t.
struct GeometricPress {
    static constexpr const char* name = "geometric_press";

    template <class T>
    static RAYPROOF_INLINE detail::RootPair<T> roots(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        const Vec3<T> dp = s.center - ray.origin;
        const Vec3<T>& d = ray.direction;
        const T a = glm::dot(d, d);
        const T inv_a = T(1) / a; // depends on the ray only: hoisted out of loops over shapes
        const T b = glm::dot(d, dp);
        const Vec3<T> l = dp - (b * inv_a) * d;
        const T rr = s.radius * s.radius;
        const T disc = a * (rr - glm::dot(l, l));
        if (!(disc >= T(0))) return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
        const T c = glm::dot(dp, dp) - rr;
        const T q = b + std::copysign(std::sqrt(disc), b);
        return {q * inv_a, c / q};
    }
};

inline constexpr GeometricPress geometric_press{};

} // namespace rayproof::sphere_method
