// conformance/runner/shape_runner.hpp — the generic measurement loop for one shape family:
// every method against the oracle's exact answer, the timing, the row. Used by every shape
// after the sphere (planes, polygons, triangles, boxes).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <algorithm>
#include <type_traits>
#include <vector>

#include <rayproof/hit.hpp>

#include "parallel.hpp"
#include "results.hpp"
#include "sphere_oracle.hpp"
#include "statistics.hpp"

namespace rayproof::conformance {

/// The oracle's answer for one case, in the form the loop needs.
struct ExactAnswer {
    bool invalid = false; // the contract calls the input invalid (expected: miss)
    bool hit = false;
    oracle::ExactRoot t;  // the exact parameter of the first hit (meaningful if hit)
};

template <class T>
constexpr oracle::Precision precision_of() noexcept
{
    return std::is_same_v<T, float> ? oracle::Precision::float32 : oracle::Precision::float64;
}

template <class T>
const char* precision_name() noexcept
{
    return std::is_same_v<T, float> ? "float" : "double";
}

namespace detail {

template <class T>
bool finite_hit(const Hit<T>& h)
{
    auto f = [](T x) { return std::abs(x) <= std::numeric_limits<T>::max(); };
    return f(h.t) && f(h.normal.x) && f(h.normal.y) && f(h.normal.z);
}

template <class T>
double ulp_at(T x)
{
    const T a = std::abs(x);
    if (!(a <= std::numeric_limits<T>::max())) return std::numeric_limits<double>::infinity();
    return double(std::nextafter(a, std::numeric_limits<T>::infinity())) - double(a);
}

inline bool selected(const std::vector<std::string>& list, const std::string& name)
{
    return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
}

} // namespace detail

/// Per-case verdict of one method (kept for stability bins and error images).
struct CaseOutcome {
    std::uint8_t status = 0; // 0 agree, 1 false hit, 2 false miss
    float ulp = -1;          // ULP error when both hit
};

/// Checks a hit the oracle agrees with: ULP error, and the bound claims (t within t_error;
/// t_error <= 2^-45|t| + 1 ULP, the certified methods' accuracy claim).
template <class T>
double judge_agreed_hit(const Hit<T>& h, const oracle::ExactRoot& exact, Diagnostics& d)
{
    const double ulp = oracle::ulp_error(exact, double(h.t), precision_of<T>());
    ++d.hits_compared;
    if (std::abs(h.t_error) <= std::numeric_limits<T>::max()) {
        ++d.bounded_hits;
        if (!oracle::within(exact, double(h.t), double(h.t_error))) ++d.bound_violations;
        if (!(double(h.t_error) <= 0x1p-45 * std::abs(double(h.t)) + detail::ulp_at(h.t))) ++d.loose_bounds;
        d.max_bound_ulps = std::max(d.max_bound_ulps, double(h.t_error) / detail::ulp_at(h.t));
    }
    return ulp;
}

/// Judges one method result against the exact answer (false hit / false miss / ULP / bounds).
template <class T>
CaseOutcome judge_hit(const std::optional<Hit<T>>& h, const ExactAnswer& a, Row& row, std::vector<double>& ulps)
{
    CaseOutcome out;
    Diagnostics& d = row.diag;
    Record& r = row.record;
    if (h) {
        if (!detail::finite_hit(*h)) {
            ++d.nan_hits;
            ++r.false_hits;
            out.status = 1;
            return out;
        }
        if (a.invalid) ++d.invalid_hits;
        if (!a.hit) {
            ++r.false_hits;
            out.status = 1;
            return out;
        }
        const double ulp = judge_agreed_hit(*h, a.t, d);
        ulps.push_back(ulp);
        out.ulp = float(ulp);
    } else if (a.hit) {
        ++r.false_misses;
        out.status = 2;
    }
    return out;
}

/// Runs every method of `methods` (a std::tuple of method tags, each with a `name`) over the
/// cases: exact answers from `solve(case) -> ExactAnswer` (parallel), method results judged
/// (parallel), occluded() cross-checked, then a single-threaded timing loop. `kind` prefixes the
/// family name (e.g. "triangle" + "random" -> "triangle_random").
template <class T, class Case, class Solve, class... Methods>
void run_shape_family(const std::string& family, const std::vector<Case>& cases, Solve solve,
                      const std::tuple<Methods...>& methods, const Options& o, Results& res)
{
    const std::size_t n = cases.size();
    std::vector<ExactAnswer> answers(n);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) answers[i] = solve(cases[i]);
    });
    auto one = [&](auto method) {
        using M = decltype(method);
        if (!detail::selected(o.methods, M::name)) return;
        std::vector<Row> rows(static_cast<std::size_t>(std::max(1, o.threads)));
        std::vector<std::vector<double>> ulps(rows.size());
        parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
            Row& row = rows[static_cast<std::size_t>(w)];
            for (std::size_t i = b; i < e; ++i) {
                const auto h = intersect(cases[i].ray, cases[i].shape, method);
                if (occluded(cases[i].ray, cases[i].shape, method) != h.has_value()) ++row.diag.occluded_mismatch;
                judge_hit<T>(h, answers[i], row, ulps[static_cast<std::size_t>(w)]);
            }
        });
        Row total;
        std::vector<double> all;
        for (std::size_t w = 0; w < rows.size(); ++w) {
            merge(total, rows[w]);
            all.insert(all.end(), ulps[w].begin(), ulps[w].end());
        }
        total.record.method = M::name;
        total.record.precision = precision_name<T>();
        total.record.family = family;
        total.record.cases = n;
        const Quantiles q = quantiles(all);
        total.record.ulp_median = q.median;
        total.record.ulp_p99 = q.p99;
        total.record.ulp_max = q.max;
        // Timing: wall time per intersect() call, one thread, until min_timing_seconds passed.
        using Clock = std::chrono::steady_clock;
        std::uint64_t sink = 0, reps = 0;
        for (std::size_t i = 0; i < n; ++i) sink += intersect(cases[i].ray, cases[i].shape, method).has_value();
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
        res.rows.push_back(total);
    };
    std::apply([&](auto... m) { (one(m), ...); }, methods);
}

} // namespace rayproof::conformance
