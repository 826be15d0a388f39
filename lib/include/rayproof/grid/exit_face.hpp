// rayproof/grid/exit_face.hpp — the lecture's grid traversal by potential exit faces.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "rayproof/detail/grid_walk.hpp"
#include "rayproof/grid/geometry.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::grid_traversal {

/// exit_face — the lecture's "processing of potential exit faces" (ray-tracing lecture,
/// space-subdivision methods): in the current cell with entry point p_in, the potential exit faces
/// are those whose outward normal n_k has d·n_k > 0 (per axis the face on the side of sign(d_a);
/// none for d_a = ±0); for each, t_k = (x_k - x_0)/x_d with x_0 the coordinate of p_in; the
/// smallest t_k wins, p_out = p_in + t_k·d is the next cell's entry point, and the walk steps
/// across that face. Computed in T. Equal smallest t_k (an exit through an edge or corner) step
/// all tied axes at once. The coordinate of p_out on the exit axis is set to the face plane x_k
/// (the lecture's n_k·p_out = -D_k); the other coordinates are the computed p_in + t_k·d, so the
/// position error accumulates from cell to cell, as does the parameter t (a sum of the t_k).
///
/// Entry: the robust slab interval of the grid box (box_method::Robust) and the computed entry
/// point o + t0·d, located by the right-limit rule on its computed coordinates (clamped). Exit:
/// when a stepped index would leave the grid, or the next crossing is not below ray.t_max
/// (re-read every step).
///
/// Numerics contract: NO guarantee that the sequence equals the normative one (measured by the
/// conformance suite). Guaranteed: indices always in range; at most n_x + n_y + n_z + 1 cells
/// (each step advances every stepped axis toward the exit; hard-capped as well); an invalid ray or
/// geometry visits nothing; a NaN t_k (never produced for finite inputs) is never chosen, and if
/// no face qualifies the walk ends. t_enter/t_exit: the accumulated parameter, clamped to t0 and
/// ray.t_max and made non-decreasing (a rounded p_in just past a face gives a slightly negative
/// t_k, which still selects that face and is clamped in the report).
struct ExitFace {
    static constexpr const char* name = "exit_face";

    template <class T, class F>
    static void walk(const GridGeometry<T>& g, const Ray<T>& ray, F&& f)
    {
        const detail::GridStart<T> s = detail::grid_start(g, ray);
        if (!s.hit) return;
        const T inf = std::numeric_limits<T>::infinity();
        std::array<std::uint32_t, 3> c = s.cell;
        Vec3<T> p = s.p0;
        T t = s.t0;
        GridCell<T> cell;
        cell.t_enter = s.t0;
        const std::uint64_t cap = detail::grid_step_cap(g);
        for (std::uint64_t count = 0; count < cap; ++count) {
            // Potential exit faces (d·n_k > 0) and their t_k = (x_k - x_0)/x_d; the smallest wins.
            T best = inf;
            unsigned tied = 0;
            T face[3] = {T(0), T(0), T(0)};
            for (int a = 0; a < 3; ++a) {
                const T d = ray.direction[a];
                if (!(d > T(0) || d < T(0))) continue;
                const std::vector<T>& pl = g.planes[std::size_t(a)];
                face[a] = pl[std::size_t(c[std::size_t(a)]) + (d > T(0) ? 1 : 0)];
                const T tk = (face[a] - p[a]) / d;
                if (tk < best) {
                    best = tk;
                    tied = 1u << a;
                } else if (tk == best && tied != 0) {
                    tied |= 1u << a;
                }
            }
            bool stop = tied == 0;
            for (int a = 0; a < 3 && !stop; ++a) {
                if (!((tied >> a) & 1u)) continue;
                const bool up = ray.direction[a] > T(0);
                stop = up ? c[std::size_t(a)] + 1 >= cells_on_axis(g, a) : c[std::size_t(a)] == 0;
            }
            const T t_next = t + best;
            const T limit = ray.t_max; // re-read: the callback may have lowered it
            if (!(t_next < limit)) stop = true;
            T t_exit = detail::grid_finite_or(t_next < limit ? t_next : limit, cell.t_enter);
            if (t_exit < cell.t_enter) t_exit = cell.t_enter;
            cell.index = c;
            cell.t_exit = t_exit;
            if (f(static_cast<const GridCell<T>&>(cell)) || stop) return;
            if (!(t_next < ray.t_max)) return; // t_max lowered by the callback
            // p_out = p_in + t_k·d, on the exit face(s) exactly; step across.
            for (int a = 0; a < 3; ++a) {
                if ((tied >> a) & 1u) {
                    p[a] = face[a];
                    c[std::size_t(a)] = ray.direction[a] > T(0) ? c[std::size_t(a)] + 1 : c[std::size_t(a)] - 1;
                } else {
                    p[a] = p[a] + best * ray.direction[a];
                }
            }
            t = t_next;
            cell.t_enter = t_exit;
        }
    }
};

inline constexpr ExitFace exit_face{};

} // namespace rayproof::grid_traversal
