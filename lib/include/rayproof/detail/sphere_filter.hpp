// rayproof/detail/sphere_filter.hpp — stages 0 and 1 of the certified ray–sphere method:
// floating-point evaluation with a rigorous forward error bound (a "filter" in the sense of
// Shewchuk 1997 and of CGAL's filtered predicates; bound derivations after Higham ch. 3 and
// pbrt-v4 §6.8). A stage either decides with proof or says "undecided".
//
// Exact quantities (all polynomials in the given inputs), with Δp = c - e:
//   a = d·d,  b = d·Δp,  cc = |Δp|^2 - R^2,  D = b^2 - a cc = a R^2 - |d × Δp|^2,
//   roots t = (b ± sqrt(D)) / a.
#pragma once

#include <cmath>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/sphere_query.hpp"

namespace rayproof::detail {

/// Absorbs the rounding of the few dozen operations that evaluate a bound (each bound below is
/// a sum of non-negative terms, so its computed value is within γ_32 of the exact one).
template <class W>
RAYPROOF_INLINE W inflate(W bound) noexcept
{
    return bound * (W(1) + gamma<W>(32));
}

// ---- Stage 0: the cheap certain-miss test ---------------------------------------------------
/// True only if the line misses the sphere (D < 0) with proof. Uses the naive discriminant
/// D0 = b^2 - a·cc, whose error is at most
///   γ_16 (b^2 + 2|a cc| + 4 a R^2)                          (rounding, see docs/numerics.md)
///   + eta (8|b| + 4|cc| + 4|Δp|^2 + 8a + 16)               (underflowing products)
/// The eta term is needed only when W products can underflow (double inputs in double); for
/// float inputs evaluated in double no product of at most four floats underflows. Overflow
/// makes the bound infinite or the comparison NaN: never a false "miss".
template <class W, bool MayUnderflow>
RAYPROOF_INLINE bool certainly_misses_line(const Vec3<W>& e, const Vec3<W>& d, const Vec3<W>& c,
                                           W radius) noexcept
{
    const Vec3<W> dp = c - e;
    const W a = glm::dot(d, d);
    const W b = glm::dot(d, dp);
    const W s = glm::dot(dp, dp);
    const W rr = radius * radius;
    const W cc = s - rr;
    const W b2 = b * b;
    const W ac = a * cc;
    const W d0 = b2 - ac;
    W bound = gamma<W>(16) * (b2 + W(2) * std::abs(ac) + W(4) * a * rr);
    if constexpr (MayUnderflow)
        bound += underflow_eta<W>() *
                 (W(8) * std::abs(b) + W(4) * std::abs(cc) + W(4) * s + W(8) * a + W(16));
    return d0 + bound < W(0);
}

// ---- Stage 1: the filter with root enclosures -----------------------------------------------

/// Result of stage 1: an outcome, plus enclosures of the smaller (lo) and larger (hi) root that
/// are valid whenever D >= 0 (used to report t when a later stage decides).
template <class W>
struct FilterResult {
    SphereOutcome outcome = SphereOutcome::undecided;
    bool no_real_roots = false; // D < 0 proven (lo/hi then unset)
    Enclosure<W> lo, hi;
};

/// +1 if x > y with proof, -1 if x <= y with proof, 0 otherwise (x known as t ± err).
template <class W>
RAYPROOF_INLINE int compare_enclosure(const Enclosure<W>& x, W y) noexcept
{
    // fl(t - y) is within u|t - y| of t - y; the factor (1 - γ_4) absorbs it and the product's
    // own rounding.
    const W diff = x.t - y;
    if (diff * (W(1) - gamma<W>(4)) > x.err) return 1;
    if (-diff * (W(1) - gamma<W>(4)) >= x.err) return -1;
    return 0;
}

/// Stage 1 in working precision W. Requires that no product in it under- or overflows: true for
/// float inputs in double, for double inputs in double whose non-zero magnitudes lie in
/// [2^-180, 2^180] (checked by the caller), and for double inputs in x87 long double.
template <class W>
inline FilterResult<W> sphere_filter(const SphereQuery<W>& q) noexcept
{
    constexpr W u = unit_roundoff<W>();
    FilterResult<W> r;
    const Vec3<W> dp = q.c - q.e; // each component within u (relative)
    const Vec3<W>& d = q.d;
    const Vec3<W> ad = glm::abs(d), adp = glm::abs(dp);

    // Discriminant in cross-product form: D = a R^2 - |w|^2, w = d × Δp. |w~_i - w_i| <= γ_6 P_i
    // with P_i the sum of the absolute products forming w_i; this keeps the error of order
    // u·|Δp|·R for far tiny spheres (no b^2 - a|Δp|^2 cancellation).
    const W a = glm::dot(d, d);
    const Vec3<W> w = glm::cross(d, dp);
    const Vec3<W> p(ad.y * adp.z + ad.z * adp.y, ad.z * adp.x + ad.x * adp.z,
                    ad.x * adp.y + ad.y * adp.x);
    const W rr = q.radius * q.radius;
    const W big_a = a * rr; // within γ_7 (relative)
    const W big_b = glm::dot(w, w);
    const W disc = big_a - big_b;
    const Vec3<W> ew = gamma<W>(6) * p;
    const W e_disc = inflate(gamma<W>(2) * std::abs(disc) + gamma<W>(7) * big_a +
                             gamma<W>(6) * big_b + glm::dot(ew, W(2) * glm::abs(w) + ew));
    if (disc < -e_disc) {
        r.outcome = SphereOutcome::miss;
        r.no_real_roots = true;
        return r;
    }
    const bool positive = disc > e_disc;

    const W b = glm::dot(d, dp);
    const W e_b = gamma<W>(7) * glm::dot(ad, adp);
    const W s = glm::dot(dp, dp);
    const W cc = s - rr;
    const W e_cc = gamma<W>(7) * s + gamma<W>(2) * rr + gamma<W>(2) * std::abs(cc);

    bool have_roots = false;
    if (positive) {
        // Press form (Numerical Recipes §5.6): q = b + sign(b) sqrt(D), roots q/a and cc/q.
        const W sq = std::sqrt(disc);
        const W e_sq = inflate(e_disc / sq + u * sq); // |sqrt(D) - sqrt(D~)| <= E_D / sqrt(D~)
        const W qv = b + (b >= W(0) ? sq : -sq);      // no cancellation: same signs
        const W aq = std::abs(qv);
        const W e_q = inflate(e_b + e_sq + u * aq);
        if (aq > W(2) * e_q) {
            const W rel_q = e_q / (aq - e_q);
            const W rel_1 = inflate(rel_q + gamma<W>(5) * (W(1) + rel_q));
            const W t1 = qv / a;
            const Enclosure<W> r1{t1, inflate(std::abs(t1) * rel_1 / (W(1) - rel_1))};
            const W t2 = cc / qv;
            const Enclosure<W> r2{
                t2, inflate(e_cc / aq + (std::abs(cc) + e_cc) * e_q / ((aq - e_q) * aq) +
                            gamma<W>(2) * std::abs(t2))};
            if (rel_1 < W(0.5)) {
                r.lo = qv > W(0) ? r2 : r1;
                r.hi = qv > W(0) ? r1 : r2;
                have_roots = true;
            }
        }
    }
    if (!have_roots) {
        // Near-tangent form: roots v ± h, v = b/a, h = sqrt(D)/a, with |sqrt(D) - sqrt(D~+)|
        // <= sqrt(E_D) (square root is 1/2-Hölder) whenever D >= 0.
        const W v = b / a;
        const W e_v = inflate(gamma<W>(5) * std::abs(v) + (e_b / a) * (W(1) + gamma<W>(4)));
        const W dplus = disc > W(0) ? disc : W(0);
        const W sd = std::sqrt(dplus);
        const W h = sd / a;
        const W e_h = inflate((std::sqrt(e_disc) * (W(1) + gamma<W>(4)) + gamma<W>(4) * sd) / a +
                              gamma<W>(2) * h);
        const W lo = v - h, hi = v + h;
        r.lo = {lo, inflate(e_v + e_h + u * std::abs(lo))};
        r.hi = {hi, inflate(e_v + e_h + u * std::abs(hi))};
    }

    // Locate the roots against (t_min, t_max]; a hit needs D > 0 proven (tangency and exact
    // ties go to the exact stage).
    const int lo_min = compare_enclosure(r.lo, q.t_min);
    if (lo_min > 0) {
        const int lo_max = compare_enclosure(r.lo, q.t_max);
        if (lo_max > 0) r.outcome = SphereOutcome::miss;
        else if (lo_max < 0 && positive) r.outcome = SphereOutcome::hit_near;
    } else if (lo_min < 0) {
        const int hi_min = compare_enclosure(r.hi, q.t_min);
        if (hi_min < 0) {
            r.outcome = SphereOutcome::miss;
        } else if (hi_min > 0) {
            const int hi_max = compare_enclosure(r.hi, q.t_max);
            if (hi_max > 0) r.outcome = SphereOutcome::miss;
            else if (hi_max < 0 && positive) r.outcome = SphereOutcome::hit_far;
        }
    }
    return r;
}

} // namespace rayproof::detail
