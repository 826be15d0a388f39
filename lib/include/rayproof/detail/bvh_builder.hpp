// rayproof/detail/bvh_builder.hpp — the top-down SAH builder behind build_bvh: binned SAH (Wald
// 2007), full sweep SAH (MacDonald & Booth 1990), object-median fallback, and the fixed task
// decomposition that makes the parallel build produce the same tree for any thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "rayproof/bvh/bvh.hpp"

namespace rayproof::detail {

/// Cost of visiting a node relative to one primitive test, in the SAH (MacDonald & Booth 1990):
/// cost(split) = C_trav + (A_L n_L + A_R n_R) / A, cost(leaf) = n. A named model constant.
inline constexpr double bvh_traversal_cost = 1.0;

/// A node with at most this many primitives that still needs splitting becomes an independent
/// build task (fixed, so that the task decomposition — and the tree — never depends on threads).
inline constexpr std::uint32_t bvh_task_grain = 4096;

/// Largest bin count of the binned build (BvhBuildOptions::bins is clamped to [2, 256]).
inline constexpr unsigned bvh_max_bins = 256;

/// One primitive during the build: its box (in double: every float/double is exact in it), its
/// centroid and its original index.
struct BvhRef {
    double lo[3], hi[3], c[3];
    std::uint32_t prim;
};

struct BvhBounds {
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};
    void grow(const double* l, const double* h) noexcept
    {
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], l[i]);
            hi[i] = std::max(hi[i], h[i]);
        }
    }
    // Half the surface area (the SAH needs ratios only); +inf for unbounded boxes, NaN possible
    // for inf * 0 (then no split compares as better).
    double half_area() const noexcept
    {
        const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
};

struct BvhSplit {
    double cost = std::numeric_limits<double>::infinity(); // A_L n_L + A_R n_R
    int axis = -1;
    std::uint32_t position = 0; // bin (binned) or count on the left (sweep)
};

struct BvhBuildTask {
    std::uint32_t slot, begin, end;
    int depth;
};

template <class T>
struct BvhBuilder {
    std::vector<BvhRef>& refs;
    int quality; // 0 binned, 1 sweep
    unsigned bins;
    std::uint32_t max_leaf;

    static bool key_less(const BvhRef& a, const BvhRef& b, int axis) noexcept
    {
        return a.c[axis] < b.c[axis] || (a.c[axis] == b.c[axis] && a.prim < b.prim);
    }

    // Step 1 (Wald 2007, "On fast Construction of SAH-based Bounding Volume Hierarchies"): bin
    // the centroids into K equal intervals per axis, sweep the K - 1 bin boundaries.
    BvhSplit binned(std::uint32_t b, std::uint32_t e, const BvhBounds& cb) const
    {
        BvhSplit best;
        const unsigned k_bins = bins; // <= bvh_max_bins (build_bvh clamps)
        // Per-thread scratch, allocated once (not per node).
        thread_local std::vector<BvhBounds> box_store(bvh_max_bins);
        thread_local std::vector<std::uint32_t> count_store(bvh_max_bins);
        thread_local std::vector<double> area_store(bvh_max_bins);
        BvhBounds* box = box_store.data();
        std::uint32_t* count = count_store.data();
        double* right_area = area_store.data();
        for (int a = 0; a < 3; ++a) {
            const double extent = cb.hi[a] - cb.lo[a];
            if (!(extent > 0) || !(extent <= std::numeric_limits<double>::max())) continue;
            const double scale = double(k_bins) / extent;
            std::fill(box, box + k_bins, BvhBounds{});
            std::fill(count, count + k_bins, 0u);
            for (std::uint32_t i = b; i < e; ++i) {
                const unsigned k = bin_of(refs[i].c[a], cb.lo[a], scale);
                box[k].grow(refs[i].lo, refs[i].hi);
                ++count[k];
            }
            BvhBounds acc;
            std::uint32_t n = 0;
            for (unsigned k = k_bins - 1; k > 0; --k) {
                acc.grow(box[k].lo, box[k].hi);
                n += count[k];
                right_area[k] = acc.half_area() * double(n);
            }
            acc = BvhBounds{};
            n = 0;
            for (unsigned k = 0; k + 1 < k_bins; ++k) {
                acc.grow(box[k].lo, box[k].hi);
                n += count[k];
                if (n == 0 || n == e - b) continue;
                const double cost = acc.half_area() * double(n) + right_area[k + 1];
                if (cost < best.cost) best = {cost, a, k + 1};
            }
        }
        return best;
    }

    unsigned bin_of(double c, double lo, double scale) const noexcept
    {
        const double x = (c - lo) * scale;
        return x >= double(bins - 1) ? bins - 1 : (x > 0 ? unsigned(x) : 0u);
    }

