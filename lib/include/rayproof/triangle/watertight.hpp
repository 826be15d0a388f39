// rayproof/triangle/watertight.hpp — the watertight ray–triangle test of Woop, Benthin and Wald.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/detail/materialize.hpp"
#include "rayproof/detail/triangle_normal.hpp"
#include "rayproof/detail/triangle_watertight.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp" // is_valid(Ray)
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::triangle_method {

/// watertight — S. Woop, C. Benthin, I. Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1),
/// 2013, non-culling: translate the vertices to the ray origin, permute (kz = dominant |d| axis,
/// kx/ky swapped when d[kz] < 0) and shear so the ray becomes the +z axis, then the 2D edge
/// functions U, V, W of the sheared x, y in T; if any is 0 (or, here, not finite) all three are
/// recomputed with exact signs (double for float inputs as in the paper; ExactFloat for double);
/// mixed signs -> miss; det = U + V + W == 0 -> miss; t = (U z0 + V z1 + W z2)/det with the
/// paper's sign-safe comparison (the numerator's sign xor det's against t_min·|det|, t_max·|det|)
/// and a final check t_min < t <= t_max on the reported t.
///
/// Numerics contract:
/// - Classification: the inside test is exactly the closed 2D point-in-triangle predicate of the
///   sheared/translated vertex coordinates (x_i, y_i) as rounded in T — which depend only on the
///   vertex and the ray. It is therefore *watertight*: two triangles sharing an edge or a vertex
///   (the same vertex values) project to closed 2D triangles sharing exactly that edge/vertex, so no
///   ray passes between them; a ray crossing a closed mesh through a shared edge or vertex hits at
///   least one of the incident triangles (double hits are possible: both closed triangles contain
///   a ray exactly on the projected edge). It is not the exact predicate on the original
///   coordinates: near an edge, rounding of the translation and shear (relative ~u_T) decides; an
///   exactly degenerate or edge-on triangle may be hit when rounding makes its projection
///   non-degenerate (and vice versa).
/// - The interval test uses the computed t (not exact). Hit::t_error bounds |t - t_exact| with
///   t_exact the exact ray parameter of the ORIGINAL triangle's plane (pbrt-v4's δx, δy, δz, δe
///   analysis, completed with the denominator's error and underflow terms; derivation in
///   docs/numerics_triangle_box.md); +inf when det does not dominate its error bound (nearly
///   edge-on rays, near-degenerate triangles). A forward bound: a few hundred u_T|t| for a
///   triangle at a distance comparable to its size, growing with distance/size.
/// - Domain: sheared coordinates must be finite (|v - e| well below the overflow threshold);
///   outside it the method reports a miss. Overflow of det or of the t numerator, and magnitudes
///   where its products may underflow (|det| or |num| < min_normal·2^(p+2)), take the wide path
///   (double for float, long double for double), so tiny and huge coordinates keep their t.
///   Inputs: NaN/Inf anywhere, zero direction, t_min >= t_max: miss. Never a NaN or infinite t.
/// - Hit::normal = unit((v1-v0)×(v2-v0)) (not flipped); Hit::u, v = V/det, W/det (the weights of
///   v1, v2) as computed, within a few u_T of the sheared-space barycentrics.
struct Watertight {
    static constexpr const char* name = "watertight";

    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray_in, const Triangle<T>& tri_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Triangle<T> tri = detail::materialize(tri_in);
        Hit<T> h;
        if (!test(ray, tri, true, h)) return std::nullopt;
        h.normal = detail::triangle_unit_normal(tri, detail::triangle_fallback_normal(ray.direction));
        return h;
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray_in, const Triangle<T>& tri_in) noexcept
    {
        const Ray<T> ray = detail::materialize(ray_in);
        const Triangle<T> tri = detail::materialize(tri_in);
        Hit<T> h;
        return test(ray, tri, false, h);
    }

private:
    template <class T>
    static RAYPROOF_INLINE bool in_interval(const Ray<T>& ray, T t) noexcept
    {
        return t > ray.t_min && t <= ray.t_max && detail::is_finite(t);
    }

    template <class T>
    static RAYPROOF_INLINE bool test(const Ray<T>& ray, const Triangle<T>& tri, bool want_hit, Hit<T>& h) noexcept
    {
        // Woop et al. §3: per-ray permutation and shear; translated and sheared vertices.
        const detail::WatertightShear<T> s = detail::make_watertight_shear(ray.direction);
        const Vec3<T> v[3] = {tri.v0, tri.v1, tri.v2};
        const detail::WatertightVertices<T> w = detail::make_watertight_vertices(ray.origin, v, s);
        // Edge functions U, V, W (the weights of v0, v1, v2) in T.
        T e[3];
        detail::watertight_edges(w, e);
        using detail::is_finite;
        const bool fast = e[0] != T(0) && e[1] != T(0) && e[2] != T(0) && is_finite(e[0]) && is_finite(e[1]) &&
                          is_finite(e[2]);
        if (RAYPROOF_LIKELY(fast)) {
            // Non-zero finite values have the exact signs (rounding is monotone): reject mixed signs.
            if ((e[0] < T(0) || e[1] < T(0) || e[2] < T(0)) && (e[0] > T(0) || e[1] > T(0) || e[2] > T(0)))
                return false;
            const T det = e[0] + e[1] + e[2]; // same signs: no cancellation, non-zero
            T z[3];
            for (int i = 0; i < 3; ++i) z[i] = s.sz * w.az[i];
            const T num = e[0] * z[0] + e[1] * z[1] + e[2] * z[2];
            // Overflow, or magnitudes where the products e_i z_i may have underflowed: wide path.
            // (tiny = min_normal·2^(p+2): an underflow's η is then below u^2 relative.)
            constexpr T tiny = std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon() * T(8);
            if (RAYPROOF_LIKELY(is_finite(det) && is_finite(num) && std::fabs(det) >= tiny && std::fabs(num) >= tiny)) {
                // Sign-safe interval test (Woop et al. §3, generalised to (t_min, t_max]).
                const T num_s = det < T(0) ? -num : num; // xorf(num, sign(det))
                const T abs_det = std::fabs(det);
                if (!(num_s > ray.t_min * abs_det) || num_s > ray.t_max * abs_det) return false;
                const T t = num / det;
                if (!in_interval(ray, t)) return false;
                if (!(is_valid(ray) && is_valid(tri))) return false; // hit path only
                if (want_hit) fill<T, T>(h, w, z, e, det, t);
                return true;
            }
        }
        return wide(ray, tri, s, w, want_hit, h);
    }

    // The paper's fallback, exact for both T: edge-function signs exact, det and t in the wide
    // type W (no overflow of det, t or z = a_kz / d_kz there).
    template <class T>
    static RAYPROOF_NOINLINE bool wide(const Ray<T>& ray, const Triangle<T>& tri, const detail::WatertightShear<T>& s,
                                       const detail::WatertightVertices<T>& w, bool want_hit, Hit<T>& h) noexcept
    {
        using W = detail::triangle_wide_t<T>;
        if (!(is_valid(ray) && is_valid(tri))) return false;
        W e[3];
        int sg[3];
        try {
            if (!detail::watertight_exact_edges(w, e, sg)) return false;
        } catch (...) { // std::bad_alloc in ExactFloat: nothing can be decided
            return false;
        }
        if ((sg[0] < 0 || sg[1] < 0 || sg[2] < 0) && (sg[0] > 0 || sg[1] > 0 || sg[2] > 0)) return false;
        if (sg[0] == 0 && sg[1] == 0 && sg[2] == 0) return false; // det == 0: edge-on or degenerate
        const W det = e[0] + e[1] + e[2];
        const W dk = static_cast<W>(ray.direction[s.kz]);
        W z[3];
        for (int i = 0; i < 3; ++i) z[i] = static_cast<W>(w.az[i]) / dk;
        const W num = e[0] * z[0] + e[1] * z[1] + e[2] * z[2];
        const W tw = num / det;
        if (!(std::abs(tw) <= static_cast<W>(std::numeric_limits<T>::max()))) return false;
        T t = static_cast<T>(tw);
        RAYPROOF_FP_BARRIER(t); // keep the narrowing (see config.hpp)
        if (!in_interval(ray, t)) return false;
        if (want_hit) fill<T, W>(h, w, z, e, det, t);
        return true;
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
