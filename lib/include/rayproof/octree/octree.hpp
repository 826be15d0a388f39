// rayproof/octree/octree.hpp — the octree of A. S. Glassner, "Space Subdivision for Fast Ray
// Tracing" (IEEE CG&A 4(10), 1984): a cube split recursively into octants, a primitive stored in
// every leaf its box overlaps. Built so that every split plane is an exactly representable T.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rayproof/box/box.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/octree/visit.hpp"

namespace rayproof {

/// Default depth limit of build_octree (256 finest cells per axis; a named choice, not tuned).
inline constexpr unsigned octree_default_max_depth = 8;
/// Default occupancy that triggers a split (a named choice, not tuned).
inline constexpr unsigned octree_default_max_items_per_leaf = 8;
/// Largest accepted max_depth: 2^20 finest cells per axis keeps every plane index below 2^22,
/// exactly representable next to the root corner in float (24-bit significand).
inline constexpr unsigned octree_max_depth_limit = 20;

/// Build rule: a node is split while it holds more than max_items_per_leaf primitives and its
/// depth is below max_depth (root depth 0) — except when every child would receive all of the
/// node's primitives (splitting could not help; this bounds the size for heavily overlapping
/// boxes).
struct OctreeBuildOptions {
    unsigned max_depth = octree_default_max_depth;
    unsigned max_items_per_leaf = octree_default_max_items_per_leaf;
};

/// Marks an internal node in OctreeNode::count.
inline constexpr std::uint32_t octree_internal = ~std::uint32_t(0);

/// A node: internal (count == octree_internal): its 8 children are nodes first .. first + 7,
/// child index (x << 2) | (y << 1) | z with bit 1 meaning the upper half on that axis (the
/// numbering of Revelles et al. 2000); leaf: items[first .. first + count). The node id of a
/// leaf is its index in Octree::nodes.
struct OctreeNode {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    bool leaf() const noexcept { return count != octree_internal; }
};

/// An octree over primitive boxes. `root` is a cube whose side S is a power of two and whose lo
/// corner is an integer multiple m_a of S / 2^D, D = max(max_depth, 1), with |m_a| + 2^D <= 2^p
/// (p the significand bits of T), so every split plane lo + k·S/2^max_depth is exactly a T.
/// `unbounded` lists primitives whose box is not inside the root (infinite or huge bounds): they
/// are offered to every valid ray. Empty boxes (is_empty) are stored nowhere.
template <class T>
struct Octree {
    Box<T> root;
    unsigned max_depth = 0; // the option: the finest level has 2^max_depth cells per axis
    std::vector<OctreeNode> nodes;
    std::vector<std::uint32_t> items;
    std::vector<std::uint32_t> unbounded;
    static constexpr bool may_repeat = true;
    using Visit = OctreeVisit<T>;
};

/// Side of the root cube (exact).
template <class T>
inline T side(const Octree<T>& o) noexcept
{
    return o.root.hi.x - o.root.lo.x;
}

namespace detail {

// The root cube rule (see Octree): the smallest power-of-two side S >= the extent for which the
// aligned corner covers [lo, hi] and stays within the exact range. False when no finite cube exists.
template <class T>
bool octree_root_cube(const Vec3<T>& lo, const Vec3<T>& hi, unsigned depth, Box<T>& root)
{
    constexpr int p = std::numeric_limits<T>::digits;
    const T limit = std::ldexp(T(1), p); // 2^p
    // The corner is a multiple of S / 2^max(depth, 1): with depth 0 there is no split plane, and a
    // multiple of S / 2 still lets the cube straddle the origin.
    const T levels = std::ldexp(T(1), int(depth > 0 ? depth : 1));
    // cell = 2^e, starting at the smallest subnormal.
    for (int e = std::numeric_limits<T>::min_exponent - p; e < std::numeric_limits<T>::max_exponent; ++e) {
        // The side itself must be finite (hi - lo is computed; regression: a double scene
        // spanning ±2^1023 gave side = inf and NaN leaf boxes — fuzz_octree).
        bool ok = detail::is_finite(std::ldexp(levels, e));
        Box<T> r;
        for (int a = 0; a < 3 && ok; ++a) {
            const T q = std::ldexp(lo[a], -e); // exact (power-of-two scaling) unless it overflows
            if (!(std::abs(q) < limit)) {
                ok = false;
                break;
            }
            const T m = std::floor(q);
            if (!(std::abs(m) + levels <= limit)) {
                ok = false;
                break;
            }
            r.lo[a] = std::ldexp(m, e);
            r.hi[a] = std::ldexp(m + levels, e); // m + levels exact (<= 2^p)
            if (!(detail::is_finite(r.hi[a]) && r.hi[a] >= hi[a])) ok = false;
        }
        if (ok) {
            root = r;
            return true;
        }
    }
    return false;
}

template <class T>
struct OctreeBuilder {
    const std::vector<Box<T>>& boxes;
    OctreeBuildOptions opt;
    Octree<T>& out;

    static bool overlaps(const Box<T>& b, const Vec3<T>& lo, const Vec3<T>& hi) noexcept
    {
        // Closed boxes, exact comparisons.
        return b.lo.x <= hi.x && b.hi.x >= lo.x && b.lo.y <= hi.y && b.hi.y >= lo.y && b.lo.z <= hi.z &&
               b.hi.z >= lo.z;
    }

