// rayproof/detail/bvh_traversal.hpp — the BVH traversal loop, templated on the arithmetic type W
// of its slab tests (T itself on the fast path, a wider type where T's error bounds would not
// apply), after Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "rayproof/accel/query.hpp"
#include "rayproof/bvh/bvh.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/box_padding.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// The per-ray constants in W: origin, 1/d (IEEE: 1/±0 = ±inf), the sign bit of 1/d per axis
/// (Williams et al. 2005: near plane bounds[sign], far plane bounds[1 - sign]) and t_min
/// (-inf replaced by the most negative finite T).
template <class W>
struct BvhRay {
    W o[3];
    W inv[3];
    int neg[3];
    W t_min;
};

template <class W, class T>
RAYPROOF_INLINE BvhRay<W> make_bvh_ray(const Ray<T>& ray) noexcept
{
    BvhRay<W> r;
    for (int i = 0; i < 3; ++i) {
        r.o[i] = W(ray.origin[i]);
        r.inv[i] = W(1) / W(ray.direction[i]);
        r.neg[i] = std::signbit(r.inv[i]) ? 1 : 0;
    }
    const T big = std::numeric_limits<T>::max();
    r.t_min = W(ray.t_min < -big ? -big : ray.t_min);
    return r;
}

/// ray.t_max in W, +inf replaced by the largest finite T (re-read before every node).
template <class W, class T>
RAYPROOF_INLINE W bvh_t_max(const Ray<T>& ray) noexcept
{
    const T big = std::numeric_limits<T>::max();
    return W(ray.t_max > big ? big : ray.t_max);
}

/// Robust slab test of one node (box_method::Robust's computation): entry = max of the near-plane
/// distances, exit = min of the far-plane distances, a NaN (0·inf: origin on a plane of a ±0
/// axis) never winning; both padded outward (box_pad_down / box_pad_up: Ize's far-distance
/// padding, derived for both signs and underflow); clipped to [t_min, t_max]. `t_enter` receives
/// the clipped lower end (front-to-back order and the re-check after t_max shrinks).
template <class W, class T>
RAYPROOF_INLINE bool bvh_slab(const BvhRay<W>& r, const BvhNode<T>& n, W t_max, W& t_enter) noexcept
{
    // The three axes written out (the column index a compile-time constant, the row — near or
    // far plane — the ray's sign bit): no loop, no per-axis branch.
    const int n0 = r.neg[0], n1 = r.neg[1], n2 = r.neg[2];
    const W tn0 = (W(n.bounds[n0][0]) - r.o[0]) * r.inv[0];
    const W tf0 = (W(n.bounds[1 - n0][0]) - r.o[0]) * r.inv[0];
    const W tn1 = (W(n.bounds[n1][1]) - r.o[1]) * r.inv[1];
    const W tf1 = (W(n.bounds[1 - n1][1]) - r.o[1]) * r.inv[1];
    const W tn2 = (W(n.bounds[n2][2]) - r.o[2]) * r.inv[2];
    const W tf2 = (W(n.bounds[1 - n2][2]) - r.o[2]) * r.inv[2];
    // max / min with a NaN operand never winning (x > m ? x : m keeps m when x is NaN).
    W entry = -std::numeric_limits<W>::infinity(), exit = std::numeric_limits<W>::infinity();
    entry = tn0 > entry ? tn0 : entry;
    entry = tn1 > entry ? tn1 : entry;
    entry = tn2 > entry ? tn2 : entry;
    exit = tf0 < exit ? tf0 : exit;
    exit = tf1 < exit ? tf1 : exit;
    exit = tf2 < exit ? tf2 : exit;
    const W lo = box_pad_down(entry), hi = box_pad_up(exit);
    t_enter = lo > r.t_min ? lo : r.t_min;
    const W t_exit = hi < t_max ? hi : t_max;
    return t_enter <= t_exit;
}

template <class V>
inline constexpr bool bvh_visits_v = !std::is_same_v<std::decay_t<V>, NoVisitor>;

/// The two children c, c + 1 of an interior node against the current segment: the slab test of
/// each (Cull) or "entered at t_min" (no culling). Forced inline: as an out-of-line call (GCC
/// did not inline the former per-node lambda) the node test was a third of the traversal time.
/// (An SSE2 test of both children at once, bit-identical to this, measured ~10% slower on the
/// sphereflake: the traversal is latency-bound, the transposes cost more than they save.)
template <class W, bool Cull, class T>
RAYPROOF_INLINE void bvh_test_children(const BvhRay<W>& r, const BvhNode<T>* c, W t_max, W& e0, W& e1, bool& h0,
                                       bool& h1) noexcept
{
    if constexpr (Cull) {
        h0 = bvh_slab(r, c[0], t_max, e0);
        h1 = bvh_slab(r, c[1], t_max, e1);
    } else {
        (void)c, (void)t_max;
        e0 = e1 = r.t_min;
        h0 = h1 = true;
    }
}

