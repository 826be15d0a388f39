// conformance/runner/quadric_conformance.hpp — the quadric families (issue 4): general quadrics,
// cylinders, NFF cones and ellipsoids against the exact quadric oracle
// (conformance/oracle/quadric_oracle.hpp).
#pragma once

#include <string>
#include <vector>

#include "results.hpp"

namespace rayproof::conformance {

/// The family names, in run order: quadric_random, quadric_tangent, quadric_axis,
/// quadric_far_tiny, quadric_surface, quadric_general, cone_apex, ellipsoid_aspect
/// (conformance/cases/quadric_cases.hpp). "quadric" in Options::families selects all of them.
const std::vector<std::string>& quadric_family_names();

/// Runs every selected quadric family (100k cases per family and precision at scale 1) for the
/// methods quadric_method::naive, press and geometric (names "naive", "press", "geometric"),
/// float and double. Per row: false hits and false misses against the oracle's exact first hit,
/// ULP median/p99/max of t where both hit (the oracle's certified ulp_error), ns per intersect()
/// call (one thread), and in Diagnostics nan_hits, invalid_hits, occluded_mismatch and
/// bounded_hits (hits with a finite t_error; every quadric method reports +inf), and
/// root_list_violations (the oracle-free hit rules: quadric_roots() well formed, a hit's t in
/// (t_min, t_max] and one of the method's roots, the first in the window for shapes without an
/// extent). With
/// `cone_apex_stability`, the cone_apex family's outcomes binned by log10(closest approach of
/// the ray line to the tip / height) are appended there (one bin series per method ×
/// precision; kept out of Results::stability, which is the sphere far_tiny chart's).
void run_quadric_conformance(const Options& options, Results& results,
                             std::vector<StabilityBin>* cone_apex_stability = nullptr);

/// cone_apex_stability.csv: method,precision,log10_ratio_lo,log10_ratio_hi,cases,misclassified,
/// ulp_median,ulp_p99,ulp_max (ratio = closest approach to the tip / height; the lowest bin also
/// holds every smaller ratio, including exactly 0). Writes nothing for an empty series.
void write_cone_apex_stability_csv(const std::string& path, const std::vector<StabilityBin>& bins);

} // namespace rayproof::conformance
