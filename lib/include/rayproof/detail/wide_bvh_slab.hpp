// rayproof/detail/wide_bvh_slab.hpp — the robust slab test of all N child boxes of a wide BVH node
// at once: a scalar lane loop calling the binary traversal's bvh_slab, and SIMD versions (SSE2 for
// 4 float lanes, AVX2 / AVX-512 machines' 256-bit registers for 8; two SSE2 halves otherwise)
// that perform exactly the same IEEE operations lane-wise (T. Ize, "Robust BVH Ray Traversal",
// JCGT 2(2), 2013; I. Wald et al., "Getting Rid of Packets", IEEE RT 2008).
//
// Identity of the SIMD and scalar decisions (proof, per lane; compiled with -ffp-contract=off as
// rayproof::rayproof requires, so no product is fused): bvh_slab computes, per axis a,
// tn_a = (b_near - o_a)·inv_a and tf_a = (b_far - o_a)·inv_a with the same plane selected by the
// same sign bit (near = bounds[neg_a]); subps / mulps round like the scalar binary32 operations.
// It folds entry = (tn_a > entry ? tn_a : entry) over a = 0, 1, 2 from -inf, and maxps(x, y) is
// defined as (x > y ? x : y) — the same expression, NaN operands never winning; likewise minps
// for exit. box_pad_down / up select (x >= 0 ? shrink : grow) — cmpge_ps / _CMP_GE_OQ with the
// same result for ±0 and NaN — then one multiply and one subtraction / addition of 4η. The clip
// max(lo, t_min), min(hi, t_max) and the final ordered t_enter <= t_exit are again maxps, minps,
// cmple (false on NaN). So every lane's hit bit and entry distance are bit-identical to bvh_slab
// on the same box: a child is culled exactly when the binary traversal's test would cull it.
// Unused lanes hold the empty box (lo = +inf, hi = -inf): their entry is +inf (the near plane
// gives (±inf - o)·inv = +inf for either sign of inv, inv never 0 or NaN for a valid ray), so
// they always miss, in both versions.
#pragma once

#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "rayproof/bvh/wide.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/box_padding.hpp"
#include "rayproof/detail/bvh_traversal.hpp"

