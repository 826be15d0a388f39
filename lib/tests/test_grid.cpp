// lib/tests/test_grid.cpp — the regular grid: geometry, build, the four cell walks (hand-worked
// sequences, the exact walk against a brute-force reference, safety of all walks), and the
// traversal protocol against brute force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/accel/query.hpp>
#include <rayproof/grid/traverse.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "test_grid_support.hpp"
#include "test_support.hpp"

using rayproof::Box;
using rayproof::Grid;
using rayproof::GridCell;
using rayproof::GridGeometry;
using rayproof::Ray;
using rayproof::Vec3;
using rayproof_test::Cell;
using rayproof_test::reference_cells;
using rayproof_test::Rng;
using rayproof_test::test_seed;
namespace gt = rayproof::grid_traversal;

namespace {

template <class T>
Vec3<T> V(double x, double y, double z)
{
    return Vec3<T>(T(x), T(y), T(z));
}

template <class T>
Ray<T> R(Vec3<T> o, Vec3<T> d, T t_min = T(0), T t_max = std::numeric_limits<T>::infinity())
{
    return Ray<T>{o, d, t_min, t_max};
}

template <class T>
GridGeometry<T> cube_grid(double lo, double hi, std::uint32_t n)
{
    return rayproof::make_uniform_geometry(Box<T>{V<T>(lo, lo, lo), V<T>(hi, hi, hi)}, {n, n, n});
}

template <class T, class M>
std::vector<GridCell<T>> walk(const GridGeometry<T>& g, const Ray<T>& r, M m)
{
    std::vector<GridCell<T>> out;
    rayproof::for_each_cell(g, r, m, [&](const GridCell<T>& c) {
        out.push_back(c);
        return false;
    });
    return out;
}

template <class T, class M>
std::vector<Cell> cells(const GridGeometry<T>& g, const Ray<T>& r, M m)
{
    std::vector<Cell> out;
    for (const auto& c : walk(g, r, m)) out.push_back(c.index);
    return out;
}

// Safety properties every walk guarantees: indices in range, at most n_x + n_y + n_z + 1 cells,
// reported intervals finite, non-decreasing and contiguous.
template <class T, class M>
void check_safe(const GridGeometry<T>& g, const Ray<T>& r, M m)
{
    const auto w = walk(g, r, m);
    CAPTURE(M::name);
    const std::size_t cap = std::size_t(rayproof::cells_on_axis(g, 0)) + rayproof::cells_on_axis(g, 1) +
                            rayproof::cells_on_axis(g, 2) + 1;
    REQUIRE(w.size() <= cap);
    for (std::size_t i = 0; i < w.size(); ++i) {
        for (int a = 0; a < 3; ++a) REQUIRE(w[i].index[std::size_t(a)] < rayproof::cells_on_axis(g, a));
        REQUIRE(std::abs(w[i].t_enter) <= std::numeric_limits<T>::max());
        REQUIRE(w[i].t_enter <= w[i].t_exit);
        if (i > 0) REQUIRE(w[i].t_enter == w[i - 1].t_exit);
    }
}

template <class F>
void for_each_walk(F&& f)
{
    f(gt::exact);
    f(gt::amanatides_woo);
    f(gt::exit_face);
    f(gt::trial_plane);
}

std::vector<Cell> seq(std::initializer_list<Cell> l) { return std::vector<Cell>(l); }

} // namespace

// ---- geometry -------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("grid geometry: uniform planes are exact at the ends and strictly increasing", "", float, double)
{
    using T = TestType;
    const auto g = rayproof::make_uniform_geometry(Box<T>{V<T>(-1, 0, 0.1), V<T>(3, 1e-3, 0.7)}, {7, 1, 1000});
    REQUIRE(rayproof::is_valid(g));
    for (int a = 0; a < 3; ++a) {
        const auto& p = g.planes[std::size_t(a)];
        REQUIRE(p.front() == g.bounds.lo[a]);
        REQUIRE(p.back() == g.bounds.hi[a]);
        for (std::size_t k = 1; k < p.size(); ++k) REQUIRE(p[k - 1] < p[k]);
    }
    REQUIRE(rayproof::cell_count(g) == 7000u);
    REQUIRE(g.planes[0][2] == T(-1 + 4.0 * 2 / 7));
}

