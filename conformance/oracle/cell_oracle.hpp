// conformance/oracle/cell_oracle.hpp — the exact oracle of the cell sequence a ray passes
// through in a rectilinear grid (issue 5: grids and octrees), and the exact segment–box test of
// the octree reference.
//
// Independent of lib/ in its computations. Every decision is exact: a crossing parameter
// t = (b - o_a)/d_a is never rounded; two of them are compared by the sign of
// (b_i - o_i)·sgn(d_i)·|d_j| - (b_j - o_j)·sgn(d_j)·|d_i| (cross-multiplied, no division),
// evaluated in CGAL::Mpzf (exact sums and products of doubles) whenever the interval enclosures
// (CGAL::Interval_nt, upward rounding, gradual underflow) of the two quotients overlap.
//
// The normative convention (docs/conformance.md "Grid and octree cell sequences", context
// "Acceleration (issue 5)"):
//   grid      per axis a the planes b_0 < b_1 < ... < b_n (n >= 1, finite doubles); cell k on axis
//             a is [b_k, b_{k+1}]; the box is [b_0, b_n] per axis.
//   cell c(t) per axis, with x = o_a + t·d_a, a RIGHT LIMIT: the cell containing x(t + ε) for an
//             infinitesimal ε > 0, cells half-open [b_k, b_{k+1}), the last one closed. So at
//             x = b_k exactly: d_a > 0 -> cell k; d_a < 0 -> cell k - 1; d_a == 0 (+0 or -0) ->
//             cell k (n - 1 if k == n).
//   segment   the ray is invalid (empty sequence) when a value is NaN, an origin or direction
//             component is infinite, the direction is zero or !(t_min < t_max). t_min = -inf and
//             t_max = +inf mean no bound (no clamp to a largest finite value). With entry/exit the
//             exact slab parameters of the line (an axis with d_a == 0 requires
//             b_0 <= o_a <= b_n), t0 = max(t_min, entry) and t1 = min(t_max, exit), the sequence
//             is empty unless entry <= exit and t0 <= t1 (so a ray leaving the box exactly at
//             t_min still gets the one cell c(t_min): the rule t0 == t1 below, as the library's
//             exact traversals read it, although (t_min, t_max] itself does not meet the box).
//   sequence  If t0 < t1: the distinct consecutive cells c(t) for t in [t0, t1) — a ray through
//             an edge or a corner moves diagonally (cells touched only at a point or along an
//             edge are not listed). If t0 == t1: the single cell c(t0), each index clamped into
//             [0, n_a - 1].
//
// Floating-point environment: the filters run in their own SSE mode (upward rounding, gradual
// underflow), exact parts in round-to-nearest, and the caller's control register is restored on
// return: the caller's rounding mode and FTZ/DAZ change no result. Reentrant; a CellOracle may be
// shared by threads (read only).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planar_oracle.hpp" // RayInput

namespace rayproof::oracle {

/// Cell indices (i, j, k) along x, y, z.
using CellIndex = std::array<std::uint32_t, 3>;
/// The planes of a grid per axis (strictly increasing finite doubles, at least two per axis).
using GridPlanes = std::array<std::vector<double>, 3>;

/// Counters of one or more oracle calls (diagnostics; the oracle tests use them to show that
/// both the filter and the exact path are exercised).
struct CellOracleStats {
    std::uint64_t comparisons = 0; ///< parameter comparisons that needed more than a double compare
    std::uint64_t exact = 0;       ///< of those, decided by the exact (Mpzf) fallback
};

/// True iff every axis has at least two planes, all finite and strictly increasing.
bool valid_grid_planes(const GridPlanes& planes) noexcept;

/// A grid validated once; the sequence queries may then be repeated for many rays.
class CellOracle {
public:
    /// Throws std::invalid_argument unless valid_grid_planes(planes) and every axis has at most
    /// 2^32 - 1 cells.
    explicit CellOracle(GridPlanes planes);
    const GridPlanes& planes() const noexcept { return planes_; }
    /// n_a: the number of cells along axis a.
    std::uint32_t cells(int axis) const noexcept { return static_cast<std::uint32_t>(planes_[axis].size() - 1); }

    /// The exact cell sequence of `ray` under the convention above, written to `out` (cleared
    /// first). At most n_0 + n_1 + n_2 - 2 cells. Exact (filtered); never throws for any ray
    /// values (NaN, inf, ±0, subnormal: as specified).
    void sequence(const RayInput& ray, std::vector<CellIndex>& out, CellOracleStats* stats = nullptr) const;
    std::vector<CellIndex> sequence(const RayInput& ray, CellOracleStats* stats = nullptr) const;

private:
    GridPlanes planes_;
};

/// One-shot form of CellOracle::sequence (validates the planes on every call: O(n)).
std::vector<CellIndex> exact_cell_sequence(const GridPlanes& planes, const double origin[3], const double direction[3],
                                           double t_min, double t_max, CellOracleStats* stats = nullptr);

/// True iff the segment {o + t·d : t in (t_min, t_max]} (closed_segment: [t_min, t_max]) meets
/// the closed box [lo, hi] (no clamp of infinite t bounds). False for an invalid ray (rule
/// "segment" above), a NaN bound or an empty box (lo_k > hi_k); infinite bounds are allowed.
/// Exact: the comparisons near_i <= far_j, far_j > t_min (>= when closed), near_i <= t_max (and
/// lo_k <= o_k <= hi_k for d_k == ±0) by interval filters, by exact cross-multiplication (Mpzf)
/// when those do not decide. Every cell of CellOracle::sequence meets the closed segment.
bool exact_segment_meets_box(const RayInput& ray, const double lo[3], const double hi[3], bool closed_segment = false);

} // namespace rayproof::oracle
