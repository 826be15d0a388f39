// rayproof/torus/polished.hpp — yuksel's roots polished by Newton's method on the original
// (unshifted, unrotated) defining function, in a wider type.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/materialize.hpp"
#include "rayproof/detail/poly_eval.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/torus/implicit.hpp"
#include "rayproof/torus/roots.hpp"
#include "rayproof/torus/torus.hpp"
#include "rayproof/torus/yuksel.hpp"

namespace rayproof::detail {

/// Working type of the polish: double for float inputs, x87 long double (64-bit significand)
/// for double inputs where available, else double.
template <class T>
using TorusPolishType =
    std::conditional_t<std::is_same_v<T, float>, double,
                       std::conditional_t<(std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits),
                                          long double, double>>;

/// Newton steps per root: from yuksel's root the quadratic convergence reaches W's resolution
/// in 1-3 steps (measured over 2000 rays each: double always <= 1, float <= 3 except far thin
/// tubes, 1e4 R away with r = R 2^-10, up to 5 — and 3 % of those do not converge and keep
/// yuksel's root); 6 leaves room.
inline constexpr int torus_polish_steps = 6;

/// F(e + t d) = G1·G2 (torus/implicit.hpp) along the ray, evaluated in W from the inputs (no
/// shift, no frame, no normalisation): the "original" implicit function of the contract.
template <class W>
struct TorusAlongRay {
    Vec3<W> q0, d, n; ///< e - centre, direction, unit axis (all in W)
    W R, r, q0_mag, d_mag;

    template <class T>
    TorusAlongRay(const Ray<T>& ray, const Torus<T>& torus) noexcept
        : q0(widen<W>(ray.origin) - widen<W>(torus.center)), d(widen<W>(ray.direction)),
          n(unit_vector(widen<W>(torus.axis), Vec3<W>(0, 0, 1))), R(W(torus.major)), r(W(torus.minor))
    {
        q0_mag = std::abs(q0.x) + std::abs(q0.y) + std::abs(q0.z);
        d_mag = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    }

    struct Value {
        TorusFactors<W> f;
        W value, slope; ///< F, dF/dt
        W e_g1, e_g2;   ///< first-order error bounds of G1, G2
        W bound;        ///< first-order error bound of F
    };

