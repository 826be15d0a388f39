// tools/bench/accel_bench.cpp — rayproof-bench-accel: rays per second of every rayproof
// acceleration structure against Embree 3 (fast and robust), on the SPD sphereflake as spheres
// and as triangles, and their throughput ratios measured in the same run.
//
// Scenes (accel_scenes.hpp): the level-4 sphereflake (7381 spheres) and the same flake with
// every sphere an 80-triangle icosphere (590 480 triangles, one mesh). Rays (accel_rays.hpp),
// generated once per scene and traced unchanged by every row: `primary` — 1000 x 1000 rays of
// the SPD view, row-major; `shuffled` — the same rays in a fixed random order; `diffuse` — one
// cosine-weighted bounce per primary hit, its origin offset off the surface by the hit point's
// error bound; these three are closest-hit queries. `shadow` — from every primary hit toward
// each SPD light in front of it, any-hit queries. The primary hits that seed `diffuse` and
// `shadow` are found with rayproof's BVH (binned) and the robust method (certified spheres,
// watertight triangles).
//
// Rows: structure x primitive method — bvh_binned, bvh_sweep, bvh_wide8 (8-wide, collapsed from
// bvh_binned), sphere_tree (the flake's own
// hierarchy; spheres only), grid (exact traversal), octree; spheres with geometric (the fastest
// method without naive's systematic false hits) and certified, triangles with watertight and
// moller_trumbore — plus embree/fast and embree/robust (rayproof::embree adapter). Every row is
// timed single-threaded and with 2 threads (std::thread; chunks of kChunk consecutive rays
// dealt round-robin). One Google Benchmark iteration traces the whole ray set; items = rays, so
// Mrays/s = items_per_second / 1e6. Single-thread rows are timed in CPU time of the tracing
// thread (as the other rayproof benches: robust against the load of a shared machine), 2-thread
// rows in wall-clock time (the second thread's work is not the caller's CPU time); on an idle
// machine the two agree for one thread, so 2t/1t is the speed-up there. Repetitions default
// to 5 with random interleaving (ratio_table.hpp); the table reports medians and ratios within the run:
// rayproof / Embree robust and / Embree fast at the same thread count, and 2-thread / 1-thread.
// Targets (issue 5, informational, never the exit status): bvh_binned and bvh_wide8 with the robust method
// >= 1.2x embree/robust and >= 1.0x embree/fast on primary, shuffled and diffuse rays; every
// row's 2-thread/1-thread >= 1.9x.
//
// Before the timed runs (untimed): build times (min over --build-reps builds; BVH with
// BvhBuildOptions::threads = 1 and 2, Embree's own build time as its adapter reports it) and
// memory per primitive; then traversal statistics of every rayproof structure with the robust
// method, counted through the traversal protocol's visitor and leaf calls: nodes (or cells)
// visited per ray, nodes entered per ray, primitive tests per ray, hit fraction; and the
// self-intersection check of the secondary rays (SelfHits). The extra rows
// bvh_binned/traversal_only time the BVH traversal without primitive tests (the profile's
// split between node and primitive cost).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <rayproof/accel/mesh.hpp>
#include <rayproof/accel/query.hpp>
#include <rayproof/accel/sphere_tree.hpp>
#include <rayproof/bvh/build.hpp>
#include <rayproof/bvh/primitives.hpp>
#include <rayproof/bvh/traverse.hpp>
#include <rayproof/bvh/wide.hpp>
#include <rayproof/bvh/wide_traverse.hpp>
#include <rayproof/grid/grid.hpp>
#include <rayproof/grid/traverse.hpp>
#include <rayproof/mesh/access.hpp>
#include <rayproof/octree/octree.hpp>
#include <rayproof/octree/traverse.hpp>
#include <rayproof/sphere/intersect.hpp>
#include <rayproof/triangle/intersect.hpp>
#include <rayproof_embree/embree_scene.hpp>

#include "accel_rays.hpp"
#include "accel_scenes.hpp"
#include "ratio_table.hpp"

namespace {

using rayproof::Hit;
using rayproof::Ray;
using rayproof::Sphere;
using rayproof::TriangleMesh;
using rayproof::Vec3;
namespace bench = rayproof::bench;
namespace sm = rayproof::sphere_method;
namespace trm = rayproof::triangle_method;

constexpr const char* kTool = "rayproof-bench-accel";

// ---- options --------------------------------------------------------------------------------

struct Options {
    std::uint64_t seed = 20190225; // fixed default: the same shuffle and bounces every run
    std::string json_path;
    bool quick = false;
    int flake_level = 4;
    int width = 1000; // width x width primary rays
    int build_reps = 3;
    bool stats = true;
};

void print_own_help()
{
    std::printf(
        "rayproof-bench-accel: Mrays/s of every rayproof acceleration structure vs Embree 3.\n"
        "\n"
        "Own options (removed before Google Benchmark sees the command line):\n"
        "  --seed N          seed of the shuffle and the diffuse bounces (default 20190225)\n"
        "  --json FILE       write the tables (throughput, builds, memory, statistics) as JSON\n"
        "  --quick           smoke-test sizes: level-2 flake, 64x64 rays, one build repetition\n"
        "  --flake-level N   sphereflake size factor 0..5 (default 4: 7381 spheres)\n"
        "  --width N         N x N primary rays (default 1000)\n"
        "  --build-reps N    builds per structure for the build times (default 3; min reported)\n"
        "  --no-stats        skip the traversal statistics pass\n"
        "Defaults injected unless given: --benchmark_repetitions=5\n"
        "  --benchmark_enable_random_interleaving=true\n"
        "Benchmark names: <spheres|triangles>/<primary|shuffled|diffuse|shadow>/<1t|2t>/<structure>/<method>\n"
        "\n"
        "Google Benchmark options:\n");
}

void print_help()
{
    print_own_help();
    benchmark::PrintDefaultHelp();
}

[[noreturn]] void usage_error(const std::string& msg)
{
    std::fprintf(stderr, "%s: %s (see --help)\n", kTool, msg.c_str());
    std::exit(2);
}

std::uint64_t parse_u64(const std::string& flag, const std::string& v)
{
    char* end = nullptr;
    errno = 0;
    const unsigned long long x = std::strtoull(v.c_str(), &end, 0);
    if (v.empty() || *end != '\0' || errno != 0 || v[0] == '-')
        usage_error("invalid value '" + v + "' for " + flag);
    return static_cast<std::uint64_t>(x);
}

Options parse_own_flags(int argc, char** argv, std::vector<char*>& rest)
{
    Options o;
    rest.push_back(argv[0]);
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value_of = [&](const char* name, std::string& out) {
            const std::string n = name;
            if (arg == n) {
                if (i + 1 >= argc) usage_error(n + " needs a value");
                out = argv[++i];
                return true;
            }
            if (arg.rfind(n + "=", 0) == 0) {
                out = arg.substr(n.size() + 1);
                return true;
            }
            return false;
        };
        std::string v;
        if (value_of("--seed", v)) {
            o.seed = parse_u64("--seed", v);
        } else if (value_of("--json", v)) {
            if (v.empty()) usage_error("--json needs a file name");
            o.json_path = v;
        } else if (value_of("--flake-level", v)) {
            const std::uint64_t n = parse_u64("--flake-level", v);
            if (n > 5) usage_error("--flake-level must be in 0..5");
            o.flake_level = static_cast<int>(n);
        } else if (value_of("--width", v)) {
            const std::uint64_t n = parse_u64("--width", v);
            if (n < 1 || n > 4096) usage_error("--width must be in 1..4096");
            o.width = static_cast<int>(n);
        } else if (value_of("--build-reps", v)) {
            const std::uint64_t n = parse_u64("--build-reps", v);
            if (n < 1 || n > 100) usage_error("--build-reps must be in 1..100");
            o.build_reps = static_cast<int>(n);
        } else if (arg == "--no-stats") {
            o.stats = false;
        } else if (arg == "--quick") {
            o.quick = true;
        } else {
            rest.push_back(argv[i]);
        }
    }
    if (o.quick) {
        o.flake_level = std::min(o.flake_level, 2);
        o.width = std::min(o.width, 64);
        o.build_reps = 1;
    }
    return o;
}

