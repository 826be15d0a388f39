// conformance/runner/results.hpp — what every conformance run produces: rows (one per method ×
// precision × family), stability bins, error images; and the options of a run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rayproof::conformance {

/// One row of conformance.json: exactly the fields the spec names.
struct Record {
    std::string method, precision, family;
    std::uint64_t cases = 0, false_hits = 0, false_misses = 0, wrong_closest = 0;
    double ulp_median = 0, ulp_p99 = 0, ulp_max = 0, ns_per_test = 0;
};

/// Further counters per row, checked by the contracts but not part of conformance.json.
struct Diagnostics {
    std::uint64_t hits_compared = 0;    // both method and oracle hit (ULP statistics population)
    std::uint64_t nan_hits = 0;         // hits with a non-finite t or normal
    std::uint64_t invalid_hits = 0;     // hits reported for inputs the contract calls invalid
    std::uint64_t bound_violations = 0; // |t - t_exact| > t_error (methods that report a bound)
    std::uint64_t bounded_hits = 0;     // hits that carried a finite t_error
    std::uint64_t exact_ties = 0;       // family a: method chose another sphere with an exactly equal root
    std::uint64_t occluded_mismatch = 0; // occluded() disagreed with intersect().has_value()
    std::uint64_t loose_bounds = 0;      // t_error > 2^-45·|t| + 1 ULP of T (certified's accuracy claim)
    std::uint64_t duplicate_hits = 0;    // mesh families: rays with several triangles at the method's closest t
    std::uint64_t excluded_edge_on = 0;  // mesh families: exact contact only edge-on (not counted as holes)
    std::uint64_t holes = 0;             // mesh families: no hit although the ray passes through the surface
                                         // at its closest exact contact (oracle degree != 0)
    std::uint64_t touch_misses = 0;      // mesh families: no hit, the closest exact contact only touches
                                         // (degree 0: silhouette edge or vertex); false misses, not holes
    std::uint64_t malformed_spans = 0;   // csg family: csg_spans() lists that are not is_well_formed
    std::uint64_t root_list_violations = 0; // torus families: a hit or torus_roots() entry outside
                                            // (t_min, t_max], unsorted roots, or t != first root
    // Bézier patches (bezier_conformance.cpp):
    std::uint64_t bezier_undecided = 0;     // reference undecided (tangent/boundary within its resolution)
    std::uint64_t bezier_failures = 0;      // cases where some patch's BezierDiagnostics::unresolved()
    std::uint64_t bezier_silent_misses = 0; // false misses out of the tolerance band, no failure reported
    std::uint64_t bezier_far_hits = 0;      // hits proven farther than 4·tol from S(u, v)
    double max_bound_ulps = 0;          // largest t_error, in ULPs of the exact root
};

struct Row {
    Record record;
    Diagnostics diag;
};

/// ULP error versus distance/radius (far-tiny family), one row per method × precision × bin.
struct StabilityBin {
    std::string method, precision;
    double log10_ratio_lo = 0, log10_ratio_hi = 0;
    std::uint64_t cases = 0, misclassified = 0;
    double ulp_median = 0, ulp_p99 = 0, ulp_max = 0;
};

/// The torus stability figure (issue 4, torus_conformance.cpp): per method × precision × bin of
/// log10(r/R) (axis "r_over_R", family torus_thin) or log10(|origin - centre|/R) (axis
/// "distance_over_R", family torus_far).
struct TorusStabilityBin {
    std::string method, precision, axis;
    double log10_lo = 0, log10_hi = 0;
    std::uint64_t cases = 0, misclassified = 0;
    double ulp_median = 0, ulp_p99 = 0, ulp_max = 0;
};

/// Per-pixel outcome of the flake's primary rays (the error image), one per method × precision.
struct ErrorImage {
    std::string method, precision;
    int level = 0, width = 0, height = 0;
    std::vector<std::uint8_t> code; // 0 agree, 1 false hit, 2 false miss, 3 wrong sphere
    std::vector<float> ulp;         // ULP error where code == 0 and both hit, else -1
    std::vector<std::uint8_t> oracle_hit;
};

struct Options {
    std::uint64_t seed = 20261214;
    double scale = 1.0;            // multiplies every family's case count
    int flake_width = 128;         // primary-ray resolution for the flake family
    int flake_levels_lo = 1, flake_levels_hi = 5;
    int image_level = 4;           // error image level (resolution image_size²)
    int image_size = 0;            // 0: no error image
    int threads = 2;
    double min_timing_seconds = 0.05;
    std::vector<std::string> families; // empty: all
    std::vector<std::string> methods;  // empty: all
    bool verbose = true;
};

struct Results {
    std::vector<Row> rows;
    std::vector<StabilityBin> stability;
    std::vector<TorusStabilityBin> torus_stability; // torus families (torus_stability.csv)
    std::vector<ErrorImage> images;
    std::vector<ErrorImage> bezier_images; // the teapot error image (bezier_conformance.cpp)
    double seconds = 0;
};

} // namespace rayproof::conformance
