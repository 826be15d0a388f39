// conformance/oracle/cell_oracle.cpp — the exact cell sequence of a ray in a rectilinear grid
// (a 3D DDA in the manner of Amanatides & Woo 1987, but with every step decided exactly: the
// next crossing is the smallest exact parameter (b - o_a)/d_a, found by cross-multiplied
// comparisons, and equal parameters step their axes together).
#include "cell_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstddef>
#include <stdexcept>
#include <utility>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using detail::I;
using detail::Ring;

namespace {

// A ray parameter: ±inf (inf != 0), the double `v` (axis < 0) or the quotient (v - o_axis)/d_axis
// of a plane v on `axis` (axis >= 0, d_axis != 0). `enc` encloses the finite value.
struct Param {
    int inf = 0;
    int axis = -1;
    double v = 0;
    I enc{0};
};

bool ray_valid(const RayInput& r) noexcept
{
    bool nonzero = false;
    for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(r.origin[k]) || !std::isfinite(r.direction[k])) return false;
        nonzero = nonzero || r.direction[k] != 0.0;
    }
    return nonzero && r.t_min < r.t_max; // false for NaN bounds
}

// Exact comparisons of parameters of one ray. Construct inside an UpwardScope (the enclosures of
// quotients are computed in make()); compare() opens a NearestScope for its exact part.
class Params {
public:
    Params(const RayInput& r, CellOracleStats* stats) : r_(r), stats_(stats) {}

    // The double t (t may be ±inf).
    Param value(double t) const
    {
        Param p;
        if (std::isinf(t)) p.inf = t > 0 ? 1 : -1;
        else {
            p.v = t;
            p.enc = I(t);
        }
        return p;
    }
    // The crossing parameter of plane b on axis k (d_k != 0; b may be ±inf).
    Param plane(int k, double b) const
    {
        Param p;
        p.axis = k;
        p.v = b;
        if (std::isinf(b)) p.inf = (b > 0) == (r_.direction[k] > 0) ? 1 : -1;
        else p.enc = (I(b) - I(r_.origin[k])) / I(r_.direction[k]);
        return p;
    }

    // Exact sign of p - q.
    int compare(const Param& p, const Param& q) const
    {
        if (p.inf != 0 || q.inf != 0) return p.inf == q.inf ? 0 : (p.inf > q.inf ? 1 : -1);
        if (p.axis < 0 && q.axis < 0) return (p.v > q.v) - (p.v < q.v);
        if (p.axis == q.axis) { // (bp - o)/d - (bq - o)/d = (bp - bq)/d: a double comparison
            const int s = (p.v > q.v) - (p.v < q.v);
            return r_.direction[p.axis] > 0 ? s : -s;
        }
        if (stats_) ++stats_->comparisons;
        if (p.enc.sup() < q.enc.inf()) return -1;
        if (p.enc.inf() > q.enc.sup()) return 1;
        if (stats_) ++stats_->exact;
        const detail::NearestScope exact;
        if (q.axis < 0) return sign_minus_value(p, q.v);
        if (p.axis < 0) return -sign_minus_value(q, p.v);
        // (bp - op)/dp - (bq - oq)/dq = ((bp - op)·dq - (bq - oq)·dp) / (dp·dq)
        const double dp = r_.direction[p.axis], dq = r_.direction[q.axis];
        const Ring x = (Ring(p.v) - Ring(r_.origin[p.axis])) * Ring(dq) - (Ring(q.v) - Ring(r_.origin[q.axis])) * Ring(dp);
        return detail::ring_sign(x) * ((dp > 0) == (dq > 0) ? 1 : -1);
    }

private:
    const RayInput& r_;
    CellOracleStats* stats_;

    // Exact sign of (b - o)/d - x for the plane parameter p and a finite double x.
    int sign_minus_value(const Param& p, double x) const
    {
        const double d = r_.direction[p.axis];
        const Ring v = Ring(p.v) - Ring(r_.origin[p.axis]) - Ring(x) * Ring(d);
        return detail::ring_sign(v) * (d > 0 ? 1 : -1);
    }
};

// The segment's parameter range inside the closed box given by per-axis bounds lo[k], hi[k].
struct Range {
    bool meets = false;
    Param t0, t1; // max(t_min, entry), min(t_max, exit) (when meets)
};

