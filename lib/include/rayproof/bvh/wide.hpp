// rayproof/bvh/wide.hpp — the wide (4- or 8-ary) BVH: nodes with structure-of-arrays child boxes,
// collapsed from the binary Bvh<T> of build_bvh, sharing its primitive order.
//
// The collapse is the greedy one of I. Wald, C. Benthin, S. Boulos, "Getting Rid of Packets —
// Efficient SIMD Single-Ray Traversal using Multi-branching BVHs" (IEEE RT 2008) and H. Dammertz,
// J. Hanika, A. Keller, "Shallow Bounding Volume Hierarchies for Fast SIMD Ray Tracing of
// Incoherent Rays" (EGSR 2008): a wide node starts with the two children of a binary node and
// repeatedly replaces the interior child of largest surface area (the SAH's hit probability) by
// its two children until it has N children or only leaves remain.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "rayproof/box/box.hpp"
#include "rayproof/bvh/bvh.hpp"

namespace rayproof {

/// Child index of an unused lane (its box is empty: lo = +inf, hi = -inf).
inline constexpr std::uint32_t wide_bvh_empty_lane = std::numeric_limits<std::uint32_t>::max();

/// One wide node: the boxes of its N children as bounds[0 = lo, 1 = hi][axis][lane] (SoA, so the
/// slab test reads a lane-contiguous row per plane), and per lane either a child node
/// (count == 0, child = node index), a leaf (count > 0, primitives[child .. child + count)) or
/// nothing (child == wide_bvh_empty_lane, count == 0, box empty). Used lanes come first.
/// 128 bytes for <float, 4>, 256 for <float, 8>. Each box is exactly a binary node's box.
template <class T, int N>
struct WideBvhNode {
    static_assert(N == 4 || N == 8, "WideBvhNode: N is 4 or 8");
    T bounds[2][3][N];
    std::uint32_t child[N];
    std::uint32_t count[N];

    Box<T> box(int lane) const noexcept
    {
        return Box<T>{Vec3<T>(bounds[0][0][lane], bounds[0][1][lane], bounds[0][2][lane]),
                      Vec3<T>(bounds[1][0][lane], bounds[1][1][lane], bounds[1][2][lane])};
    }
    bool used(int lane) const noexcept { return child[lane] != wide_bvh_empty_lane; }
    bool is_leaf(int lane) const noexcept { return count[lane] != 0; }
};

/// The visitor event of traverse(const WideBvh&, ...): one per child lane tested, in traversal
/// order. `node` is the wide node holding the lane, `depth` the child's depth (the root node's
/// children have depth 1; the root node itself has no box of its own and no event). `entered`
/// and `leaf` mean what they mean for BvhVisit: a lane that misses is reported at once with
/// entered = false, the nearest hit lane at once with entered = true, the other hit lanes when
/// they are taken from the stack (entered = whether they still start before the current t_max).
template <class T>
struct WideBvhVisit {
    std::uint32_t node;
    int lane;
    int depth;
    Box<T> box;
    bool entered;
    bool leaf;
};

/// A wide BVH over the same primitives as the binary Bvh it was collapsed from: nodes[0] is the
/// root (no nodes: the binary tree was empty); `primitives` is the binary tree's array (leaves
/// are its leaves, unchanged). depth = deepest child lane (<= max(binary depth, 1) <= bvh_max_depth:
/// every wide level descends at least one binary level; a leaf root is a lane of depth 1). coordinate_bound as in Bvh.
template <class T, int N>
struct WideBvh {
    using Visit = WideBvhVisit<T>;
    using Node = WideBvhNode<T, N>;
    static constexpr int width = N;
    /// Every primitive is in at most one leaf (as in Bvh).
    static constexpr bool may_repeat = false;

