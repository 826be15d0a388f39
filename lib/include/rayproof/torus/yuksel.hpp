// rayproof/torus/yuksel.hpp — the ray–torus quartic formed near the torus in its own frame and
// solved by Yuksel's bracketing root finder.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/polynomial.hpp"
#include "rayproof/torus/frame.hpp"
#include "rayproof/torus/quartic.hpp"
#include "rayproof/torus/roots.hpp"
#include "rayproof/torus/torus.hpp"

namespace rayproof::detail {

/// The ray in the torus' local frame, shifted and scaled: world point e + t d corresponds to
/// local point o + τ dl with t = t_shift + 2^k τ / length.
template <class T>
struct TorusLocalRay {
    Vec3<T> o{}, dl{};   ///< local origin (scaled by 2^-k) and unit direction, axis = z
    T R{}, r{};          ///< radii scaled by 2^-k (max(R, r) in [1/2, 1))
    T t_shift{};         ///< world t of the local origin
    T length{};          ///< |ray.direction|
    int k = 0;           ///< scale exponent
};

/// Roots of the local quartic mapped back to world t, sorted, double roots twice; the window is
/// (t_min, t_max] widened by the rounding of the maps, so the caller filters in world t.
template <class T>
struct TorusCandidates {
    std::array<T, 4> t{};
    int count = 0;
};

/// A root of the local quartic lies within |τ| <= |o| + R + r (the torus is inside the ball of
/// radius R + r and dl is unit); the solver searches |τ| <= 2(|o| + R + r), the factor 2 leaving
/// room for roots of the rounded quartic that the rounding moved outwards.
inline constexpr int torus_root_bound_factor = 2;

template <class T>
RAYPROOF_INLINE TorusLocalRay<T> torus_local_ray(const Ray<T>& ray, const Torus<T>& torus) noexcept
{
    TorusLocalRay<T> L;
    // Step 1: normalise the direction (and the axis), keeping |d| for the way back.
    const UnitAndLength<T> du = unit_and_length(ray.direction);
    const UnitAndLength<T> nu = unit_and_length(torus.axis);
    L.length = du.length;
    // Step 2 (POV-Ray's torus: move the ray origin close to the torus first): the point of the
    // line nearest the centre, t_shift = -(q0·d)/(d·d). Coefficients are then formed with
    // |o| <= R + r for every ray that meets the bounding ball, instead of |e - c|. (Shifting only
    // far origins was tried: keeping origins within 2(R + r) unshifted made coefficients up to
    // ~2^6 larger and the measured errors ~20x worse, and did not help roots near t = 0, whose
    // error the frame rotation already makes absolute, ~u·|e - c|.)
    const Vec3<T> q0 = ray.origin - torus.center;
    L.t_shift = -glm::dot(q0, du.unit) / du.length;
    const Vec3<T> qs = q0 + L.t_shift * ray.direction;
    // Step 3: coordinates in an orthonormal frame around the axis (Duff et al. 2017), axis = z.
    const Frame<T> f = frame_around(nu.unit);
    // Step 4: scale lengths by 2^-k (exact) so that max(R, r) lies in [1/2, 1): coefficients of
    // order 1, no over/underflow for any finite torus.
    L.k = std::ilogb(std::max(torus.major, torus.minor)) + 1;
    const Vec3<T> ol = f.to_local(qs);
    L.o = Vec3<T>(std::ldexp(ol.x, -L.k), std::ldexp(ol.y, -L.k), std::ldexp(ol.z, -L.k));
    L.dl = f.to_local(du.unit);
    L.R = std::ldexp(torus.major, -L.k);
    L.r = std::ldexp(torus.minor, -L.k);
    return L;
}

/// The local τ of world t (plus a first-order bound of the rounding of both maps, γ_4 of the
/// terms: each map is at most three roundings). Infinite t gives ±inf.
template <class T>
RAYPROOF_INLINE T torus_local_t(const TorusLocalRay<T>& L, T t, T& margin) noexcept
{
    const T tau = std::ldexp((t - L.t_shift) * L.length, -L.k);
    margin = gamma<T>(4) * (std::ldexp((std::abs(t) + std::abs(L.t_shift)) * L.length, -L.k) + std::abs(tau));
    return tau;
}

/// Yuksel's method up to the world candidates (shared by torus_method::Yuksel and ::Polished).
/// `wide_tangency`: add the coefficient error bounds to the solver's tangency tolerance (for
/// callers that re-decide every reported touch, as Polished does); without it the tolerance is
/// the evaluation error bound μ alone.
template <class T>
inline TorusCandidates<T> torus_yuksel_candidates(const Ray<T>& ray, const Torus<T>& torus, bool wide_tangency,
                                                  PolyStats* stats = nullptr) noexcept
{
    TorusCandidates<T> out;
    const TorusLocalRay<T> L = torus_local_ray(ray, torus);
    // Step 5: the local quartic and its coefficient error bounds (torus/quartic.hpp).
    const TorusQuartic<T> q = local_quartic(L.o, L.dl, L.R, L.r);
    // Step 6: the window (t_min, t_max] in local τ, widened by the maps' rounding and clipped to
    // the root bound.
    const T bound = T(torus_root_bound_factor) * (std::sqrt(glm::dot(L.o, L.o)) + L.R + L.r);
    T m0, m1;
    const T tau0 = torus_local_t(L, ray.t_min, m0);
    const T tau1 = torus_local_t(L, std::min(ray.t_max, std::numeric_limits<T>::max()), m1);
    const T x0 = std::max(-bound, tau0 - m0), x1 = std::min(bound, tau1 + m1);
    if (!(x0 <= x1)) return out;
    // Step 7: Yuksel's root finder (detail/polynomial.hpp); critical points with |F̂| within the
    // tolerance are tangent touches (double roots, reported twice).
    const PolyRoots<T, 4> pr = polynomial_roots(q.c, x0, x1, wide_tangency ? &q.err : nullptr, stats);
    // Step 8: back to world t = t_shift + 2^k τ / |d|.
    for (int i = 0; i < pr.count; ++i)
        out.t[static_cast<std::size_t>(out.count++)] =
            L.t_shift + std::ldexp(pr.x[static_cast<std::size_t>(i)] / L.length, L.k);
    return out;
}

} // namespace rayproof::detail

