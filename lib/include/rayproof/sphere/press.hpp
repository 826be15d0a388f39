// rayproof/sphere/press.hpp — the stable quadratic root selection alone.
#pragma once

#include <cmath>

#include "rayproof/sphere/roots.hpp"

namespace rayproof::sphere_method {

/// press — the naive discriminant with the stable root selection of Press et al., "Numerical
/// Recipes" §5.6: q = b + sign(b)·sqrt(disc), roots q/a and c/q (Vieta), c = |Δp|^2 - R^2.
/// The cancelling difference b - sqrt(disc) is never formed, which fixes the near root when the
/// origin is near the surface; it does nothing for far spheres (the discriminant still cancels).
///
/// Numerics contract: none claimed — measured and charted only.
/// Inputs: NaN/Inf anywhere, zero direction, radius <= 0, t_min >= t_max: miss. Never reports a
/// NaN or infinite t (q = 0, i.e. b = disc = 0, yields the root 0 and a rejected NaN).
struct Press {
    static constexpr const char* name = "press";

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
        const T q = b + std::copysign(std::sqrt(disc), b);
        return {q / a, c / q};
    }
};

inline constexpr Press press{};

} // namespace rayproof::sphere_method
