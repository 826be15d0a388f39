// rayproof/torus/naive.hpp — the ray–torus quartic as many ray tracers ship it: expanded
// coefficients from the ray as given, Ferrari's closed form.
#pragma once

#include <array>
#include <cmath>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/poly_closed_form.hpp"
#include "rayproof/torus/quartic.hpp"
#include "rayproof/torus/roots.hpp"
#include "rayproof/torus/torus.hpp"

namespace rayproof::torus_method {

/// naive — the textbook method: the quartic's coefficients are formed in T directly from the ray
/// origin and direction as given (no shift, no normalisation, axis projection through
/// (·a)²/(a·a); torus/quartic.hpp world_quartic, after Cychosz, Graphics Gems II) and solved in
/// closed form by Ferrari's method via the resolvent cubic (Schwarze, Graphics Gems I,
/// detail/poly_closed_form.hpp). The normal is torus.hpp's normal() at e + t d.
///
/// Numerics contract: none claimed — measured only (docs/numerics_torus.md). Known failures:
/// - far tori: the coefficients carry errors ~u·|e - c|⁴ while a root's information is ~R²r·|d|
///   per unit t, so once |e - c|/R exceeds about (8 (r/R)²/u)^(1/4) (r = R/4: ~50 in float, ~8e3
///   in double) roots are displaced by more than r, lost or invented (measured: every float ray
///   at 1e2 R and every double ray at 1e4 R misses or errs by more than r/64);
/// - symmetric roots (rays through the centre): the depressed quartic is nearly biquadratic,
///   Ferrari's u = sqrt(z² - r) cancels and the roots keep about half their digits (~sqrt(u));
/// - thin tori (r << R) lose about R/r in accuracy;
/// - generic rays: median 175 ULP (float; 20 % of hits off by more than r/64), 358 ULP (double);
/// - grazing rays / tangent touches: the closed form's case decisions on rounded discriminants
///   make double roots appear as a pair, a single root or nothing (the double-precision ray over
///   the top of a tube, an exact tangent, is a miss).
/// Inputs: NaN/Inf anywhere, zero direction, degenerate torus (R <= 0, r <= 0, zero axis),
/// t_min >= t_max: miss (validated before anything else). Never reports a NaN or infinite t.
struct Naive {
    static constexpr const char* name = "naive";

    /// All real roots in (t_min, t_max], sorted (double roots twice when Ferrari returns them so).
    template <class T>
    static TorusRoots<T> roots(const Ray<T>& ray, const Torus<T>& torus) noexcept
    {
        if (!detail::torus_candidate(ray, torus)) return {};
        const detail::TorusQuartic<T> q = detail::world_quartic(ray.origin, ray.direction, torus);
        const detail::PolyRoots<T, 4> pr = detail::quartic_roots_ferrari(q.c);
        return detail::roots_in_window(pr.x, pr.count, ray.t_min, ray.t_max);
    }

    /// Unit outward normal at the root t (fallback: against the ray direction).
    /// First root as a Hit (normal: torus.hpp's normal() at e + t d, in T).
    template <class T>
    static std::optional<Hit<T>> intersect(const Ray<T>& ray, const Torus<T>& torus) noexcept
    {
        return detail::first_hit(ray, torus, roots(ray, torus));
    }
};

inline constexpr Naive naive{};

} // namespace rayproof::torus_method
