// conformance/runner/contracts.cpp
#include "contracts.hpp"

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

std::vector<ContractCheck> check_sphere_contracts(const Results& results)
{
    std::vector<ContractCheck> out;
    bool naive_float_far_miss = false, have_naive_float_far = false;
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
            add(out, r, "exact closest sphere", r.wrong_closest == 0, count("wrong closest", r.wrong_closest));
            add(out, r, "t within t_error", d.bound_violations == 0 && d.bounded_hits == d.hits_compared,
                count("violations", d.bound_violations) + ", " + count("hits without bound", d.hits_compared - d.bounded_hits));
            add(out, r, "t_error <= 2^-45 |t| + 1 ULP", d.loose_bounds == 0, count("looser bounds", d.loose_bounds));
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
    return out;
}

bool all_passed(const std::vector<ContractCheck>& checks)
{
    for (const auto& c : checks)
        if (!c.passed) return false;
    return true;
}

} // namespace rayproof::conformance
