// rayproof/sphere/certified.hpp — the certified ray–sphere method: exact classification,
// proven error bound on t.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/materialize.hpp"
#include "rayproof/detail/sphere_exact.hpp"
#include "rayproof/detail/sphere_filter.hpp"
#include "rayproof/detail/sphere_stage0.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::sphere_method {

/// certified — an adaptive exact predicate in three stages (Shewchuk, "Adaptive Precision
/// Floating-Point Arithmetic and Fast Robust Geometric Predicates", DCG 1997; the filtered
/// predicates of CGAL, Brönnimann et al. 2001):
///   0. a certain-miss test as cheap as the naive discriminant, its error bound folded into one
///      coefficient (detail/sphere_stage0.hpp);
///   1. signs of |e + t d - c|^2 - R^2 and of its slope at t_min, the cross-product discriminant
///      and a Press-form root enclosure compared with t_max, all with rigorous forward error
///      bounds (detail/sphere_filter.hpp);
///   2. where stage 1 cannot decide (tangent rays, origins on the surface, roots within rounding
///      of t_min/t_max), the exact signs of the same polynomials (detail/sphere_exact.hpp).
/// Stages 0-1 run in double for float inputs, in double for double inputs whose direction,
/// centre - origin, radius and t_min have non-zero magnitudes in [2^-180, 2^180], and in x87
/// long double for other double inputs.
///
/// Numerics contract:
/// - Classification exact: a hit is reported iff the exact root set of |e + t d - c| = R over the
///   given float/double values has a root in (t_min, t_max] (t_max = +inf meaning the largest
///   finite T); tangent rays touching inside the interval are hits; the reported root is the
///   exact first one (near or far). occluded() is therefore exact too.
/// - Hit::t_error provably bounds |t - t_exact|, and t_error <= 2^-45·|t| (+ the rounding to T):
///   hits whose filter bound is looser — tangent rays, roots near 0 such as origins on the
///   surface — are refined from the exact coefficients (about 8u|t|). So float results are the
///   exact root rounded (within 0.5 ULP + 2^-45 relative); double results are within 2^-45
///   relative, i.e. 128 ULP (measured maximum ~40 ULP, p99 ~4 ULP: docs/benchmarks.md).
/// - Inputs: NaN anywhere, infinite origin/direction/centre/radius, zero direction,
///   radius <= 0, t_min >= t_max: miss. Never a NaN or infinite t.
/// Cost: stage 0 costs what `naive` costs; stages 1-2 run only for rays within rounding
/// distance of meeting the sphere (hits and near misses); stage 2 is rare.
struct Certified {
    static constexpr const char* name = "certified";

    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray_in, const Sphere<T>& s_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Sphere<T> s = detail::materialize(s_in);
        detail::LineTerms<double> k;
        if (stage0_misses(ray, s, k)) return std::nullopt;
        return decide<T>(ray, s, k, true, nullptr);
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray_in, const Sphere<T>& s_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Sphere<T> s = detail::materialize(s_in);
        detail::LineTerms<double> k;
        if (stage0_misses(ray, s, k)) return false;
        return decide<T>(ray, s, k, false, nullptr).has_value();
    }

    /// The exact first-root outcome (for tests and conformance; same stages, no Hit built).
    template <class T>
    static detail::SphereOutcome outcome(const Ray<T>& ray_in, const Sphere<T>& s_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Sphere<T> s = detail::materialize(s_in);
        detail::LineTerms<double> k;
        if (stage0_misses(ray, s, k)) return detail::SphereOutcome::miss;
        detail::SphereOutcome o = detail::SphereOutcome::miss;
        decide<T>(ray, s, k, false, &o);
        return o;
    }

