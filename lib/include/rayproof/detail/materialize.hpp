// rayproof/detail/materialize.hpp — copies of a certified routine's inputs whose float
// components are pinned as floats.
#pragma once

#include <type_traits>

#include "rayproof/box/box.hpp"
#include "rayproof/config.hpp"
#include "rayproof/plane/plane.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/sphere/sphere.hpp"
#include "rayproof/triangle/triangle.hpp"

namespace rayproof::detail {

/// Pins every component of v in a register of type T (RAYPROOF_FP_BARRIER). No-op for double.
template <class T>
RAYPROOF_INLINE void pin(Vec3<T>& v) noexcept
{
    if constexpr (std::is_same_v<T, float>)
        for (int i = 0; i < 3; ++i) RAYPROOF_FP_BARRIER(v[i]);
}

template <class T>
RAYPROOF_INLINE void pin(T& x) noexcept
{
    if constexpr (std::is_same_v<T, float>) RAYPROOF_FP_BARRIER(x);
}

// When a caller narrows doubles to a float ray and the call is inlined, GCC 12's SLP vectoriser
// can drop the double(float(x)) round trip (config.hpp), so that part of a certified computation
// would see the unrounded doubles and part the stored floats — a wrong "proof". The certified
// methods work on these copies only. (Found by the planar unit tests in a Release build.)
template <class T>
RAYPROOF_INLINE Ray<T> materialize(Ray<T> r) noexcept
{
    pin(r.origin);
    pin(r.direction);
    pin(r.t_min);
    pin(r.t_max);
    return r;
}

template <class T>
RAYPROOF_INLINE Plane<T> materialize(Plane<T> p) noexcept
{
    pin(p.normal);
    pin(p.d);
    return p;
}

template <class T>
RAYPROOF_INLINE Sphere<T> materialize(Sphere<T> s) noexcept
{
    pin(s.center);
    pin(s.radius);
    return s;
}

template <class T>
RAYPROOF_INLINE Triangle<T> materialize(Triangle<T> t) noexcept
{
    pin(t.v0);
    pin(t.v1);
    pin(t.v2);
    return t;
}

template <class T>
RAYPROOF_INLINE Box<T> materialize(Box<T> b) noexcept
{
    pin(b.lo);
    pin(b.hi);
    return b;
}

} // namespace rayproof::detail
