// rayproof/detail/triangle_filter.hpp — stage 1 of the certified ray–triangle method: the signs of
// the three edge triple products and the enclosure of t = N/M in floating point with rigorous
// forward error bounds (Higham, "Accuracy and Stability of Numerical Algorithms", ch. 3; pbrt-v4
// §6.8). It decides with proof or says "undecided". Derivations: docs/numerics_triangle_box.md,
// "certified, stage 1".
//
// Exact quantities (p_i = v_i - e, E_0 = v2 - v1, E_1 = v0 - v2, E_2 = v1 - v0):
//   w_0 = d·(p_1 × E_0) = d·(p_1 × p_2),  w_1 = d·(p_2 × E_1),  w_2 = d·(p_0 × E_2)
//   (the Plücker side of the ray line against each edge; w_i is the weight of v_i),
//   n = E_1 × E_2 = (v1 - v0) × (v2 - v0),  M = d·n = w_0 + w_1 + w_2,  N = p_0·n,  t = N/M.
// The line meets the closed triangle iff the w_i are not of mixed signs and not all zero (then
// M != 0: not edge-on, not degenerate); the hit is t = N/M, counted iff t_min < t <= t_max.
// Requires that nothing under- or overflows in W except the quotient N/M (whose η is added):
// the caller guarantees it (float inputs in double; double inputs in double inside the magnitude
// domain of certified.hpp, otherwise in the wide long double).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/enclosure.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::detail {

/// A ray–triangle query converted exactly to W (float -> double, double -> long double are
/// exact). t_min/t_max are clamped to the finite range of the input type T (see Ray).
template <class W>
struct TriangleQuery {
    Vec3<W> e, d, v0, v1, v2;
    W t_min, t_max;
};

template <class W, class T>
RAYPROOF_INLINE TriangleQuery<W> make_triangle_query(const Ray<T>& ray, const Triangle<T>& tri) noexcept
{
    const T big = std::numeric_limits<T>::max();
    TriangleQuery<W> q;
    q.e = widen<W>(ray.origin);
    q.d = widen<W>(ray.direction);
    q.v0 = widen<W>(tri.v0);
    q.v1 = widen<W>(tri.v1);
    q.v2 = widen<W>(tri.v2);
    q.t_min = static_cast<W>(std::max(ray.t_min, -big));
    q.t_max = static_cast<W>(std::min(ray.t_max, big));
    return q;
}

/// Outcome of a ray–triangle decision.
enum class TriangleOutcome : unsigned char { miss, hit, undecided };

/// (|x| × |y|) component-wise with the absolute values of both products: the sums bounding the
/// error of a cross product.
template <class W>
RAYPROOF_INLINE Vec3<W> triangle_abs_cross(const Vec3<W>& x, const Vec3<W>& y) noexcept
{
    const Vec3<W> ax = rayproof::abs(x), ay = rayproof::abs(y);
    return Vec3<W>(ax.y * ay.z + ax.z * ay.y, ax.z * ay.x + ax.x * ay.z, ax.x * ay.y + ax.y * ay.x);
}

/// Enclosure of N/M from N~ ± e_n and M~ ± e_m. With t0 = N~/M~ and t~ = fl(t0):
///   |t0 - N/M| <= (e_n + |t0| e_m) / (|M~| - e_m),  |t~ - t0| <= u|t0| + η,  |t0| <= |t~|(1 + γ_1)
/// (+ η). Needs |M~| > e_m (else err = +inf); a non-finite t~ or bound also gives +inf.
template <class W>
RAYPROOF_INLINE Enclosure<W> triangle_quotient(W num, W e_num, W den, W e_den) noexcept
{
    Enclosure<W> r;
    const W ad = std::abs(den);
    if (!(ad > e_den)) return r; // err = inf
    r.t = num / den;
    const W at = std::abs(r.t);
    const W at0 = at * (W(1) + gamma<W>(1)) + underflow_eta<W>(); // >= |t0|
    r.err = inflate((e_num + at0 * e_den) / (ad - e_den) + unit_roundoff<W>() * at0) + underflow_eta<W>();
    if (!(at <= std::numeric_limits<W>::max() && r.err <= std::numeric_limits<W>::max()))
        r.err = std::numeric_limits<W>::infinity();
    return r;
}

