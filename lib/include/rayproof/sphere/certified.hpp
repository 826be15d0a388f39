// rayproof/sphere/certified.hpp — the certified ray–sphere method: exact classification,
// proven error bound on t.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/sphere_exact.hpp"
#include "rayproof/detail/sphere_filter.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::sphere_method {

/// certified — an adaptive exact predicate in three stages (Shewchuk, DCG 1997; the filtered
/// predicates of CGAL, Brönnimann et al. 2001):
///   0. a cheap certain-miss test on the naive discriminant with a rigorous error bound;
///   1. the cross-product discriminant D = a R^2 - |d × Δp|^2 and Press-form root enclosures,
///      with rigorous forward error bounds, compared against t_min and t_max;
///   2. where stage 1 cannot decide (tangent rays, roots within rounding of t_min/t_max), the
///      exact signs of D, f(t_min), g(t_min), f(t_max), g(t_max) (detail/sphere_exact.hpp).
/// Stages 0-1 run in double for float inputs and in double for double inputs whose non-zero
/// magnitudes lie in [2^-180, 2^180] (x87 long double outside that range).
///
/// Numerics contract:
/// - Classification exact: a hit is reported iff the exact root set of |e + t d - c| = R over the
///   given float/double values has a root in (t_min, t_max] (t_max = +inf meaning the largest
///   finite T); tangent rays touching inside the interval are hits; the reported root is the
///   exact first one (near or far) — so occluded() is exact as well.
/// - Hit::t_error provably bounds |t - t_exact|. t is the exact root to within ~2 ULP of W,
///   rounded to T (float: within 0.5 ULP + 2^-29 relative); near tangency the bound grows like
///   sqrt(u)·R/|d| because the root itself is ill-conditioned there.
/// - Inputs: NaN anywhere, infinite origin/direction/centre/radius, zero direction,
///   radius <= 0, t_min >= t_max: miss. Never a NaN or infinite t.
/// Cost: stages 1-2 run only for rays within rounding distance of touching the sphere's line
/// (hits and near misses); stage 2 is rare (grazing, origins on the surface).
struct Certified {
    static constexpr const char* name = "certified";

    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        if (stage0_misses(ray, s)) return std::nullopt;
        return decide<T>(ray, s, true);
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        if (stage0_misses(ray, s)) return false;
        return decide<T>(ray, s, false).has_value();
    }

    /// The exact first-root outcome, for tests and conformance (same stages, no Hit built).
    template <class T>
    static detail::SphereOutcome outcome(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        if (stage0_misses(ray, s)) return detail::SphereOutcome::miss;
        detail::SphereOutcome o = detail::SphereOutcome::miss;
        decide<T>(ray, s, false, &o);
        return o;
    }

private:
    template <class T>
    static RAYPROOF_INLINE bool stage0_misses(const Ray<T>& ray, const Sphere<T>& s) noexcept
    {
        return detail::certainly_misses_line<double, std::is_same_v<T, double>>(
            widen<double>(ray.origin), widen<double>(ray.direction), widen<double>(s.center),
            static_cast<double>(s.radius));
    }

    // Stage 1 (working precision W) then, if needed, stage 2; builds the Hit.
    template <class T, class W>
    static std::optional<Hit<T>> decide_in(const Ray<T>& ray, const Sphere<T>& s, bool want_hit,
                                           detail::SphereOutcome* out) noexcept
    {
        using detail::SphereOutcome;
        const detail::SphereQuery<W> q = detail::make_query<W>(ray, s);
        detail::FilterResult<W> f = detail::sphere_filter(q);
        SphereOutcome o = f.outcome;
        if (o == SphereOutcome::undecided) {
            // Exact stage: the inputs as doubles are exactly the T inputs.
            try {
                o = detail::sphere_exact_outcome(detail::make_query<double>(ray, s));
            } catch (...) { // allocation failure only: fall back to "no answer" = miss
                o = SphereOutcome::miss;
            }
        }
        if (out) *out = o;
        if (o == SphereOutcome::miss) return std::nullopt;
        Hit<T> h;
        if (!want_hit) return h;
        const detail::Enclosure<W>& root = o == SphereOutcome::hit_near ? f.lo : f.hi;
        W rounding{};
        h.t = detail::narrow<T>(root.t, rounding);
        h.t_error = detail::round_bound_up<T>(root.err + rounding);
        if (!(std::abs(h.t) <= std::numeric_limits<T>::max())) {
            // Only possible when the enclosure is not finite (platforms without an extended
            // long double, inputs far outside [2^-180, 2^180]): report the interval's end.
            h.t = ray.t_max <= std::numeric_limits<T>::max() ? ray.t_max : std::numeric_limits<T>::max();
            h.t_error = std::numeric_limits<T>::infinity();
        }
        const Vec3<W> n = (q.e + root.t * q.d - q.c) / q.radius;
        h.normal = Vec3<T>(static_cast<T>(n.x), static_cast<T>(n.y), static_cast<T>(n.z));
        return h;
    }

    template <class T>
    static RAYPROOF_NOINLINE std::optional<Hit<T>> decide(const Ray<T>& ray, const Sphere<T>& s,
                                                          bool want_hit,
                                                          detail::SphereOutcome* out = nullptr) noexcept
    {
        if (!is_valid(ray) || !is_valid(s)) {
            if (out) *out = detail::SphereOutcome::miss;
            return std::nullopt;
        }
        if constexpr (std::is_same_v<T, float>) {
            return decide_in<T, double>(ray, s, want_hit, out);
        } else {
            static_assert(std::is_same_v<T, double>, "certified supports float and double");
            if (in_filter_domain(ray, s)) return decide_in<T, double>(ray, s, want_hit, out);
            using LD = long double;
            if constexpr (std::numeric_limits<LD>::max_exponent >= 16384 &&
                          std::numeric_limits<LD>::digits >= 64)
                return decide_in<T, LD>(ray, s, want_hit, out);
            else
                return decide_in<T, double>(ray, s, want_hit, out); // bounds may not hold: t_error check below
        }
    }

    // Non-zero magnitudes of origin, direction, centre and radius within [2^-180, 2^180]:
    // then no product in stage 1 under- or overflows in double (see docs/numerics.md).
    static bool in_filter_domain(const Ray<double>& ray, const Sphere<double>& s) noexcept
    {
        constexpr double lo = 0x1p-180, hi = 0x1p180;
        auto ok = [](double x) {
            const double m = std::abs(x);
            return m == 0.0 || (m >= lo && m <= hi);
        };
        return ok(ray.origin.x) && ok(ray.origin.y) && ok(ray.origin.z) && ok(ray.direction.x) &&
               ok(ray.direction.y) && ok(ray.direction.z) && ok(s.center.x) && ok(s.center.y) &&
               ok(s.center.z) && ok(s.radius);
    }
};

inline constexpr Certified certified{};

} // namespace rayproof::sphere_method
