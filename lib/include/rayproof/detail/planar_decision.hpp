// rayproof/detail/planar_decision.hpp — the certified ray–plane decision shared by the certified
// plane, polygon and polyhedron methods: filter (detail/planar_filter.hpp) -> exact
// (detail/planar_exact.hpp), the choice of working precision, and the Hit it produces.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "rayproof/config.hpp"
#include "rayproof/detail/planar_exact.hpp"
#include "rayproof/detail/planar_filter.hpp"
#include "rayproof/detail/planar_normal.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::detail {

/// Relative error bound above which a hit's t is refined from the exact terms: 2^-45, as for the
/// certified sphere (docs/numerics.md). The filter's enclosure is ~10u|t| unless D + n·e or n·d
/// cancel, so the refinement runs only for origins near the plane (relative to their distance
/// from the coordinate origin) and grazing rays.
template <class W>
constexpr W planar_refine_threshold() noexcept
{
    return W(0x1p-45);
}

/// Outcome of the certified ray–plane decision in working precision W.
template <class W>
struct PlaneDecision {
    bool hit = false;
    int side = 0;   // exact sign of M = n·d when hit (-1: front face)
    Enclosure<W> t; // encloses the exact t = N/M when hit
};

/// The certified decision: a hit iff M != 0 exactly, the face is wanted (Faces::front: M < 0
/// exactly) and N/M lies in (t_min, t_max] exactly. `use_filter` = false skips the filter (double
/// inputs outside the domain on a platform without extended long double). `refine`: replace an
/// enclosure looser than planar_refine_threshold by the exact one. Invalid ray or plane: miss.
/// May throw std::bad_alloc (ExactFloat).
template <class W, class T>
RAYPROOF_INLINE PlaneDecision<W> decide_plane(const Ray<T>& ray, const Plane<T>& plane, Faces faces, bool use_filter,
                                              bool refine, ExactPlane& x)
{
    PlaneDecision<W> r;
    if (!is_valid(ray) || !is_valid(plane)) return r;
    const PlaneQuery<W> q = make_plane_query<W>(ray, plane);
    constexpr W inf = std::numeric_limits<W>::infinity();
    const PlaneTerms<W> k = use_filter ? plane_terms(q) : PlaneTerms<W>{W(0), inf, W(0), inf};

    // Side: sign(n·d) exactly (the lecture's front-face test d·n < 0).
    int s = proven_sign(k.den, k.e_den);
    if (s == 0) s = x.side();
    if (s == 0 || (faces == Faces::front && s > 0)) return r; // parallel (or in the plane), or a back face

    // Interval: N/M in (t_min, t_max], by the enclosure or exactly.
    Enclosure<W> t = quotient_enclosure(k.num, k.e_num, k.den, k.e_den);
    const int lo = compare_enclosure(t, q.t_min), hi = compare_enclosure(t, q.t_max);
    if (lo < 0 || hi > 0) return r;
    if ((lo == 0 || hi == 0) && !x.in_interval(static_cast<double>(q.t_min), static_cast<double>(q.t_max))) return r;

    if (refine && !(t.err <= planar_refine_threshold<W>() * std::abs(t.t))) t = x.quotient<W>();
    r.hit = true;
    r.side = s;
    r.t = t;
    return r;
}

/// Calls f(W{}, use_filter) with the working precision of the certified planar methods: double
/// for float inputs (exact conversion; products of two or three floats neither under- nor
/// overflow) and for double inputs inside in_plane_filter_domain; x87/quad long double for other
/// double inputs (double products of three factors stay in its range); where long double is not
/// wider than double, the filter is skipped (exact stage only).
template <class T, class F>
RAYPROOF_INLINE auto with_planar_precision(const Ray<T>& ray, const Plane<T>& plane, F&& f)
{
    if constexpr (std::is_same_v<T, float>) {
        return f(double(0), true);
    } else {
        static_assert(std::is_same_v<T, double>, "the certified planar methods support float and double");
        if (RAYPROOF_LIKELY(in_plane_filter_domain(ray, plane))) return f(double(0), true);
        using LD = long double;
        if constexpr (std::numeric_limits<LD>::max_exponent >= 16384 && std::numeric_limits<LD>::digits >= 64)
            return f(LD(0), true);
        else
            return f(double(0), false);
    }
}

/// The Hit of a certified planar decision: t = the enclosure's centre clamped to (t_min, t_max]
/// (the exact t lies there, so clamping only shrinks the error) and rounded to T,
/// t_error = round_up(err + rounding); normal = the unit plane normal facing the ray's origin
/// (against the direction).
template <class T, class W>
RAYPROOF_INLINE Hit<T> planar_hit(const Ray<T>& ray, const Plane<T>& plane, const PlaneDecision<W>& d) noexcept
{
    const T big = std::numeric_limits<T>::max();
    const W t_min = static_cast<W>(std::max(ray.t_min, -big)), t_max = static_cast<W>(std::min(ray.t_max, big));
    Hit<T> h;
    W t = d.t.t, err = d.t.err;
    if (!(std::abs(t) <= std::numeric_limits<W>::max())) { // defensive: enclosures have finite centres
        t = t_max;
        err = std::numeric_limits<W>::infinity();
    }
    t = std::min(std::max(t, t_min), t_max);
    W rounding{};
    h.t = narrow<T>(t, rounding);
    h.t_error = err <= std::numeric_limits<W>::max() ? round_bound_up<T>(err + rounding)
                                                     : std::numeric_limits<T>::infinity();
    const Vec3<T> n = plane_unit_normal(plane);
    h.normal = d.side < 0 ? n : -n;
    return h;
}

} // namespace rayproof::detail
