// conformance/runner/csg_conformance.cpp — family "csg": the library's CSG evaluation (Roth 1982
// span lists, csg/intersect.hpp) against the exact CSG oracle, per precision and sphere method;
// trees of spheres and boxes plus a quarter as many with curved leaves (quadrics, infinite
// cylinders, ellipsoids: the library's default quadric method in every row).
#include "csg_conformance.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <rayproof/csg/intersect.hpp>
#include <rayproof/sphere/geometric_press.hpp>
#include <rayproof/sphere/naive.hpp>

#include "csg_cases.hpp"
#include "csg_oracle.hpp"
#include "oracle_inputs.hpp"
#include "parallel.hpp"
#include "shape_runner.hpp"
#include "statistics.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

/// The tree exactly as the library stores it (values widened exactly, ops and indices as is).
template <class T>
ro::CsgInput tree_input(const CsgTree<T>& tree)
{
    ro::CsgInput in;
    for (const CsgPrimitive<T>& p : tree.primitives)
        std::visit(
            [&](const auto& s) {
                using P = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<P, Sphere<T>>) {
                    in.primitives.push_back(ro::csg_sphere(point(s.center), double(s.radius)));
                } else if constexpr (std::is_same_v<P, Box<T>>) {
                    in.primitives.push_back(ro::csg_box(point(s.lo), point(s.hi)));
                } else if constexpr (std::is_same_v<P, Quadric<T>>) {
                    in.primitives.push_back(ro::csg_quadric(ro::QuadricInput{
                        double(s.qxx), double(s.qyy), double(s.qzz), double(s.qxy), double(s.qxz), double(s.qyz),
                        {double(s.b.x), double(s.b.y), double(s.b.z)}, double(s.c)}));
                } else if constexpr (std::is_same_v<P, Cylinder<T>>) {
                    in.primitives.push_back(ro::csg_cylinder(ro::CylinderInput{
                        {double(s.base.x), double(s.base.y), double(s.base.z)},
                        {double(s.axis.x), double(s.axis.y), double(s.axis.z)}, double(s.radius), s.finite}));
                } else if constexpr (std::is_same_v<P, Ellipsoid<T>>) {
                    in.primitives.push_back(ro::csg_ellipsoid(ro::EllipsoidInput{
                        {double(s.center.x), double(s.center.y), double(s.center.z)},
                        {double(s.radii.x), double(s.radii.y), double(s.radii.z)}}));
                } else {
                    // Torus<T>: no exact torus leaf in the CSG oracle (csg_oracle.hpp); the csg
                    // cases never generate one.
                    throw std::invalid_argument("csg conformance: torus leaves have no exact CSG oracle");
                }
            },
            p);
    for (const CsgNode& n : tree.nodes)
        in.nodes.push_back(ro::CsgNodeInput{n.leaf, static_cast<ro::CsgOperation>(n.op), n.a, n.b});
    in.root = tree.root;
    return in;
}

/// The exact answer in the loop's form, with the primitive of the first surface.
struct CsgExact {
    ExactAnswer answer;
    std::uint32_t primitive = ro::csg_no_primitive;
};

const char* kind_name(rc::CsgRayKind k)
{
    static const char* const names[] = {"random", "corner", "edge", "face", "graze", "tangent", "on_surface", "axis", "pole"};
    static_assert(sizeof(names) / sizeof(names[0]) == rc::csg_ray_kind_count, "a name per ray kind");
    return names[static_cast<int>(k)];
}

constexpr int kind_count = rc::csg_ray_kind_count;

/// Per ray kind: false hits, false misses, wrong primitive (stderr diagnostics only).
struct KindTally {
    std::uint64_t cases = 0, false_hits = 0, false_misses = 0, wrong = 0;
};