// ---- tracing a ray set ----------------------------------------------------------------------

/// Rays per work unit of the multi-threaded split: chunks of this many consecutive rays are
/// dealt round-robin to the threads (deterministic; small enough that the costly image rows are
/// spread over both threads, large enough that a chunk is ~0.1 ms of work).
constexpr std::size_t kChunk = 1024;

/// Per-thread result, on its own cache line (no false sharing between the threads).
struct alignas(64) Tally {
    std::size_t hits = 0;
    double t_sum = 0; // sum of the hits' t (closest-hit queries): keeps the Hit really computed
};

/// Traces rays[0 .. n) with `threads` threads (the caller's thread plus threads - 1
/// std::threads); `query(const Ray<float>&, Tally&)` records one ray.
template <class Query>
Tally trace(const std::vector<Ray<float>>& rays, unsigned threads, const Query& query)
{
    const std::size_t n = rays.size();
    const Ray<float>* const r = rays.data();
    auto work = [r, n, threads, &query](unsigned k, Tally& out) {
        for (std::size_t b = std::size_t(k) * kChunk; b < n; b += std::size_t(threads) * kChunk) {
            const std::size_t e = std::min(n, b + kChunk);
            for (std::size_t i = b; i < e; ++i) query(r[i], out);
        }
    };
    std::vector<Tally> tallies(threads);
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work, k, std::ref(tallies[k]));
    work(0, tallies[0]);
    for (std::thread& t : pool) t.join();
    Tally total;
    for (const Tally& t : tallies) {
        total.hits += t.hits;
        total.t_sum += t.t_sum;
    }
    return total;
}

/// Closest-hit query adaptor: closest(ray) -> std::optional<Hit<float>>.
template <class Closest>
auto closest_query(Closest closest)
{
    return [closest](const Ray<float>& ray, Tally& out) {
        const std::optional<Hit<float>> h = closest(ray);
        if (h) {
            ++out.hits;
            out.t_sum += h->t;
        }
    };
}

/// Any-hit query adaptor: occluded(ray) -> bool.
template <class Occluded>
auto any_query(Occluded occluded)
{
    return [occluded](const Ray<float>& ray, Tally& out) { out.hits += occluded(ray) ? 1u : 0u; };
}

template <class Query>
void bm_trace(benchmark::State& state, const std::vector<Ray<float>>* rays, unsigned threads, Query query)
{
    for (auto _ : state) {
        const Tally t = trace(*rays, threads, query);
        bench::sink(t.hits);
        bench::sink(t.t_sum);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(rays->size()));
}

// ---- the run's data -------------------------------------------------------------------------

struct Scene {
    std::string shape; // "spheres" or "triangles"
    std::size_t primitives = 0;
    std::size_t primitive_bytes = 0; // the primitives' own storage (spheres; mesh vertices + indices)
    bench::RaySets rays;
};

const char* const kFamilies[] = {"primary", "shuffled", "diffuse", "shadow"};
const unsigned kThreads[] = {1, 2};

const std::vector<Ray<float>>& family_rays(const Scene& s, const std::string& family)
{
    if (family == "primary") return s.rays.primary;
    if (family == "shuffled") return s.rays.shuffled;
    if (family == "diffuse") return s.rays.diffuse;
    return s.rays.shadow;
}

std::string threads_label(unsigned t) { return std::to_string(t) + "t"; }

/// The robust primitive method of a scene (the one the targets are stated for).
std::string robust_method(const std::string& shape)
{
    return shape == "spheres" ? sm::Certified::name : trm::Watertight::name;
}

// ---- registration ---------------------------------------------------------------------------

