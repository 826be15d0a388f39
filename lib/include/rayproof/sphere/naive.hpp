// rayproof/sphere/naive.hpp — the lecture's first ray–sphere form.
#pragma once

#include <cmath>

#include "rayproof/sphere/roots.hpp"

namespace rayproof::sphere_method {

/// naive — the lecture's first form: with Δp = c - e,
///   t = d·Δp ± sqrt((d·Δp)^2 - |Δp|^2 + R^2)            (|d| = 1),
/// solved for any direction as a t^2 - 2 b t + c = 0, a = d·d, b = d·Δp, c = |Δp|^2 - R^2,
/// disc = b^2 - a c, t = (b ± sqrt(disc)) / a (bit-identical to the lecture when a == 1).
///
/// Numerics contract: none claimed — measured and charted only. Known failure (the lecture's
/// "roundoff errors when R^2 << |Δp|^2"): b^2 and a|Δp|^2 cancel, so the discriminant carries an
/// absolute error of order u·|Δp|^2·a; far tiny spheres are misclassified (false misses and false
/// hits) once |Δp|/R exceeds about u^(-1/2) (~4e3 in float, ~1e8 in double).
/// Inputs: NaN/Inf anywhere, zero direction, radius <= 0, t_min >= t_max: miss. Never reports a
/// NaN or infinite t.
struct Naive {
    static constexpr const char* name = "naive";

    template <class T>
    static RAYPROOF_INLINE detail::RootPair<T> roots(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        const Vec3<T> dp = s.center - ray.origin;
        const Vec3<T>& d = ray.direction;
        const T a = glm::dot(d, d);
        const T b = glm::dot(d, dp);
        const T c = glm::dot(dp, dp) - s.radius * s.radius;
        const T disc = b * b - a * c;
        if (!(disc >= T(0))) return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
        const T root = std::sqrt(disc);
        return {(b - root) / a, (b + root) / a};
    }
};

inline constexpr Naive naive{};

} // namespace rayproof::sphere_method
