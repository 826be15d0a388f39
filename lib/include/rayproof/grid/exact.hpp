// rayproof/grid/exact.hpp — the exact cell sequence of a ray through a grid (the shipped default).
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "rayproof/detail/grid_exact.hpp"
#include "rayproof/grid/geometry.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::grid_traversal {

/// exact — the grid walk of Amanatides & Woo ("A Fast Voxel Traversal Algorithm for Ray
/// Tracing", Eurographics 1987: from the current cell, cross whichever next plane comes first),
/// with every decision taken exactly instead of on accumulated tMax values: which next plane is
/// crossed first compares t_i = (b_i - o_i)/d_i with t_j = (b_j - o_j)/d_j through the sign of
/// (b_i - o_i)·d_j - (b_j - o_j)·d_i (no division), by a floating-point filter with a rigorous
/// error bound and an exact ExactFloat fallback (detail/grid_exact.hpp). Equal crossings move
/// diagonally (all tied axes at once).
///
/// Numerics contract: for every valid ray and every is_valid geometry, float and double, the
/// visited cells are EXACTLY the normative cell sequence (docs/acceleration.md, "Regular grid"):
/// per axis the right-limit cell of p(t + ε), cells half-open [b_k, b_{k+1}) except the last one
/// (closed), ties at b_k by the sign of d_a (d_a = ±0: cell k, n - 1 at b_n); the distinct cells
/// for t in [t0, t1) with t0 = max(t_min, box entry), t1 = min(t_max, box exit) (t_max = +inf, or
/// t_min = -inf: no bound); a single cell c(t0), clamped into range, when t0 == t1; nothing when
/// the segment misses the closed box. Each GridCell's t_enter/t_exit is the nearest T to the exact
/// crossing parameter (b - o)/d evaluated as fl(fl(b - o)/d) in double (relative error <= γ_2 of
/// double, plus half an ulp for float; saturated to ±max(T) beyond T's range), or t_min / t_max
/// exactly where those bound the segment; t_exit is additionally raised to t_enter where rounding
/// would invert them, so the reported intervals are non-decreasing and contiguous.
/// Invalid ray (is_valid(Ray) false: NaN, Inf, zero direction, t_min >= t_max) or invalid geometry:
/// nothing is visited. Zero and -0 direction components are the same (no crossing on that axis);
/// denormal components are exact like any other. At most n_x + n_y + n_z + 1 cells (each step
/// advances at least one axis by one cell); the loop is additionally hard-capped at that count.
/// ray.t_max is re-read after every callback (compared exactly): f may lower it through an alias
/// of the ray (as traverse does for closest-hit), and the walk stops at the first crossing >= t_max,
/// never entering a cell that starts at or beyond the lowered t_max.
/// Cost: O(1) filtered predicates per cell (two crossing comparisons and one t_max comparison),
/// O(log n) per axis to locate the first cell, plus the O(n_x + n_y + n_z) validity check.
struct Exact {
    static constexpr const char* name = "exact";