TEMPLATE_TEST_CASE("grid geometry: too few representable planes or a bad box is invalid", "", float, double)
{
    using T = TestType;
    const T one = T(1), up = rayproof::detail::next_up(one);
    REQUIRE_FALSE(rayproof::is_valid(rayproof::make_uniform_geometry(Box<T>{V<T>(0, 0, 1), Vec3<T>(1, 1, up)}, {1, 1, 3})));
    REQUIRE(rayproof::is_valid(rayproof::make_uniform_geometry(Box<T>{V<T>(0, 0, 1), Vec3<T>(1, 1, up)}, {1, 1, 1})));
    REQUIRE_FALSE(rayproof::is_valid(rayproof::make_uniform_geometry(Box<T>{V<T>(0, 0, 0), V<T>(1, 1, 1)}, {1, 0, 1})));
    REQUIRE_FALSE(rayproof::is_valid(rayproof::make_uniform_geometry(Box<T>{V<T>(0, 0, 0), V<T>(1, 0, 1)}, {1, 1, 1})));
    const T inf = std::numeric_limits<T>::infinity();
    REQUIRE_FALSE(rayproof::is_valid(rayproof::make_uniform_geometry(Box<T>{V<T>(0, 0, 0), Vec3<T>(1, 1, inf)}, {1, 1, 1})));
    // Full range of T: hi - lo overflows, the planes are still exact and increasing.
    const T big = std::numeric_limits<T>::max();
    const auto g = rayproof::make_uniform_geometry(Box<T>{Vec3<T>(-big), Vec3<T>(big)}, {4, 4, 4});
    REQUIRE(rayproof::is_valid(g));
    REQUIRE(g.planes[0][2] == T(0));
}

TEMPLATE_TEST_CASE("grid geometry: invalid planes make every walk visit nothing", "", float, double)
{
    using T = TestType;
    auto g = cube_grid<T>(0, 4, 4);
    const Ray<T> r = R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0));
    for_each_walk([&](auto m) { REQUIRE(walk(g, r, m).size() == 4u); });
    auto bad = g;
    std::swap(bad.planes[1][1], bad.planes[1][2]); // not increasing
    auto nan = g;
    nan.planes[2][2] = std::numeric_limits<T>::quiet_NaN();
    auto mismatch = g;
    mismatch.bounds.hi.x = T(5); // planes[0].back() != bounds.hi.x
    auto empty = g;
    empty.planes[0].clear();
    for (const auto* gg : {&bad, &nan, &mismatch, &empty}) {
        REQUIRE_FALSE(rayproof::is_valid(*gg));
        for_each_walk([&](auto m) { REQUIRE(walk(*gg, r, m).empty()); });
    }
}

TEST_CASE("grid resolution: the lambda rule, aspect scaling and the caps", "")
{
    using rayproof::grid_resolution;
    const Box<double> cube{Vec3<double>(0), Vec3<double>(1)};
    const auto r = grid_resolution(cube, 1000, {});
    REQUIRE(r == std::array<std::uint32_t, 3>{20, 20, 20}); // 2·1000^(1/3)
    const Box<double> flat{Vec3<double>(0, 0, 0), Vec3<double>(4, 2, 0)};
    REQUIRE(grid_resolution(flat, 1000, {}) == std::array<std::uint32_t, 3>{20, 10, 1});
    rayproof::GridBuildOptions o;
    o.max_cells_per_axis = 8;
    REQUIRE(grid_resolution(cube, 1000, o) == std::array<std::uint32_t, 3>{8, 8, 8});
    o = {};
    o.max_cells = 1000;
    const auto c = grid_resolution(cube, 1000000, o);
    REQUIRE(std::uint64_t(c[0]) * c[1] * c[2] <= 1000u);
    REQUIRE(c[0] >= 9);
    o = {};
    o.lambda = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(grid_resolution(cube, 1000, o) == std::array<std::uint32_t, 3>{1, 1, 1});
    REQUIRE(grid_resolution(cube, 0, {}) == std::array<std::uint32_t, 3>{1, 1, 1});
}

// ---- build ----------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("grid build: each box is in exactly the cells its closed box overlaps", "", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 501);
    for (int round = 0; round < 20; ++round) {
        CAPTURE(round);
        std::vector<Box<T>> boxes;
        const int n = rng.integer(1, 60);
        for (int i = 0; i < n; ++i) {
            Box<T> b;
            for (int a = 0; a < 3; ++a) {
                // Coordinates on a lattice of quarters so that boxes often touch planes exactly.
                const double x = std::floor(rng.uniform(-8, 8)) / 4, w = std::floor(rng.uniform(0, 8)) / 4;
                b.lo[a] = T(x);
                b.hi[a] = T(x + w);
            }
            boxes.push_back(b);
        }
        boxes.push_back(Box<T>{}); // empty: stored nowhere
        rayproof::GridBuildOptions opt;
        opt.lambda = rng.uniform(0.5, 3);
        const Grid<T> grid = round % 2 == 0 ? rayproof::build_grid(boxes, opt)
                                            : rayproof::build_grid(boxes, cube_grid<T>(-1.5, 1.5, 6));
        const auto& g = grid.geometry;
        REQUIRE(rayproof::is_valid(g));
        REQUIRE(grid.cell_begin.size() == rayproof::cell_count(g) + 1);
        for (std::uint32_t z = 0; z < rayproof::cells_on_axis(g, 2); ++z)
            for (std::uint32_t y = 0; y < rayproof::cells_on_axis(g, 1); ++y)
                for (std::uint32_t x = 0; x < rayproof::cells_on_axis(g, 0); ++x) {
                    const std::array<std::uint32_t, 3> c{x, y, z};
                    const std::size_t li = rayproof::cell_linear_index(g, c);
                    std::vector<std::uint32_t> expect;
                    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
                        bool meets = !rayproof::is_empty(boxes[i]);
                        for (int a = 0; a < 3; ++a) {
                            const auto& p = g.planes[std::size_t(a)];
                            meets = meets && p[c[std::size_t(a)]] <= boxes[i].hi[a] && boxes[i].lo[a] <= p[c[std::size_t(a)] + 1];
                        }
                        if (meets) expect.push_back(i);
                    }
                    const std::vector<std::uint32_t> got(grid.items.begin() + grid.cell_begin[li],
                                                         grid.items.begin() + grid.cell_begin[li + 1]);
                    REQUIRE(got == expect);
                }
    }
}

