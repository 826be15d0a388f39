// rayproof/detail/poly_newton.hpp — the root of a polynomial inside a sign-changing bracket:
// Newton's method safeguarded by bisection.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/poly_eval.hpp"

namespace rayproof::detail {

/// Counters of one root-finder call (tests and measurements; pass nullptr otherwise).
struct PolyStats {
    int evaluations = 0;    ///< Horner evaluations of p (with bound) over all levels
    int brackets = 0;       ///< safeguarded Newton calls
    int max_iterations = 0; ///< largest iteration count of one bracket
    int capped = 0;         ///< brackets that stopped at the iteration cap (never observed so far)
};

/// Newton steps allowed per bracket before it is finished by bisection alone: bits(T) (32 for
/// float, 64 for double). Newton converges quadratically from inside a monotonic bracket, so a
/// handful suffice (the tests record the maximum); the budget only makes the iteration count
/// provably finite.
template <class T>
constexpr int poly_newton_budget() noexcept
{
    return 8 * static_cast<int>(sizeof(T) > 8 ? 10 : sizeof(T));
}

/// Newton steps taken after the first pseudo-root (see safeguarded_newton): a step from a
/// pseudo-root lands within the actual rounding noise of the root; a second or third step
/// only helps when that noise is far below the bound, and is kept only if it halves the step.
inline constexpr int poly_polish_steps = 3;

// ---- Bisection in the order of the floats (any finite bracket in at most bits(T) steps) --------
namespace poly_detail {
template <class T>
using KeyOf = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

/// Monotone map of a float/double onto unsigned integers (-0 and +0 adjacent).
template <class T>
RAYPROOF_INLINE KeyOf<T> ordered_key(T x) noexcept
{
    using U = KeyOf<T>;
    constexpr U sign = U(1) << (8 * sizeof(U) - 1);
    U u;
    std::memcpy(&u, &x, sizeof u);
    return (u & sign) ? U(~u) : U(u | sign);
}

template <class T>
RAYPROOF_INLINE T from_ordered_key(KeyOf<T> k) noexcept
{
    using U = KeyOf<T>;
    constexpr U sign = U(1) << (8 * sizeof(U) - 1);
    const U u = (k & sign) ? U(k & ~sign) : U(~k);
    T x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}
} // namespace poly_detail

/// The bisection point of [a, b] (a < b finite): the median float of the bracket (midpoint of
/// the ordered-integer keys) for float/double — the arithmetic midpoint when a and b have one
/// sign and lie within a factor 2, the geometric-like midpoint of the exponents otherwise, and
/// exactly halving the number of floats either way; the arithmetic midpoint for other types.
/// Returns a or b only when no float lies strictly between them.
template <class T>
RAYPROOF_INLINE T bisection_point(T a, T b) noexcept
{
    if constexpr (std::numeric_limits<T>::is_iec559 && (sizeof(T) == 4 || sizeof(T) == 8)) {
        const auto ka = poly_detail::ordered_key(a), kb = poly_detail::ordered_key(b);
        return poly_detail::from_ordered_key<T>(ka + (kb - ka) / 2);
    } else { // no bit layout to rely on: a/2 + b/2 cannot overflow
        const T m = a / T(2) + b / T(2);
        return std::min(std::max(m, a), b);
    }
}

/// Hard cap on the iterations of one bracket: bits(T) + 1 bisections (each halves the number of
/// floats in the bracket: median-float bisection; Newton steps only shrink it) + the Newton budget
/// + the polishing steps, i.e. 2·bits(T) + 4 = 68 (float), 132 (double). Not reachable for
/// float/double (other types bisect arithmetically; for them it only guarantees termination).
template <class T>
constexpr int poly_max_iterations() noexcept
{
    return 2 * poly_newton_budget<T>() + poly_polish_steps + 1;
}

// ---- Safeguarded Newton iteration (Yuksel 2022 §3: Newton inside a monotonic bracket with a
// bisection fallback; safeguard of Press et al., "Numerical Recipes", §9.4 rtsafe) ---------------
/// The root of p in the open bracket (a, b), a < b finite, given p(a) = ya and p(b) = yb of
/// opposite strict signs; dp holds the coefficients of p'. The iterate never leaves [a, b].
///
/// Step choice: the Newton step from x is taken when it lands strictly inside the shrunken
/// bracket, is at most half the step before last (rtsafe), and the Newton budget is not spent;
/// otherwise the bracket is bisected at its median float.
///
/// Stopping rule (no tolerance argument): the iteration returns
///   - x with p̂(x) = 0; or
///   - once |p̂(x)| <= the running error bound μ(x) (x is a pseudo-root: an exact root of p with
///     coefficients perturbed by about 2γ_1 relative), after at most poly_polish_steps further
///     Newton steps, each kept only while it stays inside the bracket and (after the first)
///     at least halves the previous step — the quadratic phase ends where rounding noise, usually
///     far below the bound μ, takes over; or
///   - when no float lies strictly inside the bracket, the end with the smaller |p̂|;
///   - at the latest after poly_max_iterations<T>() iterations (not reachable for float/double,
///     see there), the bracket end with the smaller |p̂|.
/// Accuracy: for a root of multiplicity one this gives |x̂ - x*| <~ μ(x*)/|p'(x*)| (the backward
/// error μ times the condition number 1/|p'|), typically within a few ULP of the root of the
/// computed coefficients; for a cluster of roots, any point of the cluster's pseudo-zero set.
template <class T, std::size_t M>
inline T safeguarded_newton(const std::array<T, M>& p, const std::array<T, M - 1>& dp, T a, T b, T ya, T yb,
                            PolyStats* stats) noexcept
{
    const bool neg_at_a = ya < T(0);
    T fa = std::abs(ya), fb = std::abs(yb);
    T x = a / T(2) + b / T(2); // Yuksel starts in the middle of the monotonic interval
    if (!(x > a && x < b)) x = bisection_point(a, b);
    if (!(x > a && x < b)) return fa <= fb ? a : b;
    T dx = b - a, dx_old = dx; // may be +inf for a huge bracket: the comparisons below stay valid
    int newton_left = poly_newton_budget<T>();
    int polish = 0;
    if (stats) ++stats->brackets;
    for (int it = 1;; ++it) {
        if (stats) {
            ++stats->evaluations;
            stats->max_iterations = std::max(stats->max_iterations, it);
        }
        const PolyValue<T> v = horner_bounded(p, x);
        if (v.value == T(0)) return x;
        const bool pseudo_root = std::abs(v.value) <= v.bound && v.bound <= std::numeric_limits<T>::max();
        // Shrink the bracket (p is monotonic in it, so its sign tells the side).
        if ((v.value < T(0)) == neg_at_a) {
            a = x;
            fa = std::abs(v.value);
        } else {
            b = x;
            fb = std::abs(v.value);
        }
        const T xn = x - v.value / horner(dp, x); // NaN or inf when p'(x) = 0: rejected below
        const bool inside = xn > a && xn < b;
        if (pseudo_root) { // polishing phase: Newton while it still converges
            if (!inside || polish >= poly_polish_steps || (polish > 0 && !(T(2) * std::abs(xn - x) <= std::abs(dx))))
                return x;
            ++polish;
            dx_old = dx;
            dx = xn - x;
            x = xn;
            continue;
        }
        if (it >= poly_max_iterations<T>()) {
            if (stats) ++stats->capped;
            return fa <= fb ? a : b;
        }
        if (inside && newton_left > 0 && T(2) * std::abs(xn - x) <= std::abs(dx_old)) { // Newton, converging
            --newton_left;
            dx_old = dx;
            dx = xn - x;
            x = xn;
        } else { // bisection
            const T m = bisection_point(a, b);
            if (m == a || m == b) return fa <= fb ? a : b;
            dx_old = dx;
            dx = m - x;
            x = m;
        }
    }
}

} // namespace rayproof::detail
