// conformance/runner/contracts.cpp
#include "contracts.hpp"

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

bool all_passed(const std::vector<ContractCheck>& checks)
{
    for (const auto& c : checks)
        if (!c.passed) return false;
    return true;
}

} // namespace rayproof::conformance
