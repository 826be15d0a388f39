// rayproof/grid/traverse.hpp — the grid traversals behind one entry point, and the grid's side of
// the traversal protocol (accel/query.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>

#include "rayproof/grid/amanatides_woo.hpp"
#include "rayproof/grid/exact.hpp"
#include "rayproof/grid/exit_face.hpp"
#include "rayproof/grid/geometry.hpp"
#include "rayproof/grid/grid.hpp"
#include "rayproof/grid/trial_plane.hpp"
#include "rayproof/ray.hpp"

namespace rayproof {

namespace grid_traversal {
/// The shipped default: the exact cell sequence.
using Default = Exact;
} // namespace grid_traversal

/// Calls f(const GridCell<T>&) -> bool for the cells the ray passes through, in order, by the
/// given traversal (grid_traversal::amanatides_woo, exit_face, trial_plane, exact); f returning
/// true stops the walk. Contract: that of the method — exact: exactly the normative cell sequence
/// (docs/acceleration.md); the others: no guarantee (measured), but always terminating after at
/// most n_x + n_y + n_z + 1 cells with every index in range. Invalid ray or geometry: no call.
/// ray.t_max is re-read after every call of f, so f may lower it through an alias of `ray`; no
/// cell starting at or beyond the lowered value is entered.
template <class T, class Method = grid_traversal::Default, class F>
inline void for_each_cell(const GridGeometry<T>& geometry, const Ray<T>& ray, Method, F&& f)
{
    Method::walk(geometry, ray, std::forward<F>(f));
}

namespace detail {

// Visit the cells of `method`, offering each cell's primitives in stored order; stops when the
// leaf says so. A grid whose offset array does not match its geometry offers nothing; offsets
// beyond the item array are clamped (never read out of bounds).
template <class T, class Method, class Leaf, class Visitor>
inline void grid_traverse(const Grid<T>& grid, Ray<T>& ray, Method, Leaf& leaf, Visitor& visitor)
{
    const std::size_t cells = cell_count(grid.geometry);
    if (grid.cell_begin.size() != cells + 1) return;
    const std::size_t n_items = grid.items.size();
    Method::walk(grid.geometry, static_cast<const Ray<T>&>(ray), [&](const GridCell<T>& c) -> bool {
        visitor(c);
        const std::size_t i = cell_linear_index(grid.geometry, c.index);
        std::size_t b = grid.cell_begin[i], e = grid.cell_begin[i + 1];
        if (e > n_items) e = n_items;
        for (; b < e; ++b)
            if (leaf(grid.items[b], ray)) return true;
        return false;
    });
}

} // namespace detail

/// The traversal protocol (accel/query.hpp) for a grid, by the exact traversal: offers the
/// primitives of every cell of the normative cell sequence of (ray.t_min, ray.t_max], the visitor
/// seeing each GridCell before its primitives. Conservative: a primitive whose stored box the exact
/// segment meets lies in the closed cell around some point of the segment, and every point of the
/// segment lies in the closure of a visited cell (the right-limit cells cover [t0, t1), and the
/// last one's closure contains p(t1)). Closest-hit early exit: ray.t_max (lowered by the leaf) is
/// re-read before every step and the walk ends at the first crossing >= t_max, exactly compared
/// (a primitive touching p(t_max) is in the closure of the cell being left). Invalid ray: nothing.
template <class T, class Leaf, class Visitor>
inline void traverse(const Grid<T>& grid, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor)
{
    detail::grid_traverse(grid, ray, grid_traversal::Default{}, leaf, visitor);
}

/// A grid traversed by a chosen method (with_traversal): the same protocol with that method's
/// cell walk. With a floating-point method the structure is no longer guaranteed conservative (the
/// conformance suite measures it).
template <class T, class Method>
struct GridWithTraversal {
    const Grid<T>* grid;
    static constexpr bool may_repeat = true;
    using Visit = GridCell<T>;
};

template <class T, class Method>
constexpr GridWithTraversal<T, Method> with_traversal(const Grid<T>& grid, Method) noexcept
{
    return {&grid};
}

template <class T, class Method, class Leaf, class Visitor>
inline void traverse(const GridWithTraversal<T, Method>& g, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor)
{
    detail::grid_traverse(*g.grid, ray, Method{}, leaf, visitor);
}

} // namespace rayproof
