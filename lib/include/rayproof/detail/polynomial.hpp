// rayproof/detail/polynomial.hpp — real roots of a polynomial of small degree inside an interval
// (C. Yuksel, "High-Performance Polynomial Root Finding for Graphics", Proc. ACM Comput. Graph.
// Interact. Tech. 5(3), HPG 2022).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/poly_eval.hpp"
#include "rayproof/detail/poly_newton.hpp"

namespace rayproof::detail {

/// Up to N real roots, sorted ascending; a root reported as double (see polynomial_roots) appears
/// twice in a row.
template <class T, int N>
struct PolyRoots {
    std::array<T, static_cast<std::size_t>(N)> x{};
    int count = 0;
};

namespace poly_detail {

template <class T, int N>
RAYPROOF_INLINE void push(PolyRoots<T, N>& out, T x) noexcept
{
    if (out.count < N) out.x[static_cast<std::size_t>(out.count++)] = x;
}

template <class T>
RAYPROOF_INLINE int sign_of(bool zero, T y) noexcept
{
    return zero ? 0 : (y > T(0) ? 1 : (y < T(0) ? -1 : 0));
}

// ---- Yuksel 2022 §3: the roots of p' split [x0, x1] into intervals on which p is monotonic;
// each interval whose ends have opposite signs holds exactly one root, found by safeguarded
// Newton. Recursion down to degree 1 (whose derivative, a constant, has no roots). ----------------
template <class T, int N>
PolyRoots<T, N> roots_in(const PolyCoeffs<T, N>& c, const PolyCoeffs<T, N>& err, T x0, T x1,
                         PolyStats* stats) noexcept
{
    static_assert(N >= 1, "degree at least 1");
    PolyRoots<T, N> out;
    // Step 1: the interval ends and the critical points (roots of p') strictly inside, sorted.
    std::array<T, static_cast<std::size_t>(N) + 1> pts{};
    std::size_t np = 0;
    pts[np++] = x0;
    std::array<T, static_cast<std::size_t>(N)> dc{};
    if constexpr (N >= 2) {
        dc = derivative(c);
        const PolyRoots<T, N - 1> crit = roots_in<T, N - 1>(dc, derivative_error(c, err), x0, x1, stats);
        for (int j = 0; j < crit.count; ++j) {
            const T xc = crit.x[static_cast<std::size_t>(j)];
            if (xc > pts[np - 1] && xc < x1) pts[np++] = xc; // drops duplicates (double roots of p')
        }
    } else {
        dc[0] = c[1];
    }
    if (x1 > x0) pts[np++] = x1;

    // Step 2: p at every point; a critical point whose |p̂| is within its error bound (evaluation
    // error μ plus the effect Σ err_i |x|^i of the caller's coefficient errors) counts as a zero.
    std::array<T, static_cast<std::size_t>(N) + 1> y{};
    std::array<bool, static_cast<std::size_t>(N) + 1> zero{};
    for (std::size_t i = 0; i < np; ++i) {
        const PolyValue<T> v = horner_bounded(c, pts[i]);
        if (stats) ++stats->evaluations;
        y[i] = v.value;
        const bool interior = i > 0 && i + 1 < np;
        const T tol = v.bound + horner_magnitude(err, pts[i]);
        zero[i] = v.value == T(0) || (interior && std::abs(v.value) <= tol && tol <= std::numeric_limits<T>::max());
    }

    // Step 3: walk the intervals in order, so that the output is sorted.
    for (std::size_t i = 0; i < np; ++i) {
        if (zero[i]) {
            // A zero at a critical point between two values of one sign is an extremum touching
            // zero: a double root (reported twice). Anything else counts once.
            bool twice = false;
            if (i > 0 && i + 1 < np) {
                const int sl = sign_of(zero[i - 1], y[i - 1]);
                const int sr = sign_of(zero[i + 1], y[i + 1]);
                twice = sl != 0 && sl == sr;
            }
            push(out, pts[i]);
            if (twice) push(out, pts[i]);
        }
        if (i + 1 < np && !zero[i] && !zero[i + 1] &&
            ((y[i] < T(0) && y[i + 1] > T(0)) || (y[i] > T(0) && y[i + 1] < T(0))))
            push(out, safeguarded_newton(c, dc, pts[i], pts[i + 1], y[i], y[i + 1], stats));
    }
    return out;
}

} // namespace poly_detail

/// The real roots of p(x) = Σ c[i] x^i (degree N = c.size() - 1, 1 <= N; degrees 2..6 are tested)
/// in the closed interval [x0, x1], sorted ascending, following Yuksel (HPG 2022): the roots of
/// p' (found recursively by the same procedure) bracket the monotonic pieces of p; every piece
/// whose ends have opposite signs is solved by Newton's method safeguarded by bisection
/// (detail/poly_newton.hpp, which states the stopping rule and the iteration cap).
///
/// `coefficient_error` (optional, non-negative): absolute error bounds of the coefficients, if
/// the caller computed them with rounding; they widen the tangency test below.
///
/// Numerics contract:
/// - Every reported root lies in [x0, x1] (iterates never leave their bracket); the output is
///   sorted; at most N values. Always terminates (each bracket stops after at most
///   poly_max_iterations<T>() iterations; the recursion depth is N).
/// - Simple roots with a sign change of the computed p̂ between two critical points are found
///   with the accuracy the evaluation allows: |x̂ - x*| <~ μ(x*)/|p'(x*)| (μ: Higham's running
///   error bound), typically a few ULP for well-separated roots; exact whenever p̂ vanishes there.
/// - Double roots / tangencies (no sign change): a critical point x* with |p̂(x*)| <= μ(x*) +
///   Σ coefficient_error[i]|x*|^i between two values of one sign is reported as a double root
///   (the value twice); within its error bound a zero at a critical point counts once otherwise.
///   Such a root is accurate only to the double-root condition, ~ sqrt(tolerance/|p''|). A
///   minimum that touches zero with a computed value above this tolerance is missed; two roots
///   closer than the error of the computed critical point between them may be missed or merged.
/// - Roots exactly at x0 or x1 are reported only if p̂ vanishes there exactly.
/// - Inputs: any NaN or infinite coefficient, error or bound, x0 > x1, or the zero polynomial:
///   no roots. Huge finite coefficients may overflow the evaluation to ±inf: signs stay
///   meaningful, Newton steps turn NaN and are replaced by bisection, pseudo-root and tangency
///   tests need a finite bound — the result is still in [x0, x1] and the call terminates.
template <class T, std::size_t M>
inline PolyRoots<T, static_cast<int>(M) - 1> polynomial_roots(const std::array<T, M>& c, T x0, T x1,
                                                              const std::array<T, M>* coefficient_error = nullptr,
                                                              PolyStats* stats = nullptr) noexcept
{
    constexpr int N = static_cast<int>(M) - 1;
    static_assert(N >= 1, "polynomial_roots needs degree >= 1");
    static_assert(!std::numeric_limits<T>::is_integer, "floating-point coefficients");
    std::array<T, M> err{};
    bool nonzero = false;
    for (std::size_t i = 0; i < M; ++i) {
        if (!is_finite(c[i])) return {};
        nonzero = nonzero || c[i] != T(0);
        if (coefficient_error) {
            err[i] = (*coefficient_error)[i];
            if (!(err[i] >= T(0) && err[i] <= std::numeric_limits<T>::max())) return {};
        }
    }
    if (!nonzero || !is_finite(x0) || !is_finite(x1) || !(x0 <= x1)) return {};
    return poly_detail::roots_in<T, N>(c, err, x0, x1, stats);
}

} // namespace rayproof::detail
