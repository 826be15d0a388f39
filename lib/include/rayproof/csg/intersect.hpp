// rayproof/csg/intersect.hpp — CSG by recursive evaluation (Roth 1982; the lecture): the spans
// of a node are its children's spans combined by its operation, the hit is the first span end in
// (t_min, t_max].
#pragma once

#include <optional>
#include <utility>
#include <vector>
#include <type_traits>
#include <variant>

#include "rayproof/csg/combine.hpp"
#include "rayproof/csg/primitive_spans.hpp"
#include "rayproof/csg/tree.hpp"
#include "rayproof/hit.hpp"

namespace rayproof {

namespace detail {

// Bottom-up over the node array (children before parents): each node needed by the root is
// evaluated exactly once, so a subtree shared by several parents costs once, not once per path
// (a chain `x = x ∪ x` of depth 64 is 64 combines, not 2^64: regression "shared subtrees are
// evaluated once"), and no recursion is involved.
template <class T, class SphereMethod>
void csg_spans(const Ray<T>& ray, const CsgTree<T>& tree, SpanList<T>& out, SphereMethod m)
{
    const std::size_t n = std::size_t(tree.root) + 1;
    std::vector<unsigned char> needed(n, 0);
    needed[tree.root] = 1;
    for (std::size_t i = n; i-- > 0;) {
        const CsgNode& nd = tree.nodes[i];
        if (needed[i] && !nd.leaf) needed[nd.a] = needed[nd.b] = 1;
    }
    std::vector<SpanList<T>> spans(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!needed[i]) continue;
        const CsgNode& nd = tree.nodes[i];
        // Leaf: the primitive's own spans, tagged with its index.
        if (nd.leaf) {
            std::visit(
                [&](const auto& p) {
                    using P = std::decay_t<decltype(p)>;
                    if constexpr (std::is_same_v<P, Sphere<T>>) append_spans(ray, p, nd.a, spans[i], m);
                    else append_spans(ray, p, nd.a, spans[i]);
                },
                tree.primitives[nd.a]);
            continue;
        }
        // Inner node: an empty left operand decides intersection and difference (Roth's pruning).
        if (spans[nd.a].empty() && nd.op != CsgOp::union_) continue;
        combine(spans[nd.a], spans[nd.b], nd.op, spans[i]);
    }
    out = std::move(spans[tree.root]);
}

} // namespace detail

/// The spans of the ray's whole line inside the CSG solid (a well-formed SpanList), or none for
/// an invalid tree or ray. O(nodes · spans): every node the root needs is evaluated once, shared
/// subtrees included; no recursion; allocates one list per node.
template <class T, class SphereMethod = sphere_method::GeometricPress>
inline SpanList<T> csg_spans(const Ray<T>& ray, const CsgTree<T>& tree, SphereMethod m = {})
{
    SpanList<T> out;
    if (!is_valid(tree) || !is_valid(ray)) return out;
    detail::csg_spans(ray, tree, out, m);
    return out;
}

/// The first surface point of the CSG solid in (t_min, t_max] (the first span end there: an entry,
/// or the exit of the span holding t_min). Hit::normal = the outward normal of the solid there,
/// the primitive's own normal (negated for a subtracted part, csg/combine.hpp), not flipped toward
/// the ray; Hit::primitive = the primitive index in `tree.primitives` that produced the surface;
/// t_error = +inf, u, v = NaN.
///
/// Numerics contract: the set logic is exact on the computed span ends (comparisons only); the
/// ends carry the accuracy of the primitive routines (measured only: sphere method `m`, the
/// box slab distances, quadric_method::Default for Quadric / infinite Cylinder / Ellipsoid leaves,
/// torus_method::Default for tori; csg/primitive_spans.hpp). Unbounded leaves (quadrics) give
/// span ends at ±inf, which are never surfaces; a finite (open) cylinder gives no span.
/// Coincident surfaces: the left operand's surface wins (combine).
/// Tangent contacts have no volume and are not surfaces of the solid. Invalid ray or tree: miss;
/// invalid primitives contribute nothing. Never a NaN t, never an inverted span. May throw
/// std::bad_alloc (span lists are std::vector).
template <class T, class SphereMethod = sphere_method::GeometricPress>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const CsgTree<T>& tree, SphereMethod m = {})
{
    const SpanList<T> s = csg_spans(ray, tree, m);
    return first_surface(s, ray.t_min, ray.t_max);
}

/// intersect(ray, tree, m).has_value().
template <class T, class SphereMethod = sphere_method::GeometricPress>
inline bool occluded(const Ray<T>& ray, const CsgTree<T>& tree, SphereMethod m = {})
{
    return intersect(ray, tree, m).has_value();
}

} // namespace rayproof
