// rayproof/detail/wide_bvh_traversal.hpp — the wide BVH traversal loop, templated on the arithmetic
// type W of its slab tests as the binary loop (detail/bvh_traversal.hpp) is; single-ray traversal
// of a multi-branching BVH after Wald, Benthin, Boulos, "Getting Rid of Packets" (IEEE RT 2008),
// with the robust, padded slab test of Ize (JCGT 2013).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "rayproof/accel/query.hpp"
#include "rayproof/bvh/bvh.hpp"
#include "rayproof/bvh/wide.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/bvh_traversal.hpp"
#include "rayproof/detail/wide_bvh_slab.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// Index of the lowest set bit of a non-zero mask.
RAYPROOF_INLINE int wide_lowest_bit(unsigned m) noexcept
{
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctz(m);
#else
    int k = 0;
    while (!(m & 1u)) m >>= 1, ++k;
    return k;
#endif
}

/// Explicit stack capacity of the wide traversal: (N - 1) · bvh_max_depth. Proof: every stacked
/// entry is a hit lane of a node on the current path other than the one descended into, and an
/// expansion at depth D pushes at most N - 1 entries of depth D + 1 while every entry already on
/// the stack has depth <= D (invariant: all entries have depth <= the current depth; popping an
/// entry makes its depth current). So at most N - 1 entries per depth 1 .. bvh_max_depth (nodes
/// at depth bvh_max_depth are not expanded).
template <int N>
inline constexpr int wide_bvh_stack_capacity = (N - 1) * bvh_max_depth;

/// The loop. Cull = false tests nothing (every used lane entered at t_min: the brute-force
/// fallback). Lanes whose child or primitive range is out of range, and nodes deeper than
/// bvh_max_depth, are skipped (a malformed tree never causes undefined behaviour); collapse_bvh
/// never makes one. Hit lanes are visited nearest entry first (insertion sort of at most N,
/// ties by lane order): the nearest is descended into, the others pushed farthest first.
template <class W, bool Cull, class T, int N, class Leaf, class Visitor>
inline void wide_bvh_traverse(const WideBvh<T, N>& w, Ray<T>& ray, Leaf& leaf, Visitor& visitor)
{
    constexpr bool visits = bvh_visits_v<Visitor>;
    constexpr bool simd = Cull && wide_bvh_simd && std::is_same_v<W, float> && std::is_same_v<T, float>;
    using Node = WideBvhNode<T, N>;
    const BvhRay<W> r = make_bvh_ray<W>(ray);
    WideSimdRay s{};
    if constexpr (simd) s = make_wide_simd_ray(r);
    (void)s;
    const Node* nodes = w.nodes.data();
    const std::uint32_t* prims = w.primitives.data();
    const std::size_t node_count = w.nodes.size(), prim_count = w.primitives.size();
    // A stacked hit lane; the node and lane only when the visitor needs its box.
    struct VisitEntry {
        std::uint32_t child, count, node;
        int lane, depth;
        W t_enter;
    };
    struct LeanEntry {
        std::uint32_t child, count;
        int depth;
        W t_enter;
    };
    using Entry = std::conditional_t<visits, VisitEntry, LeanEntry>;
    Entry stack[wide_bvh_stack_capacity<N>];
    int sp = 0;
    std::uint32_t cur = 0, cur_count = 0; // the root node (interior)
    int depth = 0;
    for (;;) {
        if (cur_count == 0) {
            if (RAYPROOF_LIKELY(cur < node_count && depth < bvh_max_depth)) {
                // Interior: all N lanes against the current segment (t_max re-read).
                const Node& n = nodes[cur];
                W e[N];
                unsigned mask = 0;
                if constexpr (!Cull) {
                    for (int k = 0; k < N; ++k) {
                        e[k] = r.t_min;
                        mask |= n.used(k) ? 1u << k : 0u;
                    }
                } else if constexpr (simd) {
                    mask = wide_slab_simd<N>(r, s, n, bvh_t_max<W>(ray), e);
                } else {
                    mask = wide_slab_scalar(r, n, bvh_t_max<W>(ray), e);
                }
                if constexpr (visits)
                    for (int k = 0; k < N; ++k)
                        if (n.used(k) && !((mask >> k) & 1u))
                            visitor(WideBvhVisit<T>{cur, k, depth + 1, n.box(k), false, n.is_leaf(k)});
                if (mask != 0) {
                    // Near to far: insertion sort of the hit lanes by entry distance.
                    int lanes[N];
                    int h = 0;
                    for (unsigned m = mask; m != 0; m &= m - 1) {
                        const int k = wide_lowest_bit(m);
                        int j = h++;
                        for (; j > 0 && e[k] < e[lanes[j - 1]]; --j) lanes[j] = lanes[j - 1];
                        lanes[j] = k;
                    }
                    // sp + h - 1 <= wide_bvh_stack_capacity<N> (the proof above).
                    for (int j = h - 1; j >= 1; --j) {
                        const int k = lanes[j];
                        if constexpr (visits)
                            stack[sp++] = Entry{n.child[k], n.count[k], cur, k, depth + 1, e[k]};
                        else
                            stack[sp++] = Entry{n.child[k], n.count[k], depth + 1, e[k]};
                    }
                    const int k0 = lanes[0];
                    if constexpr (visits)
                        visitor(WideBvhVisit<T>{cur, k0, depth + 1, n.box(k0), true, n.is_leaf(k0)});
                    cur_count = n.count[k0];
                    cur = n.child[k0];
                    ++depth;
                    continue;
                }
            }
        } else if (cur <= prim_count && cur_count <= prim_count - cur) {
            // Leaf: every primitive in it; the functor may lower ray.t_max or stop.
            if (bvh_offer_leaf(prims + cur, cur_count, ray, leaf)) return;
        }
        // Pop: the entry is still worth entering only if it starts before the current t_max.
        for (;;) {
            if (sp == 0) return;
            const Entry en = stack[--sp];
            const bool still = en.t_enter <= bvh_t_max<W>(ray);
            if constexpr (visits)
                visitor(WideBvhVisit<T>{en.node, en.lane, en.depth, nodes[en.node].box(en.lane), still,
                                        en.count != 0});
            if (still) {
                cur = en.child;
                cur_count = en.count;
                depth = en.depth;
                break;
            }
        }
    }
}

} // namespace rayproof::detail
