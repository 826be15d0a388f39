// rayproof/grid/geometry.hpp — the planes of a regular (or rectilinear) grid and its cells.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "rayproof/box/box.hpp"
#include "rayproof/detail/float_bounds.hpp"

namespace rayproof {

/// The cell planes of a grid. planes[a] holds n_a + 1 strictly increasing values with
/// planes[a].front() == bounds.lo[a] and planes[a].back() == bounds.hi[a]; cell k on axis a is the
/// closed slab [planes[a][k], planes[a][k+1]]. The stored T values ARE the grid: every traversal
/// and the oracle use exactly these numbers (no implicit lo + k·width). Non-uniform spacing is
/// allowed (a rectilinear grid); see is_valid for the full set of requirements.
template <class T>
struct GridGeometry {
    static_assert(std::numeric_limits<T>::is_iec559, "rayproof needs IEEE 754 scalars");
    Box<T> bounds;
    std::array<std::vector<T>, 3> planes;
};

/// One cell along a ray, as reported by every grid traversal: the cell's index per axis (each
/// index[a] < n_a, always) and the ray-parameter interval [t_enter, t_exit] spent in it.
/// t_enter/t_exit are rounded values; their accuracy depends on the traversal (see each method:
/// grid_traversal::Exact gives values within a few ulps of the exact crossing parameters).
template <class T>
struct GridCell {
    std::array<std::uint32_t, 3> index{};
    T t_enter = T(0);
    T t_exit = T(0);
};

/// Number of cells of axis a (0 for a geometry whose planes[a] has fewer than two values).
template <class T>
inline std::uint32_t cells_on_axis(const GridGeometry<T>& g, int a) noexcept
{
    const std::size_t m = g.planes[static_cast<std::size_t>(a)].size();
    return m < 2 ? 0u : static_cast<std::uint32_t>(m - 1);
}

/// Total number of cells n_x·n_y·n_z (0 when an axis has no cell).
template <class T>
inline std::size_t cell_count(const GridGeometry<T>& g) noexcept
{
    return std::size_t(cells_on_axis(g, 0)) * cells_on_axis(g, 1) * cells_on_axis(g, 2);
}

/// Linear index of a cell: x + n_x·(y + n_y·z) (x fastest), the order of Grid::cell_begin.
template <class T>
inline std::size_t cell_linear_index(const GridGeometry<T>& g, const std::array<std::uint32_t, 3>& c) noexcept
{
    return std::size_t(c[0]) + std::size_t(cells_on_axis(g, 0)) * (std::size_t(c[1]) + std::size_t(cells_on_axis(g, 1)) * c[2]);
}

/// True when the geometry describes a grid every traversal accepts: bounds finite with
/// lo < hi on every axis; on every axis at least one cell and fewer than 2^31 planes; all plane
/// values finite and strictly increasing; planes[a].front() == bounds.lo[a] and
/// planes[a].back() == bounds.hi[a]. Cost O(n_x + n_y + n_z). Traversals of an invalid geometry
/// visit nothing.
template <class T>
inline bool is_valid(const GridGeometry<T>& g) noexcept
{
    using detail::is_finite;
    for (int a = 0; a < 3; ++a) {
        const std::vector<T>& p = g.planes[static_cast<std::size_t>(a)];
        const T lo = g.bounds.lo[a], hi = g.bounds.hi[a];
        if (!(is_finite(lo) && is_finite(hi) && lo < hi)) return false;
        if (p.size() < 2 || p.size() >= (std::size_t(1) << 31)) return false;
        if (!(p.front() == lo && p.back() == hi)) return false;
        for (std::size_t k = 1; k < p.size(); ++k)
            if (!(p[k - 1] < p[k])) return false; // NaN fails too; finite because lo, hi are
    }
    return true;
}

/// A uniform grid over `box` with res[a] cells on axis a: plane k of axis a is
/// lo + (hi - lo)·k/n evaluated in double and rounded to the nearest T (lo·(n-k)/n + hi·k/n when
/// hi - lo overflows), the ends set to lo and hi exactly, and then forced strictly increasing
/// (a plane not above its predecessor is replaced by the next T up; a plane not below its successor,
/// walking back from hi, by the next T down). If [lo, hi] holds fewer than n + 1 values of T, or
/// the box is empty or not finite, or a resolution is 0, the result is not is_valid (a traversal of
/// it visits nothing). Cell widths differ from (hi - lo)/n by the rounding of the planes (half an
/// ulp of the plane values).
template <class T>
inline GridGeometry<T> make_uniform_geometry(const Box<T>& box, const std::array<std::uint32_t, 3>& res)
{
    GridGeometry<T> g;
    g.bounds = box;
    for (int a = 0; a < 3; ++a) {
        const T lo = box.lo[a], hi = box.hi[a];
        const std::uint32_t n = res[static_cast<std::size_t>(a)];
        if (n == 0 || !(detail::is_finite(lo) && detail::is_finite(hi) && lo < hi)) {
            g.planes = {};
            return g;
        }
        std::vector<T>& p = g.planes[static_cast<std::size_t>(a)];
        p.resize(std::size_t(n) + 1);
        const double dlo = double(lo), dhi = double(hi), width = dhi - dlo, dn = double(n);
        const bool overflow = !detail::is_finite(width);
        p[0] = lo;
        p[n] = hi;
        for (std::uint32_t k = 1; k < n; ++k) {
            const double f = double(k) / dn;
            const double v = overflow ? dlo * (double(n - k) / dn) + dhi * f : dlo + width * f;
            p[k] = static_cast<T>(v);
        }
        for (std::uint32_t k = 1; k < n; ++k)
            if (!(p[k] > p[k - 1])) p[k] = detail::next_up(p[k - 1]);
        for (std::uint32_t k = n; k-- > 1;)
            if (!(p[k] < p[k + 1])) p[k] = detail::next_down(p[k + 1]);
    }
    return g;
}

} // namespace rayproof