    template <class T, class F>
    static void walk(const GridGeometry<T>& g, const Ray<T>& ray, F&& f)
    {
        if (!is_valid(ray) || !is_valid(g)) return;
        using detail::grid_cross_sign;
        using detail::grid_offset_sign;
        const double o[3] = {double(ray.origin.x), double(ray.origin.y), double(ray.origin.z)};
        const double d[3] = {double(ray.direction.x), double(ray.direction.y), double(ray.direction.z)};
        int sg[3];
        std::uint32_t n[3];
        for (int a = 0; a < 3; ++a) {
            sg[a] = d[a] > 0 ? 1 : (d[a] < 0 ? -1 : 0);
            n[a] = cells_on_axis(g, a);
        }
        auto plane = [&](int a, std::int64_t k) { return double(g.planes[std::size_t(a)][std::size_t(k)]); };
        // sign(t_e - t_a) for the crossings of plane B on axis e and plane b on axis a (both moving).
        auto compare_crossings = [&](double B, int e, double b, int a) {
            return grid_cross_sign(B, o[e], d[e], b, o[a], d[a]) * sg[e] * sg[a];
        };
        // sign(t_a - tau) for the crossing of plane b on (moving) axis a.
        auto compare_with_value = [&](double b, int a, double tau) {
            return -grid_offset_sign(tau, o[a], d[a], b) * sg[a];
        };

        // Step 1: entry and exit of the closed box, exactly. Resting axes must hold the origin.
        int ea = -1, xa = -1;
        double eb = 0, xb = 0;
        for (int a = 0; a < 3; ++a) {
            const double lo = plane(a, 0), hi = plane(a, n[a]);
            if (sg[a] == 0) {
                if (!(lo <= o[a] && o[a] <= hi)) return;
                continue;
            }
            const double near = sg[a] > 0 ? lo : hi, far = sg[a] > 0 ? hi : lo;
            if (ea < 0 || compare_crossings(near, a, eb, ea) > 0) {
                ea = a;
                eb = near;
            }
            if (xa < 0 || compare_crossings(far, a, xb, xa) < 0) {
                xa = a;
                xb = far;
            }
        }
        if (compare_crossings(eb, ea, xb, xa) > 0) return; // entry after exit: the line misses
        const T big = std::numeric_limits<T>::max();
        const bool has_tmin = ray.t_min >= -big;
        const double tmin = has_tmin ? double(ray.t_min) : 0.0;
        // t0 is the entry crossing, or t_min when t_min is not before it.
        const bool start_at_entry = !has_tmin || compare_with_value(eb, ea, tmin) > 0;
        if (start_at_entry) {
            if (ray.t_max <= big && compare_with_value(eb, ea, double(ray.t_max)) > 0) return;
        } else if (compare_with_value(xb, xa, tmin) < 0) {
            return; // the box is left before t_min
        }

        // Step 2: the first cell, per axis the right limit at t0 (binary search with exact signs).
        std::array<std::uint32_t, 3> c{};
        for (int a = 0; a < 3; ++a) {
            auto position_sign = [&](std::int64_t k) { // sign(x_a(t0) - b_k)
                const double b = plane(a, k);
                if (!start_at_entry) return grid_offset_sign(tmin, o[a], d[a], b);
                if (a == ea) return eb > b ? 1 : (eb < b ? -1 : 0);
                return grid_cross_sign(eb, o[ea], d[ea], b, o[a], d[a]) * sg[ea];
            };
            auto at_or_after = [&](std::int64_t k) { // b_k <= the right-limit position
                const int s = position_sign(k);
                return s > 0 || (s == 0 && sg[a] >= 0);
            };
            std::int64_t L = -1, H = std::int64_t(n[a]) + 1; // at_or_after(L) holds, at_or_after(H) not
            while (H - L > 1) {
                const std::int64_t m = L + (H - L) / 2;
                if (at_or_after(m)) L = m; else H = m;
            }
            c[std::size_t(a)] = std::uint32_t(L < 0 ? 0 : (L >= std::int64_t(n[a]) ? n[a] - 1 : L));
        }

        // Step 3: the walk. next[a] is the index of the next plane crossed on a moving axis.
        std::int64_t next[3];
        for (int a = 0; a < 3; ++a) next[a] = std::int64_t(c[std::size_t(a)]) + (sg[a] > 0 ? 1 : 0);
        GridCell<T> cell;
        cell.t_enter = start_at_entry ? detail::grid_crossing_value<T>(eb, o[ea], d[ea]) : ray.t_min;
        const std::uint64_t cap = std::uint64_t(n[0]) + n[1] + n[2] + 1;
        for (std::uint64_t count = 0; count < cap; ++count) {
            // The first next crossing among the moving axes; all axes tied with it step together.
            int best = -1;
            unsigned tied = 0;
            for (int a = 0; a < 3; ++a) {
                if (sg[a] == 0) continue;
                const int s = best < 0 ? 1 : compare_crossings(plane(best, next[best]), best, plane(a, next[a]), a);
                if (s > 0) {
                    best = a;
                    tied = 1u << a;
                } else if (s == 0) {
                    tied |= 1u << a;
                }
            }
            bool stop = false; // the box is left at this crossing (a tied axis reaches its boundary)
            for (int a = 0; a < 3; ++a)
                if ((tied >> a) & 1u) stop = stop || next[a] == (sg[a] > 0 ? std::int64_t(n[a]) : 0);
            const double bb = plane(best, next[best]);
            T t_exit = detail::grid_crossing_value<T>(bb, o[best], d[best]);
            const T tmax = ray.t_max; // re-read: the callback may have lowered it
            if (tmax <= big) {
                if (!stop && compare_with_value(bb, best, double(tmax)) >= 0) stop = true;
                if (stop && tmax < t_exit) t_exit = tmax;
            }
            if (t_exit < cell.t_enter) t_exit = cell.t_enter;
            cell.index = c;
            cell.t_exit = t_exit;
            if (f(static_cast<const GridCell<T>&>(cell)) || stop) return;
            // The callback may have lowered t_max (closest hit): do not enter a cell beyond it.
            const T lowered = ray.t_max;
            if (lowered < tmax && compare_with_value(bb, best, double(lowered)) >= 0) return;
            for (int a = 0; a < 3; ++a) {
                if (!((tied >> a) & 1u)) continue;
                c[std::size_t(a)] = std::uint32_t(std::int64_t(c[std::size_t(a)]) + sg[a]);
                next[a] += sg[a];
            }
            cell.t_enter = t_exit;
        }
    }
};

inline constexpr Exact exact{};

} // namespace rayproof::grid_traversal