/// One row (structure/method) of one scene: a benchmark per ray family x thread count.
template <class Closest, class Occluded>
void add_row(bench::Registry& reg, const Scene& scene, const std::string& method, Closest closest, Occluded occluded)
{
    for (const char* family : kFamilies) {
        const std::vector<Ray<float>>* rays = &family_rays(scene, family);
        for (const unsigned threads : kThreads) {
            const std::string name =
                reg.add(bench::BenchId{family, threads_label(threads), method, scene.shape}, "embree/robust");
            benchmark::internal::Benchmark* b =
                std::string(family) == "shadow"
                    ? benchmark::RegisterBenchmark(name.c_str(), bm_trace<decltype(any_query(occluded))>, rays,
                                                   threads, any_query(occluded))
                    : benchmark::RegisterBenchmark(name.c_str(), bm_trace<decltype(closest_query(closest))>, rays,
                                                   threads, closest_query(closest));
            if (threads > 1) b->UseRealTime(); // the other threads' work is not the caller's CPU time
        }
    }
}

// ---- statistics through the visitor ---------------------------------------------------------

template <class E, class = void>
struct has_entered : std::false_type {};
template <class E>
struct has_entered<E, std::void_t<decltype(std::declval<const E&>().entered)>> : std::true_type {};

struct TraversalStats {
    std::string shape, family, structure, method;
    std::size_t rays = 0, hits = 0;
    double visits = 0, entered = 0, tests = 0; // totals
    bool has_entered = false;                   // the structure's event reports `entered`
};

/// Counts, over one ray set, the visitor events (nodes or cells considered), the events with
/// entered == true (where the event has that field) and the leaf calls (primitive tests), for
/// the closest-hit query (any-hit for `shadow`) with `test(i, ray) -> std::optional<Hit<float>>`.
template <class S, class Test>
TraversalStats traversal_stats(const S& s, const std::vector<Ray<float>>& rays, bool any, Test test)
{
    TraversalStats st;
    std::size_t visits = 0, entered = 0, tests = 0;
    auto visitor = [&](const auto& e) {
        ++visits;
        if constexpr (has_entered<std::decay_t<decltype(e)>>::value) entered += e.entered ? 1u : 0u;
    };
    auto counted = [&](std::uint32_t i, const Ray<float>& r) {
        ++tests;
        return test(i, r);
    };
    for (const Ray<float>& ray : rays) {
        const bool hit = any ? rayproof::any_hit(s, ray, [&](std::uint32_t i, const Ray<float>& r) {
            return counted(i, r).has_value();
        }, visitor)
                             : rayproof::closest_hit(s, ray, counted, visitor).has_value();
        st.hits += hit ? 1u : 0u;
    }
    st.has_entered = has_entered<typename S::Visit>::value;
    st.rays = rays.size();
    st.visits = double(visits);
    st.entered = double(entered);
    st.tests = double(tests);
    return st;
}

// ---- build times and memory -----------------------------------------------------------------

struct BuildRow {
    std::string shape, structure, options;
    double seconds = 0; // min over the repetitions
    std::size_t bytes = 0, primitives = 0;
};

template <class F>
double min_seconds(int reps, F&& build)
{
    double best = 0;
    for (int k = 0; k < reps; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        build();
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (k == 0 || s < best) best = s;
    }
    return best;
}

// ---- tables ---------------------------------------------------------------------------------

double load_average()
{
    std::ifstream in("/proc/loadavg");
    double l = -1;
    in >> l;
    return l;
}

struct Measured {
    double ns = 0, ns_min = 0, ns_max = 0;
    std::size_t reps = 0;
};

struct ThroughputRow {
    std::string shape, family, method;
    std::map<unsigned, Measured> by_threads;
};



// ---- rows of one structure ------------------------------------------------------------------

/// Sphere rows: closest hit and any hit through the query protocol (query.hpp's accelerated).
template <class S, class Method>
void add_sphere_row(bench::Registry& reg, const Scene& scene, const std::string& structure, const S* s,
                    const std::vector<Sphere<float>>* spheres)
{
    add_row(
        reg, scene, structure + "/" + Method::name,
        [s, spheres](const Ray<float>& r) { return rayproof::intersect(r, rayproof::accelerated(*s, *spheres), Method{}); },
        [s, spheres](const Ray<float>& r) { return rayproof::occluded(r, rayproof::accelerated(*s, *spheres), Method{}); });
}

/// Triangle rows: the mesh overloads of rayproof/accel/mesh.hpp (the ray prepared once per ray).
template <class S, class Method>
void add_triangle_row(bench::Registry& reg, const Scene& scene, const std::string& structure, const S* s,
                      const TriangleMesh<float>* mesh)
{
    add_row(
        reg, scene, structure + "/" + Method::name,
        [s, mesh](const Ray<float>& r) { return rayproof::intersect(r, rayproof::accelerated(*s, *mesh), Method{}); },
        [s, mesh](const Ray<float>& r) { return rayproof::occluded(r, rayproof::accelerated(*s, *mesh), Method{}); });
}

/// The ray set with every t_max lowered to the ray's closest hit by `closest` (unchanged for a
/// miss): the input of the traversal-only rows.
template <class Closest>
std::vector<Ray<float>> clipped_to_hits(const std::vector<Ray<float>>& rays, Closest closest)
{
    std::vector<Ray<float>> out = rays;
    for (Ray<float>& r : out)
        if (const std::optional<Hit<float>> h = closest(r)) r.t_max = h->t;
    return out;
}

/// "<structure>/traversal_only": the structure's traversal alone, no primitive test, on the rays
/// clipped to their closest hit (clipped_to_hits) — the node tests a closest-hit query makes
/// when it knows the answer from the start (a lower bound on its traversal cost; the leaf only
/// counts the offered primitives). Closest-hit families, single thread.
template <class S>
void add_traversal_only_row(bench::Registry& reg, const Scene& scene, const std::string& structure, const S* s,
                            const std::map<std::string, std::vector<Ray<float>>>* clipped)
{
    for (const char* family : kFamilies) {
        if (!clipped->count(family)) continue;
        const std::string name = reg.add(
            bench::BenchId{family, threads_label(1), structure + "/traversal_only", scene.shape}, "embree/robust");
        auto query = [s](const Ray<float>& ray, Tally& out) {
            Ray<float> r = ray;
            std::size_t offered = 0;
            traverse(*s, r, [&offered](std::uint32_t, Ray<float>&) { ++offered; return false; }, rayproof::NoVisitor{});
            out.hits += offered;
        };
        benchmark::RegisterBenchmark(name.c_str(), bm_trace<decltype(query)>, &clipped->at(family), 1u, query);
    }
}

