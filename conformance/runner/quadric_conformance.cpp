// conformance/runner/quadric_conformance.cpp — the quadric families (issue 4): every
// quadric_method against the exact quadric oracle, per shape kind mixed in one row per family.
#include "quadric_conformance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <rayproof/quadric/intersect.hpp>

#include "oracle_inputs.hpp"
#include "parallel.hpp"
#include "quadric_cases.hpp"
#include "quadric_oracle.hpp"
#include "shape_runner.hpp"
#include "statistics.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

template <class T>
void put3(double (&out)[3], const Vec3<T>& v)
{
    for (int i = 0; i < 3; ++i) out[i] = double(v[i]);
}

// The shapes exactly as stored (float values widened exactly).
template <class T>
ro::QuadricInput input(const Quadric<T>& q)
{
    ro::QuadricInput in{};
    in.qxx = double(q.qxx);
    in.qyy = double(q.qyy);
    in.qzz = double(q.qzz);
    in.qxy = double(q.qxy);
    in.qxz = double(q.qxz);
    in.qyz = double(q.qyz);
    put3(in.b, q.b);
    in.c = double(q.c);
    return in;
}

template <class T>
ro::CylinderInput input(const Cylinder<T>& c)
{
    ro::CylinderInput in{};
    put3(in.base, c.base);
    put3(in.axis, c.axis);
    in.radius = double(c.radius);
    in.finite = c.finite;
    return in;
}

template <class T>
ro::ConeInput input(const Cone<T>& c)
{
    ro::ConeInput in{};
    put3(in.base, c.base);
    in.base_radius = double(c.base_radius);
    put3(in.apex, c.apex);
    in.apex_radius = double(c.apex_radius);
    return in;
}

template <class T>
ro::EllipsoidInput input(const Ellipsoid<T>& e)
{
    ro::EllipsoidInput in{};
    put3(in.center, e.center);
    put3(in.radii, e.radii);
    return in;
}

ro::QuadricAnswer solve(const ro::RayInput& r, const ro::QuadricInput& s, ro::Precision p) { return ro::solve_quadric(r, s, p); }
ro::QuadricAnswer solve(const ro::RayInput& r, const ro::CylinderInput& s, ro::Precision p) { return ro::solve_cylinder(r, s, p); }
ro::QuadricAnswer solve(const ro::RayInput& r, const ro::ConeInput& s, ro::Precision p) { return ro::solve_cone(r, s, p); }
ro::QuadricAnswer solve(const ro::RayInput& r, const ro::EllipsoidInput& s, ro::Precision p) { return ro::solve_ellipsoid(r, s, p); }

template <class T>
ExactAnswer exact_answer(const rc::QuadricCase<T>& c)
{
    const ro::QuadricAnswer a =
        std::visit([&](const auto& s) { return solve(ray_input(c.ray), input(s), precision_of<T>()); }, c.shape);
    ExactAnswer e;
    e.invalid = a.verdict == ro::CurvedVerdict::invalid;
    e.hit = a.verdict == ro::CurvedVerdict::hit;
    e.t = a.t;
    return e;
}

const char* kind_name(int k)
{
    static const char* const names[] = {"quadric", "cylinder", "cone", "ellipsoid"};
    static_assert(sizeof(names) / sizeof(names[0]) == rc::quadric_kind_count, "a name per shape kind");
    return names[k];
}

template <class T>
bool in_window(const Ray<T>& r, T t)
{
    return t > r.t_min && t <= r.t_max && std::abs(t) <= std::numeric_limits<T>::max();
}

template <class T>
bool has_extent(const Quadric<T>&) { return false; }
template <class T>
bool has_extent(const Ellipsoid<T>&) { return false; }
template <class T>
bool has_extent(const Cylinder<T>& c) { return c.finite; }
template <class T>
bool has_extent(const Cone<T>&) { return true; }

/// The hit-rule claims of quadric/intersect.hpp and quadric/roots.hpp that need no oracle
/// (Diagnostics::root_list_violations when false): quadric_roots() well formed (count 2: t0 <=
/// t1; count 1: t0 == t1; count 0: both NaN); a hit's t lies in (t_min, t_max] and is one of the
/// method's roots; for shapes without an extent (quadric, ellipsoid, infinite cylinder) the hit
/// is exactly the first root in (t_min, t_max] (and a miss means there is none).
template <class T, class Shape>
bool consistent(const Ray<T>& ray, const Shape& shape, const std::optional<Hit<T>>& h, const QuadricRoots<T>& r)
{
    if (r.count == 2 && !(r.t0 <= r.t1)) return false;
    if (r.count == 1 && !(r.t0 == r.t1)) return false;
    if (r.count == 0 && !(r.t0 != r.t0 && r.t1 != r.t1)) return false;
    if (r.count < 0 || r.count > 2) return false;
    if (h && (!in_window(ray, h->t) || r.count == 0 || (h->t != r.t0 && h->t != r.t1))) return false;
    if (!has_extent(shape) && r.count > 0) {
        const bool first_in = in_window(ray, r.t0);
        const bool second_in = in_window(ray, r.t1);
        if (first_in || second_in) {
            if (!h || h->t != (first_in ? r.t0 : r.t1)) return false;
        } else if (h) {
            return false;
        }
    }
    return true;
}