    // Step 1' (MacDonald & Booth 1990, full sweep): sort by centroid per axis (ties by index),
    // evaluate every one of the n - 1 prefix / suffix partitions.
    BvhSplit sweep(std::uint32_t b, std::uint32_t e) const
    {
        BvhSplit best;
        const std::uint32_t n = e - b;
        std::vector<BvhRef> tmp(refs.begin() + b, refs.begin() + e);
        std::vector<double> right_area(n);
        for (int a = 0; a < 3; ++a) {
            std::sort(tmp.begin(), tmp.end(), [a](const BvhRef& x, const BvhRef& y) { return key_less(x, y, a); });
            BvhBounds acc;
            for (std::uint32_t i = n - 1; i > 0; --i) {
                acc.grow(tmp[i].lo, tmp[i].hi);
                right_area[i] = acc.half_area() * double(n - i);
            }
            acc = BvhBounds{};
            for (std::uint32_t i = 1; i < n; ++i) {
                acc.grow(tmp[i - 1].lo, tmp[i - 1].hi);
                const double cost = acc.half_area() * double(i) + right_area[i];
                if (cost < best.cost) best = {cost, a, i};
            }
        }
        return best;
    }

    // Object median along the widest centroid axis (order by centroid, then index).
    std::uint32_t median(std::uint32_t b, std::uint32_t e, const BvhBounds& cb) const
    {
        int a = 0;
        for (int i = 1; i < 3; ++i)
            if (cb.hi[i] - cb.lo[i] > cb.hi[a] - cb.lo[a]) a = i;
        const std::uint32_t m = b + (e - b) / 2;
        std::nth_element(refs.begin() + b, refs.begin() + m, refs.begin() + e,
                         [a](const BvhRef& x, const BvhRef& y) { return key_less(x, y, a); });
        return m;
    }

    // Decide leaf or split for refs[b, e); returns the split point (b == e: leaf).
    std::uint32_t split_point(std::uint32_t b, std::uint32_t e, int depth, const BvhBounds& nb) const
    {
        const std::uint32_t n = e - b;
        if (n <= 1) return b;
        if (depth >= bvh_max_depth) return b; // unreachable (see bvh_max_depth), kept as a guard
        BvhBounds cb;
        for (std::uint32_t i = b; i < e; ++i) cb.grow(refs[i].c, refs[i].c);
        if (depth < bvh_sah_depth_limit) {
            const BvhSplit s = quality == 1 ? sweep(b, e) : binned(b, e, cb);
            const double area = nb.half_area();
            // cost(split) < cost(leaf), multiplied through by A (no division by a zero area).
            const bool worth = s.axis >= 0 && bvh_traversal_cost * area + s.cost < double(n) * area;
            if (n <= max_leaf && !worth) return b;
            if (s.axis >= 0 && (worth || n > max_leaf)) {
                const int a = s.axis;
                if (quality == 1) {
                    std::sort(refs.begin() + b, refs.begin() + e,
                              [a](const BvhRef& x, const BvhRef& y) { return key_less(x, y, a); });
                    return b + s.position;
                }
                const double scale = double(bins) / (cb.hi[a] - cb.lo[a]);
                const auto mid = std::partition(refs.begin() + b, refs.begin() + e, [&](const BvhRef& r) {
                    return bin_of(r.c[a], cb.lo[a], scale) < s.position;
                });
                return static_cast<std::uint32_t>(mid - refs.begin());
            }
        } else if (n <= max_leaf) {
            return b;
        }
        return median(b, e, cb); // no usable SAH split (e.g. all centroids equal), or too deep
    }

    // Builds the subtree of refs[b, e) into out[slot] (children appended to out). When `tasks`
    // is given, a node of at most bvh_task_grain primitives that must be split becomes a task.
    void build(std::vector<BvhNode<T>>& out, std::uint32_t slot, std::uint32_t b, std::uint32_t e, int depth,
               std::vector<BvhBuildTask>* tasks, int& max_depth) const
    {
        BvhBounds nb;
        for (std::uint32_t i = b; i < e; ++i) nb.grow(refs[i].lo, refs[i].hi);
        BvhNode<T>& node = out[slot];
        for (int i = 0; i < 3; ++i) {
            node.bounds[0][i] = static_cast<T>(nb.lo[i]); // exact: every bound is a T
            node.bounds[1][i] = static_cast<T>(nb.hi[i]);
        }
        if (tasks != nullptr && e - b <= bvh_task_grain && e - b > 1) {
            out[slot].index = 0;
            out[slot].count = 0;
            tasks->push_back({slot, b, e, depth});
            return;
        }
        const std::uint32_t m = split_point(b, e, depth, nb);
        if (m == b) {
            out[slot].index = b;
            out[slot].count = e - b;
            max_depth = std::max(max_depth, depth);
            return;
        }
        const auto child = static_cast<std::uint32_t>(out.size());
        out[slot].index = child;
        out[slot].count = 0;
        out.emplace_back();
        out.emplace_back();
        build(out, child, b, m, depth + 1, tasks, max_depth);
        build(out, child + 1, m, e, depth + 1, tasks, max_depth);
    }
};

/// Runs f(i) for i in [0, n) on up to `threads` threads (the calling one included); the first
/// exception thrown is rethrown here after all threads have joined.
template <class F>
void bvh_parallel_for(std::size_t n, unsigned threads, F&& f)
{
    if (threads <= 1 || n <= 1) {
        for (std::size_t i = 0; i < n; ++i) f(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&]() {
        for (std::size_t i; (i = next.fetch_add(1)) < n;) {
            try {
                f(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(error_mutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    const std::size_t extra = std::min<std::size_t>(threads, n) - 1;
    pool.reserve(extra);
    for (std::size_t t = 0; t < extra; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

} // namespace rayproof::detail
