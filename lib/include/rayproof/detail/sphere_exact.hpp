// rayproof/detail/sphere_exact.hpp — stage 2 of the certified ray–sphere method: the exact
// predicate, evaluated with ExactFloat on exactly the given inputs.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/sphere_query.hpp"

namespace rayproof::detail {

/// The exact coefficients of a query (a = d·d, b = d·Δp, cc = |Δp|^2 - R^2, D = b^2 - a cc).
struct ExactSphereTerms {
    ExactFloat a, b, cc, disc;
};

/// Exact outcome of the query (inputs validated by the caller: finite, R > 0, d != 0,
/// t_min < t_max, both finite). With f(t) = a t^2 - 2 b t + cc = |e + t d - c|^2 - R^2 (convex)
/// and g(t) = a t - b (half its slope), the first root in (t_min, t_max] is decided from the
/// signs of D, f(t_min), g(t_min), f(t_max), g(t_max) alone — no square root is needed:
///   f(t_min) < 0            -> t_min is inside: the far root, if f(t_max) >= 0;
///   f(t_min) = 0, g(t_min) < 0 -> t_min is the near root: the far root, if f(t_max) >= 0;
///   f(t_min) > 0, g(t_min) < 0 -> both roots ahead: the near root, if g(t_max) >= 0 or
///                                f(t_max) <= 0;
///   otherwise                -> both roots at or behind t_min: miss.
/// A tangent ray (D = 0) touching inside the interval is a hit.
inline SphereOutcome sphere_exact_outcome(const SphereQuery<double>& q, ExactSphereTerms* terms = nullptr)
{
    using X = ExactFloat;
    const X dx(q.d.x), dy(q.d.y), dz(q.d.z);
    const X px = X(q.c.x) - X(q.e.x), py = X(q.c.y) - X(q.e.y), pz = X(q.c.z) - X(q.e.z);
    const X rad(q.radius);
    const X a = dx * dx + dy * dy + dz * dz;
    const X b = dx * px + dy * py + dz * pz;
    const X cc = px * px + py * py + pz * pz - rad * rad;
    const X disc = b * b - a * cc;
    if (terms) *terms = ExactSphereTerms{a, b, cc, disc};
    if (disc.sign() < 0) return SphereOutcome::miss;

    const X two_b = b + b;
    auto f = [&](const X& t) { return (a * t - two_b) * t + cc; };
    auto g = [&](const X& t) { return a * t - b; };
    const X t_min(q.t_min), t_max(q.t_max);
    const int fm = f(t_min).sign();
    const int gm = g(t_min).sign();
    if (fm < 0 || (fm == 0 && gm < 0))
        return f(t_max).sign() >= 0 ? SphereOutcome::hit_far : SphereOutcome::miss;
    if (fm > 0 && gm < 0)
        return (g(t_max).sign() >= 0 || f(t_max).sign() <= 0) ? SphereOutcome::hit_near
                                                               : SphereOutcome::miss;
    return SphereOutcome::miss;
}

/// Enclosure of the larger (far) or smaller root from the exact coefficients (D >= 0): each is
/// rounded to W with a relative error r_x <= 3u (ExactFloat::to), then the Press form
/// (Numerical Recipes §5.6) — no cancellation — so |t - t_exact| <= about 8u|t| whatever the
/// conditioning of the query (tangent rays, origins on the surface, roots near 0). D = 0 gives
/// the double root b/a; cc = 0 gives the root 0 exactly.
template <class W>
inline Enclosure<W> exact_root_enclosure(const ExactSphereTerms& x, bool far) noexcept
{
    constexpr W u = std::numeric_limits<W>::epsilon() / W(2);
    W ea, eb, ec, ed;
    const W a = x.a.to<W>(ea), b = x.b.to<W>(eb), cc = x.cc.to<W>(ec), disc = x.disc.to<W>(ed);
    auto rel = [](W err, W v) { return v != W(0) ? err / std::abs(v) : W(0); };
    const W ra = rel(ea, a), rb = rel(eb, b), rc = rel(ec, cc), rd = rel(ed, disc);
    const W slack = W(1) + W(64) * u; // the few roundings in forming the bound itself
    if (x.disc.sign() == 0) { // double root b/a
        const W t = b / a;
        const W r = (rb + ra + u) / (W(1) - ra);
        return {t, std::abs(t) * r * slack + (std::abs(t) < std::numeric_limits<W>::min() ? std::numeric_limits<W>::denorm_min() : W(0))};
    }
    const bool pos = x.b.sign() >= 0;
    const W sq = std::sqrt(disc);
    const W rs = rd / W(2) + u;                       // sqrt halves the relative error, then rounds
    const W q = b + (pos ? sq : -sq);                 // same signs: relative error <= max + u
    const W rq = std::max(rb, rs) + u;
    W t, r;
    if (far == pos) { // t = q/a
        t = q / a;
        r = (rq + ra + u) / (W(1) - ra);
    } else {          // t = cc/q
        if (x.cc.sign() == 0) return {W(0), W(0)};
        t = cc / q;
        r = (rc + rq + u) / (W(1) - rq);
    }
    W err = std::abs(t) * r * slack;
    if (std::abs(t) < std::numeric_limits<W>::min()) err += std::numeric_limits<W>::denorm_min();
    if (!(err == err) || !(std::abs(t) <= std::numeric_limits<W>::max())) err = std::numeric_limits<W>::infinity();
    return {t, err};
}

} // namespace rayproof::detail
