// rayproof/bvh/traverse.hpp — robust BVH traversal, the protocol of accel/query.hpp.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "rayproof/accel/query.hpp"
#include "rayproof/bvh/bvh.hpp"
#include "rayproof/detail/bvh_traversal.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

namespace detail {

// The wider type in which every valid ray of T and every box of T meets the slab test's domain
// (1/d finite and normal, b - o and (b - o)·(1/d) neither overflowing nor underflowing): double
// for float (|1/d| <= 2^149, |b - o| <= 2^129); for double the x87 80-bit long double where it
// exists (|1/d| <= 2^1074, 15-bit exponent); void when there is none.
template <class T>
struct BvhWide {
    using type = void;
};
template <>
struct BvhWide<float> {
    using type = double;
};
template <>
struct BvhWide<double> {
    using type = std::conditional_t<std::numeric_limits<long double>::digits >= 64 &&
                                        std::numeric_limits<long double>::max_exponent >= 16384,
                                    long double, void>;
};

/// Whether the slab error bounds hold in T itself for this ray and tree: every non-zero
/// direction component has 1/d_i finite and normal, and |origin_i| and every finite box
/// coordinate are <= max/2 (so b - o cannot overflow).
template <class T>
RAYPROOF_INLINE bool bvh_fast_domain(const Bvh<T>& bvh, const Ray<T>& ray) noexcept
{
    const T half = std::numeric_limits<T>::max() / T(2);
    bool ok = bvh.coordinate_bound <= half;
    for (int i = 0; i < 3; ++i) {
        const T d = ray.direction[i];
        const T inv = std::abs(T(1) / d);
        ok &= std::abs(ray.origin[i]) <= half;
        ok &= d == T(0) || (inv <= std::numeric_limits<T>::max() && inv >= std::numeric_limits<T>::min());
    }
    return ok;
}

} // namespace detail

/// Robust ray traversal of a BVH (accel/query.hpp protocol): calls leaf(primitive, ray) for the
/// primitives of every leaf whose box the ray may meet, nearer child first, and visitor(
/// BvhVisit<T>) once for every node tested (root included; a child that misses is reported with
/// entered = false, a child taken from the stack when it is popped).
///
/// Method (T. Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013; slab signs of Williams, Barrus,
/// Morley, Shirley, JGT 10(1), 2005): per ray the inverse direction (1/±0 = ±inf) and its sign
/// bits select the near and far plane of each slab with no per-node branch; the node's entry and
/// exit distances are padded outward by the derived rounding bound (detail/box_padding.hpp: the
/// far distance grows by 1 + 6u ≥ Ize's 1 + 2γ_3, the near one shrinks, plus 4η for underflow)
/// and clipped to [t_min, t_max]; children are visited front to back by padded entry from an
/// explicit stack of bvh_max_depth entries (proven sufficient, see bvh.hpp); ray.t_max is
/// re-read before every node and before a stacked node is entered, so a functor that lowers it
/// (closest hit) prunes everything behind. Both children of a node are tested together, inline,
/// with the nearer-first order and the stack push branch-free; leaves are offered out of line.
///
/// Numerics contract: conservative — every primitive whose stored box the exact segment
/// {o + t d : t_min <= t <= t_max} meets (t_max = +inf meaning the largest finite T, t_max as
/// lowered by the functor at that moment) is offered; no false misses, for every valid ray and
/// every tree from build_bvh, including ±0 components (rays in a slab plane: 0·inf never wins)
/// and rays through box corners and along faces. Rays outside the fast path's domain (a
/// direction component with 1/d_i infinite or subnormal, e.g. a denormal d_i; coordinates
/// beyond max/2) are traversed with the same padded tests in a wider type (double for float;
/// x87 long double for double), where the domain always holds; for double without a wider long
/// double such rays are offered every primitive (brute force) — still no false misses.
/// Invalid rays (is_valid false: NaN, infinite origin or direction, zero direction,
/// !(t_min < t_max)) offer nothing; every call terminates after at most two slab tests per node
/// and one offer per stored primitive. No allocation, no recursion.
template <class T, class Leaf, class Visitor = NoVisitor>
inline void traverse(const Bvh<T>& bvh, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor = {})
{
    if (bvh.nodes.empty() || !is_valid(ray)) return;
    if (RAYPROOF_LIKELY(detail::bvh_fast_domain(bvh, ray))) {
        detail::bvh_traverse<T, true>(bvh, ray, leaf, visitor);
        return;
    }
    using Wide = typename detail::BvhWide<T>::type;
    if constexpr (!std::is_void_v<Wide>)
        detail::bvh_traverse<Wide, true>(bvh, ray, leaf, visitor);
    else
        detail::bvh_traverse<T, false>(bvh, ray, leaf, visitor);
}

} // namespace rayproof
