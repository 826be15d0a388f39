// rayproof/detail/grid_walk.hpp — plumbing shared by the floating-point grid traversals
// (Amanatides-Woo, exit face, trial plane): the robust entry into the grid box and the cell of a
// computed point.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "rayproof/box/robust.hpp"
#include "rayproof/box/slabs.hpp"
#include "rayproof/grid/geometry.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// The cell of coordinate x on axis a by the right-limit rule applied to the COMPUTED x: the
/// largest k with b_k <= x, one less when x == b_k and d < 0; clamped into [0, n - 1] (a computed
/// point slightly outside the grid, an infinite one, or a NaN all give an index in range).
template <class T>
inline std::uint32_t grid_locate(const std::vector<T>& planes, T x, T d) noexcept
{
    const std::size_t n = planes.size() - 1; // >= 1 (valid geometry)
    const auto it = std::upper_bound(planes.begin(), planes.end(), x); // first b > x (NaN: end)
    std::ptrdiff_t k = (it - planes.begin()) - 1;
    if (k >= 0 && std::size_t(k) <= n && planes[std::size_t(k)] == x && d < T(0)) --k;
    if (k < 0) k = 0;
    if (std::size_t(k) >= n) k = std::ptrdiff_t(n) - 1;
    return std::uint32_t(k);
}

/// Where a floating-point traversal starts: the robust slab interval of the grid box
/// (box_method::Robust: a proven enclosure of the exact [entry, exit] ∩ [t_min, t_max], padded by a
/// few ulps), the computed point p0 = o + t0·d at its lower end and the cell of p0 (grid_locate).
template <class T>
struct GridStart {
    bool hit = false;
    T t0 = T(0);
    Vec3<T> p0{};
    std::array<std::uint32_t, 3> cell{};
};

template <class T>
inline GridStart<T> grid_start(const GridGeometry<T>& g, const Ray<T>& ray) noexcept
{
    GridStart<T> s;
    if (!is_valid(ray) || !is_valid(g)) return s;
    const SlabInterval<T> iv = box_method::Robust::interval(make_ray_slabs(ray), g.bounds);
    if (!iv.nonempty()) return s;
    s.hit = true;
    s.t0 = iv.t_near;
    for (int a = 0; a < 3; ++a) {
        s.p0[a] = ray.origin[a] + s.t0 * ray.direction[a];
        s.cell[std::size_t(a)] = grid_locate(g.planes[std::size_t(a)], s.p0[a], ray.direction[a]);
    }
    return s;
}

/// The hard cap on the number of cells of one walk: n_x + n_y + n_z + 1 (a walk that moves every
/// step by one cell in the direction of travel cannot take more).
template <class T>
inline std::uint64_t grid_step_cap(const GridGeometry<T>& g) noexcept
{
    return std::uint64_t(cells_on_axis(g, 0)) + cells_on_axis(g, 1) + cells_on_axis(g, 2) + 1;
}

/// t clamped to the finite range of T, NaN replaced by `fallback`.
template <class T>
inline T grid_finite_or(T t, T fallback) noexcept
{
    const T big = std::numeric_limits<T>::max();
    if (t != t) return fallback;
    return t > big ? big : (t < -big ? -big : t);
}

} // namespace rayproof::detail
