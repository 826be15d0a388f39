// rayproof/octree/revelles.hpp — the parametric octree traversal of J. Revelles, C. Ureña and
// M. Lastra, "An Efficient Parametric Algorithm for Octree Traversal" (WSCG 2000), in T
// arithmetic.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "rayproof/octree/octree.hpp"
#include "rayproof/octree/visit.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// Stack entries of either octree walk: at most 3 pending siblings per level plus the current.
inline constexpr std::size_t octree_stack_capacity = 3 * octree_max_depth_limit + 2;

/// The Revelles walk: calls f(const OctreeVisit<T>&) -> bool stop for every node whose computed
/// parameter interval meets the ray's, parents before children, children in ray order.
///
/// Algorithm (Revelles et al. 2000): (1) mirror the ray so that every non-zero direction
/// component is positive — o_a := lo_a + hi_a - o_a, d_a := -d_a, and bit a of the mirroring
/// mask `a` set (child index 4x + 2y + z, so the mask is 4, 2, 1 per axis); (2) per axis
/// t0 = (lo - o)/d, t1 = (hi - o)/d of the root; (3) at a node, tm = (t0 + t1)/2; the first child
/// from the entry plane (the largest t0): bit a set where tm_a <= max t0; (4) the next-node state
/// table: leaving a child through the plane of its smallest exit t1 moves to the neighbour along
/// that axis, or ends when that bit is already set. Each visited child is child ^ a.
/// Zero direction components (+0 and -0: the paper's special case) are not mirrored: t0 = -inf,
/// t1 = +inf if lo <= o <= hi (else nothing is visited), and tm = +inf if o < mid else -inf —
/// which is the normative right-limit rule. A NaN tm (a denormal component: -inf + inf) is
/// treated the same way. Deviations from the paper, to follow the normative convention: a tm
/// equal to the entry selects the upper child (the right limit), and equal exit parameters on
/// several axes move diagonally (the paper steps one axis at a time).
///
/// Numerics: no contract beyond termination — the mirrored origin and each t carry roundings,
/// so a ray within rounding of a split plane or edge may visit a different (neighbouring) leaf
/// sequence than the exact one, and a leaf crossed over a short length may be skipped. The
/// conformance suite measures the share of rays whose sequence differs. Always terminates (each
/// node pushes at most 4 children; the depth is bounded), never reads out of bounds, and an
/// invalid ray visits nothing.
template <class T, class F>
void octree_walk(const Octree<T>& tree, const Ray<T>& ray, octree_traversal::Revelles, F&& f)
{
    if (!is_valid(ray) || tree.nodes.empty()) return;
    constexpr T inf = std::numeric_limits<T>::infinity();
    const T big = std::numeric_limits<T>::max();
    const Box<T>& root = tree.root;
    Vec3<T> o = ray.origin, d = ray.direction;
    unsigned mask = 0;
    struct Entry {
        std::uint32_t node;
        int depth;
        Vec3<T> lo; // un-mirrored corner
        std::array<T, 3> t0, t1;
    };
    Entry first{0, 0, root.lo, {}, {}};
    // Steps 1, 2: mirroring and the root's slab parameters.
    for (int a = 0; a < 3; ++a) {
        if (d[a] < T(0)) {
            o[a] = root.lo[a] + root.hi[a] - o[a];
            d[a] = -d[a];
            mask |= 4u >> a;
        }
        if (d[a] == T(0)) {
            if (!(root.lo[a] <= o[a] && o[a] <= root.hi[a])) return;
            first.t0[a] = -inf;
            first.t1[a] = inf;
        } else {
            first.t0[a] = (root.lo[a] - o[a]) / d[a];
            first.t1[a] = (root.hi[a] - o[a]) / d[a];
        }
    }
    const T t_lo = ray.t_min < -big ? -big : ray.t_min;
    std::array<Entry, octree_stack_capacity> stack;
    std::size_t top = 0;
    stack[top++] = first;
    while (top > 0) {
        const Entry e = stack[--top];
        const T entry = std::max(e.t0[0], std::max(e.t0[1], e.t0[2]));
        const T exit = std::min(e.t1[0], std::min(e.t1[1], e.t1[2]));
        const T t_hi = ray.t_max > big ? big : ray.t_max; // live: the leaf functor may lower it
        const T ta = std::max(entry, t_lo), tb = std::min(exit, t_hi);
        if (!(ta <= tb)) continue; // the node lies outside the ray's interval
        const T size = std::ldexp(side(tree), -e.depth);
        const OctreeNode& n = tree.nodes[e.node];
        if (f(OctreeVisit<T>{e.node, e.depth, Box<T>{e.lo, e.lo + size}, ta, tb, n.leaf()})) return;
        if (n.leaf() || e.depth >= int(octree_max_depth_limit)) continue; // hand-made trees only
        // Step 3: mid-plane parameters and the first child.
        const T half = size / T(2);
        std::array<T, 3> tm;
        for (int a = 0; a < 3; ++a) {
            tm[a] = e.t0[a] / T(2) + e.t1[a] / T(2); // halves first: no overflow
            if (d[a] == T(0) || tm[a] != tm[a]) tm[a] = o[a] < e.lo[a] + half ? inf : -inf;
        }
        unsigned cur = (tm[0] <= entry ? 4u : 0u) | (tm[1] <= entry ? 2u : 0u) | (tm[2] <= entry ? 1u : 0u);
        // Step 4: the state table, generated: exit through the smallest child t1.
        std::array<Entry, 4> seq;
        unsigned count = 0;
        for (;;) {
            Entry c;
            c.depth = e.depth + 1;
            const unsigned actual = cur ^ mask;
            c.node = n.first + actual;
            for (int a = 0; a < 3; ++a) {
                const bool up = (cur >> (2 - a)) & 1u;
                c.t0[a] = up ? tm[a] : e.t0[a];
                c.t1[a] = up ? e.t1[a] : tm[a];
                c.lo[a] = e.lo[a] + (((actual >> (2 - a)) & 1u) ? half : T(0));
            }
            seq[count++] = c;
            const T out = std::min(c.t1[0], std::min(c.t1[1], c.t1[2]));
            unsigned flip = 0;
            bool leaves_parent = false;
            for (int a = 0; a < 3; ++a)
                if (c.t1[a] == out) {
                    if ((cur >> (2 - a)) & 1u) leaves_parent = true;
                    flip |= 4u >> a;
                }
            if (leaves_parent || out == inf || count == 4) break;
            cur |= flip;
        }
        for (unsigned k = count; k-- > 0;) stack[top++] = seq[k];
    }
}

} // namespace rayproof::detail
