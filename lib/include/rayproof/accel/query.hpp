// rayproof/accel/query.hpp — the one traversal protocol every acceleration structure speaks, and
// the closest-hit / any-hit / all-hits queries built on it.
//
// A structure S (Bvh, SphereTree, Grid, Octree, ...) provides, found by argument-dependent lookup:
//
//     template <class T, class Leaf, class Visitor>
//     void traverse(const S& s, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor);
//
//   - leaf(std::uint32_t primitive, Ray<T>& ray) -> bool is called for every primitive the
//     structure cannot exclude for the current segment (ray.t_min, ray.t_max]. It may lower
//     ray.t_max (the structure re-reads it before every node or cell and prunes against it);
//     returning true stops the traversal at once.
//   - visitor(const S::Visit&) is called for every node or cell the traversal considers, in
//     traversal order; the event type is the structure's own (node index, depth, bounds, the
//     parametric interval, whether it was entered). NoVisitor compiles to nothing.
//   - Contract of every structure: conservative — a primitive whose stored bounds the exact ray
//     segment meets is offered to the leaf functor (no false misses by the structure; a false
//     "maybe" only costs time). Invalid rays (see is_valid(Ray)) offer nothing. Traversal always
//     terminates (NaN, Inf, zero and -0 direction components included).
//   - S::may_repeat (static constexpr bool) says whether one primitive can be offered more than
//     once per traversal (grids and octrees store a primitive in every cell it overlaps).
//
// The queries below therefore return exactly what testing every primitive would (brute force),
// up to the tie rule stated on closest_hit: the structure changes the speed, never the answer.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

/// A visitor that ignores every event (the default).
struct NoVisitor {
    template <class Event>
    constexpr void operator()(const Event&) const noexcept {}
};

/// The closest hit along the ray among the primitives of `s`.
///
/// `hit_primitive(std::uint32_t i, const Ray<T>& r) -> std::optional<Hit<T>>` intersects primitive
/// i with r (the ray with t_max lowered to the best reported t so far). Contract: a miss exactly
/// when brute force over all primitives misses, for any primitive routine whose hit decision
/// does not depend on t_max beyond the interval test; otherwise the hit with the smallest
/// reported t, equal reported t going to the lowest index among the primitives tested. That is
/// the brute-force primitive and t except for ties within rounding: a primitive whose exact t (or
/// whose bounds' entry) lies just above the best *reported* t is pruned, although brute force
/// might have computed the same reported t for it and preferred its lower index. Both answers
/// then hit at the same exact t up to the two methods' rounding (the "tie band" the conformance
/// suite allows). A routine that refines its root inside the interval (the certified sphere
/// method in double) may likewise report a t one rounding away once t_max is its own hit.
/// Hit::primitive is set to the index. A hit at t <= r.t_min (rounding) does not shrink the
/// interval.
template <class S, class T, class F, class V = NoVisitor>
inline std::optional<Hit<T>> closest_hit(const S& s, const Ray<T>& ray, F&& hit_primitive, V&& visitor = {})
{
    std::optional<Hit<T>> best;
    if (!is_valid(ray)) return best;
    Ray<T> r = ray;
    // Step 1: every offered primitive is tested against the current best interval; the interval
    // shrinks to (t_min, best t] so that the structure prunes what lies behind.
    auto leaf = [&](std::uint32_t i, Ray<T>& q) -> bool {
        // A structure that repeats primitives (grid, octree) may offer the current best again;
        // re-testing it against its own t could only return the same hit or (for a routine that
        // refines inside the interval) a value one rounding away — keep the first answer.
        if (best && i == best->primitive) return false;
        std::optional<Hit<T>> h = hit_primitive(i, static_cast<const Ray<T>&>(q));
        if (h && (!best || h->t < best->t || (h->t == best->t && i < best->primitive))) {
            best = h;
            best->primitive = i;
            if (h->t > q.t_min) q.t_max = h->t; // t_max is inclusive: equal-t hits still arrive
        }
        return false;
    };
    traverse(s, r, leaf, std::forward<V>(visitor));
    return best;
}

