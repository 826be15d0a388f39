// conformance/runner/oracle_inputs.hpp — the library's rays and points as the oracle's inputs:
// every value widened exactly to double (float -> double is exact), nothing else changed.
#pragma once

#include <rayproof/ray.hpp>
#include <rayproof/vec.hpp>

#include "planar_oracle.hpp" // oracle::RayInput, oracle::Point3

namespace rayproof::conformance {

template <class T>
oracle::RayInput ray_input(const Ray<T>& r)
{
    oracle::RayInput in{};
    for (int i = 0; i < 3; ++i) {
        in.origin[i] = double(r.origin[i]);
        in.direction[i] = double(r.direction[i]);
    }
    in.t_min = double(r.t_min);
    in.t_max = double(r.t_max);
    return in;
}

template <class T>
oracle::Point3 point(const Vec3<T>& v)
{
    return {double(v.x), double(v.y), double(v.z)};
}

} // namespace rayproof::conformance