// `closed`: the segment [t_min, t_max] (the cell sequence's t0 <= t1 rule), else (t_min, t_max].
Range clip(const RayInput& r, const Params& ps, const double lo[3], const double hi[3], bool closed)
{
    Range out;
    bool have = false;
    Param enter, exit;
    for (int k = 0; k < 3; ++k) {
        if (!(lo[k] <= hi[k])) return out; // an empty box or a NaN bound
        const double d = r.direction[k], o = r.origin[k];
        if (d == 0.0) { // +0 or -0: the slab condition, exactly
            if (!(lo[k] <= o && o <= hi[k])) return out;
            continue;
        }
        const Param n = ps.plane(k, d > 0 ? lo[k] : hi[k]);
        const Param f = ps.plane(k, d > 0 ? hi[k] : lo[k]);
        if (!have) {
            enter = n;
            exit = f;
            have = true;
            continue;
        }
        if (ps.compare(n, enter) > 0) enter = n;
        if (ps.compare(f, exit) < 0) exit = f;
    }
    // have: the direction is non-zero (a valid ray).
    const Param tmin = ps.value(r.t_min), tmax = ps.value(r.t_max);
    const int exit_vs_tmin = ps.compare(exit, tmin);
    if (ps.compare(enter, exit) > 0 || (closed ? exit_vs_tmin < 0 : exit_vs_tmin <= 0) || ps.compare(enter, tmax) > 0)
        return out;
    out.meets = true;
    out.t0 = ps.compare(enter, tmin) > 0 ? enter : tmin;
    out.t1 = ps.compare(exit, tmax) < 0 ? exit : tmax;
    return out;
}

// The right-limit cell of axis k at the parameter t, where entry <= t <= exit (so o + t·d lies in
// [b_0, b_n]), clamped into [0, n - 1].
std::uint32_t cell_at(const std::vector<double>& b, const RayInput& r, int k, const Params& ps, const Param& t)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(b.size()) - 1;
    const double d = r.direction[k];
    std::ptrdiff_t c = 0;
    if (d == 0.0) {
        // The largest m with b_m <= o (b_0 <= o: the slab condition held).
        std::ptrdiff_t lo = 0, hi = n + 1; // b_lo <= o; hi == n + 1 or b_hi > o
        while (hi - lo > 1) {
            const std::ptrdiff_t mid = lo + (hi - lo) / 2;
            if (b[static_cast<std::size_t>(mid)] <= r.origin[k]) lo = mid;
            else hi = mid;
        }
        c = lo;
    } else if (d > 0) {
        // x(t) >= b_m iff t >= t_m, t_m increasing in m: c = the largest m with t_m <= t
        // (t >= entry >= t_0).
        std::ptrdiff_t lo = 0, hi = n + 1; // t_lo <= t; hi == n + 1 or t_hi > t
        while (hi - lo > 1) {
            const std::ptrdiff_t mid = lo + (hi - lo) / 2;
            if (ps.compare(ps.plane(k, b[static_cast<std::size_t>(mid)]), t) <= 0) lo = mid;
            else hi = mid;
        }
        c = lo;
    } else {
        // x(t) <= b_m iff t >= t_m, t_m decreasing in m: with m* the smallest m with t_m <= t
        // (t >= entry >= t_n, so m* <= n), x(t) lies in (b_{m*-1}, b_{m*}]: c = m* - 1.
        std::ptrdiff_t lo = -1, hi = n; // lo == -1 or t_lo > t; t_hi <= t
        while (hi - lo > 1) {
            const std::ptrdiff_t mid = lo + (hi - lo) / 2;
            if (ps.compare(ps.plane(k, b[static_cast<std::size_t>(mid)]), t) <= 0) hi = mid;
            else lo = mid;
        }
        c = hi - 1;
    }
    if (c < 0) c = 0; // only for a one-point segment: x = b_0 reached with d < 0
    if (c > n - 1) c = n - 1; // x = b_n with d > 0, or d == 0 with o == b_n
    return static_cast<std::uint32_t>(c);
}

} // namespace

bool valid_grid_planes(const GridPlanes& planes) noexcept
{
    for (const auto& b : planes) {
        if (b.size() < 2) return false;
        for (std::size_t i = 0; i < b.size(); ++i) {
            if (!std::isfinite(b[i])) return false;
            if (i > 0 && !(b[i - 1] < b[i])) return false;
        }
    }
    return true;
}

