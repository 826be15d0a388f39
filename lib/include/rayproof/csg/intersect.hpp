// rayproof/csg/intersect.hpp — CSG by recursive evaluation (Roth 1982; the lecture): the spans
// of a node are its children's spans combined by its operation, the hit is the first span end in
// (t_min, t_max].
#pragma once

#include <optional>
#include <type_traits>
#include <variant>

#include "rayproof/csg/combine.hpp"
#include "rayproof/csg/primitive_spans.hpp"
#include "rayproof/csg/tree.hpp"
#include "rayproof/hit.hpp"

namespace rayproof {

namespace detail {

template <class T, class SphereMethod>
void csg_spans(const Ray<T>& ray, const CsgTree<T>& tree, std::uint32_t node, SpanList<T>& out, SphereMethod m)
{
    out.clear();
    const CsgNode& nd = tree.nodes[node];
    // Leaf: the primitive's own spans, tagged with its index.
    if (nd.leaf) {
        std::visit(
            [&](const auto& p) {
                using P = std::decay_t<decltype(p)>;
                if constexpr (std::is_same_v<P, Sphere<T>>) append_spans(ray, p, nd.a, out, m);
                else append_spans(ray, p, nd.a, out);
            },
            tree.primitives[nd.a]);
        return;
    }
    // Inner node: evaluate the left child; an empty left operand decides intersection and
    // difference without the right one (Roth's pruning).
    SpanList<T> a, b;
    csg_spans(ray, tree, nd.a, a, m);
    if (a.empty() && nd.op != CsgOp::union_) return;
    csg_spans(ray, tree, nd.b, b, m);
    combine(a, b, nd.op, out);
}

} // namespace detail

/// The spans of the ray's whole line inside the CSG solid (a well-formed SpanList), or none for
/// an invalid tree or ray. Recursion depth <= csg_max_depth (is_valid); allocates per node.
template <class T, class SphereMethod = sphere_method::GeometricPress>
inline SpanList<T> csg_spans(const Ray<T>& ray, const CsgTree<T>& tree, SphereMethod m = {})
{
    SpanList<T> out;
    if (!is_valid(tree) || !is_valid(ray)) return out;
    detail::csg_spans(ray, tree, tree.root, out, m);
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
/// box slab distances). Coincident surfaces: the left operand's surface wins (combine).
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
