// rayproof/detail/octree_time.hpp — exact comparison of ray parameters at axis-aligned planes,
// the predicate behind the octree's exact traversal.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// A ray parameter held symbolically: axis < 0 — the T value itself (t_min, t_max); axis a in
/// 0..2 — the exact crossing t = (value - o_a) / d_a of the plane x_a = value (d_a != 0).
template <class T>
struct PlaneTime {
    int axis = -1;
    T value = T(0);
};

/// Exact sign of x - y for two plane times of one ray (no division: with x = n_x/d_x,
/// sign(x - y) = sign(n_x d_y - n_y d_x)·sign(d_x)·sign(d_y)). A double filter decides first:
/// each product carries at most 2 roundings plus one underflow η, the difference one more, so
/// |computed - exact| <= γ_4(|A| + |B|) + 4η decides whenever the computed difference exceeds it;
/// otherwise ExactFloat decides exactly. Every value must be finite (callers never pass ±inf).
template <class T>
int compare_times(const Vec3<T>& o, const Vec3<T>& d, const PlaneTime<T>& x, const PlaneTime<T>& y)
{
    if (x.axis < 0 && y.axis < 0) return x.value < y.value ? -1 : (y.value < x.value ? 1 : 0);
    const double dx = x.axis < 0 ? 1.0 : double(d[x.axis]);
    const double dy = y.axis < 0 ? 1.0 : double(d[y.axis]);
    const double ox = x.axis < 0 ? 0.0 : double(o[x.axis]);
    const double oy = y.axis < 0 ? 0.0 : double(o[y.axis]);
    const int s = (dx < 0) != (dy < 0) ? -1 : 1;
    // Step 1: filter.
    const double a = (double(x.value) - ox) * dy;
    const double b = (double(y.value) - oy) * dx;
    const double diff = a - b;
    const double bound = gamma<double>(4) * (std::abs(a) + std::abs(b)) + 4 * underflow_eta<double>();
    if (std::abs(diff) <= std::numeric_limits<double>::max() && std::abs(diff) > bound)
        return diff > 0 ? s : -s;
    // Step 2: exact.
    const ExactFloat ea = (ExactFloat(double(x.value)) - ExactFloat(ox)) * ExactFloat(dy);
    const ExactFloat eb = (ExactFloat(double(y.value)) - ExactFloat(oy)) * ExactFloat(dx);
    return (ea - eb).sign() * s;
}

/// The plane time rounded to T (for reporting t_enter / t_exit): the quotient evaluated in
/// double, then rounded to T — within 2 ulps of T for float, 3 ulps for double (no guarantee is
/// claimed beyond "approximately"; decisions never use it). Saturates to ±max.
template <class T>
T approximate_time(const Vec3<T>& o, const Vec3<T>& d, const PlaneTime<T>& x) noexcept
{
    if (x.axis < 0) return x.value;
    const double t = (double(x.value) - double(o[x.axis])) / double(d[x.axis]);
    const double big = double(std::numeric_limits<T>::max());
    if (!(t <= big)) return t == t ? std::numeric_limits<T>::max() : T(0);
    if (!(t >= -big)) return -std::numeric_limits<T>::max();
    T r = static_cast<T>(t);
    RAYPROOF_FP_BARRIER(r);
    return r;
}

} // namespace rayproof::detail
