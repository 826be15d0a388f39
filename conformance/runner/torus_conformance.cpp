// conformance/runner/torus_conformance.cpp — the torus families: every torus method
// (naive Ferrari, yuksel, polished) against the certified oracle (exact Sturm verdicts,
// certified root enclosures and ULP brackets), per precision; the torus stability bins.
#include "torus_conformance.hpp"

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
#include <tuple>
#include <vector>

#include <rayproof/torus/intersect.hpp>

#include "oracle_inputs.hpp"
#include "parallel.hpp"
#include "shape_runner.hpp"
#include "statistics.hpp"
#include "torus_cases.hpp"
#include "torus_oracle.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

template <class T>
ro::TorusInput torus_input(const Torus<T>& t)
{
    ro::TorusInput in{};
    for (int i = 0; i < 3; ++i) {
        in.center[i] = double(t.center[i]);
        in.axis[i] = double(t.axis[i]);
    }
    in.major = double(t.major);
    in.minor = double(t.minor);
    return in;
}

/// The oracle's answer in the loop's form.
struct TorusExact {
    bool invalid = false, hit = false, tangent = false;
    ro::RootEnclosure t;
};

const char* family_name(rc::TorusFamily f)
{
    static const char* const names[] = {"torus_tangent", "torus_axis", "torus_far",
                                        "torus_thin",    "torus_surface", "torus_random"};
    static_assert(sizeof(names) / sizeof(names[0]) == rc::torus_family_count, "a name per family");
    return names[static_cast<int>(f)];
}

const char* kind_name(rc::TorusKind k)
{
    static const char* const names[] = {"outer", "hole", "top", "axis", "aimed", "ball", "surface", "random", "invalid"};
    static_assert(sizeof(names) / sizeof(names[0]) == rc::torus_kind_count, "a name per kind");
    return names[static_cast<int>(k)];
}

/// Per kind (stderr diagnostics): cases, false hits, false misses, wrong root, exact tangent answers.
struct KindTally {
    std::uint64_t cases = 0, false_hits = 0, false_misses = 0, wrong = 0, tangent = 0;
};

/// The window test of ray.hpp in T: t_min < t <= t_max (t_max = +inf: largest finite T).
template <class T>
bool in_window(const Ray<T>& r, T t)
{
    const T hi = std::min(r.t_max, std::numeric_limits<T>::max());
    return r.t_min < t && t <= hi;
}

/// The stability axis of a case: log10(r/R) (thin) or log10(|origin - centre|/R) (far).
template <class T>
double stability_x(rc::TorusFamily f, const rc::TorusCase<T>& c)
{
    const double R = double(c.shape.major);
    if (f == rc::TorusFamily::thin) return std::log10(double(c.shape.minor) / R);
    const Vec3<double> q = Vec3<double>(c.ray.origin) - Vec3<double>(c.shape.center);
    return std::log10(glm::length(q) / R);
}

struct BinAxis {
    const char* name;
    double lo, hi; // bins of 0.5 decades over [lo, hi)
};

BinAxis bin_axis(rc::TorusFamily f)
{
    return f == rc::TorusFamily::thin ? BinAxis{"r_over_R", -4.0, 0.5} : BinAxis{"distance_over_R", 0.0, 6.5};
}

constexpr double bin_width = 0.5;

/// Hits farther than this from the first exact root (in ULPs of it) are checked against the
/// later exact roots (a cheap pre-filter: torus_roots is only called for them).
constexpr double wrong_root_ulps = 1024;

/// True when a later exact root of the case is strictly nearer to t than the first one: the
/// method skipped the first contact (counted as wrong_closest, like a wrong primitive in the csg
/// family). Distances from the enclosures' double midpoints (within 1 double ulp of the roots:
/// a diagnostic split, not a certified one).
template <class T>
bool later_root_nearer(const rc::TorusCase<T>& c, double t)
{
    const std::vector<ro::RootEnclosure> roots =
        ro::torus_roots(ray_input(c.ray), torus_input(c.shape), precision_of<T>());
    if (roots.size() < 2) return false;
    auto dist = [&](const ro::RootEnclosure& e) {
        return std::abs(t - (0.5 * e.lower_double() + 0.5 * e.upper_double()));
    };
    const double first = dist(roots[0]);
    for (std::size_t k = 1; k < roots.size(); ++k)
        if (dist(roots[k]) < first) return true;
    return false;
}

