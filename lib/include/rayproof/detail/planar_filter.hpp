// rayproof/detail/planar_filter.hpp — the floating-point filter of the certified planar methods:
// the ray–plane terms N = -(D + n·e), M = n·d with rigorous forward error bounds (Higham ch. 3;
// pbrt-v4 §6.8) and an enclosure of t = N/M. Derivations in docs/numerics_planar.md.
//
// The bounds assume that nothing under- or overflows in W except where an η term is added. The
// caller guarantees it (certified plane/polygon: float inputs in double; double inputs in double
// only inside the magnitude domain of in_plane_filter_domain, otherwise in x87 long double).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/enclosure.hpp"
#include "rayproof/detail/materialize.hpp"
#include "rayproof/plane/plane.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)

namespace rayproof::detail {

/// A ray–plane query converted exactly to W (float -> double, double -> long double are exact).
/// t_min/t_max are clamped to the finite range of the input type T (see Ray).
template <class W>
struct PlaneQuery {
    Vec3<W> e, d, n;
    W dd;           // the plane's D
    W t_min, t_max; // clamped to [-max T, max T]
};

template <class W, class T>
RAYPROOF_INLINE PlaneQuery<W> make_plane_query(const Ray<T>& ray, const Plane<T>& plane) noexcept
{
    const T big = std::numeric_limits<T>::max();
    PlaneQuery<W> q;
    q.e = widen<W>(ray.origin);
    q.d = widen<W>(ray.direction);
    q.n = widen<W>(plane.normal);
    q.dd = static_cast<W>(plane.d);
    q.t_min = static_cast<W>(std::max(ray.t_min, -big));
    q.t_max = static_cast<W>(std::min(ray.t_max, big));
    return q;
}

/// The double-precision filter is proven for double inputs whose normal, origin, direction and
/// D components are zero or of magnitude in [2^-120, 2^120]: then every product n_i e_i, n_i d_i
/// is a multiple of 2^-344 below 2^240, so a non-zero M or N exceeds 2^-344, |t| < 2^587, and no
/// operation of the plane filter or of the hit-point enclosure under- or overflows
/// (docs/numerics_planar.md, "domain"). Float inputs need no check.
inline bool in_plane_filter_domain(const Ray<double>& ray, const Plane<double>& plane) noexcept
{
    constexpr double lo = 0x1p-120, hi = 0x1p120;
    auto ok = [](double x) {
        const double m = std::abs(x);
        return m == 0.0 || (m >= lo && m <= hi);
    };
    return ok(ray.origin.x) && ok(ray.origin.y) && ok(ray.origin.z) && ok(ray.direction.x) &&
           ok(ray.direction.y) && ok(ray.direction.z) && ok(plane.normal.x) && ok(plane.normal.y) &&
           ok(plane.normal.z) && ok(plane.d);
}

/// N~ and M~ with |N~ - N| <= e_n, |M~ - M| <= e_m. Dot products of three terms: γ_3 relative to
/// the sum of the absolute products (Higham, eq. 3.5); N adds D: γ_4.
template <class W>
struct PlaneTerms {
    W num, e_num; // N = -(D + n·e)
    W den, e_den; // M = n·d
};

template <class W>
RAYPROOF_INLINE PlaneTerms<W> plane_terms(const PlaneQuery<W>& q) noexcept
{
    PlaneTerms<W> k;
    k.den = glm::dot(q.n, q.d);
    k.num = -(q.dd + glm::dot(q.n, q.e));
    const Vec3<W> an = rayproof::abs(q.n);
    k.e_den = inflate(gamma<W>(3) * glm::dot(an, rayproof::abs(q.d)));
    k.e_num = inflate(gamma<W>(4) * (std::abs(q.dd) + glm::dot(an, rayproof::abs(q.e))));
    return k;
}

/// Enclosure of N/M from N~ ± e_n and M~ ± e_m (any origin of the bounds: the filter or
/// ExactFloat::to), with one division. With i~ = fl(1/M~), t~ = fl(N~ i~), r = e_m |i~| (the
/// relative error of M~, rounded upward by the factor 1 + γ_4) and t0 = N~/M~:
///   |t0 - N/M| <= (e_n + |t0| e_m)/(|M~| - e_m) = (e_n/|M~| + |t0| r')/(1 - r'),  r' = e_m/|M~| <= r,
///   1/(1 - r') <= 1 + 2r' for r' <= 1/2,   |t~ - t0| <= γ_2|t0|,   |t0| <= |t~|(1 + γ_2),
/// so err = inflate((e_n|i~| + |t~| r)(1 + 2r)(1 + γ_4) + γ_4|t~|) + η. Needs r < 1/2; otherwise,
/// or if t~ or the bound is not finite, the result is {0, +inf}: nothing proven (a finite centre,
/// so that compare_enclosure undecides instead of comparing infinities).
template <class W>
RAYPROOF_INLINE Enclosure<W> quotient_enclosure(W num, W e_num, W den, W e_den) noexcept
{
    Enclosure<W> res;
    if (!(den != W(0))) return {W(0), std::numeric_limits<W>::infinity()}; // (no division by zero)
    const W inv = W(1) / den;
    const W ai = std::abs(inv);
    const W r = e_den * ai * (W(1) + gamma<W>(4)); // >= e_m/|M~| despite the roundings of i~ and r
    res.t = num * inv;
    const W at = std::abs(res.t);
    // (|i~| >= the smallest normal: 1/M~ did not underflow.)
    if (!(r < W(0.5) && at <= std::numeric_limits<W>::max() && ai >= std::numeric_limits<W>::min()))
        return {W(0), std::numeric_limits<W>::infinity()}; // finite centre: compares undecided
    res.err = inflate((e_num * ai + at * r) * (W(1) + W(2) * r) * (W(1) + gamma<W>(4)) + gamma<W>(4) * at) +
              underflow_eta<W>();
    if (!(res.err <= std::numeric_limits<W>::max())) return {W(0), std::numeric_limits<W>::infinity()};
    return res;
}

/// +1 / -1 if x > 0 / x < 0 with proof (x known as x~ ± err), 0 otherwise — and 0 whenever x~ is
/// not finite: a value computed by + - × only is non-finite as soon as any intermediate
/// overflowed, so a finite x~ certifies that the error model (no overflow) held.
template <class W>
RAYPROOF_INLINE int proven_sign_finite(W x, W err) noexcept
{
    if (!(std::abs(x) <= std::numeric_limits<W>::max())) return 0;
    return proven_sign(x, err);
}

} // namespace rayproof::detail
