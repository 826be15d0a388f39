// rayproof/triangle/watertight.hpp — the watertight ray–triangle test of Woop, Benthin and Wald.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/materialize.hpp"
#include "rayproof/detail/triangle_exact.hpp"
#include "rayproof/detail/triangle_filter.hpp"
#include "rayproof/detail/triangle_normal.hpp"
#include "rayproof/detail/triangle_watertight.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::triangle_method {

/// watertight — S. Woop, C. Benthin, I. Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1),
/// 2013, non-culling: translate the vertices to the ray origin, permute (kz = dominant |d| axis,
/// kx/ky swapped when d[kz] < 0) and shear so the ray becomes the +z axis, then the 2D edge
/// functions U, V, W of the sheared x, y in T, each with a rigorous bound b on its error against
/// the edge function of the original inputs (detail::watertight_edge_bound: each sheared
/// coordinate's error bounded on its own, about 48u·L·Z + 24u·L², L the triangle's sheared extent
/// about the ray, Z its largest translated depth); proven mixed signs (beyond ±b) -> miss; all three
/// beyond ±b -> det = U + V + W, t = (U z0 + V z1 + W z2)/det with the paper's sign-safe
/// comparison (the numerator's sign xor det's against t_min·|det|, t_max·|det|) and a final check
/// t_min < t <= t_max on the reported t. Otherwise the paper's fallback in the wide type (double
/// for float, long double for double) with the same bound, and for an edge still within it the
/// exact signs of the triple products d·((v_j - e) × (v_k - e)) in ExactFloat on the original
/// coordinates (shared with certified: detail::triangle_exact_outcome), t then from the exact terms.
///
/// Numerics contract:
/// - Classification: exactly the closed-triangle predicate on the given float/double values (the
///   signs of the three triple products not mixed, not all zero), as certified's: every sign is
///   either proven by the bound or computed exactly. An edge-on ray (d exactly parallel to the
///   plane) or an exactly degenerate triangle never hits. It is therefore *watertight*: a ray
///   crossing a closed mesh through a shared edge or vertex hits at least one incident triangle,
///   folds included; a ray exactly on an edge's line hits both closed triangles (double hits, as
///   before). The half-open interval (t_min, t_max] is tested on the reported t (below), so the
///   overall hit is exact up to t within t_error of an interval end.
/// - The interval test uses the computed t (not exact). Hit::t_error bounds |t - t_exact| with
///   t_exact the exact ray parameter of the ORIGINAL triangle's plane (pbrt-v4's δx, δy, δz, δe
///   analysis, completed with the denominator's error and underflow terms; derivation in
///   docs/numerics_triangle_box.md); +inf when det does not dominate its error bound (nearly
///   edge-on rays, near-degenerate triangles). A forward bound: a few hundred u_T|t| for a
///   triangle at a distance comparable to its size, growing with distance/size. Hits decided by
///   the exact fallback take t from the exact N, M: t_error about 7u_W|t| + the rounding to T.
/// - Domain: none for the classification (sheared coordinates outside T's range take the exact
///   fallback). Overflow of det or of the t numerator, and magnitudes where its products may
///   underflow (|det| or |num| < min_normal·2^(p+2)), take the wide path
///   (double for float, long double for double), so tiny and huge coordinates keep their t.
///   Inputs: NaN/Inf anywhere, zero direction, t_min >= t_max: miss. Never a NaN or infinite t.
/// - Hit::normal = unit((v1-v0)×(v2-v0)) (not flipped); Hit::u, v = V/det, W/det (the weights of
///   v1, v2) as computed, within a few u_T of the sheared-space barycentrics (exact-fallback hits:
///   w_1/M, w_2/M from the exact terms).
///
/// Per-ray form (Woop et al. §3 compute the permutation and shear once per ray, as Embree's
/// precalculations do): prepare(ray) then intersect(prepared, tri) / occluded(prepared, tri) for
/// every triangle. The results are bit-identical to intersect(ray, tri) / occluded(ray, tri)
/// (which are exactly prepare + the prepared call), so the contract above holds unchanged; only
/// the per-ray work (three divisions, the permutation, the validity of the ray) is not repeated.
struct Watertight {
    static constexpr const char* name = "watertight";

