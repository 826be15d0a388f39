// rayproof/triangle/certified.hpp — the certified ray–triangle method: exact classification
// against the original coordinates, proven error bound on t.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/materialize.hpp"
#include "rayproof/detail/triangle_exact.hpp"
#include "rayproof/detail/triangle_filter.hpp"
#include "rayproof/detail/triangle_normal.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::triangle_method {

/// certified — an adaptive exact predicate in the orientation (Plücker) form (Shewchuk, "Adaptive
/// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", DCG 1997; the
/// filtered predicates of CGAL, Brönnimann et al. 2001):
///   1. the signs of the three triple products w_i = d·((v_j - e) × E_i) of the ray line against
///      the edges, and an enclosure of t = N/M (N = (v0 - e)·n, M = d·n, n = (v1-v0)×(v2-v0))
///      compared with t_min and t_max, all with rigorous forward error bounds
///      (detail/triangle_filter.hpp);
///   2. where stage 1 cannot decide (rays through or within rounding of an edge or vertex,
///      edge-on rays, degenerate triangles, t within rounding of t_min/t_max), the exact signs of
///      the same polynomials (detail/triangle_exact.hpp, ExactFloat).
/// Stage 1 runs in double for float inputs, in double for double inputs whose direction, vertex -
/// origin and edge vectors have non-zero magnitudes in [2^-300, 2^300], and in x87 long double for
/// other double inputs (exact stage only where long double is not wider than double).
///
/// Numerics contract:
/// - Classification exact for the given float/double values: hit iff the ray line meets the
///   closed triangle (edges and vertices included) at a parameter t with t_min < t <= t_max
///   (t_max = +inf meaning the largest finite T); edge-on rays (d exactly parallel to the plane)
///   and degenerate triangles (exact zero area) never hit. occluded() is therefore exact, and a
///   closed mesh has neither cracks nor spurious misses: a ray through a shared edge or vertex
///   hits every incident triangle whose closed region it meets (at least one when it crosses).
/// - Hit::t is t = N/M rounded: Hit::t_error provably bounds |t - t_exact| and
///   t_error <= 2^-45·|t| (+ the rounding to T): hits whose filter bound is looser are refined from
///   the exact N and M (about 7u_W|t|). Float results are the exact t rounded to within 0.5 ULP +
///   2^-45 relative; double results within 2^-45 relative.
/// - Hit::u, v (weights of v1, v2) are w_1/M, w_2/M from the filter (absolute error
///   <= (e_w1 + |u| e_M)/(|M~| - e_M), i.e. a few u_W times (|p||E|/|M|): far below a float ULP
///   except for grazing rays) or from the exact terms (relative ~7u_W); clamped to [0, 1].
/// - Hit::normal = unit((v1-v0)×(v2-v0)), not flipped; from the exact cross product when the
///   computed one is not reliable (near-degenerate triangles).
/// - Inputs: NaN anywhere, infinite origin/direction/vertex, zero direction, t_min >= t_max: miss
///   (validated off the proven-miss path). Never a NaN or infinite t.
/// Cost: stage 1 is ~5 triple products and one division; stage 2 (~2 µs) only for rays within
/// rounding of an edge or the interval ends, or with loose filter bounds.
struct Certified {
    static constexpr const char* name = "certified";

    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray_in, const Triangle<T>& tri_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Triangle<T> tri = detail::materialize(tri_in);
        return decide<T>(ray, tri, true);
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray_in, const Triangle<T>& tri_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Triangle<T> tri = detail::materialize(tri_in);
        return decide<T>(ray, tri, false).has_value();
    }

    /// The exact outcome (tests and conformance): miss or hit.
    template <class T>
    static detail::TriangleOutcome outcome(const Ray<T>& ray_in, const Triangle<T>& tri_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Triangle<T> tri = detail::materialize(tri_in);
        return decide<T>(ray, tri, false).has_value() ? detail::TriangleOutcome::hit : detail::TriangleOutcome::miss;
    }

