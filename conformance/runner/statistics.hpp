// conformance/runner/statistics.hpp — quantiles and row merging.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "results.hpp"

namespace rayproof::conformance {

struct Quantiles {
    double median = 0, p99 = 0, max = 0;
};

/// Nearest-rank quantiles (the p-quantile is the ceil(p·n)-th smallest value); 0 for no data.
/// Reorders `v`.
inline Quantiles quantiles(std::vector<double>& v)
{
    Quantiles q;
    if (v.empty()) return q;
    auto rank = [&](double p) {
        const auto k = static_cast<std::size_t>(std::ceil(p * double(v.size())));
        const std::size_t i = k == 0 ? 0 : k - 1;
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
        return v[i];
    };
    q.median = rank(0.5);
    q.p99 = rank(0.99);
    q.max = *std::max_element(v.begin(), v.end());
    return q;
}

/// Adds b's counters to a (names are taken from b when a has none).
inline void merge(Row& a, const Row& b)
{
    a.record.cases += b.record.cases;
    a.record.false_hits += b.record.false_hits;
    a.record.false_misses += b.record.false_misses;
    a.record.wrong_closest += b.record.wrong_closest;
    Diagnostics& d = a.diag;
    const Diagnostics& e = b.diag;
    d.hits_compared += e.hits_compared;
    d.nan_hits += e.nan_hits;
    d.invalid_hits += e.invalid_hits;
    d.bound_violations += e.bound_violations;
    d.bounded_hits += e.bounded_hits;
    d.exact_ties += e.exact_ties;
    d.occluded_mismatch += e.occluded_mismatch;
    d.loose_bounds += e.loose_bounds;
    d.duplicate_hits += e.duplicate_hits;
    d.excluded_edge_on += e.excluded_edge_on;
    d.holes += e.holes;
    d.touch_misses += e.touch_misses;
    d.malformed_spans += e.malformed_spans;
    d.root_list_violations += e.root_list_violations;
    d.bezier_undecided += e.bezier_undecided;
    d.bezier_failures += e.bezier_failures;
    d.bezier_silent_misses += e.bezier_silent_misses;
    d.bezier_far_hits += e.bezier_far_hits;
    d.max_bound_ulps = std::max(d.max_bound_ulps, e.max_bound_ulps);
}

} // namespace rayproof::conformance