TEMPLATE_TEST_CASE("grid build: no usable box gives a grid that offers nothing", "", float, double)
{
    using T = TestType;
    const T inf = std::numeric_limits<T>::infinity();
    const std::vector<Box<T>> boxes{Box<T>{}, Box<T>{V<T>(0, 0, 0), Vec3<T>(1, 1, inf)}};
    const Grid<T> grid = rayproof::build_grid(boxes);
    int offered = 0;
    Ray<T> r = R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0));
    traverse(grid, r, [&](std::uint32_t, Ray<T>&) { return ++offered, false; }, rayproof::NoVisitor{});
    REQUIRE(offered == 0);
}

TEMPLATE_TEST_CASE("grid build: a flat set of boxes gets a padded axis with one cell", "", float, double)
{
    using T = TestType;
    std::vector<Box<T>> boxes;
    for (int i = 0; i < 100; ++i) boxes.push_back(Box<T>{V<T>(i, 0, 2), V<T>(i + 1, 1, 2)});
    const Grid<T> grid = rayproof::build_grid(boxes);
    REQUIRE(rayproof::is_valid(grid.geometry));
    REQUIRE(rayproof::cells_on_axis(grid.geometry, 2) == 1u);
    REQUIRE(grid.geometry.bounds.lo.z < T(2));
    REQUIRE(grid.geometry.bounds.hi.z > T(2));
}

// ---- hand-worked sequences (the normative convention, literal inputs) -----------------------

