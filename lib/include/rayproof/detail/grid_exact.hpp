// rayproof/detail/grid_exact.hpp — the two exact sign predicates of the exact grid traversal:
// a floating-point filter with a rigorous error bound, ExactFloat as the fallback.
//
// With the ray p(t) = o + t·d, a crossing of plane b on axis a happens at t_a = (b - o_a)/d_a. The
// traversal never divides to decide; it only needs the signs of
//   cross(B, e, b, a) = (B - o_e)·d_a - (b - o_a)·d_e    (compares t_e = (B - o_e)/d_e with t_a:
//                                                        sign(t_e - t_a) = sign(cross)·sign(d_e)·sign(d_a);
//                                                        and x_a(t_e) with b: sign(x_a(t_e) - b) =
//                                                        sign(cross)·sign(d_e), valid for d_a = 0 too)
//   offset(tau, a, b)  = (o_a - b) + tau·d_a             (= x_a(tau) - b, and sign(t_a - tau) =
//                                                        -sign(offset)·sign(d_a))
// Both are evaluated in double (float inputs are widened exactly).
//
// Filter bound (Higham's model fl(x op y) = (x op y)(1 + δ) + η, |δ| <= u, |η| <= η_min for
// products only). For r = fl(fl(s1·p) - fl(s2·q)) with s_i = fl(x_i - y_i):
//   each product carries (1 + δ)(1 + δ') plus η: |fl(s·p) - S·P| <= γ_2|S·P| + η, and
//   |S·P| <= (|fl(s·p)| + η)/(1 - γ_2); the final subtraction adds u·|p1 - p2|. Altogether
//   |r - exact| <= (u + γ_2/(1 - γ_2))(|p1| + |p2|) + 3η <= γ_4(|p1| + |p2|) + 3η.
// The bound is itself evaluated in floating point (three roundings, each at most a factor
// (1 - u) low), so γ_8(|p1| + |p2|) + 4η is used: a proven bound. The same bound covers offset
// (one product, one subtraction, one addition: <= γ_2(|s| + |p|) + 2η). If |r| exceeds the bound
// the sign of r is the exact sign; otherwise (including overflow to inf or NaN in the filter) the
// sign is computed exactly with ExactFloat (exact for every finite double input).
#pragma once

#include <cmath>

#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/float_bounds.hpp"

namespace rayproof::detail {

/// Rigorous filter bound for r = p1 - p2 (or s + p) computed as above.
inline double grid_filter_bound(double p1, double p2) noexcept
{
    constexpr double g8 = gamma<double>(8);
    return g8 * (std::abs(p1) + std::abs(p2)) + 4.0 * underflow_eta<double>();
}

inline int sign_of(double r) noexcept { return r > 0 ? 1 : (r < 0 ? -1 : 0); }

/// Exact sign of (B - oe)·da - (b - oa)·de for finite doubles.
inline int grid_cross_sign(double B, double oe, double de, double b, double oa, double da) noexcept
{
    const double p1 = (B - oe) * da;
    const double p2 = (b - oa) * de;
    const double r = p1 - p2;
    if (std::abs(r) > grid_filter_bound(p1, p2)) return sign_of(r);
    using X = ExactFloat;
    const X e = (X(B) - X(oe)) * X(da) - (X(b) - X(oa)) * X(de);
    return e.sign();
}

/// Exact sign of (oa - b) + tau·da for finite doubles.
inline int grid_offset_sign(double tau, double oa, double da, double b) noexcept
{
    const double s = oa - b;
    const double p = tau * da;
    const double r = s + p;
    if (std::abs(r) > grid_filter_bound(s, p)) return sign_of(r);
    using X = ExactFloat;
    const X e = (X(oa) - X(b)) + X(tau) * X(da);
    return e.sign();
}

/// The nearest T to (b - o)/d (d != 0), computed as fl(fl(b - o)/d) in double and then rounded to
/// T: relative error <= γ_2 (double) plus, for float, half an ulp of float; absolute error up to
/// the smallest double subnormal when the quotient underflows. Saturates to ±max(T) beyond the
/// range of T (a valid ray's parameters are finite by convention).
template <class T>
inline T grid_crossing_value(double b, double o, double d) noexcept
{
    const double q = (b - o) / d;
    const double big = double(std::numeric_limits<T>::max());
    if (!(std::abs(q) <= big)) return q > 0 ? std::numeric_limits<T>::max() : -std::numeric_limits<T>::max();
    return static_cast<T>(q);
}

} // namespace rayproof::detail
