// rayproof/quadric/press.hpp — the expanded coefficients with an accurate discriminant and the
// stable root selection.
#pragma once

#include "rayproof/config.hpp"
#include "rayproof/detail/difference_of_products.hpp"
#include "rayproof/detail/quadric_expanded.hpp"
#include "rayproof/quadric/roots.hpp"

namespace rayproof::quadric_method {

/// press — the same expanded coefficients as `naive` (detail/quadric_expanded.hpp), then
/// 1. the discriminant D = B² - A C as an accurate difference of products
///    (detail/difference_of_products.hpp: Kahan's algorithm with FMA, Dot2 of Ogita–Rump–Oishi
///    without; float through double), so D has about one rounding relative to itself;
/// 2. the stable root selection of Press et al., "Numerical Recipes" §5.6:
///    q = -(B + sign(B) sqrt(D)), roots q/A and C/q, and the linear root -C/(2B) when A == 0.
///
/// Numerics contract: none claimed — measured only. Fixes the near-surface cancellation of the
/// near root (C/q never cancels), the rounding of B² - AC itself, and A == 0 (a ray parallel to a
/// cone's generator or a paraboloid's axis: the linear equation is solved). It cannot undo the
/// rounding already in A, B, C: for far origins C carries an absolute error ~u|w|², so small far
/// shapes are still misclassified (less often than by naive: only the coefficients' error is
/// left). A ray parallel to a cylinder's axis misses when A and B round to 0 and otherwise may
/// hit at a huge t; a ray lying in the surface (f ≡ 0) misses.
/// Range: B² or A·C beyond T's range makes D inf/NaN: treated as no real roots (a miss).
/// Inputs (checked by the entry points, quadric/intersect.hpp): NaN/Inf anywhere, zero
/// direction, degenerate shape, !(t_min < t_max): miss. Never reports a NaN or infinite t.
struct Press {
    static constexpr const char* name = "press";

    template <class T, class Shape>
    static RAYPROOF_INLINE QuadricRoots<T> roots(const Ray<T>& ray, const Shape& shape) noexcept
    {
        const detail::QuadraticCoefficients<T> k = detail::expanded_coefficients(ray, shape);
        return detail::solve_press(k, detail::difference_of_products(k.b, k.b, k.a, k.c));
    }
};

inline constexpr Press press{};

} // namespace rayproof::quadric_method