TEMPLATE_TEST_CASE("grid exact: hand-worked sequences", "", float, double)
{
    using T = TestType;
    const auto g = cube_grid<T>(0, 2, 2); // planes 0, 1, 2 on every axis
    const T inf = std::numeric_limits<T>::infinity();
    auto ex = [&](const Ray<T>& r) { return cells(g, r, gt::exact); };
    // Diagonal through the edge x = y = 1 (entering at the edge x = y = 0): a diagonal move.
    REQUIRE(ex(R(V<T>(-1, -1, 0.5), V<T>(1, 1, 0))) == seq({{0, 0, 0}, {1, 1, 0}}));
    // Through the centre corner (1, 1, 1), moving diagonally, and back with negative directions.
    REQUIRE(ex(R(V<T>(0.5, 0.5, 0.5), V<T>(1, 1, 1))) == seq({{0, 0, 0}, {1, 1, 1}}));
    REQUIRE(ex(R(V<T>(1.5, 1.5, 1.5), V<T>(-1, -1, -1))) == seq({{1, 1, 1}, {0, 0, 0}}));
    REQUIRE(ex(R(V<T>(1.5, 0.5, 1.5), V<T>(-1, 1, -2))) == seq({{1, 0, 1}, {1, 0, 0}, {0, 1, 0}}));
    // Along the plane y = 1 (d_y = +0 and -0): the cell above the plane.
    REQUIRE(ex(R(V<T>(0.5, 1, 0.5), V<T>(1, 0, 0))) == seq({{0, 1, 0}, {1, 1, 0}}));
    REQUIRE(ex(R(V<T>(0.5, 1, 0.5), V<T>(1, -0.0, 0))) == seq({{0, 1, 0}, {1, 1, 0}}));
    // Along the top face y = 2: cell n - 1.
    REQUIRE(ex(R(V<T>(0.5, 2, 0.5), V<T>(1, 0, 0))) == seq({{0, 1, 0}, {1, 1, 0}}));
    // Origin on the boundary x = 1: d > 0 -> cell 1, d < 0 -> cell 0, d = ±0 -> cell 1.
    REQUIRE(ex(R(V<T>(1, 0.5, 0.5), V<T>(1, 0, 0))) == seq({{1, 0, 0}}));
    REQUIRE(ex(R(V<T>(1, 0.5, 0.5), V<T>(-1, 0, 0))) == seq({{0, 0, 0}}));
    REQUIRE(ex(R(V<T>(1, 0.5, 0.5), V<T>(0, 1, 0))) == seq({{1, 0, 0}, {1, 1, 0}}));
    REQUIRE(ex(R(V<T>(1, 0.5, 0.5), V<T>(-0.0, 1, 0))) == seq({{1, 0, 0}, {1, 1, 0}}));
    // Origin on the edge x = z = 1 moving along y.
    REQUIRE(ex(R(V<T>(1, 0.25, 1), V<T>(0, 1, -0.0))) == seq({{1, 0, 1}, {1, 1, 1}}));
    // Starting outside, entering through a face.
    const auto w = walk(g, R(V<T>(-5, 0.5, 0.5), V<T>(1, 0, 0)), gt::exact);
    REQUIRE(w.size() == 2u);
    REQUIRE(w[0].index == Cell{0, 0, 0});
    REQUIRE(w[0].t_enter == T(5));
    REQUIRE(w[0].t_exit == T(6));
    REQUIRE(w[1].t_exit == T(7));
    // Touching the box at one corner only: the single right-limit cell, clamped.
    REQUIRE(ex(R(V<T>(1, -1, -1), V<T>(-1, 1, 1))) == seq({{0, 0, 0}}));
    REQUIRE(ex(R(V<T>(1, 3, 3), V<T>(1, -1, -1))) == seq({{1, 1, 1}}));
    // Grazing along an outer edge: the segment on x = 0, y = 2 stays in the box.
    REQUIRE(ex(R(V<T>(0, 2, -1), V<T>(0, 0, 1))) == seq({{0, 1, 0}, {0, 1, 1}}));
    // Missing the box, just outside an edge.
    REQUIRE(ex(R(V<T>(-1, 2.5, 0.5), V<T>(1, 0.5, 0))).empty());
    // Touching the box along an outer edge at one point: one cell.
    REQUIRE(ex(R(V<T>(-1, 1, 0.5), V<T>(1, 1, 0))) == seq({{0, 1, 0}}));
    // Entering through that edge instead and leaving through the centre edge: diagonal moves.
    REQUIRE(ex(R(V<T>(-1, 3, 0.5), V<T>(1, -1, 0))) == seq({{0, 1, 0}, {1, 0, 0}}));
    REQUIRE(ex(R(V<T>(2.5, 0.5, 0.5), V<T>(1, 0, 0))).empty());
    REQUIRE(ex(R(V<T>(2.5, 0.5, 0.5), V<T>(0, 1, 0))).empty());
    // t_max inside a cell, exactly on a crossing (not entered), and just past it.
    REQUIRE(ex(R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), T(0), T(0.25))) == seq({{0, 0, 0}}));
    REQUIRE(ex(R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), T(0), T(0.5))) == seq({{0, 0, 0}}));
    REQUIRE(ex(R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), T(0), rayproof::detail::next_up(T(0.5)))) ==
            seq({{0, 0, 0}, {1, 0, 0}}));
    // t_min clipping: starting exactly on x = 1 (right limit: cell 1), and t_min = -inf.
    REQUIRE(ex(R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0), T(2))) == seq({{1, 0, 0}}));
    REQUIRE(ex(R(V<T>(1.5, 0.5, 0.5), V<T>(1, 0, 0), -inf)) == seq({{0, 0, 0}, {1, 0, 0}}));
    // t_min exactly at the exit: the single cell of the exit point.
    REQUIRE(ex(R(V<T>(1.5, 0.5, 0.5), V<T>(1, 0, 0), T(0.5))) == seq({{1, 0, 0}}));
    REQUIRE(ex(R(V<T>(1.5, 0.5, 0.5), V<T>(1, 0, 0), rayproof::detail::next_up(T(0.5)))).empty());
    // The entry exactly at t_max: one cell.
    REQUIRE(ex(R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0), T(0), T(1))) == seq({{0, 0, 0}}));
    REQUIRE(ex(R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0), T(0), rayproof::detail::next_down(T(1)))).empty());
    // A non-unit, tiny direction (t measured in its units).
    const auto tiny = walk(g, R(V<T>(0.5, 0.5, 0.5), V<T>(0x1p-20, 0, 0)), gt::exact);
    REQUIRE(tiny.size() == 2u);
    REQUIRE(tiny[0].t_exit == T(0x1p19));
}

TEMPLATE_TEST_CASE("grid exact: non-uniform planes, hand-worked", "", float, double)
{
    using T = TestType;
    GridGeometry<T> g;
    g.bounds = Box<T>{V<T>(0, 0, 0), V<T>(10, 1, 1)};
    g.planes[0] = {T(0), T(1), T(1.5), T(4), T(10)};
    g.planes[1] = {T(0), T(1)};
    g.planes[2] = {T(0), T(0.5), T(1)};
    REQUIRE(rayproof::is_valid(g));
    // From (0, 0, 0) toward (4, 1, 1): crosses x = 1 at t = 0.25, x = 1.5 at 0.375, z = 0.5 at 0.5,
    // and leaves at t = 1 through the corner (4, 1, 1) of cells x = 2.
    REQUIRE(cells(g, R(V<T>(0, 0, 0), V<T>(4, 1, 1)), gt::exact) == seq({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, 1}}));
    // Through x = 1.5 and z = 0.5 at the same t = 0.5: diagonal; leaves through z = 1 at t = 1.
    REQUIRE(cells(g, R(V<T>(0.5, 0.5, 0), V<T>(2, 0, 1)), gt::exact) == seq({{0, 0, 0}, {1, 0, 0}, {2, 0, 1}}));
}