template <class T, class M>
void run_method(M method, rc::TorusFamily family, const std::vector<rc::TorusCase<T>>& cases,
                const std::vector<TorusExact>& exact, const Options& o, Results& res)
{
    if (!detail::selected(o.methods, M::name)) return;
    const std::size_t n = cases.size();
    const std::size_t workers = static_cast<std::size_t>(std::max(1, o.threads));
    std::vector<Row> rows(workers);
    std::vector<std::vector<double>> ulps(workers);
    std::vector<CaseOutcome> outcome(n);
    std::vector<std::vector<KindTally>> tally(workers, std::vector<KindTally>(rc::torus_kind_count));
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
        Row& row = rows[static_cast<std::size_t>(w)];
        Diagnostics& d = row.diag;
        Record& r = row.record;
        for (std::size_t i = b; i < e; ++i) {
            const rc::TorusCase<T>& c = cases[i];
            const TorusExact& a = exact[i];
            KindTally& kt = tally[static_cast<std::size_t>(w)][static_cast<std::size_t>(c.kind)];
            ++kt.cases;
            kt.tangent += a.hit && a.tangent;
            const std::optional<Hit<T>> h = intersect(c.ray, c.shape, method);
            if (occluded(c.ray, c.shape, method) != h.has_value()) ++d.occluded_mismatch;
            // The root list: at most 4, sorted, inside the window; its first entry is intersect's t.
            const TorusRoots<T> roots = torus_roots(c.ray, c.shape, method);
            bool list_ok = roots.count >= 0 && roots.count <= 4 && (roots.count > 0) == h.has_value();
            for (int j = 0; list_ok && j < roots.count; ++j) {
                const T x = roots.t[static_cast<std::size_t>(j)];
                list_ok = in_window(c.ray, x) && (j == 0 || roots.t[static_cast<std::size_t>(j - 1)] <= x);
            }
            if (list_ok && h) list_ok = in_window(c.ray, h->t) && h->t == roots.t[0];
            if (!list_ok) ++d.root_list_violations;
            CaseOutcome& out = outcome[i];
            if (h) {
                if (!detail::finite_hit(*h)) {
                    ++d.nan_hits;
                    ++r.false_hits;
                    ++kt.false_hits;
                    out.status = 1;
                    continue;
                }
                if (a.invalid) ++d.invalid_hits;
                if (!a.hit) {
                    ++r.false_hits;
                    ++kt.false_hits;
                    out.status = 1;
                    continue;
                }
                const double ulp = ro::ulp_error_bounds(a.t, double(h->t), precision_of<T>()).value;
                if (ulp > wrong_root_ulps && later_root_nearer(c, double(h->t))) {
                    ++r.wrong_closest; // another contact than the first: no ULP statistic
                    ++kt.wrong;
                    out.status = 3;
                    continue;
                }
                ++d.hits_compared;
                if (std::abs(h->t_error) <= std::numeric_limits<T>::max()) { // no torus method claims one
                    ++d.bounded_hits;
                    if (!ro::within(a.t, double(h->t), double(h->t_error))) ++d.bound_violations;
                }
                ulps[static_cast<std::size_t>(w)].push_back(ulp);
                out.ulp = float(ulp);
            } else if (a.hit) {
                ++r.false_misses;
                ++kt.false_misses;
                out.status = 2;
            }
        }
    }, 64);
    Row total;
    std::vector<double> all;
    std::vector<KindTally> kinds(rc::torus_kind_count);
    for (std::size_t w = 0; w < workers; ++w) {
        merge(total, rows[w]);
        all.insert(all.end(), ulps[w].begin(), ulps[w].end());
        for (int k = 0; k < rc::torus_kind_count; ++k) {
            const KindTally& t = tally[w][static_cast<std::size_t>(k)];
            KindTally& s = kinds[static_cast<std::size_t>(k)];
            s.cases += t.cases;
            s.false_hits += t.false_hits;
            s.false_misses += t.false_misses;
            s.wrong += t.wrong;
            s.tangent += t.tangent;
        }
    }
    total.record.method = M::name;
    total.record.precision = precision_name<T>();
    total.record.family = family_name(family);
    total.record.cases = n;
    const Quantiles q = quantiles(all);
    total.record.ulp_median = q.median;
    total.record.ulp_p99 = q.p99;
    total.record.ulp_max = q.max;
    // Timing: wall time per intersect() call, one thread, until min_timing_seconds passed.
    std::uint64_t sink = 0, reps = 0;
    const auto t0 = Clock::now();
    double elapsed = 0;
    do {
        for (std::size_t i = 0; i < n; ++i) {
            const auto h = intersect(cases[i].ray, cases[i].shape, method);
            if (h) {
                T t = h->t;
                std::uint64_t bits = 0;
                std::memcpy(&bits, &t, sizeof(T));
                sink += bits;
            }
        }
        ++reps;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (elapsed < o.min_timing_seconds && n > 0);
    total.record.ns_per_test = n ? elapsed * 1e9 / double(reps * n) : 0;
    if (sink == 42) std::fputc(' ', stderr); // keep the timed work observable
    if (o.verbose) {
        std::fprintf(stderr, "[conformance] %s %s %s by kind (cases/false hits/false misses/wrong root/exact tangent):",
                     family_name(family), precision_name<T>(), M::name);
        for (int k = 0; k < rc::torus_kind_count; ++k) {
            const KindTally& s = kinds[static_cast<std::size_t>(k)];
            if (s.cases == 0) continue;
            std::fprintf(stderr, " %s %llu/%llu/%llu/%llu/%llu", kind_name(static_cast<rc::TorusKind>(k)),
                         (unsigned long long)s.cases, (unsigned long long)s.false_hits,
                         (unsigned long long)s.false_misses, (unsigned long long)s.wrong,
                         (unsigned long long)s.tangent);
        }
        std::fputc('\n', stderr);
    }
    res.rows.push_back(total);
    // Stability bins (thin: r/R, far: distance/R).
    if (family == rc::TorusFamily::thin || family == rc::TorusFamily::far) {
        const BinAxis ax = bin_axis(family);
        const int nb = static_cast<int>(std::lround((ax.hi - ax.lo) / bin_width));
        std::vector<std::vector<double>> bin_ulps(static_cast<std::size_t>(nb));
        std::vector<TorusStabilityBin> bins(static_cast<std::size_t>(nb));
        for (std::size_t i = 0; i < n; ++i) {
            const double x = stability_x(family, cases[i]);
            const int b = std::clamp(static_cast<int>(std::floor((x - ax.lo) / bin_width)), 0, nb - 1);
            TorusStabilityBin& s = bins[static_cast<std::size_t>(b)];
            ++s.cases;
            s.misclassified += outcome[i].status != 0;
            if (outcome[i].status == 0 && outcome[i].ulp >= 0)
                bin_ulps[static_cast<std::size_t>(b)].push_back(double(outcome[i].ulp));
        }
        for (int b = 0; b < nb; ++b) {
            TorusStabilityBin& s = bins[static_cast<std::size_t>(b)];
            s.method = M::name;
            s.precision = precision_name<T>();
            s.axis = ax.name;
            s.log10_lo = ax.lo + bin_width * b;
            s.log10_hi = s.log10_lo + bin_width;
            const Quantiles bq = quantiles(bin_ulps[static_cast<std::size_t>(b)]);
            s.ulp_median = bq.median;
            s.ulp_p99 = bq.p99;
            s.ulp_max = bq.max;
            if (s.cases > 0) res.torus_stability.push_back(s);
        }
    }
}