namespace rayproof::torus_method {

/// yuksel — the quartic formed close to the torus and solved by bracketing (steps in
/// detail::torus_yuksel_candidates): normalise the direction; move the origin to the point of
/// the line nearest the centre (POV-Ray's torus); express the ray in an orthonormal frame around
/// the axis (Duff et al. 2017) and scale lengths by a power of two near max(R, r); form the local
/// quartic (torus/quartic.hpp, constant term from the factorised F) with first-order error
/// bounds; find its real roots in the shifted window with Yuksel's root finder (HPG 2022,
/// detail/polynomial.hpp); shift t back. Normal: torus.hpp's normal() at e + t d.
///
/// Numerics contract: none claimed — measured only (docs/numerics_torus.md). Expected behaviour:
/// - far tori: the shift removes the |e - c|⁴ cancellation; what remains is the rounding of
///   e - c and of the shift itself, a perturbation of the ray of ~u·|e - c| (an ULP or so of t);
///   the error of t is absolute, ~u·(|e - c| + R + r)/|d| (shift, frame rotation), so a root
///   much nearer the origin than that (a secondary ray leaving a surface close to the torus)
///   loses relative accuracy — measured 516 ULP (double), 1.3e3 (float) at t ~ 1e-3·(R + r)/|d|;
/// - measured (docs/numerics_torus.md): median ~0.3 ULP, p99 ~1-3 ULP on generic and far tori
///   (up to 1e6 R: naive has failed completely by 1e2 R in float, 1e4 R in double);
/// - thin tori (r << R): the quartic's conditioning costs ~R/r: relative t errors ~u·R/r·(a few);
/// - grazing rays: critical points with |F̂| within Higham's evaluation error bound μ are tangent
///   hits (double roots, reported twice by torus_roots): a ray-to-tube distance window of
///   ~u·(R + r)²/r·(a few). The rounding of the coefficients, of the same order, is deliberately
///   left out of this tolerance: with it, the two crossings of a 2^-10-thin tube in float merge
///   into one "touch" at the tube's centre (measured; Polished re-decides every touch in W and
///   uses the wide tolerance). Near-tangent rays are therefore decided by rounding either way;
///   double roots are located to ~sqrt(u)·r;
/// - rays along the axis: the frame makes the radial terms (dx² + dy², ox dx + oy dy) exact-ish
///   instead of cancelling; a ring torus (r < R) is missed, exactly as it must be.
/// Inputs: NaN/Inf anywhere, zero direction, degenerate torus (R <= 0, r <= 0, zero axis),
/// t_min >= t_max: miss. Never reports a NaN or infinite t. Hit::t_error = +inf.
struct Yuksel {
    static constexpr const char* name = "yuksel";

    template <class T>
    static TorusRoots<T> roots(const Ray<T>& ray, const Torus<T>& torus) noexcept
    {
        if (!detail::torus_candidate(ray, torus)) return {};
        const detail::TorusCandidates<T> c = detail::torus_yuksel_candidates(ray, torus, false);
        return detail::roots_in_window(c.t, c.count, ray.t_min, ray.t_max);
    }

    /// First root as a Hit (normal: torus.hpp's normal() at e + t d, in T).
    template <class T>
    static std::optional<Hit<T>> intersect(const Ray<T>& ray, const Torus<T>& torus) noexcept
    {
        return detail::first_hit(ray, torus, roots(ray, torus));
    }
};

inline constexpr Yuksel yuksel{};

} // namespace rayproof::torus_method
