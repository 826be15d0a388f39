// rayproof/octree/traverse.hpp — octree traversal: the exact leaf sequence (for_each_leaf), the
// traversal protocol (traverse) and a view selecting the traversal method.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

#include "rayproof/detail/octree_time.hpp"
#include "rayproof/octree/octree.hpp"
#include "rayproof/octree/revelles.hpp"
#include "rayproof/octree/visit.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

namespace detail {

/// The exact walk: the parametric hierarchy of Revelles et al. 2000 (per node the interval
/// [ta, tb), the entry child, then the mid-plane crossings in order), with every decision taken
/// by compare_times — exact. Calls f(const OctreeVisit<T>&) -> bool stop for every node whose
/// part of the normative sequence is non-empty, parents first, leaves in sequence order.
///
/// The normative rule (context of issue 5) restated per node: at parameter t the child bit on
/// axis a is, with tm_a the crossing of the node's mid-plane m_a: d_a > 0: t >= tm_a;
/// d_a < 0: t < tm_a; d_a == 0 (either sign): o_a >= m_a — the right limit with half-open cells,
/// which at the root's hi face gives the last (closed) cell. A node's children follow its entry
/// child by flipping the bits of the crossings strictly inside (ta, tb), equal crossings at once
/// (diagonal moves); a single-point segment (ta == tb) gets its one child. Leaves therefore come
/// in the order of the finest-cell sequence, each once (a leaf is convex). Early exit: nodes are
/// popped in increasing exact ta, so the walk stops at the first ta > ray.t_max (re-read, exact).
template <class T, class F>
void octree_walk(const Octree<T>& tree, const Ray<T>& ray, octree_traversal::Exact, F&& f)
{
    if (!is_valid(ray) || tree.nodes.empty()) return;
    using PT = PlaneTime<T>;
    const T big = std::numeric_limits<T>::max();
    const Vec3<T> o = ray.origin, d = ray.direction;
    auto cmp = [&](const PT& x, const PT& y) { return compare_times(o, d, x, y); };
    const Box<T>& root = tree.root;
    // Step 1: the segment's parameter interval in the closed root cube (t_max = +inf: the
    // largest finite T; t_min = -inf: the most negative).
    PT entry{-1, ray.t_min < -big ? -big : ray.t_min};
    PT exit{-1, ray.t_max > big ? big : ray.t_max};
    const T t_max0 = exit.value;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == T(0)) {
            if (!(root.lo[a] <= o[a] && o[a] <= root.hi[a])) return;
            continue;
        }
        const PT near{a, d[a] > T(0) ? root.lo[a] : root.hi[a]};
        const PT far{a, d[a] > T(0) ? root.hi[a] : root.lo[a]};
        if (cmp(near, entry) > 0) entry = near;
        if (cmp(far, exit) < 0) exit = far;
    }
    if (cmp(entry, exit) > 0) return;
    struct Entry {
        std::uint32_t node;
        int depth;
        Vec3<T> lo;
        PT ta, tb;
    };
    std::array<Entry, octree_stack_capacity> stack;
    std::size_t top = 0;
    stack[top++] = Entry{0, 0, root.lo, entry, exit};
    while (top > 0) {
        const Entry e = stack[--top];
        // Step 2: closest-hit early exit, proven (ray.t_max only ever decreases).
        if (ray.t_max < t_max0 && cmp(e.ta, PT{-1, ray.t_max}) > 0) return;
        const T size = std::ldexp(side(tree), -e.depth);
        const OctreeNode& n = tree.nodes[e.node];
        const OctreeVisit<T> v{e.node, e.depth, Box<T>{e.lo, e.lo + size}, approximate_time(o, d, e.ta),
                               approximate_time(o, d, e.tb), n.leaf()};
        if (f(v)) return;
        // Below the depth limit only a hand-made octree has children: not visited (memory safety).
        if (n.leaf() || e.depth >= int(octree_max_depth_limit)) continue;
        // Step 3: the entry child (right limit at ta) and the mid-plane crossings inside (ta, tb).
        const T half = size / T(2);
        unsigned bits = 0;
        std::array<PT, 3> cross;
        unsigned nc = 0;
        for (int a = 0; a < 3; ++a) {
            const T mid = e.lo[a] + half; // exact: the root cube rule
            const unsigned bit = 4u >> a;
            if (d[a] == T(0)) {
                if (o[a] >= mid) bits |= bit;
                continue;
            }
            const PT tm{a, mid};
            const int c = cmp(e.ta, tm);
            if (d[a] > T(0) ? c >= 0 : c < 0) bits |= bit;
            if (c < 0 && cmp(tm, e.tb) < 0) cross[nc++] = tm;
        }
        // Step 4: crossings in increasing order (insertion sort of <= 3, exact).
        for (unsigned i = 1; i < nc; ++i)
            for (unsigned j = i; j > 0 && cmp(cross[j], cross[j - 1]) < 0; --j) std::swap(cross[j], cross[j - 1]);
        std::array<Entry, 4> seq;
        unsigned count = 0;
        PT start = e.ta;
        for (unsigned i = 0; i <= nc;) {
            // The current child runs from `start` to the next crossing group (or tb).
            unsigned j = i;
            unsigned flip = 0;
            if (i < nc) {
                flip = 4u >> cross[i].axis;
                for (j = i + 1; j < nc && cmp(cross[j], cross[i]) == 0; ++j) flip |= 4u >> cross[j].axis;
            }
            const PT end = i < nc ? cross[i] : e.tb;
            Vec3<T> lo = e.lo;
            for (int a = 0; a < 3; ++a)
                if (bits & (4u >> a)) lo[a] += half;
            seq[count++] = Entry{n.first + bits, e.depth + 1, lo, start, end};
            if (i == nc) break;
            bits ^= flip;
            start = end;
            i = j;
        }
        for (unsigned k = count; k-- > 0;) stack[top++] = seq[k];
    }
}

} // namespace detail

