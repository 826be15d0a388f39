// conformance/runner/csg_conformance.hpp — CSG trees of spheres and boxes (issue 4) against the
// exact CSG oracle (conformance/oracle/csg_oracle.hpp).
#pragma once

#include "results.hpp"

namespace rayproof::conformance {

/// Family "csg" (conformance/cases/csg_cases.hpp), 100k cases per precision at scale 1, when
/// selected by Options::families. Methods: the library's CSG intersect with sphere leaves by
/// sphere_method::naive ("csg_naive") and sphere_method::geometric_press
/// ("csg_geometric_press"); boxes always by the slab spans of csg/primitive_spans.hpp. Per row:
/// false hits, false misses, wrong_closest = both hit but the method's surface belongs to another
/// primitive than the exact first surface (no ULP statistic then), ULP error of t against the
/// exact t (agreeing hits of the right primitive), occluded == intersect, ns per intersect() call, and
/// Diagnostics::malformed_spans = csg_spans() lists that are not is_well_formed.
void run_csg_conformance(const Options& options, Results& results);

} // namespace rayproof::conformance
