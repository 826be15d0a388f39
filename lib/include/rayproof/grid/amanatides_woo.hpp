// rayproof/grid/amanatides_woo.hpp — the 3D DDA of Amanatides & Woo (1987), in T, incremental.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "rayproof/detail/grid_walk.hpp"
#include "rayproof/grid/geometry.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::grid_traversal {

/// amanatides_woo — J. Amanatides, A. Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing",
/// Eurographics 1987, the textbook way in T: per axis step = sign(d), tMax = the parameter of the
/// first plane crossing, tDelta = the cell width / |d|; each iteration visits the current cell,
/// picks the axis of the smallest tMax by the paper's comparison cascade (strict `<`, so a tie goes
/// to the later axis and only ONE axis steps: a ray through an edge or corner also visits a cell it
/// only touches), steps that axis and adds tDelta to its tMax. On a rectilinear (non-uniform)
/// geometry tDelta is the width of the cell just entered (planes[k+1] - planes[k]) times 1/|d|.
/// tMax accumulates one rounding per step: on big grids in float the chosen axis drifts from the
/// exact order, which the conformance suite measures.
///
/// Entry: the robust slab interval of the grid box (box_method::Robust), the computed point
/// o + t0·d and its cell by the right-limit rule on the computed coordinates (clamped). Exit: when
/// the stepped index would leave the grid, or the next crossing is not below ray.t_max (re-read
/// every step, so a callback may lower it).
///
/// Numerics contract: NO guarantee that the sequence equals the normative one (measured by the
/// conformance suite). Guaranteed: indices always in range; at most n_x + n_y + n_z + 1 cells
/// (each step advances one axis toward the exit; hard-capped as well); an invalid ray or geometry
/// visits nothing. Zero and -0 components never step (tMax = +inf); a 1/d that overflows (denormal
/// d) gives tMax = ±inf, and 0·inf = NaN (origin on the plane) is taken as 0 (its limit);
/// t_enter/t_exit are the accumulated tMax values clamped to t0 and ray.t_max, non-decreasing.
struct AmanatidesWoo {
    static constexpr const char* name = "amanatides_woo";

    template <class T, class F>
    static void walk(const GridGeometry<T>& g, const Ray<T>& ray, F&& f)
    {
        const detail::GridStart<T> s = detail::grid_start(g, ray);
        if (!s.hit) return;
        const T inf = std::numeric_limits<T>::infinity();
        // Initialisation (Amanatides & Woo §3): step, tMax, tDelta per axis.
        std::array<std::uint32_t, 3> c = s.cell;
        int step[3];
        T t_max[3], inv_abs[3];
        for (int a = 0; a < 3; ++a) {
            const T d = ray.direction[a];
            const std::vector<T>& p = g.planes[std::size_t(a)];
            step[a] = d > T(0) ? 1 : (d < T(0) ? -1 : 0);
            if (step[a] == 0) {
                t_max[a] = inf;
                inv_abs[a] = inf;
                continue;
            }
            const T inv = T(1) / d;
            inv_abs[a] = inv < T(0) ? -inv : inv;
            const T b = p[std::size_t(c[std::size_t(a)]) + (step[a] > 0 ? 1 : 0)];
            const T t = (b - ray.origin[a]) * inv;
            t_max[a] = t != t ? T(0) : t;
        }
        GridCell<T> cell;
        cell.t_enter = s.t0;
        const std::uint64_t cap = detail::grid_step_cap(g);
        for (std::uint64_t count = 0; count < cap; ++count) {
            // Incremental phase (Amanatides & Woo §4): the smallest tMax decides the axis.
            int axis;
            if (t_max[0] < t_max[1]) axis = t_max[0] < t_max[2] ? 0 : 2;
            else axis = t_max[1] < t_max[2] ? 1 : 2;
            const T t_next = t_max[axis];
            const std::int64_t next = std::int64_t(c[std::size_t(axis)]) + step[axis];
            const std::int64_t n = std::int64_t(cells_on_axis(g, axis));
            const T limit = ray.t_max; // re-read: the callback may have lowered it
            const bool stop = step[axis] == 0 || next < 0 || next >= n || !(t_next < limit);
            T t_exit = detail::grid_finite_or(t_next < limit ? t_next : limit, cell.t_enter);
            if (t_exit < cell.t_enter) t_exit = cell.t_enter;
            cell.index = c;
            cell.t_exit = t_exit;
            if (f(static_cast<const GridCell<T>&>(cell)) || stop) return;
            if (!(t_next < ray.t_max)) return; // t_max lowered by the callback
            c[std::size_t(axis)] = std::uint32_t(next);
            const std::vector<T>& p = g.planes[std::size_t(axis)];
            const T width = p[std::size_t(next) + 1] - p[std::size_t(next)];
            t_max[axis] += width * inv_abs[axis]; // tMax += tDelta
            cell.t_enter = t_exit;
        }
    }
};

inline constexpr AmanatidesWoo amanatides_woo{};

} // namespace rayproof::grid_traversal
