// conformance/runner/contracts.cpp
#include "contracts.hpp"
#include "accel_conformance.hpp" // acceleration families (issue 5)

#include <cstdint>
#include <sstream>

namespace rayproof::conformance {
namespace {

void add(std::vector<ContractCheck>& out, const Record& r, const std::string& contract, bool ok,
         const std::string& detail)
{
    out.push_back(ContractCheck{contract, r.method, r.precision, r.family, ok, detail});
}

std::string count(const char* what, unsigned long long n)
{
    std::ostringstream s;
    s << what << " = " << n;
    return s.str();
}

} // namespace

std::vector<ContractCheck> check_contracts(const Results& results)
{
    std::vector<ContractCheck> out;
    bool naive_float_far_miss = false, have_naive_float_far = false;
    std::uint64_t mt_vertex_holes = 0, naive_node_misses = 0;
    bool have_mt_vertex = false, have_naive_node = false;
    bool have_torus_naive_far = false;   // tori
    bool have_quadric_far = false, have_quadric_general = false; // quadrics
    std::uint64_t quadric_naive_far_wrong = 0, quadric_naive_general_misses = 0; // quadrics
    std::uint64_t torus_naive_far_wrong = 0; // tori
    bool have_cells_aw_aimed = false;          // cell sequences
    std::uint64_t cells_aw_aimed_mismatch = 0; // cell sequences
    for (const Row& row : results.rows) {
        const Record& r = row.record;
        const Diagnostics& d = row.diag;
        // Every method: never a NaN/inf hit, invalid inputs are misses, occluded == intersect.
        add(out, r, "no non-finite hit", d.nan_hits == 0, count("non-finite hits", d.nan_hits));
        add(out, r, "invalid input is a miss", d.invalid_hits == 0, count("hits on invalid input", d.invalid_hits));
        add(out, r, "occluded agrees with intersect", d.occluded_mismatch == 0,
            count("disagreements", d.occluded_mismatch));
        if (r.method == "certified") {
            add(out, r, "exact classification", r.false_hits == 0 && r.false_misses == 0,
                count("false hits", r.false_hits) + ", " + count("false misses", r.false_misses));
            add(out, r, "exact closest", r.wrong_closest == 0, count("wrong closest", r.wrong_closest));
            add(out, r, "t within t_error", d.bound_violations == 0 && d.bounded_hits == d.hits_compared,
                count("violations", d.bound_violations) + ", " + count("hits without bound", d.hits_compared - d.bounded_hits));
            add(out, r, "t_error <= 2^-45 |t| + 1 ULP", d.loose_bounds == 0, count("looser bounds", d.loose_bounds));
        }
        const bool mesh_family = r.family.rfind("mesh_", 0) == 0;
        if (r.method == "watertight") {
            if (mesh_family)
                add(out, r, "watertight: no holes on closed meshes", d.holes == 0,
                    count("holes", d.holes) + ", " + count("touch misses (allowed)", d.touch_misses));
            add(out, r, "t within t_error", d.bound_violations == 0, count("violations", d.bound_violations));
        }
        // CSG (issue 4): nothing exact is claimed for the library's CSG (measured only); its span
        // lists must always be well formed (csg/span.hpp).
        if (r.family == "csg")
            add(out, r, "csg: spans well formed", d.malformed_spans == 0, count("malformed span lists", d.malformed_spans));
        // ---- quadrics (issue 4; docs/numerics_quadric.md, docs/conformance.md "Quadrics") -------
        // No quadric method claims an accuracy or classification bound (all "measured only").
        // Claimed for all, beyond the checks above: Hit::t_error = +inf; quadric_roots() well
        // formed, a hit's t in (t_min, t_max] and one of the method's roots, the first in the
        // window for shapes without an extent (quadric_conformance.cpp: root_list_violations).
        if (r.family.rfind("quadric_", 0) == 0 || r.family == "cone_apex" || r.family == "ellipsoid_aspect") {
            add(out, r, "quadric: t_error = +inf (no bound claimed)", d.bounded_hits == 0,
                count("hits with a finite t_error", d.bounded_hits));
            add(out, r, "quadric: hit is a method root in (t_min, t_max], roots well formed", d.root_list_violations == 0,
                count("violations", d.root_list_violations));
            if (r.method == "naive" && r.precision == "float" && r.family == "quadric_far_tiny") {
                have_quadric_far = true;
                quadric_naive_far_wrong = r.false_hits + r.false_misses;
            }
            if (r.method == "naive" && r.family == "quadric_general") {
                have_quadric_general = true;
                quadric_naive_general_misses += r.false_misses;
            }
        }
        // ---- end quadrics -------------------------------------------------------------------------
        // ---- tori (issue 4; docs/numerics_torus.md, docs/conformance.md "Tori") ----------------
        // No torus method claims an accuracy or classification bound (measured only). Claimed for
        // all: invalid input is a miss, finite t, occluded == intersect (the checks above); a
        // reported t and every torus_roots() entry inside (t_min, t_max], sorted, t = first root;
        // Hit::t_error = +inf (a finite one would have to hold).
        if (r.family.rfind("torus_", 0) == 0) {
            add(out, r, "torus: roots inside the window, sorted, t = first root", d.root_list_violations == 0,
                count("violations", d.root_list_violations));
            add(out, r, "torus: t within t_error (if finite)", d.bound_violations == 0,
                count("violations", d.bound_violations) + ", " + count("hits with a finite bound", d.bounded_hits));
            if (r.method == "naive" && r.precision == "float" && r.family == "torus_far") {
                have_torus_naive_far = true;
                torus_naive_far_wrong = r.false_misses + r.false_hits + (r.ulp_max > 1e3 ? 1 : 0);
            }
        }
        // ---- end tori ---------------------------------------------------------------------------
        // ---- Bézier patches (issue 4; docs/numerics_bezier.md, docs/conformance.md "Bézier patches") --
        // Both methods: every reported hit lies within 4·tol of S(Hit::u, Hit::v) (certified by the
        // reference's enclosure of the distance). clipping: an exact root is never clipped away, so
        // no false miss out of the tolerance band (|cos| >= 0.05, farther than 16·tol/|cos| from a
        // free edge) without a failure report (BezierDiagnostics::unresolved). newton claims no
        // completeness: its false misses are measured only.
        if (r.family.rfind("bezier_", 0) == 0) {
            add(out, r, "bezier: hit within 4 tol of S(u, v)", d.bezier_far_hits == 0,
                count("hits beyond 4 tol", d.bezier_far_hits));
            if (r.method == "clipping")
                add(out, r, "bezier clipping: no silent false miss out of the band", d.bezier_silent_misses == 0,
                    count("silent false misses", d.bezier_silent_misses) + ", " +
                        count("undecided (excluded)", d.bezier_undecided));
        }
        // ---- end Bézier patches -------------------------------------------------------------------
        // ---- grid and octree cell sequences (issue 5; cell_conformance.hpp, docs/conformance.md
        // "Grid and octree cell sequences") ------------------------------------------------------
        // Every traversal: invalid rays visit nothing, no non-finite t_enter/t_exit (the checks
        // above, from invalid_hits / nan_hits), indices in range, at most the hard cap of cells,
        // non-decreasing intervals (bound_violations). The exact traversals (grid exact, octree
        // exact), float and double: exactly the normative sequence. The others: measured only.
        if (r.family.rfind("grid_", 0) == 0 || r.family.rfind("octree_", 0) == 0) {
            add(out, r, "cells: indices in range, capped length, ordered intervals", d.bound_violations == 0,
                count("rays with a breach", d.bound_violations));
            if (r.method == "exact")
                add(out, r, "cells: exact traversal equals the exact cell sequence",
                    r.false_hits + r.false_misses + r.wrong_closest == 0,
                    count("skipped", r.false_misses) + ", " + count("extra", r.false_hits) + ", " +
                        count("wrong order", r.wrong_closest) + " of " + count("rays", r.cases));
            if (r.method == "amanatides_woo" && r.family.size() > 6 &&
                r.family.compare(r.family.size() - 6, 6, "_aimed") == 0 && r.family != "grid_1_aimed") {
                have_cells_aw_aimed = true;
                cells_aw_aimed_mismatch += r.false_hits + r.false_misses + r.wrong_closest;
            }
        }
        // ---- end cell sequences ----------------------------------------------------------------------
        if (r.method == "robust" && r.family == "box_node")
            add(out, r, "conservative: no false misses", r.false_misses == 0, count("false misses", r.false_misses));
        if (r.method == "moller_trumbore" && mesh_family && r.family.size() > 7 &&
            r.family.compare(r.family.size() - 7, 7, "_vertex") == 0) {
            have_mt_vertex = true;
            mt_vertex_holes += d.holes;
        }
        if (r.method == "naive" && r.family == "box_node") {
            have_naive_node = true;
            naive_node_misses += r.false_misses;
        }
        if (r.method == "naive" && r.precision == "float" && r.family == "far_tiny") {
            have_naive_float_far = true;
            naive_float_far_miss = r.false_misses > 0;
        }
    }
    // Harness sanity: the lecture's failure must be visible, or the generator/oracle is wrong.
    if (have_naive_float_far) {
        Record r;
        r.method = "naive";
        r.precision = "float";
        r.family = "far_tiny";
        add(out, r, "sanity: naive float misses far tiny spheres", naive_float_far_miss,
            naive_float_far_miss ? "false misses present" : "no false misses: cases too easy or oracle wrong");
    }
    if (have_torus_naive_far) { // tori: the documented failure of naive (far float tori) must show
        Record r;
        r.method = "naive";
        r.precision = "float";
        r.family = "torus_far";
        add(out, r, "sanity: naive float fails on far tori", torus_naive_far_wrong > 0,
            torus_naive_far_wrong > 0 ? count("misclassified (+1 if max ULP > 1e3)", torus_naive_far_wrong)
                                      : "no failures: cases too easy or oracle wrong");
    }
    if (have_quadric_far) { // quadrics: the documented far-shape failure of naive in float must show
        Record r;
        r.method = "naive";
        r.precision = "float";
        r.family = "quadric_far_tiny";
        add(out, r, "sanity: naive float misclassifies far tiny quadrics", quadric_naive_far_wrong > 0,
            quadric_naive_far_wrong > 0 ? count("misclassified", quadric_naive_far_wrong)
                                        : "none: cases too easy or oracle wrong");
    }
    if (have_cells_aw_aimed) { // cell sequences: the paper's one-axis step at ties must show
        Record r;
        r.method = "amanatides_woo";
        r.family = "grid_*_aimed";
        add(out, r, "sanity: Amanatides-Woo differs on rays through edges and corners", cells_aw_aimed_mismatch > 0,
            cells_aw_aimed_mismatch > 0 ? count("rays with another sequence", cells_aw_aimed_mismatch)
                                        : "none: aimed rays not really through edges/corners?");
    }
    if (have_quadric_general) { // quadrics: naive loses the root of A = 0 (every ray against a plane)
        Record r;
        r.method = "naive";
        r.family = "quadric_general";
        add(out, r, "sanity: naive loses A = 0 roots (planes, paraboloid axes)", quadric_naive_general_misses > 0,
            quadric_naive_general_misses > 0 ? count("false misses", quadric_naive_general_misses)
                                             : "none: no planes generated, or naive changed");
    }
    if (have_mt_vertex) {
        Record r;
        r.method = "moller_trumbore";
        r.family = "mesh_*_vertex";
        add(out, r, "sanity: Möller–Trumbore has holes on vertex-aimed rays", mt_vertex_holes > 0,
            mt_vertex_holes > 0 ? count("holes", mt_vertex_holes) : "no holes: rays not really through vertices?");
    }
    if (have_naive_node) {
        Record r;
        r.method = "naive";
        r.family = "box_node";
        add(out, r, "sanity: the naive slab test misses box corners", naive_node_misses > 0,
            naive_node_misses > 0 ? count("false misses", naive_node_misses) : "no false misses: corners not hit exactly?");
    }
    return out;
}

// ---- acceleration structures and Embree (issue 5; docs/conformance.md "Acceleration structures
// and Embree") ----------------------------------------------------------------------------------
// Every rayproof structure with the certified sphere method / the watertight triangle method:
// conservative (no false misses for closest hit and any hit), transparent (bit-identical to brute
// force with the same primitive method), t within t_error; spheres (certified: exact
// classification) also no false hits. Embree rows: measured only, no check.
std::vector<ContractCheck> check_accel_contracts(const AccelResults& results)
{
    std::vector<ContractCheck> out;
    for (const AccelRow& a : results.rows) {
        if (!a.rayproof) continue;
        auto add_accel = [&](const std::string& contract, bool ok, const std::string& detail) {
            out.push_back(ContractCheck{contract, a.method, "float", a.family, ok, detail});
        };
        add_accel("accel: no false misses (closest hit)", a.false_misses == 0,
                  count("false misses", a.false_misses) + ", " + count("holes", a.holes));
        add_accel("accel: no false misses (any hit vs exact occlusion)", a.occlusion_false_misses == 0,
                  count("false misses", a.occlusion_false_misses));
        add_accel("accel: structure transparent (bit-identical to brute force)", a.brute_mismatch == 0,
                  count("mismatches", a.brute_mismatch));
        add_accel("accel: t within t_error", a.bound_violations == 0, count("violations", a.bound_violations));
        if (a.primitive == "triangle") // watertight: exact classification up to t at an interval end
            add_accel("accel: watertight false hits / wrong closest only at an interval end",
                      a.false_hits + a.wrong_closest == a.interval_end_errors,
                      count("false hits", a.false_hits) + ", " + count("wrong closest", a.wrong_closest) + ", " +
                          count("explained by t within t_error of t_min or t_max", a.interval_end_errors));
        if (a.primitive == "sphere")
            add_accel("accel: certified spheres, no false hits", a.false_hits == 0 && a.occlusion_false_hits == 0,
                      count("false hits", a.false_hits) + ", " + count("occlusion false hits", a.occlusion_false_hits));
    }
    if (results.reference_checked > 0) {
        ContractCheck c{"accel harness: culled brute-force reference == full brute force", "reference", "float",
                        "accel_*", results.reference_mismatch == 0,
                        count("mismatches", results.reference_mismatch) + " of " +
                            count("sampled rays", results.reference_checked)};
        out.push_back(c);
    }
    return out;
}
// ---- end acceleration ---------------------------------------------------------------------------

bool all_passed(const std::vector<ContractCheck>& checks)
{
    for (const auto& c : checks)
        if (!c.passed) return false;
    return true;
}

} // namespace rayproof::conformance