    /// A ray prepared for many triangles: the ray itself (its float components pinned, see
    /// detail/materialize.hpp), its permutation and shear (Woop et al. §3), and is_valid(ray).
    /// A traversal may lower ray.t_max to a value in (ray.t_min, ray.t_max] (a reported t, after a
    /// hit: the mesh routines do): the results are then those of the unprepared calls on the
    /// narrowed ray (the shear and the validity do not depend on t_max). Any other change needs a
    /// new prepare().
    template <class T>
    struct Prepared {
        Ray<T> ray{};
        detail::WatertightShear<T> shear{};
        bool valid = false; // is_valid(ray): checked on the hit path only
    };

    /// The per-ray constants of ray. Never fails: an invalid ray prepares to a form that every
    /// triangle misses (as the unprepared calls do).
    template <class T>
    static RAYPROOF_INLINE Prepared<T> prepare(const Ray<T>& ray_in) noexcept
    {
        Prepared<T> p;
        p.ray = detail::materialize(ray_in);
        p.shear = detail::make_watertight_shear(p.ray.direction);
        p.valid = is_valid(p.ray);
        return p;
    }

    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Triangle<T>& tri) noexcept
    {
        return intersect(prepare(ray), tri);
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Triangle<T>& tri) noexcept
    {
        return occluded(prepare(ray), tri);
    }

    /// intersect(ray, tri) for the prepared ray: the same result, bit for bit (same contract).
    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Prepared<T>& p, const Triangle<T>& tri) noexcept
    {
        return test(p, tri, true);
    }

    /// occluded(ray, tri) for the prepared ray: the same result (same contract).
    template <class T>
    static RAYPROOF_INLINE bool occluded(const Prepared<T>& p, const Triangle<T>& tri) noexcept
    {
        return test(p, tri, false).has_value();
    }

