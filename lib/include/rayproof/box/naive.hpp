// rayproof/box/naive.hpp — the textbook slab test.
#pragma once

#include <algorithm>
#include <limits>
#include <optional>

#include "rayproof/box/slabs.hpp"
#include "rayproof/config.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::box_method {

/// naive — the textbook slab test (Kay & Kajiya, "Ray Tracing Complex Scenes", SIGGRAPH 1986, as
/// written in most tutorials): per axis t0 = (lo - o)·inv, t1 = (hi - o)·inv,
///   t_near = max(t_near, min(t0, t1)),  t_far = min(t_far, max(t0, t1))   (std::min / std::max),
/// starting from the ray interval; hit iff t_near <= t_far. No padding.
///
/// Numerics contract: none claimed — measured. Known failures: (1) false misses for rays aimed at
/// an edge or corner of the box, or whose interval ends at the box: t0, t1 carry up to 3 roundings
/// (γ_3 relative), so a computed entry can exceed a computed exit that is equal in exact arithmetic;
/// (2) NaN from 0·inf when the origin lies on a slab plane and that direction component is ±0:
/// std::min(a, b) = (b < a) ? b : a and std::max(a, b) = (a < b) ? b : a return the NaN or the
/// other operand depending on the argument order: an origin on the lo plane happens to work
/// (the NaN is dropped), an origin on the hi plane (direction +0 or -0) turns the slab into
/// t_far = -inf or t_near = +inf and reports a false miss.
/// Inputs: an invalid ray (see RaySlabs) or an empty box (lo > hi, NaN) is a miss.
struct Naive {
    static constexpr const char* name = "naive";

    template <class T>
    static RAYPROOF_INLINE SlabInterval<T> interval(const RaySlabs<T>& r, const Box<T>& b) noexcept
    {
        SlabInterval<T> s;
        if (is_empty(b)) return s;
        s.t_near = r.t_min;
        s.t_far = r.t_max;
        for (int i = 0; i < 3; ++i) {
            const T t0 = (b.lo[i] - r.origin[i]) * r.inv_direction[i];
            const T t1 = (b.hi[i] - r.origin[i]) * r.inv_direction[i];
            s.t_near = std::max(s.t_near, std::min(t0, t1));
            s.t_far = std::min(s.t_far, std::max(t0, t1));
        }
        return s;
    }

    /// The box as a primitive: the first boundary point in (t_min, t_max] — the entry if it lies
    /// after t_min, else the exit — from the same computed values. Hit::normal is the outward
    /// axis normal of the face (entry: facing against the ray; exit: along it); t_error = +inf.
    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Box<T>& b) noexcept
    {
        const RaySlabs<T> r = make_ray_slabs(ray);
        if (is_empty(b) || !(r.t_min < r.t_max)) return std::nullopt;
        T entry = -std::numeric_limits<T>::infinity(), exit = std::numeric_limits<T>::infinity();
        int ea = 0, xa = 0;
        for (int i = 0; i < 3; ++i) {
            const T t0 = (b.lo[i] - r.origin[i]) * r.inv_direction[i];
            const T t1 = (b.hi[i] - r.origin[i]) * r.inv_direction[i];
            const T tn = std::min(t0, t1), tf = std::max(t0, t1);
            if (entry < tn) { // std::max(entry, tn)
                entry = tn;
                ea = i;
            }
            if (tf < exit) { // std::min(exit, tf)
                exit = tf;
                xa = i;
            }
        }
        if (!(std::max(r.t_min, entry) <= std::min(r.t_max, exit))) return std::nullopt;
        Hit<T> h;
        if (entry > r.t_min) {
            h.t = entry;
            h.normal[ea] = r.negative[ea] ? T(1) : T(-1);
        } else if (exit > r.t_min && exit <= r.t_max) {
            h.t = exit;
            h.normal[xa] = r.negative[xa] ? T(-1) : T(1);
        } else {
            return std::nullopt; // the segment lies inside the box: no boundary point
        }
        return h;
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Box<T>& b) noexcept
    {
        return intersect(ray, b).has_value();
    }
};

inline constexpr Naive naive{};

} // namespace rayproof::box_method