    // Recursion depth <= max_depth <= octree_max_depth_limit (bounded).
    void build(std::uint32_t node, const Vec3<T>& lo, unsigned depth, std::vector<std::uint32_t>& list)
    {
        const T half = std::ldexp(side(out), -int(depth + 1));
        bool split = list.size() > opt.max_items_per_leaf && depth < opt.max_depth;
        std::array<std::vector<std::uint32_t>, 8> child;
        if (split) {
            bool progress = false;
            for (unsigned c = 0; c < 8; ++c) {
                const Vec3<T> clo(lo.x + ((c >> 2) & 1u ? half : T(0)), lo.y + ((c >> 1) & 1u ? half : T(0)),
                                  lo.z + (c & 1u ? half : T(0)));
                const Vec3<T> chi = clo + half;
                for (std::uint32_t i : list)
                    if (overlaps(boxes[i], clo, chi)) child[c].push_back(i);
                if (child[c].size() < list.size()) progress = true;
            }
            split = progress;
        }
        if (!split) {
            out.nodes[node].first = static_cast<std::uint32_t>(out.items.size());
            out.nodes[node].count = static_cast<std::uint32_t>(list.size());
            out.items.insert(out.items.end(), list.begin(), list.end());
            return;
        }
        if (out.nodes.size() + 8 >= std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("octree: too many nodes");
        const auto first = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes[node].first = first;
        out.nodes[node].count = octree_internal;
        out.nodes.resize(out.nodes.size() + 8);
        list.clear();
        list.shrink_to_fit();
        for (unsigned c = 0; c < 8; ++c) {
            const Vec3<T> clo(lo.x + ((c >> 2) & 1u ? half : T(0)), lo.y + ((c >> 1) & 1u ? half : T(0)),
                              lo.z + (c & 1u ? half : T(0)));
            build(first + c, clo, depth + 1, child[c]);
        }
    }
};

} // namespace detail

/// Builds the octree of the given primitive boxes (primitive i is boxes[i]).
///
/// Root: the cube rule of Octree over the union of the finite non-empty boxes (exact split
/// planes). A primitive goes into every child whose closed box its closed box overlaps (exact
/// comparisons of stored T values: no rounding anywhere), so a leaf holds every primitive
/// whose box meets the leaf's closed box. Empty boxes are dropped; boxes with an infinite bound
/// go to Octree::unbounded (as all boxes do when their union admits no finite exact cube).
/// Throws std::invalid_argument for max_depth > octree_max_depth_limit (max_items_per_leaf 0 is
/// allowed: every non-empty node splits down to max_depth, as long as splitting makes progress).
template <class T>
Octree<T> build_octree(const std::vector<Box<T>>& boxes, const OctreeBuildOptions& options = {})
{
    if (options.max_depth > octree_max_depth_limit)
        throw std::invalid_argument("octree: max_depth above octree_max_depth_limit");
    if (boxes.size() >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("octree: too many boxes");
    Octree<T> o;
    o.max_depth = options.max_depth;
    std::vector<std::uint32_t> inside;
    Vec3<T> lo(std::numeric_limits<T>::infinity()), hi(-std::numeric_limits<T>::infinity());
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        const Box<T>& b = boxes[i];
        if (is_empty(b)) continue;
        const bool finite = detail::is_finite(b.lo.x) && detail::is_finite(b.lo.y) && detail::is_finite(b.lo.z) &&
                            detail::is_finite(b.hi.x) && detail::is_finite(b.hi.y) && detail::is_finite(b.hi.z);
        if (!finite) {
            o.unbounded.push_back(i);
            continue;
        }
        inside.push_back(i);
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    if (inside.empty()) {
        lo = hi = Vec3<T>(0);
    }
    if (!detail::octree_root_cube(lo, hi, options.max_depth, o.root)) {
        o.unbounded.insert(o.unbounded.end(), inside.begin(), inside.end());
        inside.clear();
        o.root = Box<T>{Vec3<T>(0), Vec3<T>(std::ldexp(T(1), int(options.max_depth)) *
                                            std::numeric_limits<T>::denorm_min())};
    }
    o.nodes.resize(1);
    detail::OctreeBuilder<T> b{boxes, options, o};
    b.build(0, o.root.lo, 0, inside);
    return o;
}

/// The leaf containing the finest cell `cell` (each index in [0, 2^max_depth); larger indices are
/// clamped to the last cell): descends by the index bits from the most significant. Exact.
template <class T>
std::uint32_t locate(const Octree<T>& o, std::array<std::uint32_t, 3> cell) noexcept
{
    const std::uint32_t n_max = (std::uint32_t(1) << o.max_depth) - 1;
    for (auto& c : cell) c = c > n_max ? n_max : c;
    std::uint32_t node = 0;
    for (unsigned level = 0; level < o.max_depth && !o.nodes[node].leaf(); ++level) {
        const unsigned shift = o.max_depth - 1 - level;
        const unsigned child = (((cell[0] >> shift) & 1u) << 2) | (((cell[1] >> shift) & 1u) << 1) | ((cell[2] >> shift) & 1u);
        node = o.nodes[node].first + child;
    }
    return node;
}

/// Bytes held by the octree (nodes, item lists, the object itself).
template <class T>
std::size_t memory_bytes(const Octree<T>& o) noexcept
{
    return sizeof(o) + o.nodes.capacity() * sizeof(OctreeNode) +
           (o.items.capacity() + o.unbounded.capacity()) * sizeof(std::uint32_t);
}

} // namespace rayproof