/// Per shape kind: cases, false hits, false misses (stderr diagnostics only).
struct KindTally {
    std::uint64_t cases = 0, false_hits = 0, false_misses = 0;
};

/// Stability bins of cone_apex: log10(ratio) in [lo, hi], one decade each.
constexpr int apex_bins = 16;
constexpr double apex_lo = -16, apex_hi = 0;

template <class T, class M>
void run_method(const std::string& family, M method, const std::vector<rc::QuadricCase<T>>& cases,
                const std::vector<ExactAnswer>& exact, const Options& o, Results& res,
                std::vector<StabilityBin>* stability)
{
    if (!detail::selected(o.methods, M::name)) return;
    const std::size_t n = cases.size();
    const std::size_t workers = static_cast<std::size_t>(std::max(1, o.threads));
    std::vector<Row> rows(workers);
    std::vector<std::vector<double>> ulps(workers);
    std::vector<std::vector<KindTally>> tally(workers, std::vector<KindTally>(rc::quadric_kind_count));
    std::vector<CaseOutcome> outcome(stability ? n : 0);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
        const std::size_t wi = static_cast<std::size_t>(w);
        Row& row = rows[wi];
        for (std::size_t i = b; i < e; ++i) {
            const rc::QuadricCase<T>& c = cases[i];
            const auto h = std::visit([&](const auto& s) { return intersect(c.ray, s, method); }, c.shape);
            const bool occ = std::visit([&](const auto& s) { return occluded(c.ray, s, method); }, c.shape);
            if (occ != h.has_value()) ++row.diag.occluded_mismatch;
            const bool ok = std::visit(
                [&](const auto& s) { return consistent(c.ray, s, h, quadric_roots(c.ray, s, method)); }, c.shape);
            if (!ok) ++row.diag.root_list_violations;
            const CaseOutcome out = judge_hit<T>(h, exact[i], row, ulps[wi]);
            KindTally& kt = tally[wi][c.shape.index()];
            ++kt.cases;
            if (out.status == 1) ++kt.false_hits;
            if (out.status == 2) ++kt.false_misses;
            if (stability) outcome[i] = out;
        }
    });
    Row total;
    std::vector<double> all;
    std::vector<KindTally> kinds(rc::quadric_kind_count);
    for (std::size_t w = 0; w < workers; ++w) {
        merge(total, rows[w]);
        all.insert(all.end(), ulps[w].begin(), ulps[w].end());
        for (std::size_t k = 0; k < kinds.size(); ++k) {
            kinds[k].cases += tally[w][k].cases;
            kinds[k].false_hits += tally[w][k].false_hits;
            kinds[k].false_misses += tally[w][k].false_misses;
        }
    }
    total.record.method = M::name;
    total.record.precision = precision_name<T>();
    total.record.family = family;
    total.record.cases = n;
    const Quantiles q = quantiles(all);
    total.record.ulp_median = q.median;
    total.record.ulp_p99 = q.p99;
    total.record.ulp_max = q.max;
    // Timing: wall time per intersect() call (variant dispatch included), one thread, until
    // min_timing_seconds passed.
    std::uint64_t sink = 0, reps = 0;
    auto pass = [&] {
        for (std::size_t i = 0; i < n; ++i) {
            const rc::QuadricCase<T>& c = cases[i];
            const auto h = std::visit([&](const auto& s) { return intersect(c.ray, s, method); }, c.shape);
            if (h) {
                T t = h->t;
                std::uint64_t bits = 0;
                std::memcpy(&bits, &t, sizeof(T));
                sink += bits;
            }
        }
    };
    pass(); // warm-up
    const auto t0 = Clock::now();
    double elapsed = 0;
    do {
        pass();
        ++reps;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (elapsed < o.min_timing_seconds && n > 0);
    total.record.ns_per_test = n ? elapsed * 1e9 / double(reps * n) : 0;
    if (sink == 42) std::fputc(' ', stderr); // keep the timed work observable
    if (o.verbose) {
        std::fprintf(stderr, "[conformance] %s %s %s by shape (cases/false hits/false misses):", family.c_str(),
                     precision_name<T>(), M::name);
        for (int k = 0; k < rc::quadric_kind_count; ++k) {
            const KindTally& s = kinds[static_cast<std::size_t>(k)];
            if (s.cases == 0) continue;
            std::fprintf(stderr, " %s %llu/%llu/%llu", kind_name(k), (unsigned long long)s.cases,
                         (unsigned long long)s.false_hits, (unsigned long long)s.false_misses);
        }
        std::fputc('\n', stderr);
    }
    res.rows.push_back(total);

    if (stability) {
        std::vector<std::vector<double>> bin_ulps(apex_bins);
        std::vector<StabilityBin> sb(apex_bins);
        for (std::size_t i = 0; i < n; ++i) {
            const double x = cases[i].ratio > 0 ? std::log10(cases[i].ratio) : apex_lo;
            const int k = std::clamp(int(std::floor((x - apex_lo) / (apex_hi - apex_lo) * apex_bins)), 0, apex_bins - 1);
            StabilityBin& s = sb[std::size_t(k)];
            ++s.cases;
            if (outcome[i].status != 0) ++s.misclassified;
            if (outcome[i].ulp >= 0) bin_ulps[std::size_t(k)].push_back(outcome[i].ulp);
        }
        for (int k = 0; k < apex_bins; ++k) {
            StabilityBin& s = sb[std::size_t(k)];
            s.method = M::name;
            s.precision = precision_name<T>();
            s.log10_ratio_lo = apex_lo + (apex_hi - apex_lo) * k / apex_bins;
            s.log10_ratio_hi = apex_lo + (apex_hi - apex_lo) * (k + 1) / apex_bins;
            const Quantiles bq = quantiles(bin_ulps[std::size_t(k)]);
            s.ulp_median = bq.median;
            s.ulp_p99 = bq.p99;
            s.ulp_max = bq.max;
            stability->push_back(s);
        }
    }
}

