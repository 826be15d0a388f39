// conformance/oracle/bezier_oracle.hpp — the certified reference for ray–bicubic-Bézier-patch
// queries (issue 4): the closest hit of a ray with one patch or a set of patches (the teapot).
//
// Independent of lib/. A patch is exactly its 16 stored control points P[i][j] (i along u, j
// along v), S(u, v) = Σ B_i(u) B_j(v) P_ij on [0, 1]² (context.md, docs/numerics_bezier.md); the
// ray is RayInput (planar_oracle.hpp rules: hits only for t in (t_min', t_max'], clamped to the
// precision's largest finite value; invalid: NaN anywhere, infinite origin/direction, zero
// direction, !(t_min < t_max)). A patch with a non-finite control point is invalid (a miss).
//
// Algorithm (docs/conformance.md "Bézier patches"): the ray is the intersection of two planes
// with the exact normals n1 = (d_y, -d_x, 0), or (0, d_z, -d_y) when |d_z| is the largest
// component (n1 ⊥ d exactly, non-zero), and n2 = n1 × d (enclosed); a point p is on the ray iff
// (n1·(p - e), n2·(p - e)) = 0,
// and then t = d·(p - e)/(d·d). The patch mapped by p -> (n1·(p-e), n2·(p-e), d·(p-e)) is again a
// Bézier patch (affine map), whose control net is enclosed in CGAL::Interval_nt under upward
// rounding. A best-first search (smallest t lower bound first, over the boxes of all patches of
// a set) over dyadic parameter boxes, ending when the next box starts beyond the closest root:
//   - exclusion: a box whose enclosed 2D control points all lie strictly on one side of a line
//     through the origin (five directions tried) holds no root (convex hull property; every
//     interval contains the exact sub-net's control point, so the decision is certain);
//   - t pruning: the box's t range (hull of its control points' t) outside (t_min', t_max'], or
//     beyond the closest certified root's upper bound;
//   - proof: the Krawczyk operator K(X) = x̃ - Y G(x̃) + (I - Y J(X))(X - x̃) on the box grown by
//     1/4 of its width (G the 2D map, J its interval Jacobian from the hodograph nets, Y ≈ J(x̃)⁻¹);
//     K(X) ⊂ int X proves exactly one root in X (then K is iterated to shrink the box),
//     K(X) ∩ X = ∅ proves none; otherwise the box is quartered;
//   - a box at max_depth, or any box left when the budget runs out, is undecided.
//
// Outcome classes (BezierOutcome): certain hit (the closest root proven to exist, its t in the
// enclosure [t_lo, t_hi] ⊂ (t_min', t_max'], no unresolved box can hold a closer root); certain
// miss (every box excluded or pruned); undecided (a box that could hold the closest root is
// neither excluded nor proven: a ray tangent to the surface within the reference's resolution,
// a root within it of the patch boundary (the proven root box straddles ∂[0,1]²) or of
// t_min'/t_max', or the budget). The resolution is that of double intervals: about a few units
// of 2^-53·(M + ‖e‖∞) in object space (M the largest |control-point coordinate|), far below the
// library's float and double tolerances 64u(M + ‖e‖∞).
//
// Floating-point environment: as everywhere in the oracle (own SSE mode, caller's restored).
// Reentrant.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "planar_oracle.hpp"
#include "sphere_oracle.hpp"

namespace rayproof::oracle {

/// 16 control points, P[i][j][k]: i along u, j along v, k = x, y, z.
struct BezierPatchInput {
    double P[4][4][3];
};

enum class BezierOutcome { invalid, miss, hit, undecided };

/// The reference's answer for one ray and one patch (or a set: `patch` is the index).
struct BezierAnswer {
    BezierOutcome outcome = BezierOutcome::invalid;
    /// hit: certified enclosure of the closest root's t (t_lo <= t* <= t_hi). undecided: t_lo is
    /// a lower bound of every root that might be the closest, t_hi the upper bound of the closest
    /// certified root if any (else +inf).
    double t_lo = 0, t_hi = 0;
    /// hit: the root's (u, v) lies in [u_lo, u_hi] × [v_lo, v_hi] ⊂ [0, 1]².
    double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;
    int patch = -1;             ///< hit/undecided in a set: the patch of t_lo's root or box
    std::uint32_t boxes = 0;    ///< parameter boxes examined (work)
    bool budget = false;        ///< undecided because the box budget ran out
};

struct BezierOracleOptions {
    int max_depth = 24;              ///< unresolved boxes of width 2^-max_depth are undecided
    std::uint32_t max_boxes = 8000;  ///< per query; beyond it every pending box is undecided
};

/// Finite control points.
bool is_valid(const BezierPatchInput& patch);

/// The closest hit of the ray with the patch, certified as described above. Throws
/// std::invalid_argument for a float32 case whose finite values are not floats.
BezierAnswer solve_bezier(const RayInput& ray, const BezierPatchInput& patch, Precision precision,
                          const BezierOracleOptions& options = {});

/// The closest hit over a set of patches: certain hit iff some patch is certainly hit and no
/// patch has an undecided box that could hold a root below the best certified t_hi; certain miss
/// iff every patch is a certain miss; undecided otherwise.
BezierAnswer solve_bezier_set(const RayInput& ray, const std::vector<BezierPatchInput>& patches,
                              Precision precision, const BezierOracleOptions& options = {});

/// Certified enclosure [lo, hi] of ‖e + t·d - S(u, v)‖∞ for doubles t, u, v (any u, v: the
/// polynomial is evaluated as is). Used to check the methods' "hit within 4·tol" claim.
std::pair<double, double> bezier_ray_point_distance(const RayInput& ray, const BezierPatchInput& patch, double t,
                                                    double u, double v);

} // namespace rayproof::oracle