private:
    /// Relative error bound above which a filter-decided hit is refined exactly (as the sphere's:
    /// 128 ULP of double, far below a float ULP).
    template <class W>
    static constexpr W refine_threshold() noexcept
    {
        return W(0x1p-45);
    }

    template <class T, class W>
    static RAYPROOF_INLINE std::optional<Hit<T>> decide_in(const Ray<T>& ray, const Triangle<T>& tri, bool use_filter,
                                                           bool want_hit) noexcept
    {
        using detail::TriangleOutcome;
        using B = detail::triangle_wide_t<T>; // the exact terms are rounded to the wide type
        const detail::TriangleQuery<W> q = detail::make_triangle_query<W>(ray, tri);
        detail::TriangleFilterResult<W> f;
        if (use_filter) f = detail::triangle_filter(q);
        if (f.outcome == TriangleOutcome::miss) return std::nullopt;
        // Off the proven-miss path only: invalid inputs never reach the exact stage or a hit.
        if (!(is_valid(ray) && is_valid(tri))) return std::nullopt;
        const bool loose = f.outcome == TriangleOutcome::hit && want_hit &&
                           !(f.t.err <= refine_threshold<W>() * std::abs(f.t.t));
        detail::ExactTriangleTerms x;
        bool exact = false;
        if (f.outcome == TriangleOutcome::undecided || loose) {
            try {
                if (detail::triangle_exact_outcome(detail::make_triangle_query<double>(ray, tri), &x) ==
                    TriangleOutcome::miss)
                    return std::nullopt;
            } catch (...) { // std::bad_alloc in ExactFloat: no hit can be proven
                return std::nullopt;
            }
            exact = true;
        }
        Hit<T> h;
        if (!want_hit) return h;
        const B t_min = static_cast<B>(q.t_min), t_max = static_cast<B>(q.t_max);
        B t, err, u, v;
        Vec3<B> n;
        if (exact) {
            const detail::Enclosure<B> e = detail::triangle_exact_t<B>(x);
            t = e.t;
            err = e.err;
            u = detail::triangle_exact_ratio<B>(x.w[1], x.m);
            v = detail::triangle_exact_ratio<B>(x.w[2], x.m);
            B en;
            n = Vec3<B>(x.n[0].to<B>(en), x.n[1].to<B>(en), x.n[2].to<B>(en));
        } else {
            t = static_cast<B>(f.t.t);
            err = static_cast<B>(f.t.err);
            u = static_cast<B>(f.u);
            v = static_cast<B>(f.v);
            const W mn = std::max(std::max(std::abs(f.n.x), std::abs(f.n.y)), std::abs(f.n.z));
            if (RAYPROOF_LIKELY(mn > W(4) * f.e_n)) {
                n = widen<B>(f.n);
            } else { // the computed normal may be mostly rounding: take the exact one
                try {
                    n = exact_normal<B>(q);
                } catch (...) {
                    n = widen<B>(f.n);
                }
            }
        }
        // The exact t lies in (t_min, t_max]: clamping the estimate there only shrinks its error.
        t = std::min(std::max(t, t_min), t_max);
        B rounding{};
        h.t = detail::narrow<T>(t, rounding);
        h.t_error = err == err ? detail::round_bound_up<T>(err + rounding) : std::numeric_limits<T>::infinity();
        h.u = static_cast<T>(std::min(std::max(u, B(0)), B(1)));
        h.v = static_cast<T>(std::min(std::max(v, B(0)), B(1)));
        const Vec3<B> un = detail::unit_vector(n, -detail::unit_vector(widen<B>(ray.direction), Vec3<B>(0, 0, 1)));
        h.normal = Vec3<T>(static_cast<T>(un.x), static_cast<T>(un.y), static_cast<T>(un.z));
        return h;
    }

    template <class B, class W>
    static Vec3<B> exact_normal(const detail::TriangleQuery<W>& q)
    {
        using X = detail::ExactFloat;
        // Inputs widened exactly from T, so the double conversion below is exact as well.
        const X ax = X(double(q.v0.x)), ay = X(double(q.v0.y)), az = X(double(q.v0.z));
        const X e1x = X(double(q.v1.x)) - ax, e1y = X(double(q.v1.y)) - ay, e1z = X(double(q.v1.z)) - az;
        const X e2x = X(double(q.v2.x)) - ax, e2y = X(double(q.v2.y)) - ay, e2z = X(double(q.v2.z)) - az;
        B err;
        return Vec3<B>((e1y * e2z - e1z * e2y).template to<B>(err), (e1z * e2x - e1x * e2z).template to<B>(err),
                       (e1x * e2y - e1y * e2x).template to<B>(err));
    }

    template <class T>
    static RAYPROOF_NOINLINE std::optional<Hit<T>> decide(const Ray<T> ray, const Triangle<T> tri, bool want_hit) noexcept
    {
        if constexpr (std::is_same_v<T, float>) {
            return decide_in<T, double>(ray, tri, true, want_hit);
        } else {
            static_assert(std::is_same_v<T, double>, "certified supports float and double");
            if (RAYPROOF_LIKELY(in_filter_domain(ray, tri))) return decide_in<T, double>(ray, tri, true, want_hit);
            if constexpr (detail::long_double_is_wide)
                return decide_in<T, long double>(ray, tri, true, want_hit);
            else // no wider type: exact stage only (classification stays exact)
                return decide_in<T, double>(ray, tri, false, want_hit);
        }
    }

    // Non-zero magnitudes of d, v_i - e and the edge vectors in [2^-300, 2^300]: then no product of
    // three of them (nor any sum of such) leaves the normal range of double (docs/
    // numerics_triangle_box.md, "stage 1").
    static bool in_filter_domain(const Ray<double>& ray, const Triangle<double>& tri) noexcept
    {
        constexpr double lo = 0x1p-300, hi = 0x1p300;
        bool ok = true;
        const auto check = [&](const Vec3<double>& v) {
            for (int i = 0; i < 3; ++i) {
                const double m = std::abs(v[i]);
                ok = ok && (m == 0.0 || (m >= lo && m <= hi));
            }
        };
        check(ray.direction);
        check(tri.v0 - ray.origin);
        check(tri.v1 - ray.origin);
        check(tri.v2 - ray.origin);
        check(tri.v2 - tri.v1);
        check(tri.v0 - tri.v2);
        check(tri.v1 - tri.v0);
        return ok;
    }
};

inline constexpr Certified certified{};

} // namespace rayproof::triangle_method
