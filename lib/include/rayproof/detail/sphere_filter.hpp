// rayproof/detail/sphere_filter.hpp — stage 1 of the certified ray–sphere method: floating-point
// evaluation with rigorous forward error bounds (Higham ch. 3; pbrt-v4 §6.8). It decides with
// proof or says "undecided"; derivations in docs/numerics.md ("stage 1").
//
// Exact quantities, with Δp = c - e:  a = d·d, b = d·Δp, cc = |Δp|^2 - R^2,
//   D = b^2 - a cc = a R^2 - |d × Δp|^2,  roots (b ± sqrt D)/a,
//   f(t) = (a t - 2b) t + cc = |e + t d - c|^2 - R^2,  g(t) = a t - b.
// Requires that no product under- or overflows in W (the caller guarantees it: see certified.hpp).
#pragma once

#include <cmath>

#include "rayproof/config.hpp"
#include "rayproof/detail/enclosure.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/sphere_query.hpp"
#include "rayproof/detail/sphere_stage0.hpp"

namespace rayproof::detail {

/// The coefficients of a query with their error bounds; the discriminant on demand.
template <class W>
struct SphereTerms {
    Vec3<W> dp;
    W a, b, s, rr, cc; // computed values
    W e_b, e_cc;       // |b~ - b|, |cc~ - cc|  (a~ = a(1 + θ_3), rr~ = R^2 (1 + θ_1))
    W disc = 0, e_disc = 0;

    RAYPROOF_INLINE explicit SphereTerms(const SphereQuery<W>& q) noexcept
    {
        dp = q.c - q.e; // each component within u (relative)
        a = glm::dot(q.d, q.d);
        b = glm::dot(q.d, dp);
        s = glm::dot(dp, dp);
        rr = q.radius * q.radius;
        finish(q);
    }

    /// From the terms stage 0 computed (identical formulas, so identical values).
    RAYPROOF_INLINE SphereTerms(const SphereQuery<W>& q, const LineTerms<W>& t) noexcept
        : dp(t.dp), a(t.a), b(t.b), s(t.s), rr(t.rr)
    {
        finish(q);
    }

    RAYPROOF_INLINE void finish(const SphereQuery<W>& q) noexcept
    {
        cc = s - rr;
        e_b = gamma<W>(7) * glm::dot(rayproof::abs(q.d), rayproof::abs(dp));
        e_cc = gamma<W>(7) * s + gamma<W>(2) * rr + gamma<W>(2) * std::abs(cc);
    }