template <class T, class M>
void run_method(const std::string& name, M method, const std::vector<rc::CsgCase<T>>& cases,
                const std::vector<CsgExact>& exact, const Options& o, Results& res)
{
    if (!detail::selected(o.methods, name)) return;
    const std::size_t n = cases.size();
    const std::size_t workers = static_cast<std::size_t>(std::max(1, o.threads));
    std::vector<Row> rows(workers);
    std::vector<std::vector<double>> ulps(workers);
    std::vector<std::vector<KindTally>> tally(workers, std::vector<KindTally>(kind_count));
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
        Row& row = rows[static_cast<std::size_t>(w)];
        Diagnostics& d = row.diag;
        Record& r = row.record;
        for (std::size_t i = b; i < e; ++i) {
            const rc::CsgCase<T>& c = cases[i];
            const ExactAnswer& a = exact[i].answer;
            KindTally& kt = tally[static_cast<std::size_t>(w)][static_cast<std::size_t>(c.kind)];
            ++kt.cases;
            const auto h = intersect(c.ray, c.shape, method);
            if (occluded(c.ray, c.shape, method) != h.has_value()) ++d.occluded_mismatch;
            if (!is_well_formed(csg_spans(c.ray, c.shape, method))) ++d.malformed_spans;
            // As judge_hit (shape_runner.hpp), plus the primitive check (the mesh families'
            // wrong_closest: no ULP statistic for a surface of another primitive).
            if (h) {
                if (!detail::finite_hit(*h)) {
                    ++d.nan_hits;
                    ++r.false_hits;
                    ++kt.false_hits;
                    continue;
                }
                if (a.invalid) ++d.invalid_hits;
                if (!a.hit) {
                    ++r.false_hits;
                    ++kt.false_hits;
                    continue;
                }
                if (h->primitive != exact[i].primitive) {
                    ++r.wrong_closest;
                    ++kt.wrong;
                    continue;
                }
                ulps[static_cast<std::size_t>(w)].push_back(judge_agreed_hit(*h, a.t, d));
            } else if (a.hit) {
                ++r.false_misses;
                ++kt.false_misses;
            }
        }
    }, 64);
    Row total;
    std::vector<double> all;
    std::vector<KindTally> kinds(kind_count);
    for (std::size_t w = 0; w < workers; ++w) {
        merge(total, rows[w]);
        all.insert(all.end(), ulps[w].begin(), ulps[w].end());
        for (int k = 0; k < kind_count; ++k) {
            const KindTally& t = tally[w][static_cast<std::size_t>(k)];
            KindTally& s = kinds[static_cast<std::size_t>(k)];
            s.cases += t.cases;
            s.false_hits += t.false_hits;
            s.false_misses += t.false_misses;
            s.wrong += t.wrong;
        }
    }
    total.record.method = name;
    total.record.precision = precision_name<T>();
    total.record.family = "csg";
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
        std::fprintf(stderr, "[conformance] csg %s %s by ray kind (cases/false hits/false misses/wrong primitive):",
                     precision_name<T>(), name.c_str());
        for (int k = 0; k < kind_count; ++k) {
            const KindTally& s = kinds[static_cast<std::size_t>(k)];
            std::fprintf(stderr, " %s %llu/%llu/%llu/%llu", kind_name(static_cast<rc::CsgRayKind>(k)),
                         (unsigned long long)s.cases, (unsigned long long)s.false_hits,
                         (unsigned long long)s.false_misses, (unsigned long long)s.wrong);
        }
        std::fputc('\n', stderr);
    }
    res.rows.push_back(total);
}

template <class T>
void run_precision(const Options& o, Results& res)
{
    if (o.verbose) std::fprintf(stderr, "[conformance] %s csg\n", precision_name<T>());
    const std::size_t n = std::max<std::size_t>(1, std::size_t(100000 * o.scale));
    // Spheres and boxes (n cases), then trees with curved leaves (n/4 more; issue 4).
    std::vector<rc::CsgCase<T>> cases = rc::csg_cases<T>(n, o.seed);
    {
        std::vector<rc::CsgCase<T>> curved = rc::csg_curved_cases<T>(std::max<std::size_t>(1, n / 4), o.seed);
        cases.insert(cases.end(), curved.begin(), curved.end());
    }
    const std::size_t total_cases = cases.size();
    std::vector<CsgExact> exact(total_cases);
    parallel_for(total_cases, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) {
            const ro::CsgAnswer a = ro::solve_csg(ray_input(cases[i].ray), tree_input(cases[i].shape), precision_of<T>());
            CsgExact& x = exact[i];
            x.answer.invalid = a.verdict == ro::CsgVerdict::invalid;
            x.answer.hit = a.verdict == ro::CsgVerdict::hit;
            x.answer.t = a.t;
            x.primitive = a.primitive;
        }
    }, 64);
    run_method<T>("csg_naive", sphere_method::naive, cases, exact, o, res);
    run_method<T>("csg_geometric_press", sphere_method::geometric_press, cases, exact, o, res);
}

} // namespace

void run_csg_conformance(const Options& options, Results& results)
{
    if (!detail::selected(options.families, "csg")) return;
    const auto t0 = Clock::now();
    run_precision<float>(options, results);
    run_precision<double>(options, results);
    results.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace rayproof::conformance