namespace rayproof::detail {

/// The N lanes of node n by bvh_slab, lane by lane: bit k of the result is lane k's hit,
/// t_enter[k] its clipped padded entry (meaningful where the bit is set).
template <class W, class T, int N>
RAYPROOF_INLINE unsigned wide_slab_scalar(const BvhRay<W>& r, const WideBvhNode<T, N>& n, W t_max,
                                          W (&t_enter)[N]) noexcept
{
    unsigned mask = 0;
    for (int k = 0; k < N; ++k) {
        BvhNode<T> b;
        for (int a = 0; a < 3; ++a) {
            b.bounds[0][a] = n.bounds[0][a][k];
            b.bounds[1][a] = n.bounds[1][a][k];
        }
        b.index = b.count = 0;
        mask |= bvh_slab(r, b, t_max, t_enter[k]) ? 1u << k : 0u;
    }
    return mask;
}

/// Whether wide_slab_simd is a SIMD implementation on this target (else it is the scalar loop).
#if defined(__SSE2__)
inline constexpr bool wide_bvh_simd = true;
#else
inline constexpr bool wide_bvh_simd = false;
#endif

/// Per-ray broadcasts of a float BvhRay (origin, 1/d, t_min); empty without SSE2.
struct WideSimdRay {
#if defined(__SSE2__)
    __m128 o[3], inv[3], t_min;
#endif
#if defined(__AVX512F__) || defined(__AVX2__)
    __m256 o8[3], inv8[3], t_min8;
#endif
};

RAYPROOF_INLINE WideSimdRay make_wide_simd_ray(const BvhRay<float>& r) noexcept
{
    WideSimdRay s;
#if defined(__SSE2__)
    for (int a = 0; a < 3; ++a) {
        s.o[a] = _mm_set1_ps(r.o[a]);
        s.inv[a] = _mm_set1_ps(r.inv[a]);
    }
    s.t_min = _mm_set1_ps(r.t_min);
#endif
#if defined(__AVX512F__) || defined(__AVX2__)
    for (int a = 0; a < 3; ++a) {
        s.o8[a] = _mm256_set1_ps(r.o[a]);
        s.inv8[a] = _mm256_set1_ps(r.inv[a]);
    }
    s.t_min8 = _mm256_set1_ps(r.t_min);
#endif
    (void)r;
    return s;
}

#if defined(__SSE2__)
/// Four lanes starting at `off` (the operations of bvh_slab, see the file comment).
template <int N>
RAYPROOF_INLINE unsigned wide_slab_sse(const BvhRay<float>& r, const WideSimdRay& s, const WideBvhNode<float, N>& n,
                                       int off, __m128 t_max, float* t_enter) noexcept
{
    __m128 entry = _mm_set1_ps(-std::numeric_limits<float>::infinity());
    __m128 exit = _mm_set1_ps(std::numeric_limits<float>::infinity());
    for (int a = 0; a < 3; ++a) { // unrolled by the compiler; a is a constant per copy
        const __m128 bn = _mm_loadu_ps(n.bounds[r.neg[a]][a] + off);
        const __m128 bf = _mm_loadu_ps(n.bounds[1 - r.neg[a]][a] + off);
        entry = _mm_max_ps(_mm_mul_ps(_mm_sub_ps(bn, s.o[a]), s.inv[a]), entry);
        exit = _mm_min_ps(_mm_mul_ps(_mm_sub_ps(bf, s.o[a]), s.inv[a]), exit);
    }
    const __m128 zero = _mm_setzero_ps(), eta4 = _mm_set1_ps(4.0f * underflow_eta<float>());
    const __m128 grow = _mm_set1_ps(box_grow<float>()), shrink = _mm_set1_ps(box_shrink<float>());
    const __m128 ge_lo = _mm_cmpge_ps(entry, zero), ge_hi = _mm_cmpge_ps(exit, zero);
    const __m128 f_lo = _mm_or_ps(_mm_and_ps(ge_lo, shrink), _mm_andnot_ps(ge_lo, grow));
    const __m128 f_hi = _mm_or_ps(_mm_and_ps(ge_hi, grow), _mm_andnot_ps(ge_hi, shrink));
    const __m128 lo = _mm_sub_ps(_mm_mul_ps(entry, f_lo), eta4);
    const __m128 hi = _mm_add_ps(_mm_mul_ps(exit, f_hi), eta4);
    const __m128 enter = _mm_max_ps(lo, s.t_min);
    _mm_storeu_ps(t_enter, enter);
    return unsigned(_mm_movemask_ps(_mm_cmple_ps(enter, _mm_min_ps(hi, t_max))));
}
#endif

#if defined(__AVX512F__) || defined(__AVX2__)
/// All eight lanes in one 256-bit register (the same operations; _CMP_*_OQ are the ordered
/// predicates of cmpge_ps / cmple_ps).
RAYPROOF_INLINE unsigned wide_slab_avx(const BvhRay<float>& r, const WideSimdRay& s, const WideBvhNode<float, 8>& n,
                                       float t_max, float* t_enter) noexcept
{
    __m256 entry = _mm256_set1_ps(-std::numeric_limits<float>::infinity());
    __m256 exit = _mm256_set1_ps(std::numeric_limits<float>::infinity());
    for (int a = 0; a < 3; ++a) {
        const __m256 bn = _mm256_loadu_ps(n.bounds[r.neg[a]][a]);
        const __m256 bf = _mm256_loadu_ps(n.bounds[1 - r.neg[a]][a]);
        entry = _mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(bn, s.o8[a]), s.inv8[a]), entry);
        exit = _mm256_min_ps(_mm256_mul_ps(_mm256_sub_ps(bf, s.o8[a]), s.inv8[a]), exit);
    }
    const __m256 zero = _mm256_setzero_ps(), eta4 = _mm256_set1_ps(4.0f * underflow_eta<float>());
    const __m256 grow = _mm256_set1_ps(box_grow<float>()), shrink = _mm256_set1_ps(box_shrink<float>());
    const __m256 ge_lo = _mm256_cmp_ps(entry, zero, _CMP_GE_OQ), ge_hi = _mm256_cmp_ps(exit, zero, _CMP_GE_OQ);
    const __m256 lo = _mm256_sub_ps(_mm256_mul_ps(entry, _mm256_blendv_ps(grow, shrink, ge_lo)), eta4);
    const __m256 hi = _mm256_add_ps(_mm256_mul_ps(exit, _mm256_blendv_ps(shrink, grow, ge_hi)), eta4);
    const __m256 enter = _mm256_max_ps(lo, s.t_min8);
    _mm256_storeu_ps(t_enter, enter);
    const __m256 t_exit = _mm256_min_ps(hi, _mm256_set1_ps(t_max));
    return unsigned(_mm256_movemask_ps(_mm256_cmp_ps(enter, t_exit, _CMP_LE_OQ)));
}
#endif

/// The N lanes of a float node with the widest available SIMD; bit-identical to
/// wide_slab_scalar (file comment). Without SSE2 it is wide_slab_scalar.
template <int N>
RAYPROOF_INLINE unsigned wide_slab_simd(const BvhRay<float>& r, const WideSimdRay& s, const WideBvhNode<float, N>& n,
                                        float t_max, float (&t_enter)[N]) noexcept
{
#if defined(__AVX512F__) || defined(__AVX2__)
    if constexpr (N == 8) return wide_slab_avx(r, s, n, t_max, t_enter);
#endif
#if defined(__SSE2__)
    const __m128 tm = _mm_set1_ps(t_max);
    unsigned mask = wide_slab_sse(r, s, n, 0, tm, t_enter);
    if constexpr (N == 8) mask |= wide_slab_sse(r, s, n, 4, tm, t_enter + 4) << 4;
    return mask;
#else
    (void)s;
    return wide_slab_scalar(r, n, t_max, t_enter);
#endif
}

} // namespace rayproof::detail
