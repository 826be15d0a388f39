// conformance/runner/output.cpp
#include "output.hpp"
#include "accel_conformance.hpp" // acceleration families (issue 5)

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace rayproof::conformance {
namespace {

std::ofstream open_out(const std::string& path)
{
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write " + path);
    f << std::setprecision(17);
    return f;
}

std::string fmt(double v, int prec = 3)
{
    char buf[64];
    if (v != 0 && (v >= 1e6 || v < 1e-2)) std::snprintf(buf, sizeof buf, "%.*e", prec - 1, v);
    else std::snprintf(buf, sizeof buf, "%.*f", prec - 1, v);
    return buf;
}

nlohmann::json record_json(const Record& r)
{
    return nlohmann::json{{"method", r.method},         {"precision", r.precision},
                          {"family", r.family},         {"cases", r.cases},
                          {"false_hits", r.false_hits}, {"false_misses", r.false_misses},
                          {"wrong_closest", r.wrong_closest}, {"ulp_median", r.ulp_median},
                          {"ulp_p99", r.ulp_p99},       {"ulp_max", r.ulp_max},
                          {"ns_per_test", r.ns_per_test}};
}

} // namespace

void print_table(std::ostream& os, const Results& results)
{
    std::map<std::string, std::vector<const Row*>> by_family;
    std::vector<std::string> order;
    for (const Row& r : results.rows) {
        if (!by_family.count(r.record.family)) order.push_back(r.record.family);
        by_family[r.record.family].push_back(&r);
    }
    char line[256];
    for (const std::string& f : order) {
        os << "\n== family " << f << " ==\n";
        std::snprintf(line, sizeof line, "%-16s %-7s %9s %9s %9s %9s %10s %10s %10s %9s\n", "method", "prec",
                      "cases", "false_hit", "false_mis", "wrong_cl", "ulp_med", "ulp_p99", "ulp_max", "ns/test");
        os << line;
        for (const Row* row : by_family[f]) {
            const Record& r = row->record;
            std::snprintf(line, sizeof line, "%-16s %-7s %9llu %9llu %9llu %9llu %10s %10s %10s %9s\n",
                          r.method.c_str(), r.precision.c_str(), (unsigned long long)r.cases,
                          (unsigned long long)r.false_hits, (unsigned long long)r.false_misses,
                          (unsigned long long)r.wrong_closest, fmt(r.ulp_median).c_str(),
                          fmt(r.ulp_p99).c_str(), fmt(r.ulp_max).c_str(), fmt(r.ns_per_test).c_str());
            os << line;
        }
    }
}

namespace {

struct MeshFamily {
    std::string mesh, aim;
};

// "mesh_<name>_<vertex|edge>" -> {name, aim}; nothing for other families.
bool split_mesh_family(const std::string& f, MeshFamily& out)
{
    if (f.rfind("mesh_", 0) != 0) return false;
    const auto us = f.rfind('_');
    if (us == std::string::npos || us <= 5) return false;
    out.mesh = f.substr(5, us - 5);
    out.aim = f.substr(us + 1);
    return true;
}

double per_million(std::uint64_t n, std::uint64_t cases) { return cases ? 1e6 * double(n) / double(cases) : 0.0; }

} // namespace

void print_watertightness(std::ostream& os, const Results& results)
{
    char line[256];
    bool header = false;
    for (const Row& row : results.rows) {
        MeshFamily mf;
        if (!split_mesh_family(row.record.family, mf)) continue;
        if (!header) {
            os << "\n== watertightness: rays aimed exactly at vertices and edges of closed meshes ==\n"
                  "(hole: no hit although the ray passes through the surface; touch: a missed silhouette contact)\n";
            std::snprintf(line, sizeof line, "%-16s %-7s %-18s %-6s %8s %7s %7s %9s %10s\n", "method", "prec", "mesh",
                          "aim", "rays", "holes", "touch", "dup_hits", "holes/1e6");
            os << line;
            header = true;
        }
        const Record& r = row.record;
        const Diagnostics& d = row.diag;
        std::snprintf(line, sizeof line, "%-16s %-7s %-18s %-6s %8llu %7llu %7llu %9llu %10s\n", r.method.c_str(),
                      r.precision.c_str(), mf.mesh.c_str(), mf.aim.c_str(), (unsigned long long)r.cases,
                      (unsigned long long)d.holes, (unsigned long long)d.touch_misses,
                      (unsigned long long)d.duplicate_hits, fmt(per_million(d.holes, r.cases)).c_str());
        os << line;
    }
}

void write_watertightness_csv(const std::string& path, const Results& results)
{
    auto f = open_out(path);
    f << "method,precision,mesh,aim,rays,holes,touch_misses,duplicate_hits,excluded_edge_on,false_hits,"
         "wrong_closest,holes_per_million\n";
    for (const Row& row : results.rows) {
        MeshFamily mf;
        if (!split_mesh_family(row.record.family, mf)) continue;
        const Record& r = row.record;
        const Diagnostics& d = row.diag;
        f << r.method << ',' << r.precision << ',' << mf.mesh << ',' << mf.aim << ',' << r.cases << ',' << d.holes
          << ',' << d.touch_misses << ',' << d.duplicate_hits << ',' << d.excluded_edge_on << ',' << r.false_hits
          << ',' << r.wrong_closest << ',' << per_million(d.holes, r.cases) << '\n';
    }
}

void print_contracts(std::ostream& os, const std::vector<ContractCheck>& checks)
{
    std::size_t failed = 0;
    for (const auto& c : checks)
        if (!c.passed) {
            ++failed;
            os << "CONTRACT BROKEN: " << c.contract << " — " << c.method << " " << c.precision << " "
               << c.family << ": " << c.detail << "\n";
        }
    if (failed == 0) os << "all " << checks.size() << " contract checks passed\n";
    else os << failed << " of " << checks.size() << " contract checks failed\n";
}

void write_json(const std::string& path, const Results& results)
{
    nlohmann::json arr = nlohmann::json::array();
    for (const Row& r : results.rows) arr.push_back(record_json(r.record));
    open_out(path) << arr.dump(2) << "\n";
}

void write_csv(const std::string& path, const Results& results)
{
    auto f = open_out(path);
    f << "method,precision,family,cases,false_hits,false_misses,wrong_closest,ulp_median,ulp_p99,ulp_max,"
         "ns_per_test\n";
    for (const Row& row : results.rows) {
        const Record& r = row.record;
        f << r.method << ',' << r.precision << ',' << r.family << ',' << r.cases << ',' << r.false_hits << ','
          << r.false_misses << ',' << r.wrong_closest << ',' << r.ulp_median << ',' << r.ulp_p99 << ','
          << r.ulp_max << ',' << r.ns_per_test << '\n';
    }
}

void write_contract_json(const std::string& path, const Results& results, const std::vector<ContractCheck>& checks)
{
    nlohmann::json j;
    j["passed"] = all_passed(checks);
    j["seconds"] = results.seconds;
    for (const auto& c : checks)
        j["checks"].push_back({{"contract", c.contract}, {"method", c.method}, {"precision", c.precision},
                               {"family", c.family}, {"passed", c.passed}, {"detail", c.detail}});
    for (const Row& row : results.rows) {
        const Diagnostics& d = row.diag;
        nlohmann::json r = record_json(row.record);
        r["hits_compared"] = d.hits_compared;
        r["nan_hits"] = d.nan_hits;
        r["invalid_hits"] = d.invalid_hits;
        r["bound_violations"] = d.bound_violations;
        r["bounded_hits"] = d.bounded_hits;
        r["exact_ties"] = d.exact_ties;
        r["occluded_mismatch"] = d.occluded_mismatch;
        r["loose_bounds"] = d.loose_bounds;
        r["duplicate_hits"] = d.duplicate_hits;
        r["excluded_edge_on"] = d.excluded_edge_on;
        r["holes"] = d.holes;
        r["touch_misses"] = d.touch_misses;
        r["malformed_spans"] = d.malformed_spans;
        r["root_list_violations"] = d.root_list_violations;
        r["bezier_undecided"] = d.bezier_undecided;
        r["bezier_failures"] = d.bezier_failures;
        r["bezier_silent_misses"] = d.bezier_silent_misses;
        r["bezier_far_hits"] = d.bezier_far_hits;
        r["max_bound_ulps"] = d.max_bound_ulps;
        j["rows"].push_back(r);
    }
    open_out(path) << j.dump(2) << "\n";
}

void write_stability_csv(const std::string& path, const Results& results)
{
    auto f = open_out(path);
    f << "method,precision,log10_ratio_lo,log10_ratio_hi,cases,misclassified,ulp_median,ulp_p99,ulp_max\n";
    for (const StabilityBin& s : results.stability)
        f << s.method << ',' << s.precision << ',' << s.log10_ratio_lo << ',' << s.log10_ratio_hi << ','
          << s.cases << ',' << s.misclassified << ',' << s.ulp_median << ',' << s.ulp_p99 << ',' << s.ulp_max
          << '\n';
}

void write_error_images(const std::string& dir, const Results& results)
{
    std::map<std::string, std::vector<const ErrorImage*>> by_precision;
    for (const ErrorImage& img : results.images) by_precision[img.precision].push_back(&img);
    for (const auto& [prec, imgs] : by_precision) {
        if (imgs.empty()) continue;
        auto f = open_out(dir + "/error_image_" + prec + ".csv");
        const ErrorImage& first = *imgs.front();
        f << "# sphereflake level " << first.level << ", " << first.width << "x" << first.height
          << " primary rays; code 0 agree, 1 false hit, 2 false miss, 3 wrong sphere\n";
        f << "x,y,oracle_hit";
        for (const ErrorImage* img : imgs) f << ',' << img->method << "_code," << img->method << "_ulp";
        f << '\n';
        for (int y = 0; y < first.height; ++y)
            for (int x = 0; x < first.width; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(first.width) + std::size_t(x);
                f << x << ',' << y << ',' << int(first.oracle_hit[i]);
                for (const ErrorImage* img : imgs) f << ',' << int(img->code[i]) << ',' << img->ulp[i];
                f << '\n';
            }
    }
}

// ---- acceleration structures and Embree (issue 5) ----------------------------------------------

namespace {

/// One method × scene × kind (or kind "all": every kind of the scene pooled).
struct AccelPool {
    const AccelRow* first = nullptr;
    std::string kind;
    AccelRow sum;
    double closest_ns_total = 0, any_ns_total = 0; // Σ rays·ns
};

void add_pool(AccelPool& p, const AccelRow& r)
{
    if (!p.first) p.first = &r;
    AccelRow& s = p.sum;
    s.rays += r.rays;
    s.false_hits += r.false_hits;
    s.false_misses += r.false_misses;
    s.wrong_closest += r.wrong_closest;
    s.exact_ties += r.exact_ties;
    s.band_ties += r.band_ties;
    s.holes += r.holes;
    s.nan_hits += r.nan_hits;
    s.interval_end_errors += r.interval_end_errors;
    s.bound_violations += r.bound_violations;
    s.occlusion_false_hits += r.occlusion_false_hits;
    s.occlusion_false_misses += r.occlusion_false_misses;
    s.occluded_mismatch += r.occluded_mismatch;
    s.brute_mismatch += r.brute_mismatch;
    p.closest_ns_total += double(r.rays) * r.ns_closest;
    p.any_ns_total += double(r.rays) * r.ns_any;
}

// Pools in first-appearance order: per method × scene ("all") and, if per_kind, × kind.
std::vector<AccelPool> accel_pools(const AccelResults& results, bool per_kind)
{
    std::vector<AccelPool> pools;
    std::map<std::string, std::size_t> at;
    for (const AccelRow& r : results.rows) {
        const std::string kind = per_kind ? r.kind : std::string("all");
        const std::string key = r.method + '|' + r.scene + '|' + kind;
        auto it = at.find(key);
        if (it == at.end()) {
            it = at.emplace(key, pools.size()).first;
            pools.emplace_back();
            pools.back().kind = kind;
        }
        add_pool(pools[it->second], r);
    }
    return pools;
}

double mrays(double rays, double ns_total) { return ns_total > 0 ? 1e3 * rays / ns_total : 0.0; }
double rate(std::uint64_t n, std::uint64_t rays) { return rays ? double(n) / double(rays) : 0.0; }

} // namespace

void write_accel_csv(const std::string& path, const AccelResults& results)
{
    auto f = open_out(path);
    f << "method,structure,primitive,scene,kind,rayproof,rays,mrays_per_s,mrays_per_s_any,false_miss_rate,"
         "false_hit_rate,false_misses,false_hits,wrong_closest,exact_ties,band_ties,holes,occlusion_false_misses,"
         "occlusion_false_hits,occluded_mismatch,brute_mismatch,interval_end_errors,build_seconds,memory_bytes,"
         "bytes_per_primitive,primitives\n";
    std::vector<AccelPool> pools = accel_pools(results, false);
    const std::vector<AccelPool> kinds = accel_pools(results, true);
    pools.insert(pools.end(), kinds.begin(), kinds.end());
    for (const AccelPool& p : pools) {
        const AccelRow& r = *p.first;
        const AccelRow& s = p.sum;
        f << r.method << ',' << r.structure << ',' << r.primitive << ',' << r.scene << ',' << p.kind << ','
          << (r.rayproof ? 1 : 0) << ',' << s.rays << ',' << mrays(double(s.rays), p.closest_ns_total) << ','
          << mrays(double(s.rays), p.any_ns_total) << ',' << rate(s.false_misses, s.rays) << ','
          << rate(s.false_hits, s.rays) << ',' << s.false_misses << ',' << s.false_hits << ',' << s.wrong_closest
          << ',' << s.exact_ties << ',' << s.band_ties << ',' << s.holes << ',' << s.occlusion_false_misses << ','
          << s.occlusion_false_hits << ',' << s.occluded_mismatch << ',' << s.brute_mismatch << ','
          << s.interval_end_errors << ',' << r.build_seconds << ',' << r.memory_bytes << ','
          << (r.primitives ? double(r.memory_bytes) / double(r.primitives) : 0.0) << ',' << r.primitives << '\n';
    }
}

void print_accel(std::ostream& os, const AccelResults& results)
{
    if (results.rows.empty()) return;
    os << "\n== acceleration structures and Embree: closest hit vs the exact oracle (float, all ray kinds pooled) ==\n"
          "(Mrays/s: one thread; occl: any-hit false misses/hits; brute: answers differing from brute force)\n";
    char line[256];
    std::snprintf(line, sizeof line, "%-26s %-18s %9s %8s %8s %8s %8s %9s %9s %7s %9s\n", "method", "scene", "rays",
                  "Mrays/s", "f_miss", "f_hit", "wrong", "ties", "occl m/h", "brute", "build_ms");
    os << line;
    for (const AccelPool& p : accel_pools(results, false)) {
        const AccelRow& r = *p.first;
        const AccelRow& s = p.sum;
        const std::string occl = std::to_string(s.occlusion_false_misses) + "/" + std::to_string(s.occlusion_false_hits);
        std::snprintf(line, sizeof line, "%-26s %-18s %9llu %8s %8llu %8llu %8llu %8llu %9s %7s %9s\n",
                      r.method.c_str(), r.scene.c_str(), (unsigned long long)s.rays,
                      fmt(mrays(double(s.rays), p.closest_ns_total)).c_str(), (unsigned long long)s.false_misses,
                      (unsigned long long)s.false_hits, (unsigned long long)s.wrong_closest,
                      (unsigned long long)(s.exact_ties + s.band_ties), occl.c_str(),
                      r.rayproof ? std::to_string(s.brute_mismatch).c_str() : "n/a", fmt(1e3 * r.build_seconds).c_str());
        os << line;
    }
    os << "reference culling checked on " << results.reference_checked << " rays, "
       << results.reference_mismatch << " mismatches; accel families " << results.seconds << " s\n";
}
// ---- end acceleration -----------------------------------------------------------------------------

// ---- grid and octree cell sequences (issue 5; cell_conformance.hpp) ------------------------------
namespace {

// "grid_<n>[_aimed]" / "octree_<depth>" -> n (2^depth for octrees); 0 for other grid families.
std::uint64_t cell_family_n(const std::string& f)
{
    const bool octree = f.rfind("octree_", 0) == 0;
    const std::size_t at = octree ? 7 : 5;
    std::size_t end = at;
    while (end < f.size() && f[end] >= '0' && f[end] <= '9') ++end;
    if (end == at) return 0;
    const std::uint64_t v = std::stoull(f.substr(at, end - at));
    return octree ? (std::uint64_t(1) << v) : v;
}

} // namespace

void write_cell_mismatch_csv(const std::string& path, const Results& results)
{
    auto f = open_out(path);
    f << "method,precision,family,structure,n,aimed,rays,mismatched,mismatch_share,skipped,extra,wrong_order,"
         "invalid_reported,non_finite_t,contract_breaches,ns_per_ray\n";
    for (const Row& row : results.rows) {
        const Record& r = row.record;
        const bool grid = r.family.rfind("grid_", 0) == 0, octree = r.family.rfind("octree_", 0) == 0;
        if (!grid && !octree) continue;
        const bool aimed = r.family.size() > 6 && r.family.compare(r.family.size() - 6, 6, "_aimed") == 0;
        const std::uint64_t bad = r.false_misses + r.false_hits + r.wrong_closest;
        f << r.method << ',' << r.precision << ',' << r.family << ',' << (grid ? "grid" : "octree") << ','
          << cell_family_n(r.family) << ',' << (aimed ? 1 : 0) << ',' << r.cases << ',' << bad << ','
          << (r.cases ? double(bad) / double(r.cases) : 0.0) << ',' << r.false_misses << ',' << r.false_hits << ','
          << r.wrong_closest << ',' << row.diag.invalid_hits << ',' << row.diag.nan_hits << ','
          << row.diag.bound_violations << ',' << r.ns_per_test << '\n';
    }
}
// ---- end grid and octree cell sequences -------------------------------------------------------------

} // namespace rayproof::conformance
