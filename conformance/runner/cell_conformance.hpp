// conformance/runner/cell_conformance.hpp — grid and octree traversals against the exact
// cell-sequence oracle (issue 5; docs/conformance.md "Grid and octree cell sequences").
#pragma once

#include "results.hpp"

namespace rayproof::conformance {

/// Families grid_<n> and grid_<n>_aimed (n = 1, 2, 8, 64, 256, 1024), grid_nonuniform, grid_flat
/// (every grid traversal: amanatides_woo, exit_face, trial_plane, exact) and octree_6, octree_10
/// (octree traversals exact, revelles), float and double. `--families grid` selects every grid_*
/// family, `octree` every octree_* family, `cells` both. One row per method × precision × family:
///   cases          rays;
///   false_misses   rays whose first difference from the exact sequence is a skipped cell (the
///                  method's cell at that position comes later in the exact sequence, or the
///                  method's list ends early);
///   false_hits     rays whose first difference is an extra cell (the exact cell at that position
///                  comes later in the method's list, the method continues past the end, or the
///                  method reported an index out of range);
///   wrong_closest  rays whose first difference is neither: a wrong cell or a wrong order;
///   ns_per_test    ns per ray (single thread, the walk only, a callback summing indices);
///   diag.invalid_hits     invalid rays (oracle: invalid) with any cell reported;
///   diag.nan_hits         rays with a visited cell whose t_enter or t_exit is NaN or infinite;
///   diag.bound_violations rays with an index out of range (octree: a node that is not a leaf),
///                         more cells than the traversal's hard cap (n_x + n_y + n_z + 1; octree:
///                         the number of leaves), or (grids) t_exit < t_enter or t_enter below
///                         the previous cell's;
///   diag.hits_compared    rays whose exact sequence is non-empty.
/// ULP fields are 0 (no t is graded).
void run_cell_conformance(const Options& options, Results& results);

} // namespace rayproof::conformance
