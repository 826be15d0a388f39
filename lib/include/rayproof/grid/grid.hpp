// rayproof/grid/grid.hpp — the regular grid: cell contents in compressed rows, and its build.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rayproof/box/box.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/grid/geometry.hpp"

namespace rayproof {

/// A grid over primitive bounding boxes. Cell with linear index i (cell_linear_index) holds the
/// primitives items[cell_begin[i] .. cell_begin[i+1]) in increasing primitive order (CSR;
/// cell_begin has cell_count(geometry) + 1 entries). A primitive is stored in every cell its
/// closed box overlaps, so it can be offered several times along one ray (may_repeat).
template <class T>
struct Grid {
    GridGeometry<T> geometry;
    std::vector<std::uint32_t> cell_begin;
    std::vector<std::uint32_t> items;
    static constexpr bool may_repeat = true;
    using Visit = GridCell<T>;
};

/// The grid resolution factor λ of the usual rule, cells per axis n_a ≈ λ·N^(1/3) scaled by the
/// box aspect (Cleary & Wyvill, "Analysis of an algorithm for fast ray tracing using uniform space
/// subdivision", The Visual Computer 4, 1988: the cost balance of cell steps against primitive
/// tests gives a constant number of primitives per cell, i.e. n ∝ N^(1/3) per axis). λ = 2 gives
/// 8 cells per primitive on a cube (pbrt-v1's GridAccel uses 3 along the longest axis, up to 27);
/// the lower value halves the CSR memory on big meshes. A default, not tuned by this library:
/// the benchmark may sweep it.
inline constexpr double grid_default_lambda = 2.0;

struct GridBuildOptions {
    double lambda = grid_default_lambda;       ///< resolution factor λ (NaN or <= 0: one cell)
    std::uint32_t max_cells_per_axis = 1024;   ///< per-axis cap
    std::uint64_t max_cells = std::uint64_t(1) << 24; ///< cap on n_x·n_y·n_z (uniform scale-down)
};

/// The resolution of the usual rule: n_a = round(λ·N^(1/3)·e_a/e_max) clamped to
/// [1, max_cells_per_axis] (e_a the extent of the box on axis a, e_max the largest; pbrt-v1's form
/// of the rule, robust for flat scenes), then scaled down uniformly while n_x·n_y·n_z > max_cells.
/// N = 0 or an empty box gives {1, 1, 1}.
template <class T>
inline std::array<std::uint32_t, 3> grid_resolution(const Box<T>& bounds, std::size_t primitive_count,
                                                    const GridBuildOptions& opt = {})
{
    std::array<std::uint32_t, 3> res{1, 1, 1};
    if (primitive_count == 0 || is_empty(bounds)) return res;
    double e[3], emax = 0;
    for (int a = 0; a < 3; ++a) {
        e[a] = 0.5 * double(bounds.hi[a]) - 0.5 * double(bounds.lo[a]); // half extents: no overflow
        emax = std::max(emax, e[a]);
    }
    const double cap = std::max(1.0, double(opt.max_cells_per_axis));
    const double base = opt.lambda * std::cbrt(double(primitive_count));
    for (int a = 0; a < 3; ++a) {
        const double x = emax > 0 ? std::round(base * (e[a] / emax)) : 1.0;
        res[std::size_t(a)] = x >= 1 ? std::uint32_t(std::min(x, cap)) : 1u; // NaN -> 1
    }
    const double limit = std::max(1.0, double(opt.max_cells));
    for (;;) {
        const double cells = double(res[0]) * res[1] * res[2];
        if (cells <= limit) break;
        const double s = std::cbrt(limit / cells);
        bool changed = false;
        for (auto& r : res) {
            const std::uint32_t nr = std::max<std::uint32_t>(1, std::uint32_t(std::floor(double(r) * s)));
            changed = changed || nr != r;
            r = nr;
        }
        if (!changed) --*std::max_element(res.begin(), res.end()); // progress despite rounding of s
    }
    return res;
}

namespace detail {

/// The cells [k_lo, k_hi] of one axis whose closed slab [b_k, b_{k+1}] meets [lo, hi] (exact T
/// comparisons with the stored planes); k_lo > k_hi when none.
template <class T>
inline void grid_overlap_range(const std::vector<T>& p, T lo, T hi, std::int64_t& k_lo, std::int64_t& k_hi)
{
    // smallest k with b_{k+1} >= lo; largest k with b_k <= hi
    k_lo = std::lower_bound(p.begin() + 1, p.end(), lo) - (p.begin() + 1);
    k_hi = (std::upper_bound(p.begin(), p.end() - 1, hi) - p.begin()) - 1;
}

template <class T>
inline bool grid_box_usable(const Box<T>& b) noexcept
{
    using detail::is_finite;
    return !is_empty(b) && is_finite(b.lo.x) && is_finite(b.lo.y) && is_finite(b.lo.z) && is_finite(b.hi.x) &&
           is_finite(b.hi.y) && is_finite(b.hi.z);
}

} // namespace detail

/// Fills a grid with the given geometry: primitive i goes into every cell whose closed region
/// meets its closed box (exact comparisons of the box bounds with the stored planes; a box that
/// touches a plane goes into the cells on both sides). Conservative: every point of box i inside
/// the grid lies in a cell that lists i. Boxes that are empty (lo > hi, NaN) or not finite, and the
/// parts of boxes outside the grid, are not stored. An invalid geometry gives a grid without cells
/// (traversal visits nothing). Throws std::length_error when the item count exceeds 2^32 - 1.
template <class T>
inline Grid<T> build_grid(const std::vector<Box<T>>& boxes, const GridGeometry<T>& geometry)
{
    Grid<T> grid;
    grid.geometry = geometry;
    if (!is_valid(geometry)) {
        grid.cell_begin.assign(1, 0u);
        return grid;
    }
    const std::size_t cells = cell_count(geometry);
    std::vector<std::uint64_t> count(cells + 1, 0);
    auto for_cells = [&](const Box<T>& b, auto&& visit) {
        std::int64_t lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            detail::grid_overlap_range(geometry.planes[std::size_t(a)], b.lo[a], b.hi[a], lo[a], hi[a]);
            if (lo[a] > hi[a]) return;
        }
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
            for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
                for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
                    visit(cell_linear_index(geometry, {std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)}));
    };
    // Pass 1: counts per cell.
    for (const Box<T>& b : boxes)
        if (detail::grid_box_usable(b)) for_cells(b, [&](std::size_t i) { ++count[i + 1]; });
    for (std::size_t i = 0; i < cells; ++i) count[i + 1] += count[i];
    if (count[cells] > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("rayproof::build_grid: more than 2^32 - 1 cell entries");
    grid.cell_begin.resize(cells + 1);
    for (std::size_t i = 0; i <= cells; ++i) grid.cell_begin[i] = std::uint32_t(count[i]);
    // Pass 2: fill in primitive order.
    grid.items.resize(std::size_t(count[cells]));
    for (std::size_t i = 0; i < boxes.size(); ++i)
        if (detail::grid_box_usable(boxes[i]))
            for_cells(boxes[i], [&](std::size_t c) { grid.items[std::size_t(count[c]++)] = std::uint32_t(i); });
    return grid;
}

