// rayproof/quadric/quadric.hpp — the general quadric surface f(p) = pᵀQp + 2 b·p + c = 0.
#pragma once

#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/detail/unit_vector.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// The quadric surface f(p) = 0 with (normative, docs/numerics_quadric.md)
///   f(p) = qxx x² + qyy y² + qzz z² + 2 qxy xy + 2 qxz xz + 2 qyz yz + 2 b·p + c,
/// i.e. f(p) = pᵀQp + 2 b·p + c with the symmetric Q = [[qxx qxy qxz] [qxy qyy qyz] [qxz qyz qzz]].
/// "Inside" is f < 0; the outward normal is ∇f/|∇f| = (Qp + b)/|Qp + b|. Along the ray
/// p = e + t d: f = A t² + 2 B t + C with A = dᵀQd, B = dᵀ(Qe + b), C = f(e).
/// Q = 0 with b != 0 is allowed (a plane: every ray gives a linear equation). The shape is
/// exactly the stored values: coefficients are not normalised.
template <class T>
struct Quadric {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    T qxx = T(0), qyy = T(0), qzz = T(0);
    T qxy = T(0), qxz = T(0), qyz = T(0);
    Vec3<T> b{};
    T c = T(0);
};

/// True when every coefficient is finite and f is not constant (Q and b not all zero). A constant
/// f has no surface (or is everything): degenerate, never hit. An empty real locus (x² + 1 = 0)
/// is valid; it is simply never hit.
template <class T>
inline bool is_valid(const Quadric<T>& q) noexcept
{
    using detail::is_finite;
    const bool finite = is_finite(q.qxx) && is_finite(q.qyy) && is_finite(q.qzz) && is_finite(q.qxy) &&
                        is_finite(q.qxz) && is_finite(q.qyz) && is_finite(q.b.x) && is_finite(q.b.y) &&
                        is_finite(q.b.z) && is_finite(q.c);
    const bool nonconstant = q.qxx != T(0) || q.qyy != T(0) || q.qzz != T(0) || q.qxy != T(0) ||
                             q.qxz != T(0) || q.qyz != T(0) || q.b.x != T(0) || q.b.y != T(0) || q.b.z != T(0);
    return finite && nonconstant;
}

namespace detail {
/// Q·v (rows in index order, each a left-to-right dot product in T).
template <class T>
RAYPROOF_INLINE Vec3<T> quadric_apply(const Quadric<T>& q, const Vec3<T>& v) noexcept
{
    return Vec3<T>(q.qxx * v.x + q.qxy * v.y + q.qxz * v.z, q.qxy * v.x + q.qyy * v.y + q.qyz * v.z,
                   q.qxz * v.x + q.qyz * v.y + q.qzz * v.z);
}
} // namespace detail

/// f(p) = p·(Qp) + 2 b·p + c evaluated in T as written (no error bound claimed; its rounding
/// error grows like u·(|Q||p|² + |b||p| + |c|)).
template <class T>
RAYPROOF_INLINE T evaluate(const Quadric<T>& q, const Vec3<T>& p) noexcept
{
    return glm::dot(p, detail::quadric_apply(q, p)) + T(2) * glm::dot(q.b, p) + q.c;
}

/// Unit outward normal ∇f/|∇f| = (Qp + b)/|Qp + b| at p (any point; on the surface it is the
/// surface normal), normalised without overflow. At a singular point (Qp + b == 0 as computed,
/// e.g. a cone's apex) or if Qp + b is not finite, returns `fallback` (assumed unit).
template <class T>
RAYPROOF_INLINE Vec3<T> normal(const Quadric<T>& q, const Vec3<T>& p,
                               const Vec3<T>& fallback = Vec3<T>(0, 0, 1)) noexcept
{
    return detail::unit_vector(detail::quadric_apply(q, p) + q.b, fallback);
}

} // namespace rayproof