/// Calls f(const OctreeLeafVisit<T>&) -> bool stop for every leaf of the exact normative sequence
/// (context of issue 5: the finest-level cell sequence of the segment (t_min, t_max] through the
/// closed root cube, by the right-limit rule, each finest cell mapped to its leaf by locate,
/// consecutive duplicates merged), in order. Contract: exactly that sequence for every valid
/// ray — decisions are exact (detail/octree_time.hpp), so ±0 components, origins on planes,
/// rays through edges and corners and denormal components are all exact; t_enter/t_exit are
/// roundings of the exact parameters (reporting only). Invalid rays visit nothing; always
/// terminates (bounded stack, each node at most 4 children). No allocation.
template <class T, class F>
void for_each_leaf(const Octree<T>& tree, const Ray<T>& ray, F&& f)
{
    detail::octree_walk(tree, ray, octree_traversal::exact, [&](const OctreeVisit<T>& v) {
        return v.leaf && f(OctreeLeafVisit<T>{v.node, v.depth, v.box, v.t_enter, v.t_exit});
    });
}

/// The same with a chosen method: octree_traversal::exact (the contract above) or
/// octree_traversal::revelles (the float algorithm, no exactness claimed — revelles.hpp).
template <class T, class Method, class F>
void for_each_leaf(const Octree<T>& tree, const Ray<T>& ray, Method m, F&& f)
{
    detail::octree_walk(tree, ray, m, [&](const OctreeVisit<T>& v) {
        return v.leaf && f(OctreeLeafVisit<T>{v.node, v.depth, v.box, v.t_enter, v.t_exit});
    });
}

/// An octree with a chosen traversal method, for traverse and the queries of accel/query.hpp.
template <class T, class Method>
struct OctreeWithTraversal {
    const Octree<T>* octree;
    static constexpr bool may_repeat = true;
    using Visit = OctreeVisit<T>;
};

template <class T, class Method>
constexpr OctreeWithTraversal<T, Method> with_traversal(const Octree<T>& o, Method) noexcept
{
    return {&o};
}

namespace detail {

/// Entries of the per-traversal mailbox of octree_traverse (a named choice, not tuned).
inline constexpr std::size_t octree_mailbox_size = 32;

template <class T, class Method, class Leaf, class Visitor>
void octree_traverse(const Octree<T>& tree, Ray<T>& ray, Method m, Leaf& leaf, Visitor& visitor)
{
    if (!is_valid(ray)) return;
    for (std::uint32_t i : tree.unbounded)
        if (leaf(i, ray)) return;
    // A small direct-mapped mailbox (Amanatides & Woo 1987; Arnaldi et al. 1987): a primitive
    // offered again soon after is skipped — the leaf functor has already seen it for this ray,
    // with an interval at least as large, so skipping changes no query's answer. Evicted entries
    // are offered again (may_repeat stays true). On the stack: no allocation.
    std::array<std::uint32_t, octree_mailbox_size> mailbox;
    mailbox.fill(~std::uint32_t(0));
    octree_walk(tree, static_cast<const Ray<T>&>(ray), m, [&](const OctreeVisit<T>& v) {
        visitor(v);
        if (!v.leaf) return false;
        const OctreeNode& n = tree.nodes[v.node];
        for (std::uint32_t k = 0; k < n.count; ++k) {
            const std::uint32_t i = tree.items[n.first + k];
            std::uint32_t& slot = mailbox[i % octree_mailbox_size];
            if (slot == i) continue;
            slot = i;
            if (leaf(i, ray)) return true;
        }
        return false;
    });
}

} // namespace detail

/// The traversal protocol (accel/query.hpp) with the exact walk: the primitives of
/// Octree::unbounded first, then every leaf of the exact sequence in order, each leaf's items
/// (a primitive in several leaves may be offered again — a 32-entry mailbox skips most repeats:
/// may_repeat = true). Conservative: a
/// primitive whose stored box the exact segment meets lies in a leaf whose closed box contains
/// the meeting point, and that leaf is in the sequence (the sequence covers [t0, t1] by
/// closure). Closest-hit early exit once the next leaf's exact entry exceeds ray.t_max.
/// visitor(const OctreeVisit<T>&) sees every node considered, internal ones included.
template <class T, class Leaf, class Visitor>
void traverse(const Octree<T>& tree, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor)
{
    detail::octree_traverse(tree, ray, octree_traversal::exact, leaf, visitor);
}

/// The protocol with the view's method (revelles: measured, may miss primitives near planes).
template <class T, class Method, class Leaf, class Visitor>
void traverse(const OctreeWithTraversal<T, Method>& view, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor)
{
    detail::octree_traverse(*view.octree, ray, Method{}, leaf, visitor);
}

} // namespace rayproof