TEMPLATE_TEST_CASE("grid floating-point walks: hand-worked sequences without ties", "", float, double)
{
    using T = TestType;
    const auto g = cube_grid<T>(0, 2, 2);
    auto check = [&](const Ray<T>& r, const std::vector<Cell>& expect) {
        for_each_walk([&](auto m) {
            CAPTURE(m.name);
            REQUIRE(cells(g, r, m) == expect);
        });
    };
    check(R(V<T>(-5, 0.5, 0.5), V<T>(1, 0, 0)), seq({{0, 0, 0}, {1, 0, 0}}));
    check(R(V<T>(0.5, 1, 0.5), V<T>(1, 0, 0)), seq({{0, 1, 0}, {1, 1, 0}}));
    check(R(V<T>(1, 0.5, 0.5), V<T>(-1, 0, 0)), seq({{0, 0, 0}}));
    check(R(V<T>(1, 0.5, 0.5), V<T>(-0.0, 1, 0)), seq({{1, 0, 0}, {1, 1, 0}}));
    check(R(V<T>(1.75, 1.75, 0.5), V<T>(-1, -0.5, 0)), seq({{1, 1, 0}, {0, 1, 0}, {0, 0, 0}}));
    check(R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), T(0), T(0.25)), seq({{0, 0, 0}}));
    check(R(V<T>(2.5, 0.5, 0.5), V<T>(0, 1, 0)), seq({}));
    // Amanatides-Woo steps one axis at a tie (the textbook cascade: the later axis first).
    REQUIRE(cells(g, R(V<T>(0.5, 0.5, 0.5), V<T>(1, 1, 0)), gt::amanatides_woo) == seq({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
}

// ---- the exact walk against the brute-force reference ----------------------------------------

namespace {

// A random grid: uniform (make_uniform_geometry) or with random non-uniform planes; sometimes on
// an integer lattice so that plane intersections are exactly representable.
template <class T>
GridGeometry<T> random_grid(Rng& rng, std::uint32_t max_n, bool lattice)
{
    std::array<std::uint32_t, 3> n{};
    for (auto& x : n) x = std::uint32_t(rng.integer(1, int(max_n)));
    if (lattice) {
        const auto lo = V<T>(-double(n[0]) / 2, -double(n[1] / 2), 0);
        return rayproof::make_uniform_geometry(Box<T>{lo, lo + Vec3<T>(T(n[0]), T(n[1]), T(n[2]))}, n);
    }
    if (rng.coin()) {
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            const double c = rng.uniform(-10, 10), w = std::exp2(rng.uniform(-6, 4));
            b.lo[a] = T(c);
            b.hi[a] = T(c + w);
        }
        return rayproof::make_uniform_geometry(b, n);
    }
    GridGeometry<T> g;
    for (int a = 0; a < 3; ++a) {
        std::vector<T> p;
        double x = rng.uniform(-3, 3);
        for (std::uint32_t k = 0; k <= n[std::size_t(a)]; ++k) {
            p.push_back(T(x));
            x = double(T(x)) + std::exp2(rng.uniform(-8, 0));
        }
        g.planes[std::size_t(a)] = p;
        g.bounds.lo[a] = p.front();
        g.bounds.hi[a] = p.back();
    }
    return g;
}

template <class T>
T pick_coordinate(Rng& rng, const std::vector<T>& planes)
{
    switch (rng.integer(0, 4)) {
    case 0: return planes[rng.below(planes.size())]; // exactly on a plane
    case 1: { // halfway between planes, or beyond the ends
        const std::size_t k = rng.below(planes.size() - 1);
        return T(0.5 * (double(planes[k]) + double(planes[k + 1])));
    }
    case 2: return T(double(planes.front()) - rng.uniform(0, 4));
    default: return T(rng.uniform(double(planes.front()) - 1, double(planes.back()) + 1));
    }
}

template <class T>
Ray<T> random_ray(Rng& rng, const GridGeometry<T>& g)
{
    Ray<T> r;
    for (int a = 0; a < 3; ++a) r.origin[a] = pick_coordinate(rng, g.planes[std::size_t(a)]);
    const int kind = rng.integer(0, 3);
    if (kind == 0) {
        // Aimed at a plane intersection (a corner of some cell) or along planes.
        Vec3<T> target;
        for (int a = 0; a < 3; ++a) target[a] = g.planes[std::size_t(a)][rng.below(g.planes[std::size_t(a)].size())];
        r.direction = target - r.origin; // rounded: exact on lattice grids with small coordinates
        if (rng.coin()) r.origin = target;
    } else if (kind == 1) {
        for (int a = 0; a < 3; ++a) {
            const int s = rng.integer(-3, 3);
            r.direction[a] = s == 0 ? (rng.coin() ? T(0) : T(-0.0)) : T(s);
        }
    } else {
        const Vec3<double> u = rng.unit_vector();
        r.direction = Vec3<T>(T(u.x), T(u.y), T(u.z));
        if (kind == 3) r.direction[rng.integer(0, 2)] = rng.coin() ? T(0) : T(-0.0);
    }
    const T inf = std::numeric_limits<T>::infinity();
    switch (rng.integer(0, 4)) {
    case 0: r.t_min = T(0); r.t_max = inf; break;
    case 1: r.t_min = -inf; r.t_max = inf; break;
    case 2: r.t_min = T(rng.uniform(-2, 2)); r.t_max = r.t_min + T(rng.uniform(0, 3)); break;
    case 3: r.t_min = T(0); r.t_max = T(rng.integer(1, 4)) / T(2); break;
    default: r.t_min = T(rng.integer(-2, 2)); r.t_max = T(rng.uniform(0, 40)); break;
    }
    return r;
}

} // namespace

TEMPLATE_TEST_CASE("grid exact: equals the brute-force reference on random rays and grids", "", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 502);
    std::size_t compared = 0, nonempty = 0;
    for (std::uint32_t max_n : {1u, 2u, 3u, 5u, 9u, 17u, 64u}) {
        const int grids = max_n >= 64 ? 4 : 12, rays = max_n >= 64 ? 40 : 120;
        for (int gi = 0; gi < grids; ++gi) {
            const GridGeometry<T> g = random_grid<T>(rng, max_n, gi % 3 == 0);
            REQUIRE(rayproof::is_valid(g));
            for (int ri = 0; ri < rays; ++ri) {
                const Ray<T> r = random_ray(rng, g);
                CAPTURE(max_n, gi, ri, r.origin.x, r.origin.y, r.origin.z, r.direction.x, r.direction.y,
                        r.direction.z, r.t_min, r.t_max);
                const std::vector<Cell> expect = reference_cells(g, r);
                REQUIRE(cells(g, r, gt::exact) == expect);
                ++compared;
                nonempty += expect.empty() ? 0 : 1;
                for_each_walk([&](auto m) { check_safe(g, r, m); });
            }
        }
    }
    REQUIRE(nonempty > compared / 3); // the generator exercises the walk, not only misses
}