/// Whether any primitive is hit in (t_min, t_max] (shadow rays): stops at the first primitive for
/// which `occluded_primitive(std::uint32_t i, const Ray<T>& r) -> bool` is true. Contract: equal to
/// "some primitive i has occluded_primitive(i, ray)" (brute force).
template <class S, class T, class F, class V = NoVisitor>
inline bool any_hit(const S& s, const Ray<T>& ray, F&& occluded_primitive, V&& visitor = {})
{
    if (!is_valid(ray)) return false;
    Ray<T> r = ray;
    bool found = false;
    auto leaf = [&](std::uint32_t i, Ray<T>& q) -> bool {
        found = occluded_primitive(i, static_cast<const Ray<T>&>(q));
        return found;
    };
    traverse(s, r, leaf, std::forward<V>(visitor));
    return found;
}

/// Calls sink(std::uint32_t i, const Hit<T>& h) once for every primitive hit in (t_min, t_max],
/// in traversal order (not sorted by t), and returns the count. Primitives that the structure
/// offers more than once (S::may_repeat) are reported once. Contract: the set of primitives is
/// exactly the brute-force set.
template <class S, class T, class F, class Sink, class V = NoVisitor>
inline std::size_t all_hits(const S& s, const Ray<T>& ray, F&& hit_primitive, Sink&& sink, V&& visitor = {})
{
    if (!is_valid(ray)) return 0;
    Ray<T> r = ray;
    std::size_t count = 0;
    std::vector<std::uint32_t> seen; // only used when the structure may repeat primitives
    auto leaf = [&](std::uint32_t i, Ray<T>& q) -> bool {
        if constexpr (std::decay_t<S>::may_repeat) {
            const auto it = std::lower_bound(seen.begin(), seen.end(), i);
            if (it != seen.end() && *it == i) return false;
            seen.insert(it, i);
        }
        std::optional<Hit<T>> h = hit_primitive(i, static_cast<const Ray<T>&>(q));
        if (h) {
            h->primitive = i;
            ++count;
            sink(i, *h);
        }
        return false;
    };
    traverse(s, r, leaf, std::forward<V>(visitor));
    return count;
}

/// A structure together with the primitives it indexes, so that it offers the same pair as every
/// shape: intersect(ray, accelerated(s, prims), method) and occluded(ray, accelerated(s, prims),
/// method). `Primitives` is any random-access container of shapes (std::vector<Sphere<T>>, ...);
/// primitive i of the structure is prims[i].
template <class S, class Primitives>
struct Accelerated {
    const S* structure;
    const Primitives* primitives;
};

template <class S, class Primitives>
constexpr Accelerated<S, Primitives> accelerated(const S& s, const Primitives& prims) noexcept
{
    return {&s, &prims};
}

/// Closest hit by `method` over the structure's primitives (closest_hit's contract); indices
/// outside the container are never hit.
template <class T, class S, class Primitives, class... Method>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const Accelerated<S, Primitives>& a, Method... m)
{
    const Primitives& p = *a.primitives;
    return closest_hit(*a.structure, ray, [&](std::uint32_t i, const Ray<T>& r) -> std::optional<Hit<T>> {
        if (i >= p.size()) return std::nullopt;
        return intersect(r, p[i], m...);
    });
}

/// Any hit by `method`; equal to intersect(ray, a, method).has_value().
template <class T, class S, class Primitives, class... Method>
inline bool occluded(const Ray<T>& ray, const Accelerated<S, Primitives>& a, Method... m)
{
    const Primitives& p = *a.primitives;
    return any_hit(*a.structure, ray, [&](std::uint32_t i, const Ray<T>& r) {
        return i < p.size() && occluded(r, p[i], m...);
    });
}

} // namespace rayproof