/// Traversal statistics of one structure on every ray set but `shuffled` (the primary rays in
/// another order: the same per-ray counts), with the scene's robust method.
template <class S, class Test>
void add_stats(std::vector<TraversalStats>& out, const Scene& scene, const std::string& structure, const S& s,
               Test test)
{
    for (const char* family : kFamilies) {
        if (std::string(family) == "shuffled") continue; // the primary rays again: the same counts
        TraversalStats st = traversal_stats(s, family_rays(scene, family), std::string(family) == "shadow", test);
        st.shape = scene.shape;
        st.family = family;
        st.structure = structure;
        st.method = robust_method(scene.shape);
        out.push_back(st);
    }
}

/// The per-primitive tests of the statistics pass (the unprepared calls: bit-identical results).
auto sphere_test(const std::vector<Sphere<float>>& spheres)
{
    return [&spheres](std::uint32_t i, const Ray<float>& r) { return rayproof::intersect(r, spheres[i], sm::Certified{}); };
}

auto triangle_test(const TriangleMesh<float>& mesh)
{
    return [&mesh](std::uint32_t i, const Ray<float>& r) -> std::optional<Hit<float>> {
        const auto tri = rayproof::mesh_triangle(mesh, i);
        if (!tri) return std::nullopt;
        return rayproof::intersect(r, *tri, trm::Watertight{});
    };
}

// ---- output ---------------------------------------------------------------------------------

/// Secondary rays that meet the convex solid they leave (their sphere; all 80 triangles of their
/// icosphere), tested directly against that solid with the given method: a ray leaving a convex
/// solid outward cannot meet it again, so each is a self-intersection that the origin offset
/// failed to prevent (or the method's own error near t = 0). Expected 0 for the robust methods.
struct SelfHits {
    std::string shape, method;
    std::size_t diffuse = 0, shadow = 0, diffuse_rays = 0, shadow_rays = 0;
};

template <class HitsOwn>
SelfHits count_self_hits(const Scene& scene, const std::string& method, HitsOwn hits_own)
{
    SelfHits out{scene.shape, method, 0, 0, scene.rays.diffuse.size(), scene.rays.shadow.size()};
    for (std::size_t i = 0; i < scene.rays.diffuse.size(); ++i)
        out.diffuse += hits_own(scene.rays.diffuse[i], scene.rays.diffuse_source[i]) ? 1u : 0u;
    for (std::size_t i = 0; i < scene.rays.shadow.size(); ++i)
        out.shadow += hits_own(scene.rays.shadow[i], scene.rays.shadow_source[i]) ? 1u : 0u;
    return out;
}

template <class Method>
SelfHits sphere_self_hits(const Scene& scene, const std::vector<Sphere<float>>& spheres)
{
    return count_self_hits(scene, Method::name, [&](const Ray<float>& r, std::uint32_t src) {
        return rayproof::intersect(r, spheres[src], Method{}).has_value();
    });
}

/// The segment of `r` that can meet a solid inside the ball (c, rho): a point p of the ball has
/// |p - o| <= rho + |c - o|, so t <= (rho + |c - o|)/|d|. Evaluated in double (relative error
/// below γ_d(8): the norms' squares, sums, square roots and the quotient), inflated by γ_d(8) and
/// rounded up to float: every t of the ball stays inside.
Ray<float> clip_to_ball(Ray<float> r, const Vec3<float>& c, double rho)
{
    using rayproof::detail::gamma;
    const Vec3<double> oc = rayproof::widen<double>(c) - rayproof::widen<double>(r.origin);
    const Vec3<double> d = rayproof::widen<double>(r.direction);
    const double t = (rho + std::sqrt(glm::dot(oc, oc))) / std::sqrt(glm::dot(d, d));
    r.t_max = std::min(r.t_max, rayproof::detail::round_bound_up<float>(t * (1.0 + gamma<double>(8))));
    return r;
}

/// Triangle self-hits through the BVH (any hit among the triangles of the source icosphere, on
/// the segment clipped to the source sphere's ball): the same answer as testing the 80
/// triangles, at the cost of the few nodes near the origin.
template <class Method>
SelfHits triangle_self_hits(const Scene& scene, const bench::AccelScenes& scenes, const rayproof::Bvh<float>& bvh)
{
    return count_self_hits(scene, Method::name, [&](const Ray<float>& r, std::uint32_t src) {
        const std::uint32_t solid = scenes.triangle_sphere[src];
        const Sphere<float>& ball = scenes.flake.spheres[solid];
        // make_icosphere's vertices are within (|c| + r)·u_f·√3 (plus a few double ulps) of the
        // sphere: γ_f(2) > √3·u_f covers both, so the icosphere lies in the ball of radius rho.
        const Vec3<double> c = rayproof::widen<double>(ball.center);
        const double rho = double(ball.radius) +
                           (std::sqrt(glm::dot(c, c)) + ball.radius) * double(rayproof::detail::gamma<float>(2));
        return rayproof::any_hit(bvh, clip_to_ball(r, ball.center, rho),
                                 [&](std::uint32_t i, const Ray<float>& q) {
                                     return scenes.triangle_sphere[i] == solid &&
                                            rayproof::intersect(q, *rayproof::mesh_triangle(scenes.mesh, i), Method{})
                                                .has_value();
                                 });
    });
}

struct Report {
    std::vector<SelfHits> self_hits;
    std::vector<BuildRow> builds;
    std::vector<TraversalStats> stats;
    std::vector<ThroughputRow> throughput;
};

std::optional<double> ns_of(const std::vector<ThroughputRow>& rows, const std::string& shape, const std::string& family,
                            const std::string& method, unsigned threads)
{
    for (const ThroughputRow& r : rows)
        if (r.shape == shape && r.family == family && r.method == method && r.by_threads.count(threads))
            return r.by_threads.at(threads).ns;
    return std::nullopt;
}

