// rayproof/bezier/diagnostics.hpp — what a ray–patch query did, so that a miss caused by a
// numerical failure is never silent.
#pragma once

#include <cstdint>
#include <limits>

namespace rayproof {

/// Filled (overwritten) by the ray–patch methods when the caller passes a pointer to one.
///
/// The methods never turn a numerical failure into a silent claim: a leaf (newton) or a region
/// (clipping) in which the iteration neither met the tolerance nor excluded a root is counted in
/// `not_converged` (newton's heuristic "no root here" verdicts separately, in `no_root`). intersect() still returns the closest *accepted* hit (or nullopt if there is
/// none): with not_converged > 0 the answer is unproven — a nullopt may be a false miss, a hit may
/// not be the closest — and the caller decides (retry with the other method, shade as a miss, ...).
/// occluded() stops at the first accepted hit, so its counts cover only the work done until then.
struct BezierDiagnostics {
    /// Node boxes slab-tested (newton) / regions whose sub-net was formed (clipping).
    std::uint32_t boxes_tested = 0;
    /// newton: leaves whose box the ray met; each ends in exactly one of accepted, rejected,
    /// excluded, no_root, not_converged. clipping: terminal regions.
    std::uint32_t leaves_entered = 0;
    /// newton: extra Newton runs of a leaf (seeded on the leaf's corner quad or near a corner)
    /// after the centre-seeded run found no root inside the leaf's own domain.
    std::uint32_t retries = 0;
    /// Newton iterations / clipping steps, summed.
    std::uint32_t iterations = 0;
    /// newton: leaves that contributed an accepted root (a converged root on the patch, within
    /// the tolerance, t in (t_min, t_max]); clipping: terminal regions accepted as hits.
    std::uint32_t accepted = 0;
    /// Converged roots that are not hits: off the patch (not within tol of the ray once moved onto
    /// its boundary) or t outside (t_min, t_max].
    std::uint32_t rejected = 0;
    /// newton: leaves whose centre-seeded run found no root of their own and whose sub-patch
    /// provably misses the ray (the projected control points' hull excludes it, widened by tol).
    std::uint32_t excluded = 0;
    /// newton: leaves given up as "no root here": the iterate left the leaf's window (as in
    /// Martin et al.) or its residual stalled above the tolerance — a heuristic, not proven.
    std::uint32_t no_root = 0;
    /// newton: leaves whose runs hit the iteration cap, or a singular Jacobian, with the residual
    /// above the tolerance. clipping: the step budget or the region stack ran out, or a
    /// minimum-width region's centre was not within 2·tol of the ray — counted only where such a
    /// region could hold a root closer than the reported hit. Non-zero = unresolved.
    std::uint32_t not_converged = 0;
    /// The object-space tolerance of this query (bezier_tolerance); NaN for an invalid query.
    double tolerance = std::numeric_limits<double>::quiet_NaN();

    /// True when some leaf or region was neither resolved to a root nor excluded.
    bool unresolved() const noexcept { return not_converged != 0; }
};

} // namespace rayproof
