// conformance/runner/sphere_conformance.cpp — runs the ray–sphere families against the oracle.
#include "sphere_conformance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>

#include <rayproof/rayproof.hpp>

#include "parallel.hpp"
#include "sphere_cases.hpp"
#include "shape_runner.hpp"
#include "sphere_oracle.hpp"
#include "statistics.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

template <class F>
void for_each_method(F&& f)
{
    f(sphere_method::naive);
    f(sphere_method::geometric);
    f(sphere_method::press);
    f(sphere_method::geometric_press);
    f(sphere_method::certified);
}

template <class T>
ro::SphereInput to_input(const Ray<T>& r, const Sphere<T>& s)
{
    ro::SphereInput in{};
    for (int i = 0; i < 3; ++i) {
        in.origin[i] = double(r.origin[i]);
        in.direction[i] = double(r.direction[i]);
        in.center[i] = double(s.center[i]);
    }
    in.radius = double(s.radius);
    in.t_min = double(r.t_min);
    in.t_max = double(r.t_max);
    return in;
}

bool is_hit(ro::Verdict v) { return v == ro::Verdict::hit_near || v == ro::Verdict::hit_far; }

ExactAnswer exact_answer(const ro::SphereAnswer& a)
{
    ExactAnswer e;
    e.invalid = a.verdict == ro::Verdict::invalid;
    e.hit = is_hit(a.verdict);
    e.t = a.root;
    return e;
}

using detail::finite_hit;
using detail::selected;

/// Wall time per call of `body(i)` over all i, repeated until min_seconds have passed.
template <class Body>
double time_per_item(std::size_t n, double min_seconds, Body body)
{
    if (n == 0) return 0;
    for (std::size_t i = 0; i < n; ++i) body(i); // warm-up
    std::uint64_t reps = 0;
    const auto t0 = Clock::now();
    double elapsed = 0;
    do {
        for (std::size_t i = 0; i < n; ++i) body(i);
        ++reps;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (elapsed < min_seconds);
    return elapsed * 1e9 / double(reps * n);
}

template <class T>
void sink_hit(const std::optional<Hit<T>>& h, std::uint64_t& sink)
{
    if (h) {
        T t = h->t;
        std::uint64_t bits = 0;
        std::memcpy(&bits, &t, sizeof(T));
        sink += bits;
    }
}

void finish_row(Row& row, std::vector<double>& ulps)
{
    const Quantiles q = quantiles(ulps);
    row.record.ulp_median = q.median;
    row.record.ulp_p99 = q.p99;
    row.record.ulp_max = q.max;
}

// ---- single-case families (b)-(f) ------------------------------------------------------------

template <class T>
void run_family(const std::string& family, const std::vector<rc::SphereCase<T>>& cases,
                const Options& o, Results& res, bool stability)
{
    const std::size_t n = cases.size();
    std::vector<ro::SphereAnswer> answers(n);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i)
            answers[i] = ro::solve(to_input(cases[i].ray, cases[i].sphere), precision_of<T>());
    });

    for_each_method([&](auto method) {
        using M = decltype(method);
        if (!selected(o.methods, M::name)) return;
        std::vector<Row> rows(static_cast<std::size_t>(o.threads));
        std::vector<std::vector<double>> ulps(rows.size());
        std::vector<CaseOutcome> outcome(n);
        parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
            auto& row = rows[static_cast<std::size_t>(w)];
            for (std::size_t i = b; i < e; ++i) {
                const auto h = intersect(cases[i].ray, cases[i].sphere, method);
                if (occluded(cases[i].ray, cases[i].sphere, method) != h.has_value())
                    ++row.diag.occluded_mismatch;
                outcome[i] = judge_hit<T>(h, exact_answer(answers[i]), row, ulps[static_cast<std::size_t>(w)]);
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
        finish_row(total, all);
        std::uint64_t sink = 0;
        total.record.ns_per_test = time_per_item(n, o.min_timing_seconds, [&](std::size_t i) {
            sink_hit(intersect(cases[i].ray, cases[i].sphere, method), sink);
        });
        if (sink == 42) std::fputc(' ', stderr); // keep the timed work observable
        res.rows.push_back(total);

        if (stability) {
            constexpr int bins = 16;
            constexpr double lo = 0, hi = 8;
            std::vector<std::vector<double>> bin_ulps(bins);
            std::vector<StabilityBin> sb(bins);
            for (std::size_t i = 0; i < n; ++i) {
                const double x = std::log10(cases[i].ratio);
                int k = int((x - lo) / (hi - lo) * bins);
                k = std::clamp(k, 0, bins - 1);
                ++sb[std::size_t(k)].cases;
                if (outcome[i].status != 0) ++sb[std::size_t(k)].misclassified;
                if (outcome[i].ulp >= 0) bin_ulps[std::size_t(k)].push_back(outcome[i].ulp);
            }
            for (int k = 0; k < bins; ++k) {
                StabilityBin& s = sb[std::size_t(k)];
                s.method = M::name;
                s.precision = precision_name<T>();
                s.log10_ratio_lo = lo + (hi - lo) * k / bins;
                s.log10_ratio_hi = lo + (hi - lo) * (k + 1) / bins;
                const Quantiles q = quantiles(bin_ulps[std::size_t(k)]);
                s.ulp_median = q.median;
                s.ulp_p99 = q.p99;
                s.ulp_max = q.max;
                res.stability.push_back(s);
            }
        }
    });
}