std::vector<ThroughputRow> pivot(const std::vector<bench::Row>& rows)
{
    std::vector<ThroughputRow> out;
    for (const bench::Row& r : rows) {
        const unsigned threads = static_cast<unsigned>(std::stoul(r.id.precision));
        auto it = std::find_if(out.begin(), out.end(), [&](const ThroughputRow& t) {
            return t.shape == r.id.shape && t.family == r.id.family && t.method == r.id.method;
        });
        if (it == out.end()) {
            out.push_back(ThroughputRow{r.id.shape, r.id.family, r.id.method, {}});
            it = out.end() - 1;
        }
        it->by_threads[threads] = Measured{r.ns, r.ns_min, r.ns_max, r.samples};
    }
    // Grouped by shape, then ray family (in kFamilies order), rows in registration order.
    auto family_index = [](const std::string& f) {
        return std::find_if(std::begin(kFamilies), std::end(kFamilies), [&](const char* k) { return f == k; }) -
               std::begin(kFamilies);
    };
    std::stable_sort(out.begin(), out.end(), [&](const ThroughputRow& a, const ThroughputRow& b) {
        if (a.shape != b.shape) return a.shape < b.shape;
        return family_index(a.family) < family_index(b.family);
    });
    return out;
}

bool targets_apply(const ThroughputRow& r)
{
    // Both the binary tree and the 8-wide tree collapsed from it carry the targets.
    const std::string m = robust_method(r.shape);
    return (r.method == "bvh_binned/" + m || r.method == "bvh_wide8/" + m) && r.family != "shadow";
}

constexpr double kTargetVsRobust = 1.2, kTargetVsFast = 1.0, kTargetThreads = 1.9;

const char* status(std::optional<double> ratio, double target)
{
    if (!ratio) return "n/a";
    return *ratio >= target ? "PASS" : "MISS";
}

std::string fmt(std::optional<double> v, const char* f = "%.2f")
{
    if (!v) return "-";
    char b[32];
    std::snprintf(b, sizeof b, f, *v);
    return b;
}

void print_tables(std::FILE* out, const Report& rep, const Options& o, const std::vector<Scene>& scenes,
                  double load_start, double load_end)
{
    std::fprintf(out, "\n%s: flake level %d, %dx%d primary rays, seed %llu, load average %.2f -> %.2f\n", kTool,
                 o.flake_level, o.width, o.width, static_cast<unsigned long long>(o.seed), load_start, load_end);
    std::fprintf(out, "\nBuild (min of %d) and memory (rayproof: the structure only; Embree: every byte its device\n"
                      "allocated, its copy of the primitives included). rayproof's primitives themselves:",
                 o.build_reps);
    for (const Scene& s : scenes)
        std::fprintf(out, " %s %.2f B/prim", s.shape.c_str(), double(s.primitive_bytes) / double(s.primitives));
    std::fprintf(out, "\n");
    std::fprintf(out, "%-10s %-14s %-10s %10s %12s\n", "shape", "structure", "options", "ms", "bytes/prim");
    for (const BuildRow& b : rep.builds)
        std::fprintf(out, "%-10s %-14s %-10s %10.2f %12.2f\n", b.shape.c_str(), b.structure.c_str(), b.options.c_str(),
                     1e3 * b.seconds, b.primitives ? double(b.bytes) / double(b.primitives) : 0.0);

    std::fprintf(out, "\nSelf-intersections (secondary rays meeting the solid they leave):\n");
    std::fprintf(out, "%-10s %-16s %16s %16s\n", "shape", "method", "diffuse", "shadow");
    for (const SelfHits& h : rep.self_hits)
        std::fprintf(out, "%-10s %-16s %7zu/%-8zu %7zu/%-8zu\n", h.shape.c_str(), h.method.c_str(), h.diffuse,
                     h.diffuse_rays, h.shadow, h.shadow_rays);

    if (!rep.stats.empty()) {
        std::fprintf(out, "\nTraversal statistics (robust method; per ray):\n");
        std::fprintf(out, "%-10s %-9s %-12s %10s %10s %10s %8s\n", "shape", "rays", "structure", "visited", "entered",
                     "prim tests", "hit %");
        for (const TraversalStats& s : rep.stats) {
            const double n = s.rays ? double(s.rays) : 1.0;
            const std::string entered = s.has_entered ? fmt(s.entered / n) : "-";
            std::fprintf(out, "%-10s %-9s %-12s %10.2f %10s %10.2f %8.2f\n", s.shape.c_str(), s.family.c_str(),
                         s.structure.c_str(), s.visits / n, entered.c_str(), s.tests / n, 100.0 * double(s.hits) / n);
        }
    }

    std::fprintf(out,
                 "\nThroughput (median Mrays/s; 1t: CPU time, 2t: wall clock; vs = rayproof time ratio to Embree at the same thread "
                 "count, >1 = faster than Embree):\n");
    std::fprintf(out, "%-10s %-9s %-28s %9s %9s %7s %8s %8s %6s %6s %6s\n", "shape", "rays", "structure/method",
                 "1t Mr/s", "2t Mr/s", "2t/1t", "vs rob", "vs fast", "rob", "fast", "thr");
    std::string last;
    for (const ThroughputRow& r : rep.throughput) {
        const std::string group = r.shape + "/" + r.family;
        if (!last.empty() && group != last) std::fprintf(out, "\n");
        last = group;
        auto mr = [&](unsigned t) -> std::optional<double> {
            if (!r.by_threads.count(t) || !(r.by_threads.at(t).ns > 0)) return std::nullopt;
            return 1e3 / r.by_threads.at(t).ns;
        };
        std::optional<double> speedup;
        if (mr(1) && mr(2)) speedup = *mr(2) / *mr(1);
        std::optional<double> vs_rob, vs_fast;
        if (const auto b = ns_of(rep.throughput, r.shape, r.family, "embree/robust", 1); b && r.by_threads.count(1))
            vs_rob = *b / r.by_threads.at(1).ns;
        if (const auto b = ns_of(rep.throughput, r.shape, r.family, "embree/fast", 1); b && r.by_threads.count(1))
            vs_fast = *b / r.by_threads.at(1).ns;
        const bool t = targets_apply(r);
        std::fprintf(out, "%-10s %-9s %-28s %9s %9s %7s %8s %8s %6s %6s %6s\n", r.shape.c_str(), r.family.c_str(),
                     r.method.c_str(), fmt(mr(1)).c_str(), fmt(mr(2)).c_str(), fmt(speedup).c_str(),
                     fmt(vs_rob, "%.3f").c_str(), fmt(vs_fast, "%.3f").c_str(),
                     t ? status(vs_rob, kTargetVsRobust) : "-", t ? status(vs_fast, kTargetVsFast) : "-",
                     status(speedup, kTargetThreads));
    }
    std::fprintf(out,
                 "(targets, informational: bvh_binned and bvh_wide8 /<robust method> >= %.1fx embree/robust (rob) and >= %.1fx "
                 "embree/fast (fast) on primary, shuffled, diffuse; every row 2t/1t >= %.1fx (thr))\n",
                 kTargetVsRobust, kTargetVsFast, kTargetThreads);
    std::fflush(out);
}