    std::vector<Node> nodes;
    std::vector<std::uint32_t> primitives;
    std::size_t primitive_count = 0;
    T coordinate_bound = T(0);
    int depth = 0;
};

namespace detail {

template <class T>
inline double wide_bvh_area(const BvhNode<T>& n) noexcept
{
    const double x = double(n.bounds[1][0]) - double(n.bounds[0][0]);
    const double y = double(n.bounds[1][1]) - double(n.bounds[0][1]);
    const double z = double(n.bounds[1][2]) - double(n.bounds[0][2]);
    const double a = x * y + y * z + z * x; // half the surface area (only compared)
    return a == a ? a : std::numeric_limits<double>::infinity(); // inf · 0 (unbounded flat box)
}

} // namespace detail

/// Collapses a binary BVH (build_bvh) into a WideBvh<T, N> (N = 4 or 8) by the greedy
/// largest-area rule of Wald et al. 2008 / Dammertz et al. 2008 (see the file comment). Exact: the
/// lane boxes are copied bit for bit from binary nodes, leaves and the primitive array are the
/// binary ones, so every box traverse tests is one the binary traversal would test. A binary
/// root that is a leaf becomes a root node with one lane. No recursion (an explicit work list).
/// A node's children have larger indices than the node. A malformed binary tree (child index out
/// of range) yields the lanes built up to that point; build_bvh never makes one.
template <int N, class T>
WideBvh<T, N> collapse_bvh(const Bvh<T>& bvh)
{
    static_assert(N == 4 || N == 8, "collapse_bvh: N is 4 or 8");
    using Node = WideBvhNode<T, N>;
    WideBvh<T, N> w;
    w.primitives = bvh.primitives;
    w.primitive_count = bvh.primitive_count;
    w.coordinate_bound = bvh.coordinate_bound;
    if (bvh.nodes.empty()) return w;
    const std::size_t bn = bvh.nodes.size();
    const auto valid_interior = [&](std::uint32_t b) {
        return !bvh.nodes[b].is_leaf() && std::size_t(bvh.nodes[b].index) + 1 < bn;
    };
    struct Work {
        std::uint32_t wide, binary;
        int depth; // of the wide node
    };
    std::vector<Work> todo{{0, 0, 0}};
    w.nodes.emplace_back();
    while (!todo.empty()) {
        const Work job = todo.back();
        todo.pop_back();
        // Step 1 (Wald et al. 2008): the lanes start as the binary node's children (or the node
        // itself, a leaf root); the interior lane of largest area is opened while room remains.
        std::uint32_t lanes[N];
        int used = 0;
        if (valid_interior(job.binary)) {
            lanes[used++] = bvh.nodes[job.binary].index;
            lanes[used++] = bvh.nodes[job.binary].index + 1;
        } else {
            lanes[used++] = job.binary;
        }
        while (used < N) {
            int best = -1;
            double best_area = -1;
            for (int k = 0; k < used; ++k)
                if (valid_interior(lanes[k])) {
                    const double area = detail::wide_bvh_area(bvh.nodes[lanes[k]]);
                    if (area > best_area) {
                        best = k;
                        best_area = area;
                    }
                }
            if (best < 0) break;
            const std::uint32_t c = bvh.nodes[lanes[best]].index;
            lanes[best] = c;
            lanes[used++] = c + 1;
        }
        // Step 2: fill the node; interior lanes become new wide nodes (allocated here, filled later).
        Node n{};
        for (int k = 0; k < N; ++k) {
            for (int a = 0; a < 3; ++a) {
                n.bounds[0][a][k] = std::numeric_limits<T>::infinity();
                n.bounds[1][a][k] = -std::numeric_limits<T>::infinity();
            }
            n.child[k] = wide_bvh_empty_lane;
            n.count[k] = 0;
        }
        for (int k = 0; k < used; ++k) {
            const BvhNode<T>& b = bvh.nodes[lanes[k]];
            for (int a = 0; a < 3; ++a) {
                n.bounds[0][a][k] = b.bounds[0][a];
                n.bounds[1][a][k] = b.bounds[1][a];
            }
            if (w.depth < job.depth + 1) w.depth = job.depth + 1;
            if (b.is_leaf()) {
                n.child[k] = b.index;
                n.count[k] = b.count;
            } else if (valid_interior(lanes[k])) {
                n.child[k] = static_cast<std::uint32_t>(w.nodes.size());
                w.nodes.emplace_back();
                todo.push_back({n.child[k], lanes[k], job.depth + 1});
            }
        }
        w.nodes[job.wide] = n;
    }
    return w;
}

/// Bytes of the wide hierarchy's own storage (object, nodes, primitive index array; capacity).
template <class T, int N>
inline std::size_t memory_bytes(const WideBvh<T, N>& w) noexcept
{
    return sizeof(WideBvh<T, N>) + w.nodes.capacity() * sizeof(WideBvhNode<T, N>) +
           w.primitives.capacity() * sizeof(std::uint32_t);
}

} // namespace rayproof