    /// D in cross-product form with |disc - D| <= e_disc: the error is of order u·|Δp|·|d × Δp|,
    /// i.e. u·|Δp|·R·|d| near the silhouette — no b^2 - a|Δp|^2 cancellation for far spheres.
    RAYPROOF_INLINE void discriminant(const SphereQuery<W>& q) noexcept
    {
        const Vec3<W>& d = q.d;
        const Vec3<W> ad = rayproof::abs(d), adp = rayproof::abs(dp);
        const Vec3<W> w = glm::cross(d, dp);
        // |w~_i - w_i| <= γ_6 P_i, P_i the sum of the absolute products forming w_i.
        const Vec3<W> ew = gamma<W>(6) * Vec3<W>(ad.y * adp.z + ad.z * adp.y, ad.z * adp.x + ad.x * adp.z,
                                                 ad.x * adp.y + ad.y * adp.x);
        const W big_a = a * rr; // within γ_7 (relative)
        const W big_b = glm::dot(w, w);
        disc = big_a - big_b;
        e_disc = inflate(gamma<W>(2) * std::abs(disc) + gamma<W>(7) * big_a + gamma<W>(6) * big_b +
                         glm::dot(ew, W(2) * rayproof::abs(w) + ew));
    }
};

/// Enclosure of the larger (far = true) or smaller root, valid whenever D >= 0. Press form
/// (Numerical Recipes §5.6: q = b + sign(b) sqrt D, roots q/a and cc/q) when D > 0 is proven
/// with room, else the near-tangent form v ± h, v = b/a, h = sqrt(D)/a, using
/// |sqrt D - sqrt max(D~, 0)| <= sqrt(E_D) (the square root is 1/2-Hölder). Needs discriminant().
template <class W>
RAYPROOF_INLINE Enclosure<W> root_enclosure(const SphereTerms<W>& k, bool far) noexcept
{
    constexpr W u = unit_roundoff<W>();
    if (k.disc > W(4) * k.e_disc) {
        const W sq = std::sqrt(k.disc);
        const bool pos = k.b >= W(0);
        const W q = k.b + (pos ? sq : -sq); // same signs: no cancellation
        const W inv = W(1) / (sq * std::abs(q));
        // r = E_q/|q~| with E_q = E_b + E_s + u|q~|, E_s = E_D/sqrt(D~) + u sqrt(D~) <= ... ;
        // E_s/|q~| = E_D·inv + u·sq/|q~|, and sq <= |q~|.
        const W r = inflate(k.e_disc * inv + k.e_b * sq * inv + W(3) * u);
        if (r < W(0.25)) {
            if (far == pos) {
                // t = q/a: relative error r/(1-r) from q, γ_3 from a, u from the division.
                const W t = q / k.a;
                const W rel = inflate(W(2) * r + gamma<W>(8));
                return {t, inflate(std::abs(t) * rel / (W(1) - rel))};
            }
            // t = cc/q = cc·sign(q)·sq·inv: 1/|q| = sq·inv within γ_3; cc within e_cc.
            const W inv_q = sq * inv;
            const W t = k.cc * (pos ? inv_q : -inv_q);
            const W k_q = inv_q * (W(1) + gamma<W>(4)) / (W(1) - r); // >= 1/|q| (exact q)
            return {t, inflate(k_q * ((std::abs(k.cc) + k.e_cc) * (W(2) * r + gamma<W>(6)) + k.e_cc))};
        }
    }
    const W v = k.b / k.a;
    const W e_v = inflate(gamma<W>(5) * std::abs(v) + (k.e_b / k.a) * (W(1) + gamma<W>(4)));
    const W sd = std::sqrt(k.disc > W(0) ? k.disc : W(0));
    const W h = sd / k.a;
    const W e_h = inflate((std::sqrt(k.e_disc) * (W(1) + gamma<W>(4)) + gamma<W>(4) * sd) / k.a + gamma<W>(2) * h);
    const W t = far ? v + h : v - h;
    return {t, inflate(e_v + e_h + u * std::abs(t))};
}

/// Result of stage 1: an outcome and the enclosure of the reported root (for undecided
/// outcomes, `near`/`far` hold both enclosures so a later stage can pick).
template <class W>
struct FilterResult {
    SphereOutcome outcome = SphereOutcome::undecided;
    bool no_real_roots = false; // D < 0 proven
    Enclosure<W> root;          // the reported root (hits)
    Enclosure<W> near, far;     // both roots (undecided outcomes), valid when D >= 0
};

/// The general path of stage 1 (cold): both enclosures against both interval ends; a hit needs
/// D > 0 proven.
template <class W>
RAYPROOF_NOINLINE void sphere_filter_general(const SphereQuery<W>& q, const SphereTerms<W>& k, bool positive,
                                             FilterResult<W>& r) noexcept
{
    r.near = root_enclosure(k, false);
    r.far = root_enclosure(k, true);
    const int lo_min = compare_enclosure(r.near, q.t_min);
    if (lo_min > 0) {
        const int lo_max = compare_enclosure(r.near, q.t_max);
        if (lo_max > 0) r.outcome = SphereOutcome::miss;
        else if (lo_max < 0 && positive) r.outcome = SphereOutcome::hit_near;
    } else if (lo_min < 0) {
        const int hi_min = compare_enclosure(r.far, q.t_min);
        if (hi_min < 0) {
            r.outcome = SphereOutcome::miss;
        } else if (hi_min > 0) {
            const int hi_max = compare_enclosure(r.far, q.t_max);
            if (hi_max > 0) r.outcome = SphereOutcome::miss;
            else if (hi_max < 0 && positive) r.outcome = SphereOutcome::hit_far;
        }
    }
    if (r.outcome == SphereOutcome::hit_near) r.root = r.near;
    if (r.outcome == SphereOutcome::hit_far) r.root = r.far;
}

/// Stage 1. Fast path: the signs of f and g at t_min locate t_min relative to the roots without
/// a square root (f(t_min) < 0: inside, the far root comes next; f > 0 and g < 0: both roots
/// ahead; f > 0 and g > 0: both behind); one root enclosure is then compared with t_max.
/// General path (signs undecided, e.g. origins on the surface): both enclosures are compared
/// with both interval ends.
template <class W>
RAYPROOF_INLINE FilterResult<W> sphere_filter(const SphereQuery<W>& q, const SphereTerms<W>& terms) noexcept
{
    FilterResult<W> r;
    SphereTerms<W> k = terms;

    // Signs at t_min: g = a t - b, h = a t - 2b, f = h t + cc.
    const W t = q.t_min;
    const W at = k.a * t;
    const W g = at - k.b, h = at - W(2) * k.b;
    const W f = h * t + k.cc;
    const W e_at = gamma<W>(6) * std::abs(at);
    const int gm = proven_sign(g, inflate(e_at + k.e_b + gamma<W>(2) * std::abs(g)));
    const W e_h = inflate(e_at + W(2) * k.e_b + gamma<W>(2) * std::abs(h));
    const int fm = proven_sign(f, inflate(std::abs(t) * e_h + gamma<W>(2) * std::abs(h * t) + k.e_cc +
                                          gamma<W>(2) * std::abs(f)));
    k.discriminant(q); // independent of the signs: computed alongside them
    if (fm > 0 && gm > 0) {
        r.outcome = SphereOutcome::miss; // both roots at or behind t_min (or none)
        return r;
    }
    if (k.disc < -k.e_disc) {
        r.outcome = SphereOutcome::miss;
        r.no_real_roots = true;
        return r;
    }

    // Fast path: the candidate root is known; compare it with t_max.
    const bool positive = k.disc > k.e_disc;
    if (fm < 0 || (fm > 0 && gm < 0 && positive)) {
        const bool far = fm < 0;
        r.root = root_enclosure(k, far);
        const int c = compare_enclosure(r.root, q.t_max);
        if (c < 0) {
            r.outcome = far ? SphereOutcome::hit_far : SphereOutcome::hit_near;
            return r;
        }
        if (c > 0) {
            r.outcome = SphereOutcome::miss;
            return r;
        }
    }

    sphere_filter_general(q, k, positive, r);
    return r;
}

template <class W>
RAYPROOF_INLINE FilterResult<W> sphere_filter(const SphereQuery<W>& q) noexcept
{
    return sphere_filter(q, SphereTerms<W>(q));
}

/// Both root enclosures (for the ball test of may_intersect). Needs D >= 0 to be meaningful;
/// no_real_roots reports a proven D < 0.
template <class W>
inline FilterResult<W> sphere_chord(const SphereQuery<W>& q) noexcept
{
    FilterResult<W> r;
    SphereTerms<W> k(q);
    k.discriminant(q);
    if (k.disc < -k.e_disc) {
        r.no_real_roots = true;
        return r;
    }
    r.near = root_enclosure(k, false);
    r.far = root_enclosure(k, true);
    return r;
}

} // namespace rayproof::detail
