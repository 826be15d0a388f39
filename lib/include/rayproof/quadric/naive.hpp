// rayproof/quadric/naive.hpp — the lecture's way: insert the ray, solve the quadratic as written.
#pragma once

#include "rayproof/config.hpp"
#include "rayproof/detail/quadric_expanded.hpp"
#include "rayproof/quadric/roots.hpp"

namespace rayproof::quadric_method {

/// naive — the lecture's "parametric ray equation inserted into the surface definition": the
/// expanded coefficients A, B, C of f(e + t d) = A t² + 2 B t + C (detail/quadric_expanded.hpp,
/// formed in T as written) and t = (-B ± sqrt(B² - A C)) / A, the discriminant in plain T.
///
/// Numerics contract: none claimed — measured only. Known failures: (1) far origins: C ~ |w|²
/// and B² ~ A|w|² cancel in B² - AC (absolute error ~u·A·|w|², so small far shapes are
/// misclassified once |w|/r exceeds about u^(-1/2): ~4e3 in float, ~1e8 in double); (2) origins
/// near the surface: the near root -B + sqrt(D) cancels; (3) A == 0 exactly (a ray parallel to
/// a cone's generator or a paraboloid's axis, or any ray against a plane-quadric): the formula
/// divides by zero and the linear root is lost — a miss; a ray parallel to a cylinder's axis
/// (A = B = 0 up to rounding) misses or, when rounding leaves A != 0, hits at a huge t;
/// (4) A of a cylinder or cone cancels for rays nearly parallel to the axis or a generator (it
/// may even come out with the wrong sign).
/// Inputs (checked by the entry points, quadric/intersect.hpp): NaN/Inf anywhere, zero
/// direction, degenerate shape, !(t_min < t_max): miss. Never reports a NaN or infinite t.
struct Naive {
    static constexpr const char* name = "naive";

    template <class T, class Shape>
    static RAYPROOF_INLINE QuadricRoots<T> roots(const Ray<T>& ray, const Shape& shape) noexcept
    {
        return detail::solve_textbook(detail::expanded_coefficients(ray, shape));
    }
};

inline constexpr Naive naive{};

} // namespace rayproof::quadric_method