TEMPLATE_TEST_CASE("grid exact: reported parameters are the rounded crossings", "", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 503);
    for (int i = 0; i < 300; ++i) {
        const GridGeometry<T> g = random_grid<T>(rng, 9, false);
        Ray<T> r = random_ray(rng, g);
        const auto w = walk(g, r, gt::exact);
        for (std::size_t k = 0; k + 1 < w.size(); ++k) {
            // The exit of cell k is a crossing of a plane on an axis where the index changed.
            int a = 0;
            while (a < 3 && w[k].index[std::size_t(a)] == w[k + 1].index[std::size_t(a)]) ++a;
            REQUIRE(a < 3);
            const bool up = w[k + 1].index[std::size_t(a)] > w[k].index[std::size_t(a)];
            const double b = g.planes[std::size_t(a)][w[k].index[std::size_t(a)] + (up ? 1 : 0)];
            const double t = (b - double(r.origin[a])) / double(r.direction[a]);
            CAPTURE(i, k, t, w[k].t_exit);
            REQUIRE(std::abs(double(w[k].t_exit) - t) <= 4 * std::numeric_limits<T>::epsilon() * std::abs(t) +
                                                              std::numeric_limits<T>::denorm_min());
            REQUIRE(w[k + 1].t_enter == w[k].t_exit);
        }
    }
}

// ---- safety: NaN, Inf, denormals, huge values ------------------------------------------------

TEMPLATE_TEST_CASE("grid walks: invalid rays visit nothing", "", float, double)
{
    using T = TestType;
    const auto g = cube_grid<T>(0, 4, 4);
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const std::vector<Ray<T>> bad{
        R(V<T>(0.5, 0.5, 0.5), V<T>(0, 0, 0)),
        R(V<T>(0.5, 0.5, 0.5), V<T>(-0.0, 0, -0.0)),
        R(Vec3<T>(nan, 0.5, 0.5), V<T>(1, 0, 0)),
        R(V<T>(0.5, 0.5, 0.5), Vec3<T>(1, nan, 0)),
        R(Vec3<T>(-inf, 0.5, 0.5), V<T>(1, 0, 0)),
        R(V<T>(0.5, 0.5, 0.5), Vec3<T>(inf, 0, 0)),
        R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), nan),
        R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), T(0), nan),
        R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), T(1), T(1)),
        R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), inf, inf),
        R(V<T>(0.5, 0.5, 0.5), V<T>(1, 0, 0), -inf, -inf),
    };
    for (const auto& r : bad) for_each_walk([&](auto m) { REQUIRE(walk(g, r, m).empty()); });
}

