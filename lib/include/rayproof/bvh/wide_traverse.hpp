// rayproof/bvh/wide_traverse.hpp — robust single-ray traversal of a wide BVH (4 or 8 children per
// node, SIMD slab tests), the protocol of accel/query.hpp.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "rayproof/accel/query.hpp"
#include "rayproof/bvh/traverse.hpp"
#include "rayproof/bvh/wide.hpp"
#include "rayproof/detail/wide_bvh_traversal.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

namespace detail {

/// bvh_fast_domain for a wide tree (the same conditions: every non-zero direction component has
/// 1/d_i finite and normal; |origin_i| and every finite box coordinate <= max/2).
template <class T, int N>
RAYPROOF_INLINE bool wide_bvh_fast_domain(const WideBvh<T, N>& w, const Ray<T>& ray) noexcept
{
    const T half = std::numeric_limits<T>::max() / T(2);
    bool ok = w.coordinate_bound <= half;
    for (int i = 0; i < 3; ++i) {
        const T d = ray.direction[i];
        const T inv = std::abs(T(1) / d);
        ok &= std::abs(ray.origin[i]) <= half;
        ok &= d == T(0) || (inv <= std::numeric_limits<T>::max() && inv >= std::numeric_limits<T>::min());
    }
    return ok;
}

} // namespace detail

/// Robust ray traversal of a wide BVH (accel/query.hpp protocol): calls leaf(primitive, ray) for
/// the primitives of every leaf whose box the ray may meet, and visitor(WideBvhVisit<T>) once per
/// child lane tested (see wide.hpp for the events; NoVisitor compiles them out).
///
/// Method (Wald, Benthin, Boulos, "Getting Rid of Packets", IEEE RT 2008; Dammertz et al.,
/// "Shallow Bounding Volume Hierarchies", EGSR 2008): per node the N child boxes are tested at
/// once — SSE2 for N = 4, 256-bit AVX2 (also on AVX-512 targets) or two SSE2 halves for N = 8,
/// float trees; double trees and non-x86 targets run the scalar lane loop — by exactly the robust
/// slab test of the binary traversal (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013: inverse
/// direction with sign-selected planes, NaN never winning the max / min, the outward padding
/// of detail/box_padding.hpp, clipping to [t_min, t_max]); detail/wide_bvh_slab.hpp proves the
/// SIMD lanes bit-identical to detail::bvh_slab. The hit lanes are visited nearest padded entry
/// first: the nearest descended into, the others pushed on an explicit stack of (N - 1) ·
/// bvh_max_depth entries (proven bound, detail/wide_bvh_traversal.hpp); ray.t_max is re-read
/// before every node test and before a stacked lane is entered, so a functor that lowers it
/// prunes what lies behind.
///
/// Numerics contract: conservative, with the same guarantee as traverse(const Bvh<T>&, ...): a
/// lane is culled only when bvh_slab culls the same box against the same segment, so every
/// primitive whose stored box the exact segment {o + t d : t_min <= t <= t_max} meets (t_max =
/// +inf meaning the largest finite T, t_max as lowered by the functor at that moment) is offered;
/// no false misses for every valid ray, including ±0 components, rays through box corners and
/// along faces. Rays outside the fast domain (a direction component with 1/d_i infinite or
/// subnormal, coordinates beyond max/2) use the same test in the wider type (double for float,
/// x87 long double for double) or, for double without one, offer every primitive. Invalid rays
/// (is_valid false) offer nothing and visit nothing. Terminates after one N-lane test per node
/// and one offer per stored primitive. No allocation, no recursion. With no functor lowering
/// t_max, the set offered contains the binary traversal's (no ancestor test can cull a lane).
template <class T, int N, class Leaf, class Visitor = NoVisitor>
inline void traverse(const WideBvh<T, N>& w, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor = {})
{
    if (w.nodes.empty() || !is_valid(ray)) return;
    if (RAYPROOF_LIKELY(detail::wide_bvh_fast_domain(w, ray))) {
        detail::wide_bvh_traverse<T, true>(w, ray, leaf, visitor);
        return;
    }
    using Wide = typename detail::BvhWide<T>::type;
    if constexpr (!std::is_void_v<Wide>)
        detail::wide_bvh_traverse<Wide, true>(w, ray, leaf, visitor);
    else
        detail::wide_bvh_traverse<T, false>(w, ray, leaf, visitor);
}

} // namespace rayproof
