// rayproof/box/robust.hpp — the conservative slab test of Ize (2013) with Williams et al.'s signs.
#pragma once

#include <algorithm>
#include <limits>
#include <optional>

#include "rayproof/box/slabs.hpp"
#include "rayproof/config.hpp"
#include "rayproof/detail/box_padding.hpp"
#include "rayproof/hit.hpp"

namespace rayproof::box_method {

/// robust — T. Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013, with the sign trick of Williams,
/// Barrus, Morley, Shirley (JGT 2005): per axis the near plane is bounds[sign], the far plane
/// bounds[1 - sign], t_n = (near - o)·inv, t_f = (far - o)·inv (so -0 directions work: inv = -inf,
/// sign = 1). Entry = max t_n, exit = min t_f, each max/min written as `x > m ? x : m` so a NaN
/// (0·inf: origin on a slab plane, that direction component ±0 — the ray lies in the plane, which
/// the closed slab contains) never wins. Then the padding: Ize multiplies the far distance by
/// 1 + 2γ_3; here both ends are rounded outward by the factors 1 - 5u / 1 + 6u chosen by sign, plus
/// 4η for underflow (detail/box_padding.hpp), which also covers a negative t_min and the ray's
/// own t_min/t_max ends. Interval = [max(t_min, pad_down(entry)), min(t_max, pad_up(exit))].
///
/// Numerics contract — conservative: for a non-empty box (infinite bounds allowed) and a valid
/// ray whose non-zero direction components satisfy 1/max <= |d_i| <= 1/min_normal (1/d_i finite
/// and normal) and whose finite bound - origin differences do not overflow: if the exact segment
/// {o + t d : t_min <= t <= t_max} meets the closed box, slab_test is true, and the interval
/// contains the exact [entry, exit] ∩ [t_min, t_max]. False hits only within the padding
/// (relative ~8u of the distances, + 4η). Invalid ray or empty box (lo > hi, NaN): miss.
struct Robust {
    static constexpr const char* name = "robust";

    template <class T>
    static RAYPROOF_INLINE SlabInterval<T> interval(const RaySlabs<T>& r, const Box<T>& b) noexcept
    {
        SlabInterval<T> s;
        if (is_empty(b)) return s;
        T entry, exit;
        int ea, xa;
        crossings(r, b, entry, ea, exit, xa);
        const T lo = detail::box_pad_down(entry), hi = detail::box_pad_up(exit);
        s.t_near = lo > r.t_min ? lo : r.t_min;
        s.t_far = hi < r.t_max ? hi : r.t_max;
        return s;
    }

    /// The box as a primitive: the first boundary point in (t_min, t_max] — the entry if it may lie
    /// after t_min, else the exit. Conservative like the slab test: whenever the exact first
    /// boundary point exists (and the domain above holds) a hit is reported. Hit::t is the computed
    /// entry/exit clamped to [t_min, t_max]; Hit::t_error = γ_5|t| + 4η when the hit is proven
    /// (the padded bounds place the exact boundary point in (t_min, t_max] on the same face
    /// family), else +inf. Hit::normal is the outward axis normal of the face.
    template <class T>
    static RAYPROOF_INLINE std::optional<Hit<T>> intersect(const Ray<T>& ray, const Box<T>& b) noexcept
    {
        const RaySlabs<T> r = make_ray_slabs(ray);
        if (is_empty(b) || !(r.t_min < r.t_max)) return std::nullopt;
        T entry, exit;
        int ea, xa;
        crossings(r, b, entry, ea, exit, xa);
        using detail::box_pad_down;
        using detail::box_pad_up;
        const T en_lo = box_pad_down(entry), en_hi = box_pad_up(entry);
        const T ex_lo = box_pad_down(exit), ex_hi = box_pad_up(exit);
        const bool nonempty = std::max(en_lo, r.t_min) <= std::min(ex_hi, r.t_max);
        const bool entry_candidate = en_hi > r.t_min && en_lo <= r.t_max;
        const bool exit_candidate = en_lo <= r.t_min && ex_hi > r.t_min && ex_lo <= r.t_max;
        if (!nonempty || !(entry_candidate || exit_candidate)) return std::nullopt;
        Hit<T> h;
        if (entry_candidate && (entry > r.t_min || !exit_candidate)) {
            h.t = std::min(std::max(entry, r.t_min), r.t_max);
            h.normal[ea] = r.negative[ea] ? T(1) : T(-1);
            const bool proven = en_lo > r.t_min && en_hi <= r.t_max && en_hi <= ex_lo;
            if (proven) h.t_error = detail::box_t_error(entry);
        } else {
            h.t = std::min(std::max(exit, r.t_min), r.t_max);
            h.normal[xa] = r.negative[xa] ? T(-1) : T(1);
            const bool proven = en_hi <= r.t_min && ex_lo > r.t_min && ex_hi <= r.t_max;
            if (proven) h.t_error = detail::box_t_error(exit);
        }
        return h;
    }

    template <class T>
    static RAYPROOF_INLINE bool occluded(const Ray<T>& ray, const Box<T>& b) noexcept
    {
        return intersect(ray, b).has_value();
    }

private:
    // Entry = max_i t_n, exit = min_i t_f over the axes, NaN never winning; ea/xa the axes
    // attaining them (ties to the lowest index). ±inf when no axis constrains (cannot happen for a
    // valid ray: some d_i != 0).
    template <class T>
    static RAYPROOF_INLINE void crossings(const RaySlabs<T>& r, const Box<T>& b, T& entry, int& ea, T& exit,
                                          int& xa) noexcept
    {
        entry = -std::numeric_limits<T>::infinity();
        exit = std::numeric_limits<T>::infinity();
        ea = 0;
        xa = 0;
        for (int i = 0; i < 3; ++i) {
            const T near = r.negative[i] ? b.hi[i] : b.lo[i];
            const T far = r.negative[i] ? b.lo[i] : b.hi[i];
            const T tn = (near - r.origin[i]) * r.inv_direction[i];
            const T tf = (far - r.origin[i]) * r.inv_direction[i];
            if (tn > entry) {
                entry = tn;
                ea = i;
            }
            if (tf < exit) {
                exit = tf;
                xa = i;
            }
        }
    }
};

inline constexpr Robust robust{};

} // namespace rayproof::box_method
