// rayproof/detail/poly_closed_form.hpp — the closed-form quadratic, cubic and quartic solvers
// many ray tracers ship (J. Schwarze, "Cubic and Quartic Roots", Graphics Gems I, 1990:
// Cardano / Viète for the cubic, Ferrari's method via the resolvent cubic for the quartic).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/polynomial.hpp"

namespace rayproof::detail {

namespace closed_form_detail {

/// Sorted copy of the finite values among s[0..n).
template <class T, int N>
RAYPROOF_INLINE PolyRoots<T, N> finite_sorted(const T* s, int n) noexcept
{
    PolyRoots<T, N> out;
    for (int i = 0; i < n && out.count < N; ++i)
        if (is_finite(s[i])) out.x[static_cast<std::size_t>(out.count++)] = s[i];
    sort_ascending(out.x, out.count);
    return out;
}

// ---- Schwarze's SolveQuadric: x² + 2 p x + q = 0 in normal form, D = p² - q ------------------
template <class T>
RAYPROOF_INLINE int normal_quadratic(T p, T q, T* s) noexcept
{
    const T D = p * p - q;
    if (D == T(0)) {
        s[0] = -p;
        return 1;
    }
    if (D < T(0)) return 0;
    const T sq = std::sqrt(D); // NaN inputs fall through to NaN roots, which are dropped
    s[0] = sq - p;
    s[1] = -sq - p;
    return 2;
}

// ---- Schwarze's SolveCubic: x³ + A x² + B x + C = 0; x = y - A/3 gives y³ + 3 p y + 2 q = 0 ------
template <class T>
RAYPROOF_INLINE int normal_cubic(T A, T B, T C, T* s) noexcept
{
    const T sq_A = A * A;
    const T p = (-sq_A / T(3) + B) / T(3);
    const T q = (T(2) / T(27) * A * sq_A - A * B / T(3) + C) / T(2);
    const T cb_p = p * p * p;
    const T D = q * q + cb_p;
    int n;
    if (D == T(0)) {
        if (q == T(0)) { // one triple root
            s[0] = T(0);
            n = 1;
        } else { // one single and one double root
            const T u = std::cbrt(-q);
            s[0] = T(2) * u;
            s[1] = -u;
            n = 2;
        }
    } else if (D < T(0)) { // three real roots: Viète's trigonometric form
        // acos's argument is clamped to its domain (rounding can push it past ±1).
        const T arg = std::min(T(1), std::max(T(-1), -q / std::sqrt(-cb_p)));
        const T phi = std::acos(arg) / T(3);
        const T t = T(2) * std::sqrt(-p);
        const T pi_3 = T(1.0471975511965977461542144610931676L); // π/3
        s[0] = t * std::cos(phi); // the largest of the three
        s[1] = -t * std::cos(phi + pi_3);
        s[2] = -t * std::cos(phi - pi_3);
        n = 3;
    } else { // one real root: Cardano
        const T sqrt_D = std::sqrt(D);
        s[0] = std::cbrt(sqrt_D - q) - std::cbrt(sqrt_D + q);
        n = 1;
    }
    const T sub = A / T(3);
    for (int i = 0; i < n; ++i) s[i] -= sub;
    return n;
}

} // namespace closed_form_detail

/// Real roots of c[3] x³ + c[2] x² + c[1] x + c[0] by Schwarze's closed form (sorted, finite ones
/// only, no interval). Numerics contract: none claimed — the naive form, measured only. Exact
/// comparisons with 0 select the cases (Schwarze's IsZero tolerance is an absolute 1e-9, which
/// rayproof does not copy); a zero leading coefficient gives no roots (division by zero).
template <class T>
inline PolyRoots<T, 3> cubic_roots_closed_form(const std::array<T, 4>& c) noexcept
{
    T s[3];
    const int n = closed_form_detail::normal_cubic(c[2] / c[3], c[1] / c[3], c[0] / c[3], s);
    return closed_form_detail::finite_sorted<T, 3>(s, n);
}

/// Real roots of Σ c[i] x^i, i = 0..4, by Ferrari's method via the resolvent cubic, as in Schwarze
/// (Graphics Gems I, 1990): normal form x⁴ + A x³ + B x² + C x + D, x = y - A/4 gives the
/// depressed y⁴ + p y² + q y + r; z, the largest real root of the resolvent
/// z³ - (p/2) z² - r z + (r p/2 - q²/8) = 0, makes (y² + z)² = (v y - sign(q) u)² with
/// u = sqrt(z² - r), v = sqrt(2 z - p), which splits into two quadratics.
///
/// Numerics contract: none claimed — this is the "naive form", measured only. Known failures:
/// the normal form divides by c[4] and the depressed coefficients cancel (errors ~ u A⁴); the
/// resolvent's root carries the cubic's errors into u and v, so near-double roots (tangent rays)
/// appear, vanish or split at random; z² - r or 2z - p slightly negative from rounding would
/// drop all roots, so values within their own rounding bound (γ_2 (z² + |r|), γ_2 (2|z| + |p|):
/// derived from the last subtraction only) are taken as 0. Returns finite roots, sorted; a zero
/// leading coefficient gives no roots. NaN/Inf coefficients: no roots.
template <class T>
inline PolyRoots<T, 4> quartic_roots_ferrari(const std::array<T, 5>& c) noexcept
{
    using closed_form_detail::normal_cubic;
    using closed_form_detail::normal_quadratic;
    // Step 1: normal form and the depressed quartic y⁴ + p y² + q y + r (x = y - A/4).
    const T A = c[3] / c[4], B = c[2] / c[4], C = c[1] / c[4], D = c[0] / c[4];
    const T sq_A = A * A;
    const T p = T(-3) / T(8) * sq_A + B;
    const T q = sq_A * A / T(8) - A * B / T(2) + C;
    const T r = T(-3) / T(256) * sq_A * sq_A + sq_A * B / T(16) - A * C / T(4) + D;
    T s[4];
    int n = 0;
    if (r == T(0)) {
        // Step 2a: no absolute term, y (y³ + p y + q) = 0.
        n = normal_cubic(T(0), p, q, s);
        s[n++] = T(0);
    } else {
        // Step 2b: the resolvent cubic's largest real root (Schwarze takes s[0], the largest one in
        // the trigonometric case; the max also covers the double-root case).
        T z3[3];
        const int nz = normal_cubic(-p / T(2), -r, r * p / T(2) - q * q / T(8), z3);
        if (nz == 0) return {};
        T z = z3[0];
        for (int i = 1; i < nz; ++i) z = std::max(z, z3[i]);
        // Step 3: the two quadratics y² ± v y + z ∓ u (signs as Schwarze's, by the sign of q).
        T u = z * z - r;
        T v = T(2) * z - p;
        if (std::abs(u) <= gamma<T>(2) * (z * z + std::abs(r))) u = T(0);
        else if (u > T(0)) u = std::sqrt(u);
        else return {};
        if (std::abs(v) <= gamma<T>(2) * (T(2) * std::abs(z) + std::abs(p))) v = T(0);
        else if (v > T(0)) v = std::sqrt(v);
        else return {};
        const T vq = q < T(0) ? -v : v;
        n = normal_quadratic(vq / T(2), z - u, s);
        n += normal_quadratic(-vq / T(2), z + u, s + n);
    }
    // Step 4: resubstitute x = y - A/4.
    const T sub = A / T(4);
    for (int i = 0; i < n; ++i) s[i] -= sub;
    return closed_form_detail::finite_sorted<T, 4>(s, n);
}

} // namespace rayproof::detail
