// conformance/runner/cell_conformance.cpp — issue 5's cell-sequence families: every grid and
// octree traversal against the exact cell oracle (cell_oracle.hpp), float and double.
#include "cell_conformance.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <rayproof/grid/traverse.hpp>
#include <rayproof/octree/traverse.hpp>

#include "cell_cases.hpp"
#include "cell_oracle.hpp"
#include "oracle_inputs.hpp"
#include "parallel.hpp"
#include "shape_runner.hpp"
#include "statistics.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

std::size_t scaled(double base, double scale) { return std::max<std::size_t>(1, std::size_t(base * scale)); }

bool want(const Options& o, const std::string& family)
{
    if (o.families.empty()) return true;
    for (const std::string& f : o.families) {
        if (f == family || f == "cells") return true;
        if (f == "grid" && family.rfind("grid_", 0) == 0) return true;
        if (f == "octree" && family.rfind("octree_", 0) == 0) return true;
    }
    return false;
}

// ---- comparing a method's list with the exact one ---------------------------------------------

enum class Diff { none, skipped, extra, other };

/// The kind of the first difference between `got` and `want` (see cell_conformance.hpp).
template <class C>
Diff first_difference(const std::vector<C>& got, const std::vector<C>& want)
{
    const std::size_t n = std::min(got.size(), want.size());
    std::size_t i = 0;
    while (i < n && got[i] == want[i]) ++i;
    if (i == n) {
        if (got.size() == want.size()) return Diff::none;
        return got.size() < want.size() ? Diff::skipped : Diff::extra;
    }
    if (std::find(want.begin() + std::ptrdiff_t(i) + 1, want.end(), got[i]) != want.end()) return Diff::skipped;
    if (std::find(got.begin() + std::ptrdiff_t(i) + 1, got.end(), want[i]) != got.end()) return Diff::extra;
    return Diff::other;
}

/// What a walk reported beyond its list: contract breaches of every traversal.
struct WalkChecks {
    bool out_of_range = false; // an index >= n_a (grid) or a node that is not a leaf (octree)
    bool over_cap = false;     // more cells than the hard cap
    bool bad_interval = false; // t_exit < t_enter, or t_enter below the previous one
    bool non_finite = false;   // a NaN or infinite t_enter / t_exit
};

/// Finite t_enter / t_exit (every traversal: the conformance rays are moderate), and with
/// `ordered` (the grid traversals, which claim it) t_enter <= t_exit, t_enter non-decreasing.
template <class T>
void check_interval(T t_enter, T t_exit, T& last, bool ordered, WalkChecks& w)
{
    if (!(std::abs(t_enter) <= std::numeric_limits<T>::max()) || !(std::abs(t_exit) <= std::numeric_limits<T>::max()))
        w.non_finite = true;
    else if (ordered && (t_exit < t_enter || t_enter < last))
        w.bad_interval = true;
    if (t_enter == t_enter) last = t_enter;
}

void tally(Row& row, Diff diff, const WalkChecks& w, bool invalid, bool reported, bool exact_nonempty)
{
    ++row.record.cases;
    if (diff == Diff::skipped) ++row.record.false_misses;
    if (diff == Diff::extra) ++row.record.false_hits;
    if (diff == Diff::other) ++row.record.wrong_closest;
    if (invalid && reported) ++row.diag.invalid_hits;
    if (w.non_finite) ++row.diag.nan_hits;
    if (w.out_of_range || w.over_cap || w.bad_interval) ++row.diag.bound_violations;
    if (exact_nonempty) ++row.diag.hits_compared;
}

template <class T>
Row finish(std::vector<Row>& per_worker, const char* method, const std::string& family, double ns)
{
    Row total;
    for (const Row& r : per_worker) merge(total, r);
    total.record.method = method;
    total.record.precision = precision_name<T>();
    total.record.family = family;
    total.record.ns_per_test = ns;
    return total;
}

