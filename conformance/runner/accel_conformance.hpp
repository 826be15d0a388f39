// conformance/runner/accel_conformance.hpp — issue 5's acceleration families: every rayproof
// structure (with the certified sphere method / the watertight triangle method) and Embree
// (default and ROBUST) against the exact oracle's closest hit and occlusion, and every structure
// against brute force with the same primitive method (the structure must be transparent).
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "contracts.hpp"
#include "planar_conformance.hpp" // NamedMesh
#include "results.hpp"

namespace rayproof::conformance {

/// One method × scene × ray family of the acceleration families (float rays and primitives).
struct AccelRow {
    std::string method;    ///< e.g. "bvh_binned/certified", "embree_robust"
    std::string structure; ///< "bvh_binned", "bvh_sweep", "sphere_tree", "grid", "octree", "embree_fast", ...
    std::string primitive; ///< "sphere" or "triangle"
    std::string scene;     ///< "flake_L4", "elephant", "iflake_L3", ...
    std::string family;    ///< the conformance family, "accel_<scene>_<kind>" (kind: primary, vertex, ...)
    std::string kind;      ///< the ray kind
    bool rayproof = true;  ///< false for Embree (measured only)
    std::uint64_t rays = 0;
    // Closest hit against the exact oracle.
    std::uint64_t false_hits = 0, false_misses = 0, wrong_closest = 0;
    std::uint64_t exact_ties = 0; ///< another primitive at exactly the closest exact t (agreement)
    std::uint64_t band_ties = 0;  ///< another primitive within the method's declared t_error band
    std::uint64_t holes = 0;      ///< triangles: false misses where the ray passes through the surface
    std::uint64_t nan_hits = 0;   ///< hits with a non-finite t or normal (counted as false hits too)
    /// rayproof: false hits and wrong closest whose reported primitive is not hit exactly in the
    /// interval but whose reported t is within its t_error of t_min or t_max — what the watertight
    /// method's contract allows (its interval test uses the computed t): origins within rounding
    /// of another triangle's plane (secondary rays next to sharp edges).
    std::uint64_t interval_end_errors = 0;
    std::uint64_t bound_violations = 0; ///< agreed hits with |t - t_exact| > Hit::t_error
    // Any hit against exact occlusion of the same segment.
    std::uint64_t occlusion_false_hits = 0, occlusion_false_misses = 0;
    std::uint64_t occluded_mismatch = 0; ///< occluded() != intersect().has_value()
    // Transparency: the structure's answer against brute force with the same primitive method
    // (different primitive, different t bits, or hit/miss disagreement). Embree: not applicable.
    std::uint64_t brute_mismatch = 0;
    double ns_closest = 0, ns_any = 0; ///< single thread, per ray (min-time loop)
    double build_seconds = 0;
    std::size_t memory_bytes = 0, primitives = 0;
};

struct AccelResults {
    std::vector<AccelRow> rows;
    /// Harness check: the brute-force reference over the harness's candidate culling
    /// (CandidateBvh) equals brute force over every triangle on a sample of rays.
    std::uint64_t reference_checked = 0, reference_mismatch = 0;
    double seconds = 0;
};

/// The names of the families (for --families): accel (all), accel_flake, accel_mesh, and
/// accel_<scene>_<kind> individually.
const std::vector<std::string>& accel_family_groups();

/// Runs the acceleration families: sphereflake levels 3 and 4 (kinds primary, random,
/// silhouette, diffuse, shadow) and every mesh of `meshes` plus the icosphere flake iflake_L3
/// (kinds vertex, edge, random, diffuse, shadow). Base sizes at scale 1: flake 100k primary, 50k of
/// each other kind per level; meshes 40k vertex, 40k edge, 20k of each other kind per mesh (about
/// 1.9M rays with the report's meshes). Appends one Row per method × family to results.rows
/// (precision "float"; ns_per_test = ns per ray) and returns the detailed rows.
AccelResults run_accel_conformance(const Options& options, const std::vector<NamedMesh>& meshes, Results& results);

/// The contracts of the acceleration families (defined in contracts.cpp): every rayproof structure
/// 0 false misses (closest hit and any hit) and exact agreement with brute force; the harness's
/// reference culling matches full brute force. Embree rows are measured only.
std::vector<ContractCheck> check_accel_contracts(const AccelResults& results);

/// accel.csv (defined in output.cpp): per method × scene (all kinds pooled) and per method × scene
/// × kind: rays, Mrays/s (single thread), false-miss and false-hit rates, wrong closest, ties,
/// occlusion errors, brute-force mismatches, build time, memory per primitive.
void write_accel_csv(const std::string& path, const AccelResults& results);
/// The summary table on screen (defined in output.cpp), pooled per method × scene.
void print_accel(std::ostream& os, const AccelResults& results);

} // namespace rayproof::conformance