template <class T>
void run_family(rc::TorusFamily family, const Options& o, Results& res)
{
    if (!detail::selected(o.families, family_name(family))) return;
    const auto t0 = Clock::now();
    const std::size_t n =
        std::max<std::size_t>(1, std::size_t(double(rc::torus_cases_per_family) * o.scale));
    const std::vector<rc::TorusCase<T>> cases = rc::torus_cases<T>(family, n, o.seed);
    std::vector<TorusExact> exact(n);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) {
            const ro::TorusAnswer a =
                ro::solve_torus(ray_input(cases[i].ray), torus_input(cases[i].shape), precision_of<T>());
            TorusExact& x = exact[i];
            x.invalid = a.verdict == ro::CurvedVerdict::invalid;
            x.hit = a.verdict == ro::CurvedVerdict::hit;
            x.tangent = a.tangent;
            x.t = a.t;
        }
    }, 32);
    const double oracle_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (o.verbose)
        std::fprintf(stderr, "[conformance] %s %s: %zu cases, oracle %.1f s\n", family_name(family),
                     precision_name<T>(), n, oracle_s);
    run_method<T>(torus_method::naive, family, cases, exact, o, res);
    run_method<T>(torus_method::yuksel, family, cases, exact, o, res);
    run_method<T>(torus_method::polished, family, cases, exact, o, res);
}

} // namespace

void run_torus_conformance(const Options& options, Results& results)
{
    const auto t0 = Clock::now();
    for (int f = 0; f < rc::torus_family_count; ++f) {
        run_family<float>(static_cast<rc::TorusFamily>(f), options, results);
        run_family<double>(static_cast<rc::TorusFamily>(f), options, results);
    }
    results.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

void write_torus_stability_csv(const std::string& path, const Results& results)
{
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write " + path);
    f << std::setprecision(17);
    f << "method,precision,axis,log10_lo,log10_hi,cases,misclassified,ulp_median,ulp_p99,ulp_max\n";
    for (const TorusStabilityBin& s : results.torus_stability)
        f << s.method << ',' << s.precision << ',' << s.axis << ',' << s.log10_lo << ',' << s.log10_hi << ','
          << s.cases << ',' << s.misclassified << ',' << s.ulp_median << ',' << s.ulp_p99 << ',' << s.ulp_max
          << '\n';
}

} // namespace rayproof::conformance
