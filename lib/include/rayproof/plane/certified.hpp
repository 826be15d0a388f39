// rayproof/plane/certified.hpp — the certified ray–plane method: exact classification, proven
// error bound on t.
#pragma once

#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/planar_decision.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/plane/plane.hpp"

namespace rayproof::plane_method {

/// certified — the lecture's t = -(D + n·e)/(n·d) = N/M decided exactly, as an adaptive predicate
/// (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
/// Predicates", DCG 1997): N and M with rigorous forward error bounds, an enclosure of N/M
/// compared with t_min and t_max (detail/planar_filter.hpp), and where that cannot decide, the
/// exact signs of M, N - t_min·M and t_max·M - N (detail/planar_exact.hpp; never dividing).
/// Working precision: double for float inputs and for double inputs whose non-zero magnitudes
/// (normal, D, origin, direction) lie in [2^-120, 2^120]; x87 long double for other double
/// inputs (where long double is no wider than double, e.g. MSVC, those are decided by the exact
/// stage alone, and t_error may be +inf when N or M leave double's range). Derivations:
/// docs/numerics_planar.md.
///
/// Numerics contract:
/// - Classification exact for exactly the given float/double values: parallel iff n·d == 0
///   exactly (a ray lying in the plane is parallel: a miss); with Faces::front, a hit needs
///   n·d < 0 exactly; a hit iff the exact N/M lies in (t_min, t_max] (t_max = +inf meaning the
///   largest finite T). occluded() is exact too.
/// - Hit::t_error provably bounds |t - N/M|, and t_error <= 2^-45·|t| (+ the rounding to T):
///   enclosures looser than that (origins within a few rounding errors of the plane, grazing
///   rays) are recomputed from the exact N and M (about 10u|t|). A hit whose exact t is within
///   rounding of t_min may report t == t_min.
/// - Hit::normal = the unit plane normal (within a few ULP) oriented against the ray, i.e.
///   facing the side of the origin: +n/|n| for front faces. Hit::u, v = NaN.
/// - Inputs: NaN anywhere, infinite origin/direction/normal/D, zero direction, zero normal,
///   !(t_min < t_max): miss. Never a NaN or infinite t. If ExactFloat cannot allocate
///   (std::bad_alloc, only for magnitudes beyond 512 bits and exhausted memory): miss.
struct Certified {
    static constexpr const char* name = "certified";
    Faces faces = Faces::both;

    template <class T>
    RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Plane<T>& plane) const noexcept
    {
        return run(ray, plane, true);
    }

    template <class T>
    RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Plane<T>& plane) const noexcept
    {
        return run(ray, plane, false).has_value();
    }

private:
    template <class T>
    RAYPROOF_INLINE std::optional<Hit<T>> run(const Ray<T>& ray_in, const Plane<T>& plane_in, bool want_hit) const noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Plane<T> plane = detail::materialize(plane_in);
        try {
            detail::ExactPlane x = detail::ExactPlane::of(ray, plane);
            return detail::with_planar_precision(ray, plane, [&](auto w, bool use_filter) -> std::optional<Hit<T>> {
                using W = decltype(w);
                const detail::PlaneDecision<W> d = detail::decide_plane<W>(ray, plane, faces, use_filter, want_hit, x);
                if (!d.hit) return std::nullopt;
                if (!want_hit) return Hit<T>{};
                return detail::planar_hit(ray, plane, d);
            });
        } catch (...) { // std::bad_alloc in ExactFloat: nothing can be proven
            return std::nullopt;
        }
    }
};

inline constexpr Certified certified{};

} // namespace rayproof::plane_method