private:
    template <class T>
    static RAYPROOF_INLINE bool in_interval(const Ray<T>& ray, T t) noexcept
    {
        return t > ray.t_min && t <= ray.t_max && detail::is_finite(t);
    }

    // The Hit is built on the hit paths only (no per-triangle initialisation of an unused Hit);
    // with want_hit false its fields other than existence are not computed.
    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> test(const Prepared<T>& p, const Triangle<T>& tri, bool want_hit) noexcept
    {
        const Ray<T>& ray = p.ray;
        // Woop et al. §3: vertices translated to the origin, permuted and sheared by the ray's
        // prepared constants (the permutation as compile-time indices, the triangle read in place).
        const detail::WatertightVertices<T> w = detail::watertight_sheared_vertices(ray.origin, tri, p.shear);
        // Edge functions U, V, W (the weights of v0, v1, v2) in T, and the bound b on their error
        // against the edge functions of the ORIGINAL inputs (detail::watertight_edge_bound): a
        // value beyond ±b has the exact sign.
        T e[3];
        detail::watertight_edges(w, e);
        const T b = detail::watertight_edge_bound<T>(w, p.shear);
        // Proven mixed signs: a miss, decided before anything else (one branch for the common
        // miss). lo, hi are two of the e_i (a NaN may hide from them, or make b NaN: then no
        // rejection here, the fallback decides); ±inf beyond ±b is a proven sign as well (the
        // rounded difference of two finite products is that large).
        const T lo01 = e[0] < e[1] ? e[0] : e[1], hi01 = e[0] > e[1] ? e[0] : e[1];
        const T lo = lo01 < e[2] ? lo01 : e[2], hi = hi01 > e[2] ? hi01 : e[2];
        const T nb = -b;
        if ((lo < nb) & (hi > b)) return std::nullopt;
        using detail::is_finite;
        // All three beyond +b or all beyond -b: one proven sign, the exact one. (A NaN hidden from
        // lo, hi, or an infinite e_i, makes det non-finite: the wide path then decides.)
        if (RAYPROOF_LIKELY((lo > b) | (hi < nb))) {
            const T det = e[0] + e[1] + e[2]; // same signs: no cancellation, non-zero
            T z[3];
            for (int i = 0; i < 3; ++i) z[i] = p.shear.sz * w.az[i];
            const T num = e[0] * z[0] + e[1] * z[1] + e[2] * z[2];
            // Overflow, or magnitudes where the products e_i z_i may have underflowed: wide path.
            // (tiny = min_normal·2^(p+2): an underflow's η is then below u^2 relative.)
            constexpr T tiny = std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon() * T(8);
            if (RAYPROOF_LIKELY(is_finite(det) && is_finite(num) && std::fabs(det) >= tiny && std::fabs(num) >= tiny)) {
                // Sign-safe interval test (Woop et al. §3, generalised to (t_min, t_max]).
                const T num_s = det < T(0) ? -num : num; // xorf(num, sign(det))
                const T abs_det = std::fabs(det);
                if (!(num_s > ray.t_min * abs_det) || num_s > ray.t_max * abs_det) return std::nullopt;
                const T t = num / det;
                if (!in_interval(ray, t)) return std::nullopt;
                if (!(p.valid && is_valid(tri))) return std::nullopt; // hit path only
                if (want_hit) return fill_fast(p, tri, e[0], e[1], e[2], det, t);
                return Hit<T>{};
            }
        }
        return wide(p, tri, want_hit);
    }

    // The paper's fallback, made exact on the original inputs: the edge functions of the rounded
    // sheared coordinates in the wide type W (exact signs of those, Woop et al. §3), each compared
    // with the bound b; all three beyond ±b: their signs are the exact ones and det, t follow in W
    // (no overflow of det, t or z = a_kz / d_kz there). Otherwise (an edge within rounding of the
    // ray, or sheared coordinates outside T's range): the exact classification (exact()).
    template <class T>
    static RAYPROOF_NOINLINE std::optional<Hit<T>> wide(const Prepared<T>& p, const Triangle<T>& tri, bool want_hit) noexcept
    {
        using W = detail::triangle_wide_t<T>;
        if (!(p.valid && is_valid(tri))) return std::nullopt;
        const Ray<T>& ray = p.ray;
        const detail::WatertightShear<T>& s = p.shear;
        // Recomputed rather than passed (the fast path keeps its values in registers): the same
        // bits, every operation being the same single IEEE operation (see watertight_shear_vertex).
        const detail::WatertightVertices<T> w = detail::watertight_sheared_vertices(ray.origin, tri, s);
        W e[3];
        int sg[3];
        try {
            if (!detail::watertight_exact_edges(w, e, sg)) return exact(p, tri, want_hit);
        } catch (...) { // std::bad_alloc in ExactFloat: nothing can be decided
            return std::nullopt;
        }
        const W b = detail::watertight_edge_bound<W>(w, s);
        if (!(std::abs(e[0]) > b && std::abs(e[1]) > b && std::abs(e[2]) > b)) return exact(p, tri, want_hit);
        if ((sg[0] < 0 || sg[1] < 0 || sg[2] < 0) && (sg[0] > 0 || sg[1] > 0 || sg[2] > 0)) return std::nullopt;
        const W det = e[0] + e[1] + e[2]; // one sign, none zero
        const W dk = static_cast<W>(ray.direction[s.kz]);
        W z[3];
        for (int i = 0; i < 3; ++i) z[i] = static_cast<W>(w.az[i]) / dk;
        const W num = e[0] * z[0] + e[1] * z[1] + e[2] * z[2];
        const W tw = num / det;
        if (!(std::abs(tw) <= static_cast<W>(std::numeric_limits<T>::max()))) return std::nullopt;
        T t = static_cast<T>(tw);
        RAYPROOF_FP_BARRIER(t); // keep the narrowing (see config.hpp)
        if (!in_interval(ray, t)) return std::nullopt;
        Hit<T> h;
        if (want_hit) {
            fill<T, W>(h, w, z, e, det, t);
            set_normal(h, p, tri);
        }
        return h;
    }

    // The exact fallback (valid inputs only): the signs of the triple products
    // w_i = d·((v_j - e) × (v_k - e)) in ExactFloat on the original coordinates (E_i = -w_i/|d_kz|:
    // the same classification, shear-independent), shared with the certified method
    // (detail::triangle_exact_outcome): mixed signs or all zero (edge-on, degenerate) -> miss.
    // A hit takes t, u, v from the exact N, M, w (rounded to W, detail::triangle_exact_t: about
    // 7u_W|t|); the interval test is on the reported t, as on the other paths.
    template <class T>
    static RAYPROOF_NOINLINE std::optional<Hit<T>> exact(const Prepared<T>& p, const Triangle<T>& tri, bool want_hit) noexcept
    {
        using W = detail::triangle_wide_t<T>;
        detail::ExactTriangleTerms x;
        try {
            // The outcome's own interval test is not used (x.m is set iff the line meets the
            // closed triangle, whatever t is).
            (void)detail::triangle_exact_outcome(detail::make_triangle_query<double>(p.ray, tri), &x);
        } catch (...) { // std::bad_alloc in ExactFloat: no hit can be proven
            return std::nullopt;
        }
        if (x.m.sign() == 0) return std::nullopt;
        const detail::Enclosure<W> te = detail::triangle_exact_t<W>(x);
        if (!(std::abs(te.t) <= static_cast<W>(std::numeric_limits<T>::max()))) return std::nullopt;
        W rounding{};
        const T t = detail::narrow<T>(te.t, rounding);
        if (!in_interval(p.ray, t)) return std::nullopt;
        Hit<T> h;
        if (want_hit) {
            h.t = t;
            h.t_error = te.err == te.err ? detail::round_bound_up<T>(te.err + rounding) : std::numeric_limits<T>::infinity();
            h.u = static_cast<T>(detail::triangle_exact_ratio<W>(x.w[1], x.m));
            h.v = static_cast<T>(detail::triangle_exact_ratio<W>(x.w[2], x.m));
            set_normal(h, p, tri);
        }
        return h;
    }

    // The hit path of the fast test, out of line: the sheared vertices and z are recomputed (the
    // same bits, see wide(); z_i = sz·a_kz,i is one product) and e comes by value, so that the
    // per-triangle loop neither keeps them live nor stores them for the rare hit.
    template <class T>
    static RAYPROOF_NOINLINE Hit<T> fill_fast(const Prepared<T>& p, const Triangle<T>& tri, T e0, T e1, T e2, T det,
                                              T t) noexcept
    {
        const detail::WatertightVertices<T> w = detail::watertight_sheared_vertices(p.ray.origin, tri, p.shear);
        const T e[3] = {e0, e1, e2};
        T z[3];
        for (int i = 0; i < 3; ++i) z[i] = p.shear.sz * w.az[i];
        Hit<T> h;
        fill<T, T>(h, w, z, e, det, t);
        set_normal(h, p, tri);
        return h;
    }

    // Out of line (hit paths only): the normal widens the vertices, so it works on a pinned copy
    // (the GCC 12 SLP bug, detail/materialize.hpp); the test itself never widens them.
    template <class T>
    static RAYPROOF_INLINE void set_normal(Hit<T>& h, const Prepared<T>& p, const Triangle<T>& tri) noexcept
    {
        h.normal = detail::triangle_unit_normal(detail::materialize(tri),
                                                detail::triangle_fallback_normal(p.ray.direction));
    }

    template <class T, class W>
    static RAYPROOF_INLINE void fill(Hit<T>& h, const detail::WatertightVertices<T>& w, const W* z, const W* e, W det,
                                     T t) noexcept
    {
        using B = detail::triangle_wide_t<T>; // the bound is evaluated in the wide type
        const B zb[3] = {B(z[0]), B(z[1]), B(z[2])};
        const B eb[3] = {B(e[0]), B(e[1]), B(e[2])};
        h.t = t;
        h.t_error = detail::round_bound_up<T>(detail::watertight_t_error<T, B>(w, zb, eb, B(det), B(t)));
        h.u = static_cast<T>(e[1] / det);
        h.v = static_cast<T>(e[2] / det);
    }
};

inline constexpr Watertight watertight{};

} // namespace rayproof::triangle_method