TEMPLATE_TEST_CASE("grid walks: denormal, huge and random-bit rays terminate in range", "", float, double)
{
    using T = TestType;
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    const T den = std::numeric_limits<T>::denorm_min(), big = std::numeric_limits<T>::max();
    const auto g = cube_grid<T>(-1, 1, 64);
    const std::vector<Ray<T>> special{
        R(V<T>(0.1, 0.2, 0.3), Vec3<T>(den, 0, 0)),
        R(V<T>(0.1, 0.2, 0.3), Vec3<T>(den, -den, den)),
        R(V<T>(0.1, 0.2, 0.3), Vec3<T>(1, den, -den)),
        R(Vec3<T>(0, 0, -big), Vec3<T>(den, den, 1)),
        R(Vec3<T>(-big, -big, -big), Vec3<T>(big, big, big)),
        R(Vec3<T>(-big, 0, 0), Vec3<T>(1, den, 0), -std::numeric_limits<T>::infinity()),
        R(V<T>(0, 0, 0), Vec3<T>(big, -big, den)),
        R(V<T>(1, 1, 1), Vec3<T>(-den, -den, -den), T(0), big),
    };
    for (const auto& r : special) {
        for_each_walk([&](auto m) { check_safe(g, r, m); });
        REQUIRE(cells(g, r, gt::exact) == reference_cells(g, r));
    }
    Rng rng(test_seed(), 504);
    auto random_scalar = [&]() {
        Bits b = Bits(rng.bits());
        T x;
        std::memcpy(&x, &b, sizeof(T));
        return x;
    };
    for (int i = 0; i < 2000; ++i) {
        Ray<T> r;
        for (int a = 0; a < 3; ++a) {
            r.origin[a] = rng.coin() ? random_scalar() : T(rng.uniform(-2, 2));
            r.direction[a] = rng.coin() ? random_scalar() : T(rng.uniform(-1, 1));
        }
        if (rng.coin()) r.t_min = random_scalar();
        if (rng.coin()) r.t_max = random_scalar();
        CAPTURE(i);
        for_each_walk([&](auto m) { check_safe(g, r, m); });
        if (i % 10 == 0) REQUIRE(cells(g, r, gt::exact) == reference_cells(g, r));
    }
}

TEMPLATE_TEST_CASE("grid walks: a 1024 cubed float grid is walked in range by every method", "", float, double)
{
    using T = TestType;
    const auto g = cube_grid<T>(-1, 1, 1024);
    Rng rng(test_seed(), 505);
    for (int i = 0; i < 20; ++i) {
        const Vec3<double> o = 1.5 * rng.in_cube(), d = rng.unit_vector();
        const Ray<T> r = R(Vec3<T>(T(o.x), T(o.y), T(o.z)), Vec3<T>(T(d.x), T(d.y), T(d.z)));
        for_each_walk([&](auto m) { check_safe(g, r, m); });
        // Where Amanatides-Woo drifts in float, the exact walk still equals the reference.
        if (i < 6) REQUIRE(cells(g, r, gt::exact) == reference_cells(g, r));
    }
}

// ---- the traversal protocol ------------------------------------------------------------------

namespace {

template <class T>
std::vector<Box<T>> sphere_boxes(const std::vector<rayproof::Sphere<T>>& s)
{
    std::vector<Box<T>> b;
    for (const auto& x : s) {
        Box<T> bb;
        for (int a = 0; a < 3; ++a) {
            bb.lo[a] = rayproof::detail::next_down(x.center[a] - x.radius);
            bb.hi[a] = rayproof::detail::next_up(x.center[a] + x.radius);
        }
        b.push_back(bb);
    }
    return b;
}

} // namespace

