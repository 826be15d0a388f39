// rayproof/quadric/roots.hpp — the roots of f(e + t d) = A t² + 2 B t + C along a ray, as every
// quadric method reports them, and the two ways of solving that quadratic.
#pragma once

#include <cmath>
#include <limits>
#include <utility>

#include "rayproof/config.hpp"

namespace rayproof {

/// The real roots of the unrestricted quadratic f(e + t d) = a t² + 2 b t + c of a quadric shape
/// along the ray's whole line: t_min, t_max and the finite extent of a finite cylinder or cone
/// are NOT applied (the CSG step needs both ends; quadric_roots in quadric/intersect.hpp).
/// - count == 2: two roots, t0 <= t1 (a double root, tangency, has t0 == t1). A root may be ±inf
///   when its quotient overflows (|A| tiny: the ray is nearly parallel to an asymptotic direction).
/// - count == 1: t0 == t1 is the single root of the linear equation 2 b t + c = 0 (a == 0: a
///   ray parallel to a cylinder's axis, a cone's generator, a paraboloid's axis, or a plane).
/// - count == 0: no real root (negative or NaN discriminant, a == b == 0 — including a ray lying
///   in the surface, where f vanishes identically —, or invalid input); t0 = t1 = NaN.
/// a, b, c are the method's computed coefficients of the shape's defining function f (the same
/// f for every method, see each shape's header): the sign of f along the line follows from them
/// (inside is f < 0: between the roots when a > 0, outside them when a < 0; with count == 0 the
/// sign of c, or of a, holds everywhere). NaN for invalid input.
template <class T>
struct QuadricRoots {
    T t0 = std::numeric_limits<T>::quiet_NaN();
    T t1 = std::numeric_limits<T>::quiet_NaN();
    int count = 0;
    T a = std::numeric_limits<T>::quiet_NaN();
    T b = std::numeric_limits<T>::quiet_NaN();
    T c = std::numeric_limits<T>::quiet_NaN();
};

namespace detail {

/// Coefficients of A t² + 2 B t + C (note the factor 2 on B: the discriminant is B² - AC).
template <class T>
struct QuadraticCoefficients {
    T a;
    T b;
    T c;
};

/// Packs two candidate roots: NaN candidates are dropped, the rest sorted.
template <class T>
RAYPROOF_INLINE QuadricRoots<T> pack_roots(T r0, T r1, const QuadraticCoefficients<T>& k) noexcept
{
    QuadricRoots<T> out;
    out.a = k.a;
    out.b = k.b;
    out.c = k.c;
    if (r0 != r0) std::swap(r0, r1);
    if (r0 != r0) return out;
    if (r1 != r1) {
        out.t0 = out.t1 = r0;
        out.count = 1;
        return out;
    }
    if (r1 < r0) std::swap(r0, r1);
    out.t0 = r0;
    out.t1 = r1;
    out.count = 2;
    return out;
}

/// The textbook formula as written (the lecture's "insert the ray, solve the quadratic"):
/// D = B² - A C, t = (-B ± sqrt(D)) / A.
/// Numerics contract: none claimed — measured only. Cancels in -B + sqrt(D) when |AC| << B² (an
/// origin near the surface, or a small |A|); D itself cancels when B² ≈ AC (far shapes, grazing).
/// A == 0 (a linear equation) is NOT special-cased: the formula gives ±inf and 0/0 = NaN, so the
/// linear root is lost (count 1 with t0 = ±inf, i.e. a miss). D < 0 or NaN: count 0.
template <class T>
RAYPROOF_INLINE QuadricRoots<T> solve_textbook(const QuadraticCoefficients<T>& k) noexcept
{
    const T disc = k.b * k.b - k.a * k.c;
    if (!(disc >= T(0))) return pack_roots(std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN(), k);
    const T root = std::sqrt(disc);
    return pack_roots((-k.b - root) / k.a, (-k.b + root) / k.a, k);
}

/// The stable root selection of Press et al., "Numerical Recipes" §5.6, for A t² + 2 B t + C
/// with a given discriminant D = B² - AC: q = -(B + sign(B)·sqrt(D)), roots q/A and C/q (Vieta:
/// their product is C/A). The sum B + sign(B) sqrt(D) never cancels, so each root is as accurate
/// as q, A and C are (relative error a few u beyond theirs).
/// - A == 0: the linear equation 2 B t + C = 0, t = -(C/B)/2 (count 1); B == 0 too: count 0.
/// - q == 0 (B == 0 and D == 0, A != 0): the double root t = 0.
/// - D < 0, NaN or +inf (B² or AC overflowed: the range limit of the method): count 0.
/// Numerics contract: exactly the roots of the given coefficients up to these roundings; the
/// coefficients' own errors are the calling method's business.
template <class T>
RAYPROOF_INLINE QuadricRoots<T> solve_press(const QuadraticCoefficients<T>& k, T disc) noexcept
{
    const T nan = std::numeric_limits<T>::quiet_NaN();
    if (RAYPROOF_UNLIKELY(k.a == T(0))) {
        if (!(k.b != T(0))) return pack_roots(nan, nan, k);
        return pack_roots((k.c / k.b) * T(-0.5), nan, k);
    }
    if (!(disc >= T(0) && disc <= std::numeric_limits<T>::max())) return pack_roots(nan, nan, k);
    const T q = -(k.b + std::copysign(std::sqrt(disc), k.b));
    if (RAYPROOF_UNLIKELY(q == T(0))) return pack_roots(T(0), T(0), k);
    return pack_roots(q / k.a, k.c / q, k);
}

/// t_min < t <= t_max and t finite (NaN fails every comparison; t_max = +inf means the largest
/// finite T, so ±inf roots never count).
template <class T>
RAYPROOF_INLINE bool quadric_in_interval(T t, T t_min, T t_max) noexcept
{
    return t > t_min && t <= t_max && std::abs(t) <= std::numeric_limits<T>::max();
}

} // namespace detail
} // namespace rayproof
