// rayproof/detail/triangle_watertight.hpp — the machinery of the watertight ray–triangle method
// (Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013): the per-ray
// shear, the sheared vertices, the error bound of the edge functions against the original inputs
// (within it the method decides exactly), the exact-sign fallback for the edge functions, and the
// t error bound (after pbrt-v4 Triangle::Intersect, completed; derivation in
// docs/numerics_triangle_box.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "rayproof/config.hpp"
#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/enclosure.hpp"
#include "rayproof/detail/triangle_normal.hpp" // triangle_wide_t
#include "rayproof/ray.hpp"
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::detail {

/// The per-ray constants of Woop et al. §3: kz = the dominant axis of |d| (ties to the lowest
/// index), kx, ky the next two, swapped when d[kz] < 0 to keep the winding; the shear
/// sx = d[kx]/d[kz], sy = d[ky]/d[kz] and sz = 1/d[kz]. In sheared space the ray is the +z axis
/// from the origin and t = z. perm = 2·kz + (1 if swapped) names the permutation (kx, ky, kz) in
/// use (one of six), so the per-triangle code reads the vertices through compile-time indices
/// (watertight_sheared_vertices) instead of runtime indices into registers.
/// edge_k is the per-ray coefficient of the shear's error in the edge bound
/// (watertight_edge_bound): fl(fl(γ_12·σ) + 4η) with σ = max(|sx|, |sy|) (the rounded shear),
/// which is >= (1 + γ_6)(γ_5 σ + 2η).
template <class T>
struct WatertightShear {
    int kx = 0, ky = 1, kz = 2;
    int perm = 4;
    T sx = T(0), sy = T(0), sz = T(0);
    T edge_k = std::numeric_limits<T>::infinity();
};

template <class T>
RAYPROOF_INLINE WatertightShear<T> make_watertight_shear(const Vec3<T>& d) noexcept
{
    WatertightShear<T> s;
    const T ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    s.kz = ax >= ay ? (ax >= az ? 0 : 2) : (ay >= az ? 1 : 2);
    s.kx = s.kz == 2 ? 0 : s.kz + 1;
    s.ky = s.kx == 2 ? 0 : s.kx + 1;
    const bool swapped = d[s.kz] < T(0);
    if (swapped) std::swap(s.kx, s.ky);
    s.perm = 2 * s.kz + (swapped ? 1 : 0);
    s.sx = d[s.kx] / d[s.kz];
    s.sy = d[s.ky] / d[s.kz];
    s.sz = T(1) / d[s.kz];
    // (An invalid direction may give any value here: such a ray never hits, see is_valid.)
    const T asx = std::fabs(s.sx), asy = std::fabs(s.sy);
    const T sigma = asx > asy ? asx : asy;
    s.edge_k = gamma<T>(12) * sigma + T(4) * underflow_eta<T>();
    return s;
}

/// The three vertices translated to the ray origin (a: components kx, ky, kz of v - e, rounded
/// once) and sheared (x = a_kx - sx a_kz, y = a_ky - sy a_kz), all in T as the paper computes
/// them. These x, y values define the 2D predicate the method decides exactly.
template <class T>
struct WatertightVertices {
    T ax[3], ay[3], az[3]; // translated: components kx, ky, kz of v_i - e
    T x[3], y[3];          // sheared
};

/// Vertex i of w from its translated components (a_kx, a_ky, a_kz) = (v - e)[kx, ky, kz].
/// Watertightness needs the sheared coordinates of a vertex to be the same bits in every triangle
/// of the ray, whichever code path (intersect or occluded, prepared or not, any inlining context)
/// computes them: each is one subtraction (v - e, a single IEEE operation) and a rounded product
/// subtracted. The barriers forbid FMA contraction of a_kx - sx·a_kz (GCC's -ffp-contract=fast in
/// GNU mode, clang's =on with FMA hardware), which a compiler might apply in one context and not
/// in another; with them every vertex is sheared bit-identically everywhere. (The method's exact
/// fallback and hit path recompute the vertices instead of keeping them, and rely on this too.)
template <class T>
RAYPROOF_INLINE void watertight_shear_vertex(WatertightVertices<T>& w, int i, T ax, T ay, T az,
                                             const WatertightShear<T>& s) noexcept
{
    w.ax[i] = ax;
    w.ay[i] = ay;
    w.az[i] = az;
    T px = s.sx * az, py = s.sy * az;
    RAYPROOF_FP_BARRIER(px); // no FMA: the same vertex must shear bit-identically everywhere
    RAYPROOF_FP_BARRIER(py);
    w.x[i] = ax - px;
    w.y[i] = ay - py;
}

/// The reference form: the vertices v[0..2] through the runtime indices s.kx, s.ky, s.kz.
template <class T>
RAYPROOF_INLINE WatertightVertices<T> make_watertight_vertices(const Vec3<T>& e, const Vec3<T>* v,
                                                               const WatertightShear<T>& s) noexcept
{
    WatertightVertices<T> w;
    for (int i = 0; i < 3; ++i) {
        const Vec3<T> a = v[i] - e;
        watertight_shear_vertex(w, i, a[s.kx], a[s.ky], a[s.kz], s);
    }
    return w;
}

/// Component K (compile time) of v.
template <int K, class T>
RAYPROOF_INLINE T watertight_component(const Vec3<T>& v) noexcept
{
    static_assert(K >= 0 && K < 3, "component index");
    if constexpr (K == 0)
        return v.x;
    else if constexpr (K == 1)
        return v.y;
    else
        return v.z;
}

template <int KX, int KY, int KZ, class T>
RAYPROOF_INLINE void watertight_shear_vertex_in(WatertightVertices<T>& w, int i, const Vec3<T>& v, const Vec3<T>& e,
                                                const WatertightShear<T>& s) noexcept
{
    watertight_shear_vertex(w, i, watertight_component<KX>(v) - watertight_component<KX>(e),
                            watertight_component<KY>(v) - watertight_component<KY>(e),
                            watertight_component<KZ>(v) - watertight_component<KZ>(e), s);
}

template <int KX, int KY, int KZ, class T>
RAYPROOF_INLINE WatertightVertices<T> watertight_sheared_vertices_in(const Vec3<T>& e, const Triangle<T>& tri,
                                                                     const WatertightShear<T>& s) noexcept
{
    WatertightVertices<T> w;
    watertight_shear_vertex_in<KX, KY, KZ>(w, 0, tri.v0, e, s);
    watertight_shear_vertex_in<KX, KY, KZ>(w, 1, tri.v1, e, s);
    watertight_shear_vertex_in<KX, KY, KZ>(w, 2, tri.v2, e, s);
    return w;
}

/// The same values as make_watertight_vertices(e, {v0, v1, v2}, s), bit for bit ((v - e)[k] is
/// v[k] - e[k], one IEEE subtraction either way), with the permutation s.perm dispatched once to
/// compile-time component indices: the triangle is read in place, no runtime-indexed access into
/// registers (which makes compilers spill it to the stack), and the branch is the same for every
/// triangle of a ray (predicted).
template <class T>
RAYPROOF_INLINE WatertightVertices<T> watertight_sheared_vertices(const Vec3<T>& e, const Triangle<T>& tri,
                                                                  const WatertightShear<T>& s) noexcept
{
    // perm = 2·kz + swapped; (kx, ky) = (kz+1, kz+2) mod 3, swapped when d[kz] < 0.
    switch (s.perm) {
    case 0: return watertight_sheared_vertices_in<1, 2, 0>(e, tri, s);
    case 1: return watertight_sheared_vertices_in<2, 1, 0>(e, tri, s);
    case 2: return watertight_sheared_vertices_in<2, 0, 1>(e, tri, s);
    case 3: return watertight_sheared_vertices_in<0, 2, 1>(e, tri, s);
    case 5: return watertight_sheared_vertices_in<1, 0, 2>(e, tri, s);
    default: return watertight_sheared_vertices_in<0, 1, 2>(e, tri, s);
    }
}

/// fl(fl(a b) - fl(c d)) with both products rounded on their own: an FMA-contracted form
/// fl(a b - fl(c d)) (clang's default -ffp-contract=on with FMA hardware, GCC in GNU mode) is
/// non-zero when a b = c d exactly, with a sign that the neighbouring triangle's mirrored
/// evaluation contradicts — the monotonicity argument of the watertight test needs this form.
template <class T>
RAYPROOF_INLINE T watertight_difference_of_products(T a, T b, T c, T d) noexcept
{
    T p = a * b, q = c * d;
    RAYPROOF_FP_BARRIER(p);
    RAYPROOF_FP_BARRIER(q);
    return p - q;
}

/// The edge functions of Woop et al. §3 (U, V, W: the weights of v0, v1, v2), in T:
/// e_i = x_k y_j - y_k x_j for (j, k) = (1, 2), (2, 0), (0, 1), each product rounded on its own.
template <class T>
RAYPROOF_INLINE void watertight_edges(const WatertightVertices<T>& w, T e[3]) noexcept
{
    e[0] = watertight_difference_of_products(w.x[2], w.y[1], w.y[2], w.x[1]);
    e[1] = watertight_difference_of_products(w.x[0], w.y[2], w.y[0], w.x[2]);
    e[2] = watertight_difference_of_products(w.x[1], w.y[0], w.y[1], w.x[0]);
}

/// A bound b on |e~_i - E_i| for all three edge functions, where e~_i is the value computed from
/// w in T (watertight_edges) or in the wide type (watertight_exact_edges), and E_i the edge function
/// in exact arithmetic on the ORIGINAL inputs with the exact shear (A = v - e, S_x = d_kx/d_kz,
/// S_y = d_ky/d_kz, X = A_kx - S_x A_kz, Y = A_ky - S_y A_kz, E_0 = X_2 Y_1 - Y_2 X_1, ...), whose
/// sign is that of the shear-independent triple product: E_i = -w_i/|d_kz| with
/// w_i = d·((v_j - e) × (v_k - e)) (docs/numerics_triangle_box.md, "watertight: the exact edge
/// fallback"). The error of each sheared coordinate is bounded on its own (translation, shear
/// quotient, shear product, subtraction):
///   |x~_i - X_i| <= γ_2|x~_i| + (γ_5 σ + 2η)|a~_kz,i| + 2η,  σ = max(|sx~|, |sy~|)  (y alike),
/// so with L = max_i max(|x~_i|, |y~_i|) (the sheared extent about the ray), Z = max_i |a~_kz,i|,
/// δ = γ_2 L + ζ, ζ = (γ_5 σ + 2η) Z + 2η:
///   |e~_i - E_i| <= 2γ_2 L² + 4Lδ + 2δ² + 3η <= γ_16 L² + 2ζ(2(1 + γ_2)L + ζ) + 3η,
/// which scales with L·Z (extent times distance), not with max(L, Z)². Evaluated (all operands
/// >= 0, constants chosen so that every rounding, underflow and FMA contraction keeps b above the
/// bound) as  ζ~ = fl(k·Z + 5η) with k = s.edge_k >= (1 + γ_6)(γ_5 σ + 2η),
/// m~ = fl(fl(2(1 + γ_12))·L + ζ~),  b = fl(fl(fl(L·L)·γ_24) + fl(2ζ~·m~)) + 8η;  an overflow
/// gives b = +inf (nothing is certain), a NaN b proves nothing either. So |e~_i| > b proves
/// sign(e~_i) = sign(E_i). Computed in the evaluation type B (T on the fast path, the wide type
/// on the fallback) with T's constants and the per-ray k rounded in T.
template <class B, class T>
RAYPROOF_INLINE B watertight_edge_bound(const WatertightVertices<T>& w, const WatertightShear<T>& s) noexcept
{
    constexpr B c_ll = static_cast<B>(gamma<T>(24));
    constexpr B c_l = static_cast<B>(T(2) * (T(1) + gamma<T>(12)));
    constexpr B eta5 = static_cast<B>(underflow_eta<T>()) * B(5);
    constexpr B eta8 = static_cast<B>(underflow_eta<T>()) * B(8);
    const auto m2 = [](T a, T b) {
        const T fa = std::fabs(a), fb = std::fabs(b);
        return fa > fb ? fa : fb;
    };
    const T l01 = std::max(m2(w.x[0], w.y[0]), m2(w.x[1], w.y[1]));
    const T z01 = std::max(std::fabs(w.az[0]), std::fabs(w.az[1]));
    const B l = static_cast<B>(std::max(l01, m2(w.x[2], w.y[2])));
    const B z = static_cast<B>(std::max(z01, std::fabs(w.az[2])));
    const B zeta = static_cast<B>(s.edge_k) * z + eta5;
    const B m = c_l * l + zeta;
    return (l * l * c_ll + (zeta + zeta) * m) + eta8;
}

/// Exact signs of the edge functions of the (already rounded) sheared coordinates and their
/// values in the wide type W (the paper's double-precision fallback, Woop et al. §3, made exact
/// for double inputs):
/// - T = float, W = double: the products of two floats are exact in double and the rounded
///   difference of two doubles has the exact sign, so sign(e~_i) = sign(e_i).
/// - T = double: the products and differences in ExactFloat; values rounded to W (relative 3u_W).
/// Returns false when a sheared coordinate is not finite (outside the method's domain).
template <class T, class W>
inline bool watertight_exact_edges(const WatertightVertices<T>& w, W e[3], int sign[3])
{
    for (int i = 0; i < 3; ++i)
        if (!(is_finite(w.x[i]) && is_finite(w.y[i]))) return false;
    constexpr int j[3] = {1, 2, 0}, k[3] = {2, 0, 1};
    if constexpr (std::is_same_v<T, float>) {
        static_assert(std::is_same_v<W, double>, "float's wide type is double");
        for (int i = 0; i < 3; ++i) {
            e[i] = double(w.x[k[i]]) * double(w.y[j[i]]) - double(w.y[k[i]]) * double(w.x[j[i]]);
            sign[i] = e[i] > 0 ? 1 : (e[i] < 0 ? -1 : 0);
        }
    } else {
        using X = ExactFloat;
        for (int i = 0; i < 3; ++i) {
            const X ex = X(w.x[k[i]]) * X(w.y[j[i]]) - X(w.y[k[i]]) * X(w.x[j[i]]);
            sign[i] = ex.sign();
            W err;
            e[i] = ex.template to<W>(err);
        }
    }
    return true;
}

/// Bound on |t~ - t| where t is the exact parameter of the plane hit for the ORIGINAL inputs
/// (not the sheared ones) and t~ the reported value, from the quantities the method computed
/// (any of its two paths; all arguments widened to W, the constants those of T). The pbrt-v4
/// derivation (Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th ed., §6.8.4) with three
/// completions: the shear term uses |a_kz| (pbrt uses the scaled z, which is smaller when
/// |d_kz| > 1), the denominator's error is included (pbrt bounds only the numerator: enough for
/// its t > 0 test, not for |t~ - t|), and underflow terms η are kept. See
/// docs/numerics_triangle_box.md, "watertight: the t error bound". Returns +inf when the
/// computed determinant does not dominate its own error bound (nothing is proven then).
template <class T, class W>
inline W watertight_t_error(const WatertightVertices<T>& v, const W z[3], const W e[3], W det, W t) noexcept
{
    const auto g = [](int n) { return static_cast<W>(gamma<T>(n)); };
    const W eta = static_cast<W>(underflow_eta<T>());
    W mx = 0, my = 0, dx = 0, dy = 0, sum_e = 0, sum_z = 0, sum_ez = 0, sum_edz = 0;
    W dz[3];
    for (int i = 0; i < 3; ++i) {
        const W ax = std::abs(W(v.ax[i])), ay = std::abs(W(v.ay[i])), az = std::abs(W(v.az[i]));
        mx = std::max(mx, std::abs(W(v.x[i])));
        my = std::max(my, std::abs(W(v.y[i])));
        dx = std::max(dx, g(5) * (ax + az) + W(2) * eta);
        dy = std::max(dy, g(5) * (ay + az) + W(2) * eta);
        dz[i] = g(4) * std::abs(z[i]) + W(3) * eta * (W(1) + az);
    }
    const W de = W(2) * g(2) * mx * my + W(2) * (dx * my + mx * dy + dx * dy) + W(2) * eta;
    for (int i = 0; i < 3; ++i) {
        const W ae = std::abs(e[i]), az = std::abs(z[i]);
        sum_e += ae;
        sum_z += az;
        sum_ez += ae * az;
        sum_edz += (ae + de) * dz[i];
    }
    const W d_det = W(3) * de + g(2) * sum_e;
    const W d_num = g(3) * sum_ez + de * sum_z + sum_edz + W(4) * eta;
    const W ad = std::abs(det);
    if (!(ad > d_det)) return std::numeric_limits<W>::infinity();
    const W q = (std::abs(t) + eta) / (W(1) - g(2)); // >= |N~/D~|
    const W err = inflate((d_num + q * d_det) / (ad - d_det) + g(2) * q + eta);
    return err == err ? err : std::numeric_limits<W>::infinity();
}

} // namespace rayproof::detail
