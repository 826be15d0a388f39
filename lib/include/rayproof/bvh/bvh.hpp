// rayproof/bvh/bvh.hpp — the bounding volume hierarchy: compact binary nodes, the primitive order
// of the leaves, the visitor event, and its memory footprint.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "rayproof/box/box.hpp"

namespace rayproof {

/// Proven bound on the depth of every tree build_bvh makes (the root has depth 0): the SAH
/// splits run only above depth bvh_sah_depth_limit (40); below it every split is an object
/// median, which halves the count (ceil(n/2)), so with fewer than 2^32 primitives a leaf is
/// reached after at most 32 more levels: depth <= 40 + 32 = 72. traverse sizes its explicit
/// stack from it (a pushed entry is the far sibling of a node on the current path, one per level).
inline constexpr int bvh_sah_depth_limit = 40;
inline constexpr int bvh_max_depth = bvh_sah_depth_limit + 32;

/// One node: its box as 6 scalars (bounds[0] = lo, bounds[1] = hi; 32 bytes for float, 56 for
/// double), and either two children at nodes[index], nodes[index + 1] (count == 0) or a leaf
/// holding primitives[index .. index + count) (count > 0). The box is the exact union (min/max)
/// of its primitives' boxes.
template <class T>
struct BvhNode {
    T bounds[2][3];
    std::uint32_t index;
    std::uint32_t count;

    bool is_leaf() const noexcept { return count != 0; }
    Box<T> box() const noexcept
    {
        return Box<T>{Vec3<T>(bounds[0][0], bounds[0][1], bounds[0][2]),
                      Vec3<T>(bounds[1][0], bounds[1][1], bounds[1][2])};
    }
};

static_assert(sizeof(BvhNode<float>) == 32, "BvhNode<float> must stay 32 bytes");

/// The visitor event of traverse: one per node the traversal tests, in traversal order. `entered`
/// is whether the traversal went into it (its padded slab interval met the current segment when
/// it was tested, and — for a node taken from the stack — still met it after t_max was lowered);
/// `leaf` whether it is a leaf.
template <class T>
struct BvhVisit {
    std::uint32_t node;
    int depth;
    Box<T> box;
    bool entered;
    bool leaf;
};

/// A BVH over primitives 0 .. primitive_count-1 (made by build_bvh, rayproof/bvh/build.hpp).
/// nodes[0] is the root (no nodes: no primitive had a non-empty box). Leaves store contiguous
/// ranges of `primitives` (the original indices in leaf order); primitives whose box was empty
/// (is_empty: invalid primitive) are in no leaf — no ray meets an empty box.
/// `coordinate_bound` is the largest |x| over the finite coordinates of every primitive box
/// (traversal uses it to decide whether its fast path's error bounds apply).
template <class T>
struct Bvh {
    using Visit = BvhVisit<T>;
    /// Every primitive is in at most one leaf: offered at most once per traversal.
    static constexpr bool may_repeat = false;

    std::vector<BvhNode<T>> nodes;
    std::vector<std::uint32_t> primitives;
    std::size_t primitive_count = 0;
    T coordinate_bound = T(0);
    int depth = 0; // deepest leaf (<= bvh_max_depth)
};

/// Bytes of the hierarchy's own storage: the object, its nodes and its primitive index array
/// (capacity, not size). Divide by primitive_count for the memory per primitive.
template <class T>
inline std::size_t memory_bytes(const Bvh<T>& bvh) noexcept
{
    return sizeof(Bvh<T>) + bvh.nodes.capacity() * sizeof(BvhNode<T>) +
           bvh.primitives.capacity() * sizeof(std::uint32_t);
}

} // namespace rayproof
