// rayproof/bezier/intersect.hpp — intersect() and occluded() for bicubic Bézier patches, one pair of
// entry points for every method (the method is a tag argument).
#pragma once

#include <limits>
#include <optional>

#include "rayproof/bezier/accel.hpp"
#include "rayproof/bezier/clipping.hpp"
#include "rayproof/bezier/diagnostics.hpp"
#include "rayproof/bezier/newton.hpp"
#include "rayproof/bezier/patch.hpp"
#include "rayproof/detail/bezier_ray_frame.hpp"

namespace rayproof {

namespace bezier_method {
/// The shipped default: Newton in the leaves of the box hierarchy (Martin et al. 2000).
using Default = Newton;
} // namespace bezier_method

/// The closest hit of the ray with the patch in (t_min, t_max] by the given method, within the
/// method's tolerance (see bezier_method::Newton / Clipping: the ray point at t lies within
/// 4·bezier_tolerance(ray, accel) of S(Hit::u, Hit::v) in the max-norm; no claim of exactness,
/// Hit::t_error = +inf). Hit::u, v are the patch parameters in [0, 1]², Hit::normal the unit
/// normal unit(S_u × S_v) there (not flipped toward the ray), Hit::primitive no_primitive. If
/// `diag` is given it is overwritten with what the query did; diag->unresolved() means the answer
/// is unproven (a leaf or region was neither resolved nor excluded) — see BezierDiagnostics.
template <class T, class Method = bezier_method::Default>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const BezierPatchAccel<T>& accel, Method = {},
                                       BezierDiagnostics* diag = nullptr) noexcept
{
    return Method::intersect(ray, accel, diag);
}

/// Whether intersect(ray, accel, method) has a value (always equal to it); stops at the first
/// accepted root, so `diag` covers the work up to that point only.
template <class T, class Method = bezier_method::Default>
inline bool occluded(const Ray<T>& ray, const BezierPatchAccel<T>& accel, Method = {},
                     BezierDiagnostics* diag = nullptr) noexcept
{
    return Method::occluded(ray, accel, diag);
}

/// Convenience for one-off queries: builds BezierPatchAccel(patch) (allocates; may throw
/// std::bad_alloc) and queries it. Build the accel once for repeated queries.
template <class T, class Method = bezier_method::Default>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const BicubicPatch<T>& patch, Method m = {},
                                       BezierDiagnostics* diag = nullptr)
{
    return intersect(ray, BezierPatchAccel<T>(patch), m, diag);
}

/// occluded() on a patch; see the intersect() overload above.
template <class T, class Method = bezier_method::Default>
inline bool occluded(const Ray<T>& ray, const BicubicPatch<T>& patch, Method m = {}, BezierDiagnostics* diag = nullptr)
{
    return occluded(ray, BezierPatchAccel<T>(patch), m, diag);
}

/// The object-space tolerance of every ray–patch method for this ray and patch:
/// 64·u·(M + ‖o‖∞) + 64η, M the largest |control-point coordinate|; NaN for invalid input.
template <class T>
inline T bezier_tolerance(const Ray<T>& ray, const BezierPatchAccel<T>& accel) noexcept
{
    const detail::BezierRayFrame<T> f = detail::make_bezier_ray_frame(ray, accel.scale);
    return (f.valid && accel.valid) ? f.tol : std::numeric_limits<T>::quiet_NaN();
}

} // namespace rayproof
