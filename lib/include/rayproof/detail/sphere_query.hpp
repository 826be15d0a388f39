// rayproof/detail/sphere_query.hpp — a ray–sphere query in a working precision W, and the
// outcome vocabulary of the certified method's stages.
#pragma once

#include <algorithm>
#include <limits>

#include "rayproof/detail/enclosure.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof::detail {

/// Outcome of a ray–sphere decision: no root in (t_min, t_max]; the first root in the interval
/// is the smaller ("near", entering) or the larger ("far", leaving) root; or not decided.
enum class SphereOutcome : unsigned char { miss, hit_near, hit_far, undecided };

/// The inputs of a ray–sphere query, converted exactly to W (float -> double, double -> long
/// double are exact). t_min/t_max are clamped to the finite range of the *input* type T, which is
/// how "t_max = +inf" is defined (see Ray).
template <class W>
struct SphereQuery {
    Vec3<W> e, d, c;
    W radius, t_min, t_max;
};

template <class W, class T>
inline SphereQuery<W> make_query(const Ray<T>& ray, const Sphere<T>& s) noexcept
{
    const T big = std::numeric_limits<T>::max();
    SphereQuery<W> q;
    q.e = widen<W>(ray.origin);
    q.d = widen<W>(ray.direction);
    q.c = widen<W>(s.center);
    q.radius = static_cast<W>(s.radius);
    q.t_min = static_cast<W>(std::max(ray.t_min, -big));
    q.t_max = static_cast<W>(std::min(ray.t_max, big));
    return q;
}

} // namespace rayproof::detail