private:
    template <class T>
    static RAYPROOF_INLINE bool stage0_misses(const Ray<T>& ray, const Sphere<T>& s,
                                              detail::LineTerms<double>& k) noexcept
    {
        return detail::certainly_misses_line<double, std::is_same_v<T, double>>(
            widen<double>(ray.origin), widen<double>(ray.direction), widen<double>(s.center),
            static_cast<double>(s.radius), k);
    }

    /// Relative error bound above which a filter-decided hit is refined exactly. 2^-45 (128 ULP of
    /// double) is a measured trade-off: the filter's bounds are ~50 u even when its root is
    /// accurate, so 2^-48 sends most hits to the exact stage (~1 µs each), while 2^-45 costs +20 %
    /// on far tiny spheres (docs/benchmarks.md). Far below a float ULP.
    template <class W>
    static constexpr W refine_threshold() noexcept
    {
        return W(0x1p-45);
    }

    // Stage 1 in working precision W, stage 2 if needed, then the Hit. Arguments by value: the
    // caller's ray does not escape, so a loop over spheres keeps it in registers.
    template <class T, class W>
    static RAYPROOF_INLINE std::optional<Hit<T>> decide_in(const Ray<T> ray, const Sphere<T> s,
                                                           const detail::LineTerms<double>* k0, bool want_hit,
                                                           detail::SphereOutcome* out) noexcept
    {
        using detail::SphereOutcome;
        const detail::SphereQuery<W> q = detail::make_query<W>(ray, s);
        detail::FilterResult<W> f;
        if constexpr (std::is_same_v<W, double>)
            f = k0 ? detail::sphere_filter(q, detail::SphereTerms<W>(q, *k0)) : detail::sphere_filter(q);
        else
            f = detail::sphere_filter(q);
        SphereOutcome o = f.outcome;
        detail::Enclosure<W> root = f.root;
        // A hit whose root the filter bounds loosely (near tangency, roots near 0 such as origins
        // on the surface) is refined from the exact coefficients, as are undecided queries.
        const bool hit = o == SphereOutcome::hit_near || o == SphereOutcome::hit_far;
        const bool loose = hit && want_hit && !(root.err <= refine_threshold<W>() * std::abs(root.t));
        if (o == SphereOutcome::undecided || loose) {
            detail::ExactSphereTerms x;
            try {
                o = detail::sphere_exact_outcome(detail::make_query<double>(ray, s), &x);
                if (o == SphereOutcome::hit_near || o == SphereOutcome::hit_far)
                    root = detail::exact_root_enclosure<W>(x, o == SphereOutcome::hit_far);
            } catch (...) { // std::bad_alloc in ExactFloat: no answer can be proven
                o = SphereOutcome::miss;
            }
        }
        if (out) *out = o;
        if (o == SphereOutcome::miss) return std::nullopt;
        Hit<T> h;
        if (!want_hit) return h;
        // The exact root lies in (t_min, t_max]: clamping the estimate there only shrinks its error.
        const W t = std::min(std::max(root.t, q.t_min), q.t_max);
        W rounding{};
        h.t = detail::narrow<T>(t, rounding);
        h.t_error = root.err == root.err ? detail::round_bound_up<T>(root.err + rounding)
                                         : std::numeric_limits<T>::infinity();
        const Vec3<W> n = detail::unit_vector(t * q.d - (q.c - q.e), -detail::unit_vector(q.d, Vec3<W>(0, 0, 1)));
        h.normal = Vec3<T>(static_cast<T>(n.x), static_cast<T>(n.y), static_cast<T>(n.z));
        return h;
    }

    template <class T>
    static RAYPROOF_NOINLINE std::optional<Hit<T>> decide(const Ray<T> ray, const Sphere<T> s,
                                                          const detail::LineTerms<double> k, bool want_hit,
                                                          detail::SphereOutcome* out) noexcept
    {
        if (!is_valid(ray) || !is_valid(s)) {
            if (out) *out = detail::SphereOutcome::miss;
            return std::nullopt;
        }
        if constexpr (std::is_same_v<T, float>) {
            return decide_in<T, double>(ray, s, &k, want_hit, out);
        } else {
            static_assert(std::is_same_v<T, double>, "certified supports float and double");
            if (in_filter_domain(ray, s)) return decide_in<T, double>(ray, s, &k, want_hit, out);
            using LD = long double;
            if constexpr (std::numeric_limits<LD>::max_exponent >= 16384 && std::numeric_limits<LD>::digits >= 64)
                return decide_in<T, LD>(ray, s, nullptr, want_hit, out);
            else // no wider type: bounds unproven (t_error may be inf); classification stays exact
                return decide_in<T, double>(ray, s, nullptr, want_hit, out);
        }
    }

    // Direction, centre - origin, radius and t_min non-zero magnitudes in [2^-180, 2^180]: then
    // no product in stage 1 under- or overflows in double (docs/numerics.md, "stage 1").
    static bool in_filter_domain(const Ray<double>& ray, const Sphere<double>& s) noexcept
    {
        constexpr double lo = 0x1p-180, hi = 0x1p180;
        auto ok = [](double x) {
            const double m = std::abs(x);
            return m == 0.0 || (m >= lo && m <= hi);
        };
        const Vec3<double> dp = s.center - ray.origin;
        const double t_min = std::max(ray.t_min, -std::numeric_limits<double>::max());
        return ok(ray.direction.x) && ok(ray.direction.y) && ok(ray.direction.z) && ok(dp.x) && ok(dp.y) &&
               ok(dp.z) && ok(s.radius) && ok(t_min);
    }
};

inline constexpr Certified certified{};

} // namespace rayproof::sphere_method
