// rayproof/sphere/geometric.hpp — the lecture's stable ray–sphere form.
#pragma once

#include <cmath>

#include "rayproof/sphere/roots.hpp"

namespace rayproof::sphere_method {

/// geometric — the lecture's stable form (Hearn & Baker; Haines, Günther, Akenine-Möller,
/// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7, 2019):
///   t = d·Δp ± sqrt(R^2 - |Δp - (d·Δp) d|^2)             (|d| = 1).
/// For any direction: b = d·Δp, l = Δp - (b/a) d is the vector from the point of the line
/// closest to the centre to the centre, disc = a (R^2 - |l|^2), t = (b ± sqrt(disc)) / a. The
/// one division is 1/a, a function of the ray alone (hoisted out of loops over shapes).
///
/// Numerics contract: none claimed — measured and charted only. Removes the far-sphere
/// cancellation of `naive` (the discriminant error is now of order u·|Δp|·R instead of
/// u·|Δp|^2), but the near root (b - sqrt(disc))/a still cancels when the origin is close to the
/// surface (secondary rays).
/// Inputs: NaN/Inf anywhere, zero direction, radius <= 0, t_min >= t_max: miss. Never reports a
/// NaN or infinite t.
struct Geometric {
    static constexpr const char* name = "geometric";

    template <class T>
    static RAYPROOF_INLINE detail::RootPair<T> roots(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        const Vec3<T> dp = s.center - ray.origin;
        const Vec3<T>& d = ray.direction;
        const T a = glm::dot(d, d);
        const T inv_a = T(1) / a; // depends on the ray only: hoisted out of loops over shapes
        const T b = glm::dot(d, dp);
        const Vec3<T> l = dp - (b * inv_a) * d;
        const T disc = a * (s.radius * s.radius - glm::dot(l, l));
        if (!(disc >= T(0))) return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
        const T root = std::sqrt(disc);
        return {(b - root) * inv_a, (b + root) * inv_a};
    }
};

inline constexpr Geometric geometric{};

} // namespace rayproof::sphere_method