/// Offers prims[0 .. count) to the leaf functor; true when it asked to stop. Kept out of line:
/// leaves are reached rarely (under one offer per primary ray on the sphereflake) and inlining
/// the primitive routine into the node loop made the loop slower (register pressure, measured).
template <class T, class Leaf>
RAYPROOF_NOINLINE bool bvh_offer_leaf(const std::uint32_t* prims, std::uint32_t count, Ray<T>& ray, Leaf& leaf)
{
    for (std::uint32_t k = 0; k < count; ++k)
        if (leaf(prims[k], ray)) return true;
    return false;
}

/// The traversal loop. Cull = false tests nothing (every node entered: the brute-force fallback
/// for rays whose bounds no available type can prove). Nodes with out-of-range children or
/// primitive ranges, or deeper than bvh_max_depth, are skipped (a malformed tree never causes
/// undefined behaviour or a stack overflow; build_bvh never makes one). The visitor calls are
/// compiled out for NoVisitor.
template <class W, bool Cull, class T, class Leaf, class Visitor>
inline void bvh_traverse(const Bvh<T>& bvh, Ray<T>& ray, Leaf& leaf, Visitor& visitor)
{
    constexpr bool visits = bvh_visits_v<Visitor>;
    const BvhRay<W> r = make_bvh_ray<W>(ray);
    const BvhNode<T>* nodes = bvh.nodes.data();
    const std::uint32_t* prims = bvh.primitives.data();
    const std::size_t node_count = bvh.nodes.size(), prim_count = bvh.primitives.size();
    struct Entry {
        std::uint32_t node;
        int depth;
        W t_enter;
    };
    // Invariant: the depths in the stack strictly increase upward and are <= the current depth
    // (an entry is the far sibling of a node on the current path), so bvh_max_depth entries
    // suffice for any tree of depth <= bvh_max_depth (deeper nodes are not descended into).
    Entry stack[bvh_max_depth];
    int sp = 0;
    {
        W t0 = r.t_min;
        const bool root = !Cull || bvh_slab(r, nodes[0], bvh_t_max<W>(ray), t0);
        if constexpr (visits) visitor(BvhVisit<T>{0, 0, nodes[0].box(), root, nodes[0].is_leaf()});
        if (!root) return;
    }
    std::uint32_t cur = 0;
    int depth = 0;
    for (;;) {
        const BvhNode<T>& n = nodes[cur];
        if (n.count == 0) {
            if (RAYPROOF_LIKELY(n.index < node_count - 1 && depth < bvh_max_depth)) {
                // Interior: both children against the current segment (t_max re-read), nearer first.
                const std::uint32_t c0 = n.index;
                W e0, e1;
                bool h0, h1;
                bvh_test_children<W, Cull>(r, nodes + c0, bvh_t_max<W>(ray), e0, e1, h0, h1);
                if constexpr (visits) {
                    const BvhNode<T>& n0 = nodes[c0];
                    const BvhNode<T>& n1 = nodes[c0 + 1];
                    if (!h0) visitor(BvhVisit<T>{c0, depth + 1, n0.box(), false, n0.is_leaf()});
                    if (!h1) visitor(BvhVisit<T>{c0 + 1, depth + 1, n1.box(), false, n1.is_leaf()});
                }
                if (h0 | h1) {
                    // Branch-free order and push: next is the hit child (the nearer of two); the
                    // far one is written to stack[sp] always and kept (sp + 1) only if both hit
                    // (sp < bvh_max_depth here: the stack invariant, depth < bvh_max_depth).
                    const bool both = h0 & h1;
                    const bool second = both ? e1 < e0 : h1;
                    const std::uint32_t next = c0 + (second ? 1u : 0u);
                    stack[sp] = Entry{c0 + (second ? 0u : 1u), depth + 1, second ? e0 : e1};
                    sp += both ? 1 : 0;
                    if constexpr (visits)
                        visitor(BvhVisit<T>{next, depth + 1, nodes[next].box(), true, nodes[next].is_leaf()});
                    cur = next;
                    ++depth;
                    continue;
                }
            }
        } else if (n.index <= prim_count && n.count <= prim_count - n.index) {
            // Leaf: every primitive in it; the functor may lower ray.t_max or stop.
            if (bvh_offer_leaf(prims + n.index, n.count, ray, leaf)) return;
        }
        // Pop: the entry is still worth entering only if it starts before the current t_max.
        for (;;) {
            if (sp == 0) return;
            const Entry e = stack[--sp];
            const bool still = e.t_enter <= bvh_t_max<W>(ray);
            if constexpr (visits)
                visitor(BvhVisit<T>{e.node, e.depth, nodes[e.node].box(), still, nodes[e.node].is_leaf()});
            if (still) {
                cur = e.node;
                depth = e.depth;
                break;
            }
        }
    }
}

} // namespace rayproof::detail