CellOracle::CellOracle(GridPlanes planes) : planes_(std::move(planes))
{
    if (!valid_grid_planes(planes_))
        throw std::invalid_argument("CellOracle: every axis needs >= 2 finite, strictly increasing planes");
    for (const auto& b : planes_)
        if (b.size() - 1 > std::numeric_limits<std::uint32_t>::max())
            throw std::invalid_argument("CellOracle: more than 2^32 - 1 cells on an axis");
}

std::vector<CellIndex> CellOracle::sequence(const RayInput& ray, CellOracleStats* stats) const
{
    std::vector<CellIndex> out;
    sequence(ray, out, stats);
    return out;
}

void CellOracle::sequence(const RayInput& ray, std::vector<CellIndex>& out, CellOracleStats* stats) const
{
    out.clear();
    const detail::NearestScope clean; // the caller's FTZ/DAZ and rounding mode are not used
    if (!ray_valid(ray)) return;
    const detail::UpwardScope up;     // the enclosures; exact parts open their own NearestScope
    const Params ps(ray, stats);
    const double lo[3] = {planes_[0].front(), planes_[1].front(), planes_[2].front()};
    const double hi[3] = {planes_[0].back(), planes_[1].back(), planes_[2].back()};
    const Range range = clip(ray, ps, lo, hi, true);
    if (!range.meets) return;

    // Step 1: the right-limit cell at t0 (clamped: only a single-point segment can need it).
    CellIndex cell;
    for (int k = 0; k < 3; ++k) cell[k] = cell_at(planes_[k], ray, k, ps, range.t0);
    out.push_back(cell);
    if (ps.compare(range.t0, range.t1) >= 0) return; // t0 == t1: one point

    // Step 2: per moving axis the next plane crossed: b_{c+1} for d > 0, b_c for d < 0 (its
    // parameter is > t0 strictly, by the right-limit choice of c).
    int axes[3];
    int m = 0;
    Param next[3];
    for (int k = 0; k < 3; ++k)
        if (ray.direction[k] != 0.0) {
            axes[m++] = k;
            next[k] = ps.plane(k, planes_[k][ray.direction[k] > 0 ? cell[k] + 1 : cell[k]]);
        }

    // Step 3: repeatedly the smallest next crossing t*; stop when t* >= t1 (a crossing at t1
    // itself starts no cell of [t0, t1)); else every axis whose crossing equals t* exactly steps
    // (a corner or edge: one diagonal move). Each step advances at least one index toward the
    // box's far side, so there are at most n_0 + n_1 + n_2 - 3 steps.
    for (;;) {
        int first = axes[0];
        for (int i = 1; i < m; ++i)
            if (ps.compare(next[axes[i]], next[first]) < 0) first = axes[i];
        if (ps.compare(next[first], range.t1) >= 0) return;
        bool step[3] = {false, false, false};
        step[first] = true;
        for (int i = 0; i < m; ++i)
            if (axes[i] != first && ps.compare(next[axes[i]], next[first]) == 0) step[axes[i]] = true;
        for (int i = 0; i < m; ++i) {
            const int k = axes[i];
            if (!step[k]) continue;
            const std::size_t n = planes_[k].size() - 1;
            // The crossing of b_n (d > 0) or b_0 (d < 0) is the exit, >= t1, so it never steps: the
            // index stays in [0, n - 1] (the min below only guards the invariant).
            if (ray.direction[k] > 0) {
                ++cell[k];
                next[k] = ps.plane(k, planes_[k][std::min<std::size_t>(cell[k] + 1, n)]);
            } else {
                --cell[k];
                next[k] = ps.plane(k, planes_[k][cell[k]]);
            }
        }
        out.push_back(cell);
    }
}

std::vector<CellIndex> exact_cell_sequence(const GridPlanes& planes, const double origin[3], const double direction[3],
                                           double t_min, double t_max, CellOracleStats* stats)
{
    const CellOracle oracle(planes);
    RayInput r{};
    for (int k = 0; k < 3; ++k) {
        r.origin[k] = origin[k];
        r.direction[k] = direction[k];
    }
    r.t_min = t_min;
    r.t_max = t_max;
    return oracle.sequence(r, stats);
}

bool exact_segment_meets_box(const RayInput& ray, const double lo[3], const double hi[3], bool closed_segment)
{
    const detail::NearestScope clean;
    if (!ray_valid(ray)) return false;
    const detail::UpwardScope up;
    const Params ps(ray, nullptr);
    return clip(ray, ps, lo, hi, closed_segment).meets;
}

} // namespace rayproof::oracle
