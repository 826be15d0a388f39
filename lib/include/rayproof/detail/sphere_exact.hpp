// rayproof/detail/sphere_exact.hpp — stage 2 of the certified ray–sphere method: the exact
// predicate, evaluated with ExactFloat on exactly the given inputs.
#pragma once

#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/sphere_query.hpp"

namespace rayproof::detail {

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
inline SphereOutcome sphere_exact_outcome(const SphereQuery<double>& q)
{
    using X = ExactFloat;
    const X dx(q.d.x), dy(q.d.y), dz(q.d.z);
    const X px = X(q.c.x) - X(q.e.x), py = X(q.c.y) - X(q.e.y), pz = X(q.c.z) - X(q.e.z);
    const X rad(q.radius);
    const X a = dx * dx + dy * dy + dz * dz;
    const X b = dx * px + dy * py + dz * pz;
    const X cc = px * px + py * py + pz * pz - rad * rad;
    const X disc = b * b - a * cc;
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

} // namespace rayproof::detail
