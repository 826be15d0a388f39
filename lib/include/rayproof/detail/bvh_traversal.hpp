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

/// The traversal loop. Cull = false tests nothing (every node entered: the brute-force fallback
/// for rays whose bounds no available type can prove). Nodes with out-of-range children or
/// primitive ranges, or deeper than bvh_max_depth, are skipped (a malformed tree never causes
/// undefined behaviour or a stack overflow; build_bvh never makes one).
template <class W, bool Cull, class T, class Leaf, class Visitor>
inline void bvh_traverse(const Bvh<T>& bvh, Ray<T>& ray, Leaf& leaf, Visitor& visitor)
{
    const BvhRay<W> r = make_bvh_ray<W>(ray);
    const BvhNode<T>* nodes = bvh.nodes.data();
    const std::uint32_t* prims = bvh.primitives.data();
    const std::size_t node_count = bvh.nodes.size(), prim_count = bvh.primitives.size();
    auto test = [&](std::uint32_t k, W t_max, W& t_enter) -> bool {
        if constexpr (Cull)
            return bvh_slab(r, nodes[k], t_max, t_enter);
        else
            return (void)t_max, t_enter = r.t_min, true;
    };
    auto visit = [&](std::uint32_t k, int depth, bool entered) {
        if constexpr (bvh_visits_v<Visitor>)
            visitor(BvhVisit<T>{k, depth, nodes[k].box(), entered, nodes[k].is_leaf()});
        else
            (void)k, (void)depth, (void)entered;
    };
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
    W t0;
    const bool root = test(0, bvh_t_max<W>(ray), t0);
    visit(0, 0, root);
    if (!root) return;
    std::uint32_t cur = 0;
    int depth = 0;
    for (;;) {
        const BvhNode<T>& n = nodes[cur];
        bool descended = false;
        if (n.count != 0) {
            // Leaf: every primitive in it; the functor may lower ray.t_max or stop.
            if (n.index <= prim_count && n.count <= prim_count - n.index)
                for (std::uint32_t k = n.index, e = n.index + n.count; k < e; ++k)
                    if (leaf(prims[k], ray)) return;
        } else if (n.index < node_count - 1 && depth < bvh_max_depth) {
            // Interior: both children against the current segment (t_max re-read), nearer first.
            const W t_max = bvh_t_max<W>(ray);
            const std::uint32_t c0 = n.index, c1 = n.index + 1;
            W e0, e1;
            const bool h0 = test(c0, t_max, e0), h1 = test(c1, t_max, e1);
            if (!h0) visit(c0, depth + 1, false);
            if (!h1) visit(c1, depth + 1, false);
            if (h0 || h1) {
                std::uint32_t next = h0 ? c0 : c1;
                if (h0 && h1) {
                    const bool swap = e1 < e0;
                    next = swap ? c1 : c0;
                    stack[sp++] = Entry{swap ? c0 : c1, depth + 1, swap ? e0 : e1};
                }
                visit(next, depth + 1, true);
                cur = next;
                ++depth;
                descended = true;
            }
        }
        if (descended) continue;
        // Pop: the entry is still worth entering only if it starts before the current t_max.
        for (;;) {
            if (sp == 0) return;
            const Entry e = stack[--sp];
            const bool still = e.t_enter <= bvh_t_max<W>(ray);
            visit(e.node, e.depth, still);
            if (still) {
                cur = e.node;
                depth = e.depth;
                break;
            }
        }
    }
}

} // namespace rayproof::detail
