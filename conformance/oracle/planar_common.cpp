// conformance/oracle/planar_common.cpp — validity and clamping of rays and planes for the planar
// oracle.
#include <algorithm>
#include <cmath>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

bool is_valid(const RayInput& ray)
{
    return detail::ray_is_valid(ray.origin, ray.direction, ray.t_min, ray.t_max);
}

bool is_valid(const PlaneInput& plane)
{
    const double* n = plane.normal;
    const bool finite = std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]) && std::isfinite(plane.d);
    return finite && (n[0] != 0.0 || n[1] != 0.0 || n[2] != 0.0); // -0 == 0
}

int dominant_axis(const double normal[3])
{
    if (std::isnan(normal[0]) || std::isnan(normal[1]) || std::isnan(normal[2])) return -1;
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(normal[i]) > std::abs(normal[k])) k = i; // strict: ties keep the lower index
    return k;
}

namespace detail {

RayState clamp_ray(const RayInput& ray, Precision precision, double& t0, double& t1) noexcept
{
    if (!ray_is_valid(ray.origin, ray.direction, ray.t_min, ray.t_max)) return RayState::invalid;
    const double big = max_of(precision);
    t0 = std::max(ray.t_min, -big);
    t1 = std::min(ray.t_max, big);
    return t0 < t1 ? RayState::ok : RayState::empty; // e.g. t_min = maxT, t_max = +inf
}

void check_ray_precision(const RayInput& ray, Precision precision)
{
    const double values[] = {ray.origin[0],    ray.origin[1],    ray.origin[2], ray.direction[0],
                             ray.direction[1], ray.direction[2], ray.t_min,     ray.t_max};
    check_precision(values, 8, precision);
}

} // namespace detail
} // namespace rayproof::oracle
