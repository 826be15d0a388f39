// rayproof/csg/tree.hpp — a CSG tree: primitives at the leaves, set operations at the inner
// nodes, stored flat (children before parents) so that every tree is acyclic by construction.
#pragma once

#include <cstdint>
#include <variant>
#include <vector>

#include "rayproof/box/box.hpp"
#include "rayproof/csg/combine.hpp"
#include "rayproof/quadric/cylinder.hpp"
#include "rayproof/quadric/ellipsoid.hpp"
#include "rayproof/quadric/quadric.hpp"
#include "rayproof/sphere/sphere.hpp"
#include "rayproof/torus/torus.hpp"

namespace rayproof {

/// The solids a CSG leaf can hold (each must offer append_spans, csg/primitive_spans.hpp): only
/// shapes that bound a volume. A Quadric is the solid f < 0 (possibly unbounded: its spans may
/// end at ±inf; a plane quadric is a half-space); a Cylinder must be infinite (a finite one is an
/// open tube, not a solid, and contributes no span); NFF's open Cone<T> is not a solid and is
/// deliberately absent (a compile-time error). Alternatives are only ever appended (indices of
/// the existing ones stay stable).
template <class T>
using CsgPrimitive = std::variant<Sphere<T>, Box<T>, Quadric<T>, Cylinder<T>, Ellipsoid<T>, Torus<T>>;

/// A node: a leaf (index into CsgTree::primitives) or an operation on two earlier nodes.
struct CsgNode {
    bool leaf = true;
    CsgOp op = CsgOp::union_;
    std::uint32_t a = 0, b = 0; // leaf: a = primitive index; inner: child node indices (< own index)
};

/// Depth limit of a valid tree (a leaf has depth 1). 64 levels hold any balanced tree and deep
/// hand-written chains; deeper trees are rejected (is_valid is false: never hit). Evaluation
/// itself is bottom-up and iterative (csg/intersect.hpp), so the limit is a sanity rule shared
/// with the oracle, not a stack guard.
inline constexpr int csg_max_depth = 64;

/// A CSG tree built bottom-up with add_leaf / add_operation; `root` is the last node added.
template <class T>
struct CsgTree {
    std::vector<CsgPrimitive<T>> primitives;
    std::vector<CsgNode> nodes;
    std::uint32_t root = 0;

    /// A leaf holding a new primitive; returns its node index (and makes it the root).
    std::uint32_t add_leaf(const CsgPrimitive<T>& p)
    {
        primitives.push_back(p);
        nodes.push_back(CsgNode{true, CsgOp::union_, static_cast<std::uint32_t>(primitives.size() - 1), 0});
        return root = static_cast<std::uint32_t>(nodes.size() - 1);
    }

    /// `a op b` for two existing nodes; returns its index (and makes it the root).
    std::uint32_t add_operation(CsgOp op, std::uint32_t a, std::uint32_t b)
    {
        nodes.push_back(CsgNode{false, op, a, b});
        return root = static_cast<std::uint32_t>(nodes.size() - 1);
    }
};

/// Whether the tree can be evaluated: root and every index in range, every child index smaller
/// than its parent's (acyclic), depth <= csg_max_depth. O(nodes). Primitive validity is not
/// required: an invalid primitive contributes no span (primitive_spans.hpp).
template <class T>
inline bool is_valid(const CsgTree<T>& tree) noexcept
{
    const std::size_t n = tree.nodes.size();
    if (n == 0 || tree.root >= n) return false;
    std::vector<int> depth(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const CsgNode& nd = tree.nodes[i];
        if (nd.leaf) {
            if (nd.a >= tree.primitives.size()) return false;
            depth[i] = 1;
            continue;
        }
        if (nd.op != CsgOp::union_ && nd.op != CsgOp::intersection && nd.op != CsgOp::difference) return false;
        if (nd.a >= i || nd.b >= i) return false;
        const int d = 1 + (depth[nd.a] > depth[nd.b] ? depth[nd.a] : depth[nd.b]);
        if (d > csg_max_depth) return false;
        depth[i] = d;
    }
    return true;
}

} // namespace rayproof
