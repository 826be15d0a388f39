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

/// Enclosure of the larger (far) or smaller root from the exact coefficients (D >= 0). Each
/// coefficient is split into m·2^e (ExactFloat::split: relative error <= 3u, no under- or
/// overflow whatever the inputs' exponents), then the Press form (Numerical Recipes §5.6) — no
/// cancellation — on mantissas with the exponents kept apart, so |t - t_exact| <= about 8u|t|
/// whatever the conditioning of the query (tangent rays, origins on the surface, roots near 0)
/// and whatever the scale (a discriminant below W's range still gives a normal root: regression
/// "certified double: subnormal centre, origin on the surface"). Only the final t is rounded
/// into W's range: a subnormal t adds the smallest subnormal, an overflowing t gives err = inf.
/// D = 0 gives the double root b/a; cc = 0 gives the root 0 exactly.
template <class W>
inline Enclosure<W> exact_root_enclosure(const ExactSphereTerms& x, bool far) noexcept
{
    constexpr W u = std::numeric_limits<W>::epsilon() / W(2);
    int ea = 0, eb = 0, ec = 0, ed = 0;
    const W ma = x.a.split<W>(ea), mb = x.b.split<W>(eb), mc = x.cc.split<W>(ec), md = x.disc.split<W>(ed);
    auto rel = [](W m) { return m != W(0) ? W(3) * u : W(0); }; // zero is exact (u: constexpr, not captured)
    const W ra = rel(ma), rb = rel(mb), rc = rel(mc), rd = rel(md);
    const W slack = W(1) + W(64) * u; // the few roundings in forming the bound itself
    // The final scaling into W: exact unless t leaves W's normal range.
    auto finish = [slack](W m, int e, W r) -> Enclosure<W> {
        const W t = std::ldexp(m, e);
        constexpr W tiny = std::numeric_limits<W>::min();
        W err = std::abs(t) * r * slack;
        if (std::abs(t) < tiny || err < tiny) err += std::numeric_limits<W>::denorm_min();
        if (!(err == err) || !(std::abs(t) <= std::numeric_limits<W>::max())) err = std::numeric_limits<W>::infinity();
        return {t, err};
    };
    if (x.disc.sign() == 0) // double root b/a
        return finish(mb / ma, eb - ea, (rb + ra + u) / (W(1) - ra));
    // sqrt(D) = sqrt(m_D·2^(e_D)) with e_D made even; sqrt halves the relative error, then rounds.
    W ms = md;
    int es = ed;
    if (es % 2 != 0) {
        ms *= W(2);
        es -= 1;
    }
    ms = std::sqrt(ms);
    es /= 2;
    const W rs = rd / W(2) + u;
    // q = b + sign(b) sqrt(D): same signs, no cancellation; aligned to the larger exponent (the
    // smaller term may underflow there by at most half a subnormal of a result >= 0.5: one more u).
    const bool pos = x.b.sign() >= 0;
    const int eq = mb != W(0) ? std::max(eb, es) : es;
    const W sb = mb != W(0) ? std::ldexp(mb, eb - eq) : W(0);
    const W ss = std::ldexp(ms, es - eq);
    const W mq = sb + (pos ? ss : -ss);
    const W rq = std::max(rb, rs) + W(2) * u;
    if (far == pos) // t = q/a
        return finish(mq / ma, eq - ea, (rq + ra + u) / (W(1) - ra));
    if (x.cc.sign() == 0) return {W(0), W(0)}; // t = cc/q = 0 exactly
    return finish(mc / mq, ec - eq, (rc + rq + u) / (W(1) - rq));
}

} // namespace rayproof::detail