TEMPLATE_TEST_CASE("grid traverse: closest, any and all hits equal brute force on random spheres", "", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 506);
    for (int scene = 0; scene < 6; ++scene) {
        std::vector<rayproof::Sphere<T>> spheres;
        const int n = rng.integer(1, 300);
        for (int i = 0; i < n; ++i) {
            const Vec3<double> c = rng.in_cube();
            spheres.push_back({Vec3<T>(T(c.x), T(c.y), T(c.z)), T(std::exp2(rng.uniform(-7, -2)))});
        }
        rayproof::GridBuildOptions opt;
        opt.lambda = rng.uniform(0.5, 4);
        const Grid<T> grid = rayproof::build_grid(sphere_boxes(spheres), opt);
        for (int ri = 0; ri < 300; ++ri) {
            const Vec3<double> o = 2.0 * rng.in_cube();
            const Vec3<double> d = ri % 5 == 0 ? Vec3<double>(rng.in_cube().x, 0, 0) + Vec3<double>(0, 0.25, 0)
                                               : rng.unit_vector();
            const Ray<T> r = R(Vec3<T>(T(o.x), T(o.y), T(o.z)), Vec3<T>(T(d.x), T(d.y), T(d.z)));
            CAPTURE(scene, ri);
            std::optional<rayproof::Hit<T>> brute;
            std::vector<std::uint32_t> all;
            for (std::uint32_t i = 0; i < spheres.size(); ++i) {
                const auto h = rayproof::intersect(r, spheres[i]);
                if (!h) continue;
                all.push_back(i);
                if (!brute || h->t < brute->t) {
                    brute = h;
                    brute->primitive = i;
                }
            }
            const auto got = rayproof::intersect(r, rayproof::accelerated(grid, spheres));
            REQUIRE(got.has_value() == brute.has_value());
            if (got) {
                // Same primitive; t may differ within the method's proven error: the certified
                // sphere root estimate depends on t_max (clamped / refined near it), and the query
                // tests a primitive again with t_max lowered to its own first hit.
                REQUIRE(got->primitive == brute->primitive);
                REQUIRE(std::abs(got->t - brute->t) <= got->t_error + brute->t_error);
            }
            REQUIRE(rayproof::occluded(r, rayproof::accelerated(grid, spheres)) == brute.has_value());
            std::vector<std::uint32_t> found;
            rayproof::all_hits(grid, r, [&](std::uint32_t i, const Ray<T>& q) { return rayproof::intersect(q, spheres[i]); },
                               [&](std::uint32_t i, const rayproof::Hit<T>&) { found.push_back(i); });
            std::sort(found.begin(), found.end());
            REQUIRE(found == all);
            // The other walks through with_traversal: same protocol, always terminating.
            for_each_walk([&](auto m) {
                const auto view = rayproof::with_traversal(grid, m);
                std::size_t visits = 0;
                (void)rayproof::closest_hit(view, r, [&](std::uint32_t i, const Ray<T>& q) { return rayproof::intersect(q, spheres[i]); },
                                            [&](const GridCell<T>&) { ++visits; });
                REQUIRE(visits <= rayproof::detail::grid_step_cap(grid.geometry));
            });
        }
    }
}

TEMPLATE_TEST_CASE("grid traverse regression: closest hit entered one cell past the lowered t_max", "", float, double)
{
    using T = TestType;
    // Bug found here: every walk decided a cell's exit before calling the callback, so after the
    // leaf lowered t_max the next cell was still entered. A row of spheres along x in a 16-cell
    // grid; the first one is hit at t = 1.5, inside the first cell.
    std::vector<rayproof::Sphere<T>> spheres;
    for (int i = 0; i < 8; ++i) spheres.push_back({V<T>(2 * i + 1, 0.5, 0.5), T(0.5)});
    const Grid<T> grid = rayproof::build_grid(sphere_boxes(spheres), rayproof::GridBuildOptions{8.0, 16, 1u << 20});
    const Ray<T> r = R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0));
    std::vector<GridCell<T>> seen;
    const auto h = rayproof::closest_hit(grid, r, [&](std::uint32_t i, const Ray<T>& q) { return rayproof::intersect(q, spheres[i]); },
                                         [&](const GridCell<T>& c) { seen.push_back(c); });
    REQUIRE(h.has_value());
    REQUIRE(h->primitive == 0u);
    REQUIRE_FALSE(seen.empty());
    for (const auto& c : seen) REQUIRE(c.t_enter <= h->t);
    REQUIRE(seen.size() < 4u);
    // Without the early exit the walk would see every cell along x.
    REQUIRE(cells(grid.geometry, r, gt::exact).size() == std::size_t(rayproof::cells_on_axis(grid.geometry, 0)));
}

TEMPLATE_TEST_CASE("grid traverse: a malformed offset array offers nothing", "", float, double)
{
    using T = TestType;
    const std::vector<Box<T>> boxes{Box<T>{V<T>(0, 0, 0), V<T>(1, 1, 1)}};
    Grid<T> grid = rayproof::build_grid(boxes);
    grid.cell_begin.pop_back();
    Ray<T> r = R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0));
    int offered = 0;
    traverse(grid, r, [&](std::uint32_t, Ray<T>&) { return ++offered, false; }, rayproof::NoVisitor{});
    REQUIRE(offered == 0);
}

TEMPLATE_TEST_CASE("grid walks regression: a callback lowering t_max stops every walk", "", float, double)
{
    using T = TestType;
    const auto g = cube_grid<T>(0, 8, 8);
    for_each_walk([&](auto m) {
        CAPTURE(m.name);
        Ray<T> r = R(V<T>(-1, 0.5, 0.5), V<T>(1, 0, 0));
        std::vector<Cell> seen;
        rayproof::for_each_cell(g, static_cast<const Ray<T>&>(r), m, [&](const GridCell<T>& c) {
            seen.push_back(c.index);
            if (seen.size() == 1) r.t_max = T(2.5); // inside cell 1 (x in [1, 2] at t in [2, 3])
            return false;
        });
        REQUIRE(seen == seq({{0, 0, 0}, {1, 0, 0}}));
    });
}