    Value at(W t) const noexcept
    {
        Value v;
        const Vec3<W> q = q0 + t * d;
        v.f = torus_factors(q, n, R, r);
        v.value = v.f.g1 * v.f.g2;
        v.slope = glm::dot(torus_gradient(v.f, n), d);
        // Position error of q (rounding of q0, t d, the sum; n within γ_4): γ_8 of the magnitudes.
        const W e_pos = gamma<W>(8) * (q0_mag + std::abs(t) * d_mag + v.f.rho + std::abs(v.f.h));
        const W e_d1 = e_pos + W(4) * unit_roundoff<W>() * (v.f.rho + std::abs(v.f.s1) + v.f.dist1 + r);
        const W e_d2 = e_pos + W(4) * unit_roundoff<W>() * (v.f.rho + std::abs(v.f.s2) + v.f.dist2 + r);
        v.e_g1 = e_d1 * (std::abs(v.f.dist1 - r) + v.f.dist1 + r + e_d1) + gamma<W>(2) * std::abs(v.f.g1);
        v.e_g2 = e_d2 * (std::abs(v.f.dist2 - r) + v.f.dist2 + r + e_d2) + gamma<W>(2) * std::abs(v.f.g2);
        v.bound = v.e_g1 * std::abs(v.f.g2) + std::abs(v.f.g1) * v.e_g2 + v.e_g1 * v.e_g2 + gamma<W>(1) * std::abs(v.value);
        return v;
    }
};

/// Result of polishing one root.
template <class W>
struct PolishedRoot {
    W t;
    bool converged; ///< |F̂(t)| within its error bound: t is a root of F to W's resolution
};

// ---- Newton's method on F(e + t d), safeguarded: a step is kept only while |F| decreases and the
// iterate stays inside (lo, hi) (halfway to the neighbouring roots) --------------------------------
template <class W>
inline PolishedRoot<W> polish_root(const TorusAlongRay<W>& g, W t, W lo, W hi) noexcept
{
    typename TorusAlongRay<W>::Value v = g.at(t);
    const auto within = [](const typename TorusAlongRay<W>::Value& x) {
        return std::abs(x.value) <= x.bound && x.bound <= std::numeric_limits<W>::max();
    };
    for (int i = 0; i < torus_polish_steps; ++i) {
        if (within(v)) return {t, true};
        const W tn = t - v.value / v.slope;
        if (!(tn > lo && tn < hi)) break;
        const typename TorusAlongRay<W>::Value vn = g.at(tn);
        if (!(std::abs(vn.value) < std::abs(v.value))) break;
        t = tn;
        v = vn;
    }
    return {t, within(v)};
}

// ---- A touching pair (a double root, or two close roots that would not polish): locate the
// extremum of the vanishing factor G (G1 or G2) by Newton on G' = 0, then decide from the sign of
// G there against its error bound: tangent (one double root), two crossings, or none. -------------
/// Writes 0, 2 (t, t: tangent) or 2 distinct roots into out; returns the count, or -1 when the
/// analysis cannot decide (the caller keeps yuksel's pair).
template <class W>
inline int resolve_touch(const TorusAlongRay<W>& g, W t, W lo, W hi, W* out) noexcept
{
    bool use_g1 = true;
    W gv = 0, g1 = 0, g2 = 0, e_g = 0;
    for (int i = 0; i <= torus_polish_steps; ++i) {
        const typename TorusAlongRay<W>::Value v = g.at(t);
        if (i == 0) use_g1 = std::abs(v.f.dist1 - g.r) <= std::abs(v.f.dist2 - g.r);
        const W s = use_g1 ? v.f.s1 : v.f.s2;
        gv = use_g1 ? v.f.g1 : v.f.g2;
        e_g = use_g1 ? v.e_g1 : v.e_g2;
        if (!(v.f.rho > W(0))) return -1; // on the axis: no radial derivative
        const W h1 = glm::dot(g.n, g.d);               // h'
        const W p1 = glm::dot(v.f.radial, g.d);        // ρ'
        const Vec3<W> dp = g.d - h1 * g.n;
        const W p2 = (glm::dot(dp, dp) - p1 * p1) / v.f.rho; // ρ''
        g1 = W(2) * (s * p1 + v.f.h * h1);
        g2 = W(2) * (p1 * p1 + s * p2 + h1 * h1);
        if (i == torus_polish_steps || !(g2 != W(0))) break;
        const W tn = t - g1 / g2;
        if (!(tn > lo && tn < hi)) return -1;
        if (tn == t) break;
        t = tn;
    }
    if (!(e_g <= std::numeric_limits<W>::max())) return -1;
    if (std::abs(gv) <= e_g) { // the extremum touches zero within rounding: tangent
        out[0] = out[1] = t;
        return 2;
    }
    if (gv * g2 > W(0)) return 0; // a minimum above zero or a maximum below: no crossing
    // Two crossings, about sqrt(-2G/G'') either side of the extremum.
    const W half = std::sqrt(-W(2) * gv / g2);
    const PolishedRoot<W> a = polish_root(g, t - half, lo, t);
    const PolishedRoot<W> b = polish_root(g, t + half, t, hi);
    if (!a.converged || !b.converged) return -1;
    out[0] = a.t;
    out[1] = b.t;
    return 2;
}

/// Polished roots: W values and their roundings to T, sorted, double roots twice.
template <class T>
struct TorusPolished {
    std::array<TorusPolishType<T>, 4> w{};
    std::array<T, 4> t{};
    int count = 0;
};

/// Polishes yuksel's candidates (sorted, double roots twice) in W.
template <class T>
inline TorusPolished<T> torus_polish(const TorusAlongRay<TorusPolishType<T>>& g, const TorusCandidates<T>& c) noexcept
{
    using W = TorusPolishType<T>;
    const W inf = std::numeric_limits<W>::infinity();
    const int n = c.count;
    std::array<W, 4> t{};
    std::array<bool, 4> ok{}, dbl{};
    for (int i = 0; i < n; ++i) t[std::size_t(i)] = W(c.t[std::size_t(i)]);
    for (int i = 0; i + 1 < n; ++i)
        if (t[std::size_t(i)] == t[std::size_t(i + 1)]) dbl[std::size_t(i)] = dbl[std::size_t(i + 1)] = true;
    const auto lo_of = [&](int i) { return i > 0 ? (t[std::size_t(i - 1)] + t[std::size_t(i)]) / 2 : -inf; };
    const auto hi_of = [&](int i) { return i + 1 < n ? (t[std::size_t(i)] + t[std::size_t(i + 1)]) / 2 : inf; };
    // Step 1: simple roots, each kept inside halfway to its neighbours.
    std::array<W, 4> p = t;
    for (int i = 0; i < n; ++i) {
        if (dbl[std::size_t(i)]) continue;
        const PolishedRoot<W> r = polish_root(g, t[std::size_t(i)], lo_of(i), hi_of(i));
        p[std::size_t(i)] = r.t;
        ok[std::size_t(i)] = r.converged;
    }
    // Step 2: double roots, and adjacent simple roots that both failed to converge: re-decide
    // the touch between them.
    TorusPolished<T> out;
    std::array<W, 4> res{};
    int m = 0;
    for (int i = 0; i < n;) {
        const std::size_t a = std::size_t(i), b = a + 1;
        const bool pair = i + 1 < n && ((dbl[a] && dbl[b] && t[a] == t[b]) || (!dbl[a] && !dbl[b] && !ok[a] && !ok[b]));
        if (!pair) {
            res[std::size_t(m++)] = p[a];
            ++i;
            continue;
        }
        W two[2];
        const int k = resolve_touch(g, (t[a] + t[b]) / 2, lo_of(i), hi_of(i + 1), two);
        if (k < 0) {
            res[std::size_t(m++)] = p[a];
            res[std::size_t(m++)] = p[b];
        } else {
            for (int j = 0; j < k; ++j) res[std::size_t(m++)] = two[j];
        }
        i += 2;
    }
    sort_ascending(res, m);
    for (int i = 0; i < m; ++i) {
        T x = static_cast<T>(res[std::size_t(i)]);
        RAYPROOF_FP_BARRIER(x); // keep the narrowing (config.hpp)
        out.w[std::size_t(out.count)] = res[std::size_t(i)];
        out.t[std::size_t(out.count++)] = x;
    }
    return out;
}

} // namespace rayproof::detail