// ---- family (a): closest hit over the sphereflake --------------------------------------------

template <class T, class M>
int brute_closest(const Ray<T>& ray, const std::vector<Sphere<T>>& spheres, M method, Hit<T>& best)
{
    int index = -1;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const auto h = intersect(ray, spheres[i], method);
        if (h && (index < 0 || h->t < best.t)) {
            index = int(i);
            best = *h;
        }
    }
    return index;
}

template <class T>
void run_flake(int level, int width, const Options& o, Results& res, bool image)
{
    const SphereFlake<T> flake = make_sphereflake<T>(level);
    const std::vector<Ray<T>> rays = rc::flake_primary_rays<T>(flake.view, width, width);
    ro::SphereSet set;
    for (const Sphere<T>& s : flake.spheres) {
        set.cx.push_back(double(s.center.x));
        set.cy.push_back(double(s.center.y));
        set.cz.push_back(double(s.center.z));
        set.r.push_back(double(s.radius));
    }
    set.subtree_end = flake.subtree_end;
    const ro::SphereIndex index(std::move(set));
    const std::size_t n = rays.size();
    std::vector<ro::ClosestAnswer> truth(n);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) {
            const Ray<T>& r = rays[i];
            const double org[3] = {double(r.origin.x), double(r.origin.y), double(r.origin.z)};
            const double dir[3] = {double(r.direction.x), double(r.direction.y), double(r.direction.z)};
            truth[i] = ro::closest(org, dir, double(r.t_min), double(r.t_max), index, precision_of<T>());
        }
    }, 16);

    const std::string family = "flake_L" + std::to_string(level);
    for_each_method([&](auto method) {
        using M = decltype(method);
        if (!selected(o.methods, M::name)) return;
        std::vector<Row> rows(static_cast<std::size_t>(o.threads));
        std::vector<std::vector<double>> ulps(rows.size());
        ErrorImage img;
        if (image) {
            img.method = M::name;
            img.precision = precision_name<T>();
            img.level = level;
            img.width = img.height = width;
            img.code.assign(n, 0);
            img.ulp.assign(n, -1.0f);
            img.oracle_hit.assign(n, 0);
        }
        parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
            Row& row = rows[static_cast<std::size_t>(w)];
            for (std::size_t i = b; i < e; ++i) {
                Hit<T> h;
                const int idx = brute_closest(rays[i], flake.spheres, method, h);
                const ro::ClosestAnswer& t = truth[i];
                std::uint8_t code = 0;
                float ulp = -1;
                if (idx >= 0 && !finite_hit(h)) {
                    ++row.diag.nan_hits;
                    ++row.record.false_hits;
                    code = 1;
                } else if (idx >= 0 && t.index < 0) {
                    ++row.record.false_hits;
                    code = 1;
                } else if (idx < 0 && t.index >= 0) {
                    ++row.record.false_misses;
                    code = 2;
                } else if (idx >= 0) {
                    bool same = idx == t.index;
                    if (!same) {
                        // Another sphere: an exact tie is not an error.
                        const ro::SphereAnswer other = ro::solve(
                            to_input(rays[i], flake.spheres[std::size_t(idx)]), precision_of<T>());
                        if (is_hit(other.verdict) && ro::compare(other.root, t.root) == 0) {
                            ++row.diag.exact_ties;
                            same = true;
                        }
                    }
                    if (!same) {
                        ++row.record.wrong_closest;
                        code = 3;
                    } else {
                        const double u = judge_agreed_hit(h, t.root, row.diag);
                        ulps[static_cast<std::size_t>(w)].push_back(u);
                        ulp = float(u);
                    }
                }
                if (image) {
                    img.code[i] = code;
                    img.ulp[i] = ulp;
                    img.oracle_hit[i] = t.index >= 0;
                }
            }
        }, 16);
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
        finish_row(total, all);
        // Timing: a fixed sample of rays against every sphere, one thread.
        const std::size_t sample = std::min<std::size_t>(n, 64);
        std::uint64_t sink = 0;
        const double ns_per_ray = time_per_item(sample, o.min_timing_seconds, [&](std::size_t k) {
            Hit<T> h;
            sink += std::uint64_t(brute_closest(rays[(k * n) / sample], flake.spheres, method, h) + 1);
        });
        if (sink == 42) std::fputc(' ', stderr);
        total.record.ns_per_test = ns_per_ray / double(flake.spheres.size());
        res.rows.push_back(total);
        if (image) res.images.push_back(std::move(img));
    });
}