/// ns per ray of `walk(ray, sink)` over all rays, single thread, at least min_seconds.
template <class Rays, class Walk>
double time_per_ray(const Rays& rays, double min_seconds, Walk&& walk)
{
    std::uint64_t sink = 0, reps = 0;
    const auto t0 = Clock::now();
    double el = 0;
    do {
        for (const auto& c : rays) walk(c.ray, sink);
        ++reps;
        el = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (el < min_seconds);
    if (sink == 42) std::fputc(' ', stderr);
    return rays.empty() ? 0.0 : el * 1e9 / double(reps * rays.size());
}

template <class T>
ro::GridPlanes planes_of(const GridGeometry<T>& g)
{
    ro::GridPlanes p;
    for (int a = 0; a < 3; ++a)
        for (T b : g.planes[std::size_t(a)]) p[std::size_t(a)].push_back(double(b));
    return p;
}

// ---- grids ------------------------------------------------------------------------------------

/// The cells of one grid walk, with the contract checks. Stops the walk past the hard cap.
template <class T, class M>
void grid_cells(const GridGeometry<T>& g, const Ray<T>& ray, M method, std::uint64_t cap,
                std::vector<ro::CellIndex>& out, WalkChecks& w)
{
    out.clear();
    w = WalkChecks{};
    const std::uint32_t n[3] = {cells_on_axis(g, 0), cells_on_axis(g, 1), cells_on_axis(g, 2)};
    T last = -std::numeric_limits<T>::infinity();
    for_each_cell(g, ray, method, [&](const GridCell<T>& c) {
        if (out.size() >= cap) {
            w.over_cap = true;
            return true;
        }
        for (int a = 0; a < 3; ++a)
            if (c.index[std::size_t(a)] >= n[a]) w.out_of_range = true;
        check_interval(c.t_enter, c.t_exit, last, true, w);
        out.push_back(c.index);
        return false;
    });
}

template <class T>
void run_grid_family(const rc::CellFamilySpec& spec, std::uint64_t stream, const Options& o, Results& res)
{
    const GridGeometry<T> g = rc::cell_family_geometry<T>(spec, o.seed);
    if (!is_valid(g)) throw std::runtime_error("cell conformance: invalid geometry for " + spec.name);
    const auto rays = rc::cell_rays<T>(g, spec.geometry, scaled(double(spec.base_rays), o.scale), o.seed, stream);
    const ro::CellOracle oracle(planes_of(g));
    const std::uint64_t cap = std::uint64_t(cells_on_axis(g, 0)) + cells_on_axis(g, 1) + cells_on_axis(g, 2) + 1;
    const auto methods = std::make_tuple(grid_traversal::amanatides_woo, grid_traversal::exit_face,
                                         grid_traversal::trial_plane, grid_traversal::exact);
    constexpr std::size_t M = std::tuple_size_v<decltype(methods)>;
    const std::size_t workers = std::size_t(std::max(1, o.threads));
    std::vector<std::array<Row, M>> rows(workers);
    struct Scratch {
        std::vector<ro::CellIndex> exact, got;
    };
    std::vector<Scratch> scratch(workers);
    parallel_for(rays.size(), o.threads, [&](std::size_t b, std::size_t e, int wi) {
        Scratch& s = scratch[std::size_t(wi)];
        for (std::size_t i = b; i < e; ++i) {
            const Ray<T>& ray = rays[i].ray;
            const ro::RayInput in = ray_input(ray);
            oracle.sequence(in, s.exact);
            const bool invalid = !ro::is_valid(in);
            std::size_t k = 0;
            std::apply([&](auto... m) {
                auto one = [&](auto method) {
                    Row& row = rows[std::size_t(wi)][k++];
                    if (!detail::selected(o.methods, decltype(method)::name)) return;
                    WalkChecks w;
                    grid_cells(g, ray, method, cap, s.got, w);
                    tally(row, first_difference(s.got, s.exact), w, invalid, !s.got.empty(), !s.exact.empty());
                };
                (one(m), ...);
            }, methods);
        }
    }, 64);
    std::size_t k = 0;
    std::apply([&](auto... m) {
        auto one = [&](auto method) {
            using Method = decltype(method);
            const std::size_t idx = k++;
            if (!detail::selected(o.methods, Method::name)) return;
            std::vector<Row> per;
            for (auto& w : rows) per.push_back(w[idx]);
            const double ns = time_per_ray(rays, o.min_timing_seconds, [&](const Ray<T>& r, std::uint64_t& sink) {
                for_each_cell(g, r, method, [&](const GridCell<T>& c) {
                    sink += c.index[0] + c.index[1] + c.index[2];
                    return false;
                });
            });
            res.rows.push_back(finish<T>(per, Method::name, spec.name, ns));
        };
        (one(m), ...);
    }, methods);
}

// ---- octrees ----------------------------------------------------------------------------------

struct OctreeFamilySpec {
    std::string name;
    unsigned depth;
    std::size_t boxes, base_rays;
};

std::vector<OctreeFamilySpec> octree_family_specs()
{
    return {{"octree_6", 6, 20000, 60000}, {"octree_10", 10, 20000, 12000}};
}

template <class T, class M>
void leaf_list(const Octree<T>& tree, const Ray<T>& ray, M method, std::uint64_t cap, std::vector<std::uint32_t>& out,
               WalkChecks& w)
{
    out.clear();
    w = WalkChecks{};
    T last = -std::numeric_limits<T>::infinity();
    for_each_leaf(tree, ray, method, [&](const OctreeLeafVisit<T>& v) {
        if (out.size() >= cap) {
            w.over_cap = true;
            return true;
        }
        if (v.node >= tree.nodes.size() || !tree.nodes[v.node].leaf()) w.out_of_range = true;
        check_interval(v.t_enter, v.t_exit, last, false, w);
        out.push_back(v.node);
        return false;
    });
}

template <class T>
void run_octree_family(const OctreeFamilySpec& spec, std::uint64_t stream, const Options& o, Results& res)
{
    OctreeBuildOptions opt;
    opt.max_depth = spec.depth;
    opt.max_items_per_leaf = 4;
    const Octree<T> tree = build_octree(rc::octree_boxes<T>(spec.boxes, o.seed), opt);
    // The exact reference: the finest-level cell sequence, each cell mapped to its leaf.
    const GridGeometry<T> finest = rc::octree_finest_geometry(tree.root, tree.max_depth);
    if (!is_valid(finest)) throw std::runtime_error("cell conformance: invalid octree root for " + spec.name);
    const auto rays = rc::cell_rays<T>(finest, rc::CellGeometryKind::nonuniform, scaled(double(spec.base_rays), o.scale),
                                       o.seed, stream);
    const ro::CellOracle oracle(planes_of(finest));
    std::uint64_t leaves = 0;
    for (const OctreeNode& n : tree.nodes) leaves += n.leaf();
    const auto methods = std::make_tuple(octree_traversal::revelles, octree_traversal::exact);
    constexpr std::size_t M = std::tuple_size_v<decltype(methods)>;
    const std::size_t workers = std::size_t(std::max(1, o.threads));
    std::vector<std::array<Row, M>> rows(workers);
    struct Scratch {
        std::vector<ro::CellIndex> cells;
        std::vector<std::uint32_t> exact, got;
    };
    std::vector<Scratch> scratch(workers);
    parallel_for(rays.size(), o.threads, [&](std::size_t b, std::size_t e, int wi) {
        Scratch& s = scratch[std::size_t(wi)];
        for (std::size_t i = b; i < e; ++i) {
            const Ray<T>& ray = rays[i].ray;
            const ro::RayInput in = ray_input(ray);
            oracle.sequence(in, s.cells);
            s.exact.clear();
            for (const ro::CellIndex& c : s.cells) {
                const std::uint32_t leaf = locate(tree, c);
                if (s.exact.empty() || s.exact.back() != leaf) s.exact.push_back(leaf);
            }
            const bool invalid = !ro::is_valid(in);
            std::size_t k = 0;
            std::apply([&](auto... m) {
                auto one = [&](auto method) {
                    Row& row = rows[std::size_t(wi)][k++];
                    if (!detail::selected(o.methods, decltype(method)::name)) return;
                    WalkChecks w;
                    leaf_list(tree, ray, method, leaves, s.got, w);
                    tally(row, first_difference(s.got, s.exact), w, invalid, !s.got.empty(), !s.exact.empty());
                };
                (one(m), ...);
            }, methods);
        }
    }, 64);
    std::size_t k = 0;
    std::apply([&](auto... m) {
        auto one = [&](auto method) {
            using Method = decltype(method);
            const std::size_t idx = k++;
            if (!detail::selected(o.methods, Method::name)) return;
            std::vector<Row> per;
            for (auto& w : rows) per.push_back(w[idx]);
            const double ns = time_per_ray(rays, o.min_timing_seconds, [&](const Ray<T>& r, std::uint64_t& sink) {
                for_each_leaf(tree, r, method, [&](const OctreeLeafVisit<T>& v) {
                    sink += v.node;
                    return false;
                });
            });
            res.rows.push_back(finish<T>(per, Method::name, spec.name, ns));
        };
        (one(m), ...);
    }, methods);
}

template <class T>
void run_precision(const Options& o, Results& res)
{
    const std::uint64_t base = std::is_same_v<T, float> ? 700 : 800;
    std::uint64_t stream = base;
    for (const rc::CellFamilySpec& spec : rc::cell_family_specs()) {
        ++stream;
        if (!want(o, spec.name)) continue;
        if (o.verbose) std::fprintf(stderr, "[conformance] %s %s\n", precision_name<T>(), spec.name.c_str());
        run_grid_family<T>(spec, stream, o, res);
    }
    for (const OctreeFamilySpec& spec : octree_family_specs()) {
        ++stream;
        if (!want(o, spec.name)) continue;
        if (o.verbose) std::fprintf(stderr, "[conformance] %s %s\n", precision_name<T>(), spec.name.c_str());
        run_octree_family<T>(spec, stream, o, res);
    }
}

} // namespace

void run_cell_conformance(const Options& options, Results& results)
{
    const auto t0 = Clock::now();
    run_precision<float>(options, results);
    run_precision<double>(options, results);
    results.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace rayproof::conformance