nlohmann::json report_json(const Report& rep, const Options& o, const std::vector<Scene>& scenes, double load_start,
                           double load_end)
{
    using nlohmann::json;
    json j;
    j["tool"] = kTool;
    j["seed"] = o.seed;
    j["quick"] = o.quick;
    j["time"] = "1 thread: cpu time of the tracing thread; 2 threads: real time";
    j["load_average"] = {{"start", load_start}, {"end", load_end}};
    j["hardware_threads"] = std::thread::hardware_concurrency();
    json sizes = {{"flake_level", o.flake_level}, {"width", o.width}};
    for (const Scene& s : scenes)
        sizes[s.shape] = {{"primitives", s.primitives},
                          {"primitive_bytes", s.primitive_bytes},
                          {"primary", s.rays.primary.size()},
                          {"primary_hits", s.rays.primary_hits},
                          {"diffuse", s.rays.diffuse.size()},
                          {"shadow", s.rays.shadow.size()}};
    j["sizes"] = sizes;
    j["targets"] = {{"bvh_vs_embree_robust", kTargetVsRobust},
                    {"bvh_vs_embree_fast", kTargetVsFast},
                    {"two_thread_speedup", kTargetThreads}};
    json builds = json::array();
    for (const BuildRow& b : rep.builds)
        builds.push_back({{"shape", b.shape},
                          {"structure", b.structure},
                          {"options", b.options},
                          {"seconds", b.seconds},
                          {"bytes", b.bytes},
                          {"primitives", b.primitives},
                          {"bytes_per_primitive", b.primitives ? double(b.bytes) / double(b.primitives) : 0.0}});
    j["builds"] = builds;
    json stats = json::array();
    for (const TraversalStats& s : rep.stats) {
        const double n = s.rays ? double(s.rays) : 1.0;
        stats.push_back({{"shape", s.shape},
                         {"rays", s.family},
                         {"structure", s.structure},
                         {"method", s.method},
                         {"ray_count", s.rays},
                         {"hits", s.hits},
                         {"visited_per_ray", s.visits / n},
                         {"entered_per_ray", s.has_entered ? json(s.entered / n) : json(nullptr)},
                         {"primitive_tests_per_ray", s.tests / n}});
    }
    j["traversal_stats"] = stats;
    json self = json::array();
    for (const SelfHits& h : rep.self_hits)
        self.push_back({{"shape", h.shape},
                        {"method", h.method},
                        {"diffuse_self_hits", h.diffuse},
                        {"diffuse_rays", h.diffuse_rays},
                        {"shadow_self_hits", h.shadow},
                        {"shadow_rays", h.shadow_rays}});
    j["self_intersections"] = self;
    json rows = json::array();
    for (const ThroughputRow& r : rep.throughput) {
        for (const auto& [threads, m] : r.by_threads) {
            json row = {{"shape", r.shape},
                        {"rays", r.family},
                        {"method", r.method},
                        {"threads", threads},
                        {"ns_per_ray", m.ns},
                        {"ns_per_ray_min", m.ns_min},
                        {"ns_per_ray_max", m.ns_max},
                        {"mrays_per_s", m.ns > 0 ? 1e3 / m.ns : 0.0},
                        {"repetitions", m.reps}};
            const auto rob = ns_of(rep.throughput, r.shape, r.family, "embree/robust", threads);
            const auto fast = ns_of(rep.throughput, r.shape, r.family, "embree/fast", threads);
            row["ratio_vs_embree_robust"] = rob && m.ns > 0 ? json(*rob / m.ns) : json(nullptr);
            row["ratio_vs_embree_fast"] = fast && m.ns > 0 ? json(*fast / m.ns) : json(nullptr);
            const auto one = ns_of(rep.throughput, r.shape, r.family, r.method, 1);
            row["speedup_vs_1t"] = threads != 1 && one && m.ns > 0 ? json(*one / m.ns) : json(nullptr);
            row["targets_apply"] = targets_apply(r);
            rows.push_back(row);
        }
    }
    j["rows"] = rows;
    return j;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<char*> rest;
    const Options opt = parse_own_flags(argc, argv, rest);
    if (!bench::initialize_benchmark(rest, print_help)) return 1;
    const double load_start = load_average();

    // ---- scenes -------------------------------------------------------------------------------
    const bench::AccelScenes scenes = bench::make_accel_scenes(opt.flake_level);
    const std::vector<Sphere<float>>& spheres = scenes.flake.spheres;
    const TriangleMesh<float>& mesh = scenes.mesh;
    std::vector<Scene> sc(2);
    Scene& sph = sc[0];
    Scene& tri = sc[1];
    sph.shape = "spheres";
    sph.primitives = spheres.size();
    tri.shape = "triangles";
    tri.primitives = mesh.triangles.size();
    sph.primitive_bytes = spheres.size() * sizeof(Sphere<float>);
    tri.primitive_bytes =
        mesh.vertices.size() * sizeof(mesh.vertices[0]) + mesh.triangles.size() * sizeof(mesh.triangles[0]);

    Report rep;
    auto record_build = [&](const std::string& shape, const std::string& structure, const std::string& options,
                            double seconds, std::size_t bytes, std::size_t n) {
        rep.builds.push_back(BuildRow{shape, structure, options, seconds, bytes, n});
        std::fprintf(stderr, "%s: built %s %s %s in %.1f ms\n", kTool, shape.c_str(), structure.c_str(),
                     options.c_str(), 1e3 * seconds);
    };

    // ---- structures (timed builds; the last one built is kept) -------------------------------
    const std::vector<rayproof::Box<float>> sphere_boxes = rayproof::primitive_boxes(spheres);
    const std::vector<rayproof::Box<float>> triangle_boxes = rayproof::primitive_boxes(mesh);
    rayproof::Bvh<float> bvh_binned[2], bvh_sweep[2];
    for (int k = 0; k < 2; ++k) {
        const auto& boxes = k == 0 ? sphere_boxes : triangle_boxes;
        const std::string& shape = sc[k].shape;
        for (const rayproof::BvhQuality q : {rayproof::BvhQuality::binned, rayproof::BvhQuality::sweep}) {
            rayproof::Bvh<float>& keep = q == rayproof::BvhQuality::binned ? bvh_binned[k] : bvh_sweep[k];
            for (const unsigned threads : kThreads) {
                rayproof::BvhBuildOptions bo;
                bo.quality = q;
                bo.threads = threads;
                const double s = min_seconds(opt.build_reps, [&] { keep = rayproof::build_bvh(boxes, bo); });
                record_build(shape, q == rayproof::BvhQuality::binned ? "bvh_binned" : "bvh_sweep",
                             "threads=" + std::to_string(threads), s, rayproof::memory_bytes(keep), boxes.size());
            }
        }
    }
    // The 8-wide BVH collapsed from the binned tree (its build time is binned build + collapse).
    rayproof::WideBvh<float, 8> bvh_wide8[2];
    for (int k = 0; k < 2; ++k) {
        const double s = min_seconds(opt.build_reps, [&] { bvh_wide8[k] = rayproof::collapse_bvh<8>(bvh_binned[k]); });
        record_build(sc[k].shape, "bvh_wide8", "collapse of bvh_binned", s, rayproof::memory_bytes(bvh_wide8[k]),
                     (k == 0 ? sphere_boxes : triangle_boxes).size());
    }
    rayproof::SphereTree<float> sphere_tree;
    {
        const double s = min_seconds(opt.build_reps, [&] { sphere_tree = rayproof::build_sphere_tree(scenes.flake); });
        record_build("spheres", "sphere_tree", "flake", s, rayproof::memory_bytes(sphere_tree), spheres.size());
    }
    rayproof::Grid<float> grid[2];
    for (int k = 0; k < 2; ++k) {
        const auto& boxes = k == 0 ? sphere_boxes : triangle_boxes;
        const double s = min_seconds(opt.build_reps, [&] { grid[k] = rayproof::build_grid(boxes); });
        record_build(sc[k].shape, "grid", "default", s, rayproof::memory_bytes(grid[k]), boxes.size());
    }
    rayproof::Octree<float> octree[2];
    for (int k = 0; k < 2; ++k) {
        const auto& boxes = k == 0 ? sphere_boxes : triangle_boxes;
        const double s = min_seconds(opt.build_reps, [&] { octree[k] = rayproof::build_octree(boxes); });
        record_build(sc[k].shape, "octree", "default", s, rayproof::memory_bytes(octree[k]), boxes.size());
    }
    namespace re = rayproof::embree;
    std::vector<std::unique_ptr<re::Scene>> embree_keep; // [shape][mode]
    const re::Mode kModes[] = {re::Mode::fast, re::Mode::robust};
    for (int k = 0; k < 2; ++k) {
        for (const re::Mode mode : kModes) {
            for (const unsigned threads : kThreads) {
                double best = 0;
                std::unique_ptr<re::Scene> scene;
                for (int rpt = 0; rpt < opt.build_reps; ++rpt) {
                    scene.reset(); // one device at a time
                    scene = k == 0 ? std::make_unique<re::Scene>(spheres, mode, threads)
                                   : std::make_unique<re::Scene>(mesh, mode, threads);
                    if (rpt == 0 || scene->build_seconds() < best) best = scene->build_seconds();
                }
                record_build(sc[k].shape, mode == re::Mode::fast ? "embree/fast" : "embree/robust",
                             "threads=" + std::to_string(threads), best, scene->memory_bytes(), scene->size());
                if (threads == kThreads[1]) embree_keep.push_back(std::move(scene));
            }
        }
    }

    // ---- ray sets (primary hits by the BVH with the robust method) ----------------------------
    sph.rays = bench::make_ray_sets(
        scenes.flake.view, opt.width, opt.seed, scenes.flake.lights,
        [&](const Ray<float>& r) { return rayproof::intersect(r, rayproof::accelerated(bvh_binned[0], spheres), sm::Certified{}); },
        [&](const Ray<float>& r, const Hit<float>& h) { return bench::sphere_hit_point(r, h, spheres[h.primitive]); });
    tri.rays = bench::make_ray_sets(
        scenes.flake.view, opt.width, opt.seed, scenes.flake.lights,
        [&](const Ray<float>& r) { return rayproof::intersect(r, rayproof::accelerated(bvh_binned[1], mesh), trm::Watertight{}); },
        [&](const Ray<float>&, const Hit<float>& h) {
            return bench::triangle_hit_point(h, *rayproof::mesh_triangle(mesh, h.primitive));
        });
    for (const Scene& s : sc)
        std::fprintf(stderr, "%s: %s: %zu primary rays, %zu hits, %zu diffuse, %zu shadow\n", kTool, s.shape.c_str(),
                     s.rays.primary.size(), s.rays.primary_hits, s.rays.diffuse.size(), s.rays.shadow.size());

    rep.self_hits.push_back(sphere_self_hits<sm::Certified>(sph, spheres));
    rep.self_hits.push_back(sphere_self_hits<sm::Geometric>(sph, spheres));
    rep.self_hits.push_back(triangle_self_hits<trm::Watertight>(tri, scenes, bvh_binned[1]));
    rep.self_hits.push_back(triangle_self_hits<trm::MollerTrumbore>(tri, scenes, bvh_binned[1]));

    // ---- traversal statistics (untimed) -------------------------------------------------------
    if (opt.stats) {
        add_stats(rep.stats, sph, "bvh_binned", bvh_binned[0], sphere_test(spheres));
        add_stats(rep.stats, sph, "bvh_sweep", bvh_sweep[0], sphere_test(spheres));
        add_stats(rep.stats, sph, "sphere_tree", sphere_tree, sphere_test(spheres));
        add_stats(rep.stats, sph, "grid", grid[0], sphere_test(spheres));
        add_stats(rep.stats, sph, "octree", octree[0], sphere_test(spheres));
        add_stats(rep.stats, tri, "bvh_binned", bvh_binned[1], triangle_test(mesh));
        add_stats(rep.stats, tri, "bvh_sweep", bvh_sweep[1], triangle_test(mesh));
        add_stats(rep.stats, tri, "grid", grid[1], triangle_test(mesh));
        add_stats(rep.stats, tri, "octree", octree[1], triangle_test(mesh));
    }

    // ---- benchmarks ---------------------------------------------------------------------------
    bench::Registry reg;
    add_sphere_row<rayproof::Bvh<float>, sm::Geometric>(reg, sph, "bvh_binned", &bvh_binned[0], &spheres);
    add_sphere_row<rayproof::Bvh<float>, sm::Certified>(reg, sph, "bvh_binned", &bvh_binned[0], &spheres);
    add_sphere_row<rayproof::Bvh<float>, sm::Geometric>(reg, sph, "bvh_sweep", &bvh_sweep[0], &spheres);
    add_sphere_row<rayproof::Bvh<float>, sm::Certified>(reg, sph, "bvh_sweep", &bvh_sweep[0], &spheres);
    std::map<std::string, std::vector<Ray<float>>> clipped[2];
    for (const char* family : {"primary", "shuffled", "diffuse"}) {
        clipped[0][family] = clipped_to_hits(family_rays(sph, family), [&](const Ray<float>& r) {
            return rayproof::intersect(r, rayproof::accelerated(bvh_binned[0], spheres), sm::Certified{});
        });
        clipped[1][family] = clipped_to_hits(family_rays(tri, family), [&](const Ray<float>& r) {
            return rayproof::intersect(r, rayproof::accelerated(bvh_binned[1], mesh), trm::Watertight{});
        });
    }
    add_traversal_only_row(reg, sph, "bvh_binned", &bvh_binned[0], &clipped[0]);
    add_sphere_row<rayproof::WideBvh<float, 8>, sm::Geometric>(reg, sph, "bvh_wide8", &bvh_wide8[0], &spheres);
    add_sphere_row<rayproof::WideBvh<float, 8>, sm::Certified>(reg, sph, "bvh_wide8", &bvh_wide8[0], &spheres);
    add_sphere_row<rayproof::SphereTree<float>, sm::Geometric>(reg, sph, "sphere_tree", &sphere_tree, &spheres);
    add_sphere_row<rayproof::SphereTree<float>, sm::Certified>(reg, sph, "sphere_tree", &sphere_tree, &spheres);
    add_sphere_row<rayproof::Grid<float>, sm::Geometric>(reg, sph, "grid", &grid[0], &spheres);
    add_sphere_row<rayproof::Grid<float>, sm::Certified>(reg, sph, "grid", &grid[0], &spheres);
    add_sphere_row<rayproof::Octree<float>, sm::Geometric>(reg, sph, "octree", &octree[0], &spheres);
    add_sphere_row<rayproof::Octree<float>, sm::Certified>(reg, sph, "octree", &octree[0], &spheres);
    add_triangle_row<rayproof::Bvh<float>, trm::Watertight>(reg, tri, "bvh_binned", &bvh_binned[1], &mesh);
    add_triangle_row<rayproof::Bvh<float>, trm::MollerTrumbore>(reg, tri, "bvh_binned", &bvh_binned[1], &mesh);
    add_triangle_row<rayproof::Bvh<float>, trm::Watertight>(reg, tri, "bvh_sweep", &bvh_sweep[1], &mesh);
    add_triangle_row<rayproof::Bvh<float>, trm::MollerTrumbore>(reg, tri, "bvh_sweep", &bvh_sweep[1], &mesh);
    add_traversal_only_row(reg, tri, "bvh_binned", &bvh_binned[1], &clipped[1]);
    add_triangle_row<rayproof::WideBvh<float, 8>, trm::Watertight>(reg, tri, "bvh_wide8", &bvh_wide8[1], &mesh);
    add_triangle_row<rayproof::WideBvh<float, 8>, trm::MollerTrumbore>(reg, tri, "bvh_wide8", &bvh_wide8[1], &mesh);
    add_triangle_row<rayproof::Grid<float>, trm::Watertight>(reg, tri, "grid", &grid[1], &mesh);
    add_triangle_row<rayproof::Grid<float>, trm::MollerTrumbore>(reg, tri, "grid", &grid[1], &mesh);
    add_triangle_row<rayproof::Octree<float>, trm::Watertight>(reg, tri, "octree", &octree[1], &mesh);
    add_triangle_row<rayproof::Octree<float>, trm::MollerTrumbore>(reg, tri, "octree", &octree[1], &mesh);

    for (int k = 0; k < 2; ++k) {
        for (int m = 0; m < 2; ++m) {
            const re::Scene* e = embree_keep[std::size_t(2 * k + m)].get();
            add_row(
                reg, sc[k], m == 0 ? "embree/fast" : "embree/robust",
                [e](const Ray<float>& r) { return e->intersect(r); }, [e](const Ray<float>& r) { return e->occluded(r); });
        }
    }
    bench::CollectingReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    const std::vector<bench::Row> rows = bench::build_table(reporter, reg);
    if (rows.empty()) return 0; // --benchmark_list_tests, or a filter that matched nothing
    rep.throughput = pivot(rows);
    const double load_end = load_average();
    print_tables(bench::benchmark_format_is_console(rest) ? stdout : stderr, rep, opt, sc, load_start, load_end);
    if (!opt.json_path.empty() && !bench::write_json(opt.json_path, report_json(rep, opt, sc, load_start, load_end), kTool))
        return 1;
    return 0;
}