namespace rayproof::torus_method {

/// polished — yuksel's roots, then Newton's method on the original defining function
/// F(e + t d) = G1·G2 (factorised, torus/implicit.hpp), evaluated in a wider type W (double for
/// float, x87 long double for double) directly from the inputs — no shift, frame or normalisation
/// rounding left. Simple roots: safeguarded Newton (|F| must decrease, the iterate stays halfway
/// to the neighbours) until |F̂| is within its first-order error bound. Double roots (tangent
/// rays), and adjacent pairs of roots that do not converge (a near miss the quartic saw as two
/// crossings), are re-decided: the extremum of the vanishing factor is located by Newton on G' = 0
/// and the sign of G there against its bound gives a tangent hit, two crossings or a miss. The
/// normal is ∇F at the polished point, also in W.
///
/// Numerics contract: none claimed — measured only (docs/numerics_torus.md). Roots yuksel does not
/// report cannot be recovered (its false misses remain); a reported root whose polish converged
/// is within W's resolution (first-order bound) of a root of the exact F for the given inputs,
/// else it is yuksel's. Measured against the certified oracle (conformance families torus_*):
/// p99 <= 0.5 ULP on random, far (up to 1e6 R) and thin (r/R >= 1e-4) tori, but up to 1.8e8 ULP
/// near the singular points of spindle tori on the axis and decided either way within the
/// tangency window below (docs/numerics_torus.md). Tangency window ~γ_8 (|e - c| + |t d|) in W instead of yuksel's ~u (R + r)²/r.
/// Inputs: as yuksel (miss). Input values are pinned (detail/materialize.hpp) so that W sees
/// exactly the stored T values. Cost: yuksel plus ~2 evaluations of F in W per root.
struct Polished {
    static constexpr const char* name = "polished";

    template <class T>
    static TorusRoots<T> roots(const Ray<T>& ray_in, const Torus<T>& torus_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Torus<T> torus = pinned(torus_in);
        if (!detail::torus_candidate(ray, torus)) return {};
        const detail::TorusAlongRay<detail::TorusPolishType<T>> g(ray, torus);
        const detail::TorusPolished<T> p = detail::torus_polish(g, detail::torus_yuksel_candidates(ray, torus, true));
        return detail::roots_in_window(p.t, p.count, ray.t_min, ray.t_max);
    }

    /// The first root as a Hit; the normal is ∇F at the unrounded W root.
    template <class T>
    static std::optional<Hit<T>> intersect(const Ray<T>& ray_in, const Torus<T>& torus_in) noexcept
    {
        using W = detail::TorusPolishType<T>;
        const Ray<T> ray = detail::materialize(ray_in);
        const Torus<T> torus = pinned(torus_in);
        if (!detail::torus_candidate(ray, torus)) return std::nullopt;
        const detail::TorusAlongRay<W> g(ray, torus);
        const detail::TorusPolished<T> p = detail::torus_polish(g, detail::torus_yuksel_candidates(ray, torus, true));
        // The same selection as roots_in_window (sorted, so the first one inside wins).
        for (int i = 0; i < p.count; ++i) {
            const T t = p.t[std::size_t(i)];
            if (!(t > ray.t_min && t <= ray.t_max && std::abs(t) <= std::numeric_limits<T>::max())) continue;
            Hit<T> h;
            h.t = t;
            const Vec3<W> n = detail::unit_vector(detail::torus_gradient(g.at(p.w[std::size_t(i)]).f, g.n),
                                                  -detail::unit_vector(g.d, Vec3<W>(0, 0, 1)));
            h.normal = Vec3<T>(static_cast<T>(n.x), static_cast<T>(n.y), static_cast<T>(n.z));
            return h;
        }
        return std::nullopt;
    }

private:
    template <class T>
    static Torus<T> pinned(Torus<T> t) noexcept
    {
        detail::pin(t.center);
        detail::pin(t.axis);
        detail::pin(t.major);
        detail::pin(t.minor);
        return t;
    }
};

inline constexpr Polished polished{};

} // namespace rayproof::torus_method
