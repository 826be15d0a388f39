// conformance/runner/bezier_conformance.hpp — bicubic Bézier patches (issue 4): the teapot and
// random patches against the certified reference (conformance/oracle/bezier_oracle.hpp).
#pragma once

#include <string>

#include "results.hpp"

namespace rayproof::conformance {

/// Families bezier_teapot_random, bezier_teapot_silhouette, bezier_teapot_crack,
/// bezier_teapot_camera, bezier_random_patch (conformance/cases/bezier_cases.hpp), 100k cases each
/// per precision at scale 1, selected by name or all by "bezier". Methods bezier_method::newton and
/// ::clipping; a teapot case is the closest hit over its 32 patches (one BezierPatchAccel each).
/// Per row: cases (undecided reference cases included), false hits / false misses against certain
/// reference answers, wrong_closest = hit whose t is farther from the reference enclosure than the
/// tolerance band 4·tol/max(|cos|, 2^-20) (tol = bezier_tolerance of the reference's patch, cos
/// the incidence at its root), ulp_median/p99/max = |t - t*|·|d|/tol (the t error in units of
/// the object-space tolerance, 0 inside the enclosure) over agreeing hits, ns per scene query.
/// Diagnostics: bezier_undecided, bezier_failures (some patch's diagnostics unresolved()),
/// bezier_silent_misses (false misses with no failure report, out of the band: |cos| >= 0.05 and
/// the root farther than 16·tol/|cos| from a free patch edge), bezier_far_hits (hits proven
/// farther than 4·tol from S(u, v)), nan_hits, occluded_mismatch (any-patch occluded vs hit).
/// With Options::image_size > 0 also the teapot error image (primary rays of the fixed camera)
/// into Results::bezier_images: codes 0 agree, 1 false hit, 2 false miss, 3 wrong t,
/// 4 undecided; `ulp` = t error in tolerance units.
void run_bezier_conformance(const Options& options, Results& results);

/// teapot_error_<precision>.csv: x,y,oracle_hit (0 miss, 1 hit, 2 undecided),<method>_code,
/// <method>_err,... per pixel (nothing without images).
void write_bezier_error_images(const std::string& dir, const Results& results);

} // namespace rayproof::conformance
