// rayproof/grid/trial_plane.hpp — the lecture's "trial exit plane" variant of the exit-face walk.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "rayproof/detail/grid_walk.hpp"
#include "rayproof/grid/geometry.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::grid_traversal {

/// trial_plane — the lecture's variation of the exit-face method (ray-tracing lecture,
/// "variation: trial exit plane"): the trial exit plane is the cell face perpendicular to the
/// largest direction component m (|d_m| maximal, ties to the lowest axis), on the side of
/// sign(d_m). Its crossing t_m = (x_m - x_0)/d_m gives the trial exit point q = p_in + t_m·d, and
/// q's two other coordinates (u, v, increasing axis order) are classified against the face
/// rectangle into 9 sectors:
///   0          inside (boundary included)             -> the exit is the trial plane: done;
///   1, 2, 3, 4 u below, u above, v below, v above     -> "side clear": the exit is that side face,
///                                                        t = (x_side - x_0)/x_d (one division);
///   5, 6, 7, 8 corners (u below/above × v below/above)-> "extra calculation": t_u and t_v are
///                                                        both computed, the smaller wins.
/// Only faces in the direction of travel count: a coordinate beyond the face behind the motion
/// (possible only through rounding) or on an axis with d = ±0 is classified as inside. Exact ties
/// step diagonally: q exactly on the rectangle's edge in sector 0 also steps that side axis, and
/// t_u == t_v in a corner sector steps both. p_out = p_in + t·d with the exit coordinates set to
/// their face planes (n_k·p_out = -D_k); the parameter accumulates t. Computed in T.
///
/// Entry, exit, the t_max re-read, the reported t_enter/t_exit and the numerics contract are those
/// of exit_face: NO guarantee that the sequence equals the normative one (measured); guaranteed
/// indices in range, at most n_x + n_y + n_z + 1 cells (hard-capped), nothing for an invalid ray or
/// geometry, NaN never selects a face.
struct TrialPlane {
    static constexpr const char* name = "trial_plane";

    /// The sector (0..8, numbering above) of a trial exit point with per-side classification
    /// su, sv in {-1, 0, +1} (below, inside, above).
    static constexpr int sector(int su, int sv) noexcept
    {
        if (su == 0 && sv == 0) return 0;
        if (sv == 0) return su < 0 ? 1 : 2;
        if (su == 0) return sv < 0 ? 3 : 4;
        return 5 + (su > 0 ? 1 : 0) + (sv > 0 ? 2 : 0);
    }

    template <class T, class F>
    static void walk(const GridGeometry<T>& g, const Ray<T>& ray, F&& f)
    {
        const detail::GridStart<T> s = detail::grid_start(g, ray);
        if (!s.hit) return;
        const Vec3<T>& d = ray.direction;
        // The trial axis: the largest |d| component (never zero for a valid ray).
        int m = 0;
        for (int a = 1; a < 3; ++a)
            if (std::abs(d[a]) > std::abs(d[m])) m = a;
        const int u = m == 0 ? 1 : 0, v = m == 2 ? 1 : 2;
        std::array<std::uint32_t, 3> c = s.cell;
        Vec3<T> p = s.p0;
        T t = s.t0;
        GridCell<T> cell;
        cell.t_enter = s.t0;
        auto face_of = [&](int a) {
            return g.planes[std::size_t(a)][std::size_t(c[std::size_t(a)]) + (d[a] > T(0) ? 1 : 0)];
        };
        // Classify coordinate x of axis a against the current cell, toward the motion only.
        auto side = [&](int a, T x) {
            if (d[a] > T(0)) return x > face_of(a) ? 1 : 0;
            if (d[a] < T(0)) return x < face_of(a) ? -1 : 0;
            return 0;
        };
        const std::uint64_t cap = detail::grid_step_cap(g);
        for (std::uint64_t count = 0; count < cap; ++count) {
            // Trial exit plane and the sector of the trial exit point.
            const T fm = face_of(m);
            const T tm = (fm - p[m]) / d[m];
            const T qu = p[u] + tm * d[u], qv = p[v] + tm * d[v];
            const int su = side(u, qu), sv = side(v, qv);
            T best = tm;
            unsigned tied = 1u << m;
            const int sec = sector(su, sv);
            if (sec == 0) {
                // Done: the exit is the trial plane (an exit point on the rectangle's edge also
                // leaves through that side).
                if (d[u] != T(0) && qu == face_of(u)) tied |= 1u << u;
                if (d[v] != T(0) && qv == face_of(v)) tied |= 1u << v;
            } else if (sec <= 4) {
                // Side clear: the single side face crossed before the trial plane.
                const int a = su != 0 ? u : v;
                best = (face_of(a) - p[a]) / d[a];
                tied = 1u << a;
            } else {
                // Extra calculation: both side faces, the smaller parameter wins.
                const T tu = (face_of(u) - p[u]) / d[u], tv = (face_of(v) - p[v]) / d[v];
                if (tu < tv) {
                    best = tu;
                    tied = 1u << u;
                } else if (tv < tu) {
                    best = tv;
                    tied = 1u << v;
                } else {
                    best = tu;
                    tied = (1u << u) | (1u << v); // equal (or NaN: both faces, still toward the exit)
                }
            }
            bool stop = !(best == best);
            for (int a = 0; a < 3 && !stop; ++a) {
                if (!((tied >> a) & 1u)) continue;
                stop = d[a] > T(0) ? c[std::size_t(a)] + 1 >= cells_on_axis(g, a) : c[std::size_t(a)] == 0;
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
            for (int a = 0; a < 3; ++a) {
                if ((tied >> a) & 1u) {
                    p[a] = face_of(a);
                    c[std::size_t(a)] = d[a] > T(0) ? c[std::size_t(a)] + 1 : c[std::size_t(a)] - 1;
                } else {
                    p[a] = p[a] + best * d[a];
                }
            }
            t = t_next;
            cell.t_enter = t_exit;
        }
    }
};

inline constexpr TrialPlane trial_plane{};

} // namespace rayproof::grid_traversal