std::size_t scaled(double base, double scale) { return std::max<std::size_t>(1, std::size_t(base * scale)); }

template <class T>
void run_precision(const Options& o, Results& res)
{
    const auto log = [&](const char* what) {
        if (o.verbose) std::fprintf(stderr, "[conformance] %s %s\n", precision_name<T>(), what);
    };
    auto want = [&](const std::string& f) { return selected(o.families, f); };
    if (want("far_tiny")) {
        log("far_tiny");
        run_family<T>("far_tiny", rc::far_tiny<T>(scaled(400000, o.scale), o.seed), o, res, true);
    }
    if (want("grazing")) {
        log("grazing");
        run_family<T>("grazing", rc::grazing<T>(scaled(200000, o.scale), o.seed), o, res, false);
    }
    if (want("surface")) {
        log("surface");
        run_family<T>("surface", rc::surface_origin<T>(scaled(200000, o.scale), o.seed), o, res, false);
    }
    if (want("random")) {
        log("random");
        run_family<T>("random", rc::random_cases<T>(scaled(300000, o.scale), o.seed), o, res, false);
    }
    if (want("degenerate")) {
        log("degenerate");
        run_family<T>("degenerate", rc::degenerate<T>(scaled(20000, o.scale), o.seed), o, res, false);
    }
    for (int level = o.flake_levels_lo; level <= o.flake_levels_hi; ++level) {
        const std::string f = "flake_L" + std::to_string(level);
        if (!want(f) && !want("flake")) continue;
        log(f.c_str());
        const bool image = o.image_size > 0 && level == o.image_level && o.image_size == o.flake_width;
        run_flake<T>(level, o.flake_width, o, res, image);
    }
    if (o.image_size > 0 && o.image_size != o.flake_width && (want("flake") || want("image"))) {
        log("error image");
        Results tmp;
        run_flake<T>(o.image_level, o.image_size, o, tmp, true);
        for (auto& img : tmp.images) res.images.push_back(std::move(img));
    }
}

} // namespace

const std::vector<std::string>& sphere_method_names()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for_each_method([&](auto m) { v.push_back(decltype(m)::name); });
        return v;
    }();
    return names;
}

Results run_sphere_conformance(const Options& options)
{
    const auto t0 = Clock::now();
    Results res;
    run_precision<float>(options, res);
    run_precision<double>(options, res);
    res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return res;
}

} // namespace rayproof::conformance
