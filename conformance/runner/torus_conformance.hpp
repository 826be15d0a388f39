// conformance/runner/torus_conformance.hpp — the torus methods (issue 4) against the certified
// torus oracle (conformance/oracle/torus_oracle.hpp).
#pragma once

#include <string>

#include "results.hpp"

namespace rayproof::conformance {

/// Families "torus_tangent", "torus_axis", "torus_far", "torus_thin", "torus_surface",
/// "torus_random" (conformance/cases/torus_cases.hpp), 100k cases each per precision at scale 1,
/// when selected by Options::families. Methods: torus_method::naive, yuksel, polished (the
/// default). Per row: false hits, false misses (against the exact Sturm verdict; tangent roots
/// count as hits), wrong_closest (both hit, the method's t is more than 1024 ULP from the first
/// exact root and nearer a later one: it skipped the first contact; no ULP statistic then), the
/// certified ULP error of t (ulp_error_bounds(...).value, the other agreeing hits),
/// occluded == intersect, non-finite and invalid-input hits, ns per intersect() call, and
/// Diagnostics::root_list_violations (a hit or a torus_roots() entry outside (t_min, t_max],
/// an unsorted root list, or intersect's t not the first root). Appends the stability bins
/// (Results::torus_stability): log10(r/R) over torus_thin, log10(|origin - centre|/R) over
/// torus_far, 0.5 decades per bin.
void run_torus_conformance(const Options& options, Results& results);

/// torus_stability.csv: method,precision,axis,log10_lo,log10_hi,cases,misclassified,ulp_median,
/// ulp_p99,ulp_max (axis: r_over_R or distance_over_R). Header only when no torus family ran.
void write_torus_stability_csv(const std::string& path, const Results& results);

} // namespace rayproof::conformance
