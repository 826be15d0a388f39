// rayproof/octree/visit.hpp — what an octree traversal reports, and the traversal method tags.
#pragma once

#include <cstdint>

#include "rayproof/box/box.hpp"

namespace rayproof {

/// A leaf the ray passes through: its node id (index in Octree::nodes, as locate returns), depth
/// (root 0), closed box, and the parameter interval [t_enter, t_exit] of the segment in it (T
/// roundings of the exact ends for the exact traversal; computed values for Revelles).
template <class T>
struct OctreeLeafVisit {
    std::uint32_t node;
    int depth;
    Box<T> box;
    T t_enter;
    T t_exit;
};

/// The protocol's visitor event (Octree::Visit): every node the traversal considers, internal
/// nodes included (leaf == false), in traversal order.
template <class T>
struct OctreeVisit {
    std::uint32_t node;
    int depth;
    Box<T> box;
    T t_enter;
    T t_exit;
    bool leaf;
};

namespace octree_traversal {

/// exact — the hierarchical parametric traversal of Revelles et al. with every decision (entry
/// child, order of the mid-plane crossings, early exit) taken by exact comparison of plane
/// crossing parameters (detail/octree_time.hpp): yields exactly the normative leaf sequence.
struct Exact {
    static constexpr const char* name = "exact";
};

/// revelles — J. Revelles, C. Ureña, M. Lastra, "An Efficient Parametric Algorithm for Octree
/// Traversal", WSCG 2000, in T arithmetic: measured, no exactness claimed (see revelles.hpp).
struct Revelles {
    static constexpr const char* name = "revelles";
};

inline constexpr Exact exact{};
inline constexpr Revelles revelles{};

/// The shipped default (and the method of traverse(const Octree<T>&, ...)).
using Default = Exact;

} // namespace octree_traversal

} // namespace rayproof
