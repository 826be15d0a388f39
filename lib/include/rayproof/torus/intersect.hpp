// rayproof/torus/intersect.hpp — intersect(), occluded() and torus_roots() for tori, one set of
// entry points for every method (the method is a tag argument).
#pragma once

#include <optional>

#include "rayproof/config.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/torus/naive.hpp"
#include "rayproof/torus/polished.hpp"
#include "rayproof/torus/roots.hpp"
#include "rayproof/torus/torus.hpp"
#include "rayproof/torus/yuksel.hpp"

namespace rayproof {

namespace torus_method {
/// The shipped default: the most accurate of the methods (docs/numerics_torus.md, measured).
using Default = Polished;
} // namespace torus_method

/// All real roots of the ray–torus quartic in (t_min, t_max], sorted, by the given method (at most
/// 4; a root the method takes for a tangent touch appears twice). For CSG: the ray is inside the
/// solid between t[0] and t[1] and between t[2] and t[3] when it starts outside, which a window
/// starting at t_min = -inf guarantees. Invalid input: no roots. Contract: the method's.
template <class T, class Method = torus_method::Default>
inline TorusRoots<T> torus_roots(const Ray<T>& ray, const Torus<T>& torus, Method = {}) noexcept
{
    return Method::roots(ray, torus);
}

/// First hit of the ray with the torus in (t_min, t_max] by the given method (see each method's
/// numerics contract): the smallest root, tangent touches included; the unit outward normal
/// (∇F/|∇F|, not flipped toward the ray); Hit::t_error = +inf (no method proves a bound);
/// Hit::u, v = NaN; Hit::primitive = no_primitive. Invalid input: miss.
template <class T, class Method = torus_method::Default>
inline std::optional<Hit<T>> intersect(const Ray<T>& ray, const Torus<T>& torus, Method = {}) noexcept
{
    return Method::intersect(ray, torus);
}

/// Whether the ray hits the torus in (t_min, t_max]; always equal to
/// intersect(ray, torus, method).has_value(): every method's intersect() takes the first of the
/// roots its roots() reports.
template <class T, class Method = torus_method::Default>
inline bool occluded(const Ray<T>& ray, const Torus<T>& torus, Method = {}) noexcept
{
    return Method::roots(ray, torus).count > 0;
}

} // namespace rayproof