/// What stage 1 computed: the outcome, and for hits the enclosure of t, the barycentric weights
/// and the normal vector with its error bound.
template <class W>
struct TriangleFilterResult {
    TriangleOutcome outcome = TriangleOutcome::undecided;
    Enclosure<W> t;
    W u = W(0), v = W(0);  // w_1/M, w_2/M (hits)
    Vec3<W> n{};           // (v1 - v0) × (v2 - v0) as computed (hits)
    W e_n = W(0);          // bound on every component's error of n
};

/// Stage 1 (see the header comment). Each w_i, M (both forms), N is a sum of six products of
/// three rounded factors: its error is <= γ_16 times the same sum of absolute values.
template <class W>
RAYPROOF_INLINE TriangleFilterResult<W> triangle_filter(const TriangleQuery<W>& q) noexcept
{
    TriangleFilterResult<W> r;
    const Vec3<W>& d = q.d;
    const Vec3<W> ad = rayproof::abs(d);
    const Vec3<W> p0 = q.v0 - q.e, p1 = q.v1 - q.e, p2 = q.v2 - q.e;
    const Vec3<W> E0 = q.v2 - q.v1, E1 = q.v0 - q.v2, E2 = q.v1 - q.v0;
    const W g16 = gamma<W>(16);

    // Plücker signs of the ray line against the three edges.
    const W w0 = glm::dot(d, glm::cross(p1, E0));
    const W w1 = glm::dot(d, glm::cross(p2, E1));
    const W w2 = glm::dot(d, glm::cross(p0, E2));
    const W ew0 = g16 * glm::dot(ad, triangle_abs_cross(p1, E0));
    const W ew1 = g16 * glm::dot(ad, triangle_abs_cross(p2, E1));
    const W ew2 = g16 * glm::dot(ad, triangle_abs_cross(p0, E2));
    const int s0 = proven_sign(w0, ew0), s1 = proven_sign(w1, ew1), s2 = proven_sign(w2, ew2);
    if ((s0 > 0 || s1 > 0 || s2 > 0) && (s0 < 0 || s1 < 0 || s2 < 0)) {
        r.outcome = TriangleOutcome::miss; // mixed signs proven: the line passes outside
        return r;
    }
    if (!(s0 != 0 && s0 == s1 && s1 == s2)) return r; // near an edge/vertex, edge-on, degenerate

    // The line meets the open triangle; M != 0 with sign s0. Enclose M two ways, keep the tighter.
    const Vec3<W> n = glm::cross(E1, E2);
    const Vec3<W> pn = triangle_abs_cross(E1, E2);
    const W m1 = w0 + w1 + w2;
    const W em1 = inflate(ew0 + ew1 + ew2 + gamma<W>(2) * (std::abs(w0) + std::abs(w1) + std::abs(w2)));
    const W m2 = glm::dot(d, n);
    const W em2 = g16 * glm::dot(ad, pn);
    const bool first = em1 <= em2;
    const W m = first ? m1 : m2, em = first ? em1 : em2;
    const W num = glm::dot(p0, n);
    const W e_num = g16 * glm::dot(rayproof::abs(p0), pn);
    r.t = triangle_quotient(num, e_num, m, em);
    const int lo = compare_enclosure(r.t, q.t_min); // +1: t > t_min proven, -1: t <= t_min proven
    const int hi = compare_enclosure(r.t, q.t_max); // -1: t <= t_max proven, +1: t > t_max proven
    if (lo < 0 || hi > 0) {
        r.outcome = TriangleOutcome::miss;
        return r;
    }
    if (lo > 0 && hi < 0) {
        r.outcome = TriangleOutcome::hit;
        r.u = w1 / m;
        r.v = w2 / m;
        r.n = n;
        r.e_n = g16 * std::max(std::max(pn.x, pn.y), pn.z);
    }
    return r;
}

} // namespace rayproof::detail