template <class T>
std::vector<rc::QuadricCase<T>> make_cases(const std::string& family, std::size_t n, std::uint64_t seed)
{
    if (family == "quadric_random") return rc::quadric_random<T>(n, seed);
    if (family == "quadric_tangent") return rc::quadric_tangent<T>(n, seed);
    if (family == "quadric_axis") return rc::quadric_axis<T>(n, seed);
    if (family == "quadric_far_tiny") return rc::quadric_far_tiny<T>(n, seed);
    if (family == "quadric_surface") return rc::quadric_surface<T>(n, seed);
    if (family == "quadric_general") return rc::quadric_general<T>(n, seed);
    if (family == "cone_apex") return rc::cone_apex<T>(n, seed);
    if (family == "ellipsoid_aspect") return rc::ellipsoid_aspect<T>(n, seed);
    throw std::logic_error("unknown quadric family " + family);
}

template <class T>
void run_precision(const Options& o, Results& res, std::vector<StabilityBin>* apex)
{
    const bool all = detail::selected(o.families, "quadric") && !o.families.empty();
    for (const std::string& family : quadric_family_names()) {
        if (!all && !detail::selected(o.families, family)) continue;
        if (o.verbose) std::fprintf(stderr, "[conformance] %s %s\n", precision_name<T>(), family.c_str());
        const std::size_t n = std::max<std::size_t>(1, std::size_t(100000 * o.scale));
        const std::vector<rc::QuadricCase<T>> cases = make_cases<T>(family, n, o.seed);
        std::vector<ExactAnswer> exact(n);
        parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
            for (std::size_t i = b; i < e; ++i) exact[i] = exact_answer(cases[i]);
        }, 64);
        std::vector<StabilityBin>* bins = family == "cone_apex" ? apex : nullptr;
        run_method<T>(family, quadric_method::naive, cases, exact, o, res, bins);
        run_method<T>(family, quadric_method::press, cases, exact, o, res, bins);
        run_method<T>(family, quadric_method::geometric, cases, exact, o, res, bins);
    }
}

} // namespace

const std::vector<std::string>& quadric_family_names()
{
    static const std::vector<std::string> names = {"quadric_random",   "quadric_tangent", "quadric_axis",
                                                   "quadric_far_tiny", "quadric_surface", "quadric_general",
                                                   "cone_apex",        "ellipsoid_aspect"};
    return names;
}

void run_quadric_conformance(const Options& options, Results& results, std::vector<StabilityBin>* cone_apex_stability)
{
    const auto t0 = Clock::now();
    run_precision<float>(options, results, cone_apex_stability);
    run_precision<double>(options, results, cone_apex_stability);
    results.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

void write_cone_apex_stability_csv(const std::string& path, const std::vector<StabilityBin>& bins)
{
    if (bins.empty()) return;
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write " + path);
    f << std::setprecision(17);
    f << "method,precision,log10_ratio_lo,log10_ratio_hi,cases,misclassified,ulp_median,ulp_p99,ulp_max\n";
    for (const StabilityBin& s : bins)
        f << s.method << ',' << s.precision << ',' << s.log10_ratio_lo << ',' << s.log10_ratio_hi << ',' << s.cases
          << ',' << s.misclassified << ',' << s.ulp_median << ',' << s.ulp_p99 << ',' << s.ulp_max << '\n';
}

} // namespace rayproof::conformance