/// Builds a uniform grid over the primitive boxes: bounds = the union of the usable boxes (an axis
/// of zero extent widened to [next_down(lo), next_up(hi)]), resolution by grid_resolution (the
/// λ·N^(1/3) rule; an axis whose extent holds too few representable planes gets fewer cells), planes by
/// make_uniform_geometry, contents by build_grid(boxes, geometry). Every usable box lies inside the
/// bounds, so the grid is conservative for all of them; unusable boxes (empty, NaN, infinite) are
/// never offered. No usable box: a grid without cells. Primitive indices are uint32.
template <class T>
inline Grid<T> build_grid(const std::vector<Box<T>>& boxes, const GridBuildOptions& opt = {})
{
    Box<T> bounds;
    std::size_t usable = 0;
    for (const Box<T>& b : boxes) {
        if (!detail::grid_box_usable(b)) continue;
        ++usable;
        for (int a = 0; a < 3; ++a) {
            bounds.lo[a] = std::min(bounds.lo[a], b.lo[a]);
            bounds.hi[a] = std::max(bounds.hi[a], b.hi[a]);
        }
    }
    if (usable == 0) return build_grid(boxes, GridGeometry<T>{});
    for (int a = 0; a < 3; ++a)
        if (!(bounds.lo[a] < bounds.hi[a])) {
            bounds.lo[a] = detail::next_down(bounds.lo[a]);
            bounds.hi[a] = detail::next_up(bounds.hi[a]);
        }
    std::array<std::uint32_t, 3> res = grid_resolution(bounds, usable, opt);
    GridGeometry<T> g = make_uniform_geometry(bounds, res);
    for (int tries = 0; tries < 64 && !is_valid(g); ++tries) {
        for (int a = 0; a < 3; ++a) {
            const std::vector<T>& p = g.planes[std::size_t(a)];
            bool ok = p.size() >= 2;
            for (std::size_t k = 1; ok && k < p.size(); ++k) ok = p[k - 1] < p[k];
            if (!ok) res[std::size_t(a)] = std::max<std::uint32_t>(1, res[std::size_t(a)] / 2);
        }
        g = make_uniform_geometry(bounds, res);
    }
    return build_grid(boxes, g);
}

/// Bytes held by the grid's arrays (planes, offsets, items), excluding the struct itself.
template <class T>
inline std::size_t memory_bytes(const Grid<T>& g) noexcept
{
    std::size_t b = (g.cell_begin.capacity() + g.items.capacity()) * sizeof(std::uint32_t);
    for (const auto& p : g.geometry.planes) b += p.capacity() * sizeof(T);
    return b;
}

} // namespace rayproof
