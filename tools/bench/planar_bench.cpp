// tools/bench/planar_bench.cpp — rayproof-bench-planar: nanoseconds per ray–triangle and ray–box
// test for every triangle and box method × precision, and each method's throughput ratio to its
// family's baseline (triangles: moller_trumbore; boxes: naive) measured in the same run.
//
// Families (one benchmark per family × precision × method):
//   mesh           one primary-like ray (camera at 3 radii, aimed at a random point of the
//                  sphere's bounding square) against every triangle of the level-4 icosphere
//                  (5120 triangles), intersect() keeping the closest hit;
//   mesh_occluded  the same loop with occluded(), counting occluders (brute force, no early exit,
//                  so the work per ray is identical for every method);
//   aimed          rays aimed exactly at vertices and edge midpoints of the float-snapped level-2
//                  icosphere (cases::aimed_rays), each against every triangle (320), closest hit:
//                  the cost on the hard cases (rays through shared edges and vertices);
//   node           the slab test of BVH traversal: one ray, prepared once as RaySlabs (outside
//                  the timed loop), against every box of a set of random node-like boxes
//                  (4096), slab_test() counting hits;
//   node_interval  the same with slab_interval(), counting hits and keeping the nearest entry;
//   box            cases::box_cases: one box intersect() per case, all cases per iteration.
// items = ray–primitive tests, so ns/test = 1e9 / items_per_second (CPU time). Triangles are
// materialised from the mesh once (a triangle soup), so only the triangle test is timed. The
// triangle families call the library the way a renderer (and rayproof's own mesh traversal) does:
// per ray, Method::prepare(ray) once where the method has a per-ray form (watertight: the
// permutation and shear of Woop et al.), inside the timed loop, then every triangle through it;
// methods without one (moller_trumbore, certified: nothing per ray to hoist) get the ray itself.
//
// Repetitions default to 5 with Google Benchmark's random interleaving (each repetition of every
// benchmark is run in a shuffled order, so drift on a shared machine hits all methods alike);
// both can be overridden with the usual --benchmark_* flags. After the run a table of median
// ns/test and baseline_time / method_time is printed (and written with --json); targets are
// reported as PASS/MISS but never change the exit status.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <rayproof/box/intersect.hpp>
#include <rayproof/detail/prepared_ray.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/mesh/access.hpp>
#include <rayproof/plane/plane.hpp>
#include <rayproof/polygon/polygon.hpp>
#include <rayproof/scene/icosphere.hpp>
#include <rayproof/triangle/intersect.hpp>

// The case generators pin their float roundings themselves (cases::to_t, snap_to_float), so the
// GCC 12.2 SLP bug (config.hpp, RAYPROOF_FP_BARRIER) cannot drop them; is_float_snapped and the
// aimed-ray count below check it at run time.
#include "mesh_cases.hpp"
#include "planar_cases.hpp"
#include "rng.hpp"

namespace {

using rayproof::Box;
using rayproof::Hit;
using rayproof::Ray;
using rayproof::RaySlabs;
using rayproof::SlabInterval;
using rayproof::Triangle;
using rayproof::TriangleMesh;
using rayproof::Vec3;
namespace bxm = rayproof::box_method;
namespace trm = rayproof::triangle_method;

// ---- options --------------------------------------------------------------------------------

struct Options {
    std::uint64_t seed = 20190225; // fixed default: the same cases and ray order every run
    std::string json_path;
    bool quick = false;
    int mesh_level = 4;          // icosphere of the mesh families (20·4^k triangles)
    std::size_t rays = 4096;     // primary-like rays of the mesh families
    std::size_t aimed_n = 2048;  // aimed rays requested (half vertices, half edges)
    std::size_t boxes = 4096;    // node boxes
    std::size_t box_rays = 4096; // rays of the node families
    std::size_t box_n = 65536;   // box_cases
};

constexpr int kAimedLevel = 2; // icosphere of the aimed family: 320 triangles

void print_own_help()
{
    std::printf(
        "rayproof-bench-planar: ns per ray-triangle / ray-box test for every method x precision.\n"
        "\n"
        "Own options (removed before Google Benchmark sees the command line):\n"
        "  --seed N          seed for every case set and ray order (default 20190225)\n"
        "  --json FILE       write the ratio table as JSON\n"
        "  --quick           tiny sizes (smoke test): level-2 mesh, 16 rays, 64 aimed rays,\n"
        "                    256 boxes, 16 box rays, 256 box cases\n"
        "  --mesh-level N    icosphere subdivision level 0..6 of the mesh families (default 4:\n"
        "                    5120 triangles)\n"
        "  --rays N          primary-like rays of the mesh families (default 4096)\n"
        "  --aimed-n N       aimed rays requested for the aimed family (default 2048)\n"
        "  --boxes N         node boxes of the node families (default 4096)\n"
        "  --box-rays N      rays of the node families (default 4096)\n"
        "  --box-n N         number of box cases (default 65536)\n"
        "Defaults injected unless given: --benchmark_repetitions=5\n"
        "  --benchmark_enable_random_interleaving=true\n"
        "\n"
        "Google Benchmark options:\n");
}

/// --help: ours, then Google Benchmark's (benchmark::Initialize calls this and exits).
void print_help()
{
    print_own_help();
    benchmark::PrintDefaultHelp();
}

[[noreturn]] void usage_error(const std::string& msg)
{
    std::fprintf(stderr, "rayproof-bench-planar: %s (see --help)\n", msg.c_str());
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

/// A count option in 1..max.
std::size_t parse_count(const std::string& flag, const std::string& v, std::uint64_t max)
{
    const std::uint64_t n = parse_u64(flag, v);
    if (n < 1 || n > max) usage_error(flag + " must be in 1.." + std::to_string(max));
    return static_cast<std::size_t>(n);
}

/// Removes rayproof-bench's own flags from argv (both "--flag value" and "--flag=value");
/// everything else is left, in order, for benchmark::Initialize.
Options parse_own_flags(int argc, char** argv, std::vector<char*>& rest)
{
    constexpr std::uint64_t max_count = std::uint64_t(1) << 26;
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
        } else if (value_of("--mesh-level", v)) {
            const std::uint64_t n = parse_u64("--mesh-level", v);
            if (n > 6) usage_error("--mesh-level must be in 0..6");
            o.mesh_level = static_cast<int>(n);
        } else if (value_of("--rays", v)) {
            o.rays = parse_count("--rays", v, max_count);
        } else if (value_of("--aimed-n", v)) {
            o.aimed_n = parse_count("--aimed-n", v, max_count);
        } else if (value_of("--boxes", v)) {
            o.boxes = parse_count("--boxes", v, max_count);
        } else if (value_of("--box-rays", v)) {
            o.box_rays = parse_count("--box-rays", v, max_count);
        } else if (value_of("--box-n", v)) {
            o.box_n = parse_count("--box-n", v, max_count);
        } else if (arg == "--quick") {
            o.quick = true;
        } else {
            rest.push_back(argv[i]);
        }
    }
    if (o.quick) {
        o.mesh_level = std::min(o.mesh_level, 2);
        o.rays = std::min<std::size_t>(o.rays, 16);
        o.aimed_n = std::min<std::size_t>(o.aimed_n, 64);
        o.boxes = std::min<std::size_t>(o.boxes, 256);
        o.box_rays = std::min<std::size_t>(o.box_rays, 16);
        o.box_n = std::min<std::size_t>(o.box_n, 256);
    }
    return o;
}

bool has_flag(const std::vector<char*>& args, const char* name)
{
    const std::string n = name;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string a = args[i];
        if (a == n || a.rfind(n + "=", 0) == 0) return true;
    }
    return false;
}

/// Whether the display format is the console one (the last --benchmark_format wins).
bool benchmark_format_is_console(const std::vector<char*>& args)
{
    std::string format = "console";
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string a = args[i];
        const std::string prefix = "--benchmark_format=";
        if (a.rfind(prefix, 0) == 0) format = a.substr(prefix.size());
    }
    return format == "console";
}

// ---- data -----------------------------------------------------------------------------------

template <class T>
struct TriangleData {
    std::vector<Triangle<T>> triangles;
    std::vector<Ray<T>> rays; // random order: any prefix of the cyclic order is a fair sample
};

template <class T>
struct NodeData {
    std::vector<Box<T>> boxes;
    std::vector<RaySlabs<T>> rays; // prepared once, outside the timed loop
};

template <class T>
struct BoxCaseData {
    std::vector<Ray<T>> rays;
    std::vector<Box<T>> boxes;
};

template <class T>
std::vector<Triangle<T>> triangle_soup(const TriangleMesh<T>& mesh)
{
    std::vector<Triangle<T>> out;
    out.reserve(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        if (const auto t = rayproof::mesh_triangle(mesh, i)) out.push_back(*t);
    return out;
}

/// An orthonormal camera basis looking from `eye` at the origin (computed in double).
struct Basis {
    Vec3<double> right, up;
};

Basis basis_toward_origin(const Vec3<double>& eye)
{
    const Vec3<double> forward = glm::normalize(-eye);
    const Vec3<double> right = glm::normalize(glm::cross(forward, Vec3<double>(0, 1, 0)));
    return {right, glm::cross(right, forward)};
}

/// A ray from `eye` toward `target`, unit direction in double rounded to T, t in (0, +inf].
template <class T>
Ray<T> ray_toward(const Vec3<double>& eye, const Vec3<double>& target)
{
    Ray<T> r;
    r.origin = rayproof::cases::to_t<T>(eye);
    r.direction = rayproof::cases::to_t<T>(glm::normalize(target - eye));
    return r;
}

// A generic viewing direction (no axis or symmetry plane of the icosphere, no box face).
const Vec3<double> kViewFrom = glm::normalize(Vec3<double>(0.37, 0.52, 0.77));

template <class T>
std::shared_ptr<const TriangleData<T>> make_mesh_data(const Options& o)
{
    // The unit icosphere; the camera 3 radii from its centre, rays aimed at uniform points of the
    // square [-1, 1]^2 of the plane through the centre facing the camera (78.5% hit the sphere).
    auto data = std::make_shared<TriangleData<T>>();
    data->triangles = triangle_soup(rayproof::make_icosphere<T>(o.mesh_level, Vec3<T>(0), T(1)));
    const Vec3<double> eye = 3.0 * kViewFrom;
    const Basis b = basis_toward_origin(eye);
    rayproof::cases::Rng rng(rayproof::cases::sub_seed(o.seed, 200));
    data->rays.reserve(o.rays);
    for (std::size_t i = 0; i < o.rays; ++i) {
        const double x = rng.uniform(-1, 1);
        const double y = rng.uniform(-1, 1);
        data->rays.push_back(ray_toward<T>(eye, x * b.right + y * b.up));
    }
    return data;
}

/// Whether every vertex coordinate is a float (checked through volatile, out of the optimiser's
/// reach): otherwise the aimed rays would not pass through the mesh's edges and vertices.
bool is_float_snapped(const TriangleMesh<double>& m)
{
    for (const Vec3<double>& v : m.vertices)
        for (int i = 0; i < 3; ++i) {
            volatile float f = static_cast<float>(v[i]);
            if (static_cast<double>(f) != v[i]) return false;
        }
    return true;
}

template <class T>
std::shared_ptr<const TriangleData<T>> make_aimed_data(const Options& o)
{
    namespace cs = rayproof::cases;
    auto data = std::make_shared<TriangleData<T>>();
    const TriangleMesh<double> snapped =
        cs::snap_to_float(rayproof::make_icosphere<double>(kAimedLevel, Vec3<double>(0), 1.0));
    if (!is_float_snapped(snapped)) throw std::runtime_error("the aimed mesh is not float-snapped");
    TriangleMesh<T> mesh;
    mesh.triangles = snapped.triangles;
    for (const Vec3<double>& v : snapped.vertices) mesh.vertices.push_back(cs::to_t<T>(v)); // exact
    data->triangles = triangle_soup(mesh);
    // Origins about one bounding radius from the target (the value aimed_rays recommends).
    const std::size_t nv = o.aimed_n / 2, ne = o.aimed_n - nv;
    data->rays = cs::aimed_rays<T>(snapped, cs::AimKind::vertex, nv, 1.0, o.seed);
    const std::vector<Ray<T>> edge = cs::aimed_rays<T>(snapped, cs::AimKind::edge, ne, 1.0, o.seed);
    data->rays.insert(data->rays.end(), edge.begin(), edge.end());
    if (2 * data->rays.size() < o.aimed_n)
        throw std::runtime_error("exact_aim failed for most aimed rays (miscompiled case generator?)");
    // Fisher–Yates with the portable generator, so vertex and edge rays alternate in the cycle.
    cs::Rng rng(cs::sub_seed(o.seed, 201));
    for (std::size_t i = data->rays.size(); i > 1; --i)
        std::swap(data->rays[i - 1], data->rays[rng.below(i)]);
    return data;
}

template <class T>
std::shared_ptr<const NodeData<T>> make_node_data(const Options& o)
{
    // Node-like boxes in the scene cube [-1, 1]^3: centres uniform, half-extents log-uniform over
    // 2^-6..2^-1 (the size range of a few BVH levels), each axis scaled by 0.5..1. Rays from
    // ~3 bounding radii (3·√3) toward uniform points of the cube.
    namespace cs = rayproof::cases;
    auto data = std::make_shared<NodeData<T>>();
    cs::Rng rng(cs::sub_seed(o.seed, 202));
    data->boxes.reserve(o.boxes);
    for (std::size_t i = 0; i < o.boxes; ++i) {
        const Vec3<double> c = rng.in_box(-1, 1);
        const double s = std::exp2(rng.uniform(-6, -1));
        const double hx = s * rng.uniform(0.5, 1);
        const double hy = s * rng.uniform(0.5, 1);
        const double hz = s * rng.uniform(0.5, 1);
        const Vec3<double> h(hx, hy, hz);
        Box<T> b;
        b.lo = cs::to_t<T>(c - h);
        b.hi = cs::to_t<T>(c + h);
        data->boxes.push_back(b);
    }
    const Vec3<double> eye = 3.0 * std::sqrt(3.0) * kViewFrom;
    data->rays.reserve(o.box_rays);
    for (std::size_t i = 0; i < o.box_rays; ++i)
        data->rays.push_back(rayproof::make_ray_slabs(ray_toward<T>(eye, rng.in_box(-1, 1))));
    return data;
}

template <class T>
std::shared_ptr<const BoxCaseData<T>> make_box_case_data(const Options& o)
{
    auto data = std::make_shared<BoxCaseData<T>>();
    const auto cases = rayproof::cases::box_cases<T>(o.box_n, o.seed);
    data->rays.reserve(cases.size());
    data->boxes.reserve(cases.size());
    for (const auto& k : cases) {
        data->rays.push_back(k.ray);
        data->boxes.push_back(k.shape);
    }
    return data;
}

// ---- benchmarks -----------------------------------------------------------------------------

/// Hands a loop's result to benchmark::DoNotOptimize through a fresh copy. DoNotOptimize's
/// "+r,m" constraint makes clang keep its argument in memory for the argument's whole lifetime,
/// which would turn an accumulator into a store/reload chain inside the timed loop.
template <class V>
RAYPROOF_INLINE void sink(const V& v)
{
    V copy = v;
    benchmark::DoNotOptimize(copy);
}

/// One ray (fixed for the inner loop, prepared once per ray where the method has a per-ray form)
/// against every triangle, keeping the closest hit.
template <class T, class Method>
void bm_triangles(benchmark::State& state, std::shared_ptr<const TriangleData<T>> data)
{
    const Triangle<T>* const tris = data->triangles.data();
    const std::size_t nt = data->triangles.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const Ray<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        const auto query = rayproof::detail::prepare_ray<Method>(ray); // Method::prepare or the ray
        Hit<T> best;
        best.t = ray.t_max;
        for (std::size_t i = 0; i < nt; ++i) {
            const std::optional<Hit<T>> h = Method::intersect(query, tris[i]);
            if (h && h->t < best.t) {
                best = *h;
                best.primitive = static_cast<std::uint32_t>(i);
            }
        }
        sink(best);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(nt));
}

/// One ray (prepared as in bm_triangles) against every triangle with occluded(), counting
/// occluders (no early exit).
template <class T, class Method>
void bm_triangles_occluded(benchmark::State& state, std::shared_ptr<const TriangleData<T>> data)
{
    const Triangle<T>* const tris = data->triangles.data();
    const std::size_t nt = data->triangles.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const Ray<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        const auto query = rayproof::detail::prepare_ray<Method>(ray);
        std::size_t count = 0;
        for (std::size_t i = 0; i < nt; ++i)
            count += Method::occluded(query, tris[i]) ? 1u : 0u;
        sink(count);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(nt));
}

/// One prepared ray against every node box with slab_test(), counting hits.
template <class T, class Method>
void bm_node(benchmark::State& state, std::shared_ptr<const NodeData<T>> data)
{
    const Box<T>* const boxes = data->boxes.data();
    const std::size_t nb = data->boxes.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const RaySlabs<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        std::size_t count = 0;
        for (std::size_t i = 0; i < nb; ++i) count += rayproof::slab_test(ray, boxes[i], Method{}) ? 1u : 0u;
        sink(count);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(nb));
}

/// One prepared ray against every node box with slab_interval(): hits and the nearest entry
/// (what a traversal orders its children by).
template <class T, class Method>
void bm_node_interval(benchmark::State& state, std::shared_ptr<const NodeData<T>> data)
{
    const Box<T>* const boxes = data->boxes.data();
    const std::size_t nb = data->boxes.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const RaySlabs<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        std::size_t count = 0;
        T nearest = std::numeric_limits<T>::infinity();
        for (std::size_t i = 0; i < nb; ++i) {
            const SlabInterval<T> s = rayproof::slab_interval(ray, boxes[i], Method{});
            if (s.nonempty()) {
                ++count;
                nearest = s.t_near < nearest ? s.t_near : nearest;
            }
        }
        sink(count);
        sink(nearest);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(nb));
}

/// Every box case once per iteration; hits feed a checksum so the Hit is really built.
template <class T, class Method>
void bm_box(benchmark::State& state, std::shared_ptr<const BoxCaseData<T>> data)
{
    const Ray<T>* const rays = data->rays.data();
    const Box<T>* const boxes = data->boxes.data();
    const std::size_t n = data->rays.size();
    for (auto _ : state) {
        std::size_t hits = 0;
        T sum = T(0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::optional<Hit<T>> h = rayproof::intersect(rays[i], boxes[i], Method{});
            if (h) {
                ++hits;
                sum += h->t + h->normal.x;
            }
        }
        sink(hits);
        sink(sum);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(n));
}

// ---- registration ---------------------------------------------------------------------------

struct BenchId {
    std::string family, precision, method;
};

enum class Kind { triangle, box };

struct Family {
    const char* name;
    Kind kind;
};

const Family kFamilies[] = {{"mesh", Kind::triangle}, {"mesh_occluded", Kind::triangle},
                            {"aimed", Kind::triangle}, {"node", Kind::box},
                            {"node_interval", Kind::box}, {"box", Kind::box}};
const char* const kPrecisions[] = {"float", "double"};
const std::vector<const char*> kTriangleMethods = {trm::MollerTrumbore::name, trm::Watertight::name,
                                                   trm::Certified::name};
const std::vector<const char*> kBoxMethods = {bxm::Naive::name, bxm::Robust::name};

const std::vector<const char*>& methods_of(Kind kind)
{
    return kind == Kind::triangle ? kTriangleMethods : kBoxMethods;
}

/// The method every ratio of the family is taken against (the first one listed).
const char* baseline_of(Kind kind) { return methods_of(kind).front(); }

/// Throughput targets relative to the baseline (informational only). They apply to the
/// throughput families; aimed (hard cases only) and box (the box as a primitive) are reported
/// without a target.
std::optional<double> target_for(const std::string& family, const std::string& method)
{
    if (method == trm::Watertight::name && (family == "mesh" || family == "mesh_occluded")) return 0.90;
    if (method == bxm::Robust::name && (family == "node" || family == "node_interval")) return 0.95;
    return std::nullopt;
}

template <class T>
struct PrecisionData {
    std::shared_ptr<const TriangleData<T>> mesh;
    std::shared_ptr<const TriangleData<T>> aimed;
    std::shared_ptr<const NodeData<T>> node;
    std::shared_ptr<const BoxCaseData<T>> box;
};

/// Records the benchmark's id and returns its name "family/precision/method".
std::string add_id(const std::string& family, const std::string& precision, const char* method,
                   std::map<std::string, BenchId>& ids)
{
    const std::string name = family + "/" + precision + "/" + method;
    ids[name] = BenchId{family, precision, method};
    return name;
}

template <class T, class Method>
void register_triangle(const std::string& family, const std::string& precision, const PrecisionData<T>& d,
                       std::map<std::string, BenchId>& ids)
{
    const std::string name = add_id(family, precision, Method::name, ids);
    if (family == "mesh")
        benchmark::RegisterBenchmark(name.c_str(), bm_triangles<T, Method>, d.mesh);
    else if (family == "mesh_occluded")
        benchmark::RegisterBenchmark(name.c_str(), bm_triangles_occluded<T, Method>, d.mesh);
    else
        benchmark::RegisterBenchmark(name.c_str(), bm_triangles<T, Method>, d.aimed);
}

template <class T, class Method>
void register_box(const std::string& family, const std::string& precision, const PrecisionData<T>& d,
                  std::map<std::string, BenchId>& ids)
{
    const std::string name = add_id(family, precision, Method::name, ids);
    if (family == "node")
        benchmark::RegisterBenchmark(name.c_str(), bm_node<T, Method>, d.node);
    else if (family == "node_interval")
        benchmark::RegisterBenchmark(name.c_str(), bm_node_interval<T, Method>, d.node);
    else
        benchmark::RegisterBenchmark(name.c_str(), bm_box<T, Method>, d.box);
}

template <class T>
void register_precision(const Family& family, const std::string& precision, const PrecisionData<T>& d,
                        std::map<std::string, BenchId>& ids)
{
    // Methods adjacent, so even without random interleaving each method runs next to its baseline.
    if (family.kind == Kind::triangle) {
        register_triangle<T, trm::MollerTrumbore>(family.name, precision, d, ids);
        register_triangle<T, trm::Watertight>(family.name, precision, d, ids);
        register_triangle<T, trm::Certified>(family.name, precision, d, ids);
    } else {
        register_box<T, bxm::Naive>(family.name, precision, d, ids);
        register_box<T, bxm::Robust>(family.name, precision, d, ids);
    }
}

// ---- result capture -------------------------------------------------------------------------

/// Records every run, then forwards it to the default display reporter (which honours
/// --benchmark_format and --benchmark_color).
class CollectingReporter : public benchmark::BenchmarkReporter {
public:
    explicit CollectingReporter(benchmark::BenchmarkReporter* inner) : inner_(inner) {}

    bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }

    void ReportRuns(const std::vector<Run>& reports) override
    {
        for (const Run& r : reports) {
            if (r.error_occurred) continue;
            const auto it = r.counters.find("items_per_second");
            if (it == r.counters.end() || !(it->second.value > 0)) continue;
            const double ns_per_test = 1e9 / it->second.value;
            const std::string& name = r.run_name.function_name;
            if (r.run_type == Run::RT_Iteration)
                samples_[name].push_back(ns_per_test);
            else if (r.aggregate_name == "median")
                medians_[name] = {ns_per_test, static_cast<std::size_t>(r.repetitions)};
        }
        inner_->ReportRuns(reports);
    }

    void Finalize() override { inner_->Finalize(); }

    /// Per-repetition ns/test of each benchmark (empty if only aggregates were reported).
    const std::map<std::string, std::vector<double>>& samples() const { return samples_; }
    /// Google Benchmark's own median aggregate and its repetition count (repetitions > 1).
    const std::map<std::string, std::pair<double, std::size_t>>& medians() const { return medians_; }

private:
    benchmark::BenchmarkReporter* inner_;
    std::map<std::string, std::vector<double>> samples_;
    std::map<std::string, std::pair<double, std::size_t>> medians_;
};

double median_of(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
    BenchId id;
    std::string baseline;
    double ns = 0;
    std::size_t samples = 0;
    double ns_min = 0, ns_max = 0;
    bool spread_known = true;
    std::optional<double> ratio;     // median(baseline) / median(method)
    std::optional<double> ratio_min; // min(baseline) / min(method): the least-disturbed repetitions
    std::optional<double> target;
};

std::vector<Row> build_table(const CollectingReporter& rep, const std::map<std::string, BenchId>& ids)
{
    std::vector<Row> rows;
    std::map<std::string, std::pair<double, double>> by_name; // median, min
    for (const Family& family : kFamilies)
        for (const char* precision : kPrecisions)
            for (const char* method : methods_of(family.kind)) {
                const std::string name = std::string(family.name) + "/" + precision + "/" + method;
                if (!ids.count(name)) continue;
                Row row;
                row.id = ids.at(name);
                row.baseline = baseline_of(family.kind);
                const auto s = rep.samples().find(name);
                if (s != rep.samples().end() && !s->second.empty()) {
                    row.ns = median_of(s->second);
                    row.samples = s->second.size();
                    row.ns_min = *std::min_element(s->second.begin(), s->second.end());
                    row.ns_max = *std::max_element(s->second.begin(), s->second.end());
                } else if (rep.medians().count(name)) {
                    // Only aggregates were reported (--benchmark_*_aggregates_only): no spread.
                    row.ns = row.ns_min = row.ns_max = rep.medians().at(name).first;
                    row.samples = rep.medians().at(name).second;
                    row.spread_known = false;
                } else {
                    continue; // filtered out or failed
                }
                by_name[name] = {row.ns, row.ns_min};
                rows.push_back(row);
            }
    for (Row& row : rows) {
        const std::string base = row.id.family + "/" + row.id.precision + "/" + row.baseline;
        if (by_name.count(base) && row.ns > 0) {
            row.ratio = by_name.at(base).first / row.ns;
            if (row.spread_known && row.ns_min > 0) row.ratio_min = by_name.at(base).second / row.ns_min;
        }
        row.target = target_for(row.id.family, row.id.method);
    }
    return rows;
}

const char* status_of(const Row& r)
{
    if (!r.target) return "-";
    if (!r.ratio) return "n/a";
    return *r.ratio >= *r.target ? "PASS" : "MISS";
}

void print_table(std::FILE* out, const std::vector<Row>& rows)
{
    std::fprintf(out, "\nrayproof triangle and box methods: median ns per ray-primitive test (CPU time); "
                      "ratio = baseline_time / method_time (>1: faster than the baseline)\n");
    std::fprintf(out, "%-14s %-9s %-16s %-16s %10s %8s %8s %7s %9s %7s %4s\n", "family", "precision",
                 "method", "baseline", "ns/test", "ratio", "target", "status", "min-ratio", "spread", "reps");
    std::string last;
    for (const Row& r : rows) {
        const std::string group = r.id.family + r.id.precision;
        if (!last.empty() && group != last) std::fprintf(out, "\n");
        last = group;
        char ratio[32] = "n/a", target[32] = "-", ratio_min[32] = "-", spread[32] = "-";
        if (r.ratio) std::snprintf(ratio, sizeof ratio, "%.3f", *r.ratio);
        if (r.target) std::snprintf(target, sizeof target, ">=%.2f", *r.target);
        if (r.ratio_min) std::snprintf(ratio_min, sizeof ratio_min, "%.3f", *r.ratio_min);
        if (r.spread_known && r.samples > 1)
            std::snprintf(spread, sizeof spread, "%.1f%%", 100.0 * (r.ns_max - r.ns_min) / r.ns);
        std::fprintf(out, "%-14s %-9s %-16s %-16s %10.3f %8s %8s %7s %9s %7s %4zu\n", r.id.family.c_str(),
                     r.id.precision.c_str(), r.id.method.c_str(), r.baseline.c_str(), r.ns, ratio, target,
                     status_of(r), ratio_min, spread, r.samples);
    }
    std::fprintf(out, "(status compares the median ratio with the target and is informational only; "
                      "min-ratio = fastest baseline / fastest method repetition; spread = (max - min) / "
                      "median)\n");
    std::fflush(out);
}

struct Sizes {
    std::size_t mesh_triangles, mesh_rays, aimed_triangles, aimed_rays_float, aimed_rays_double, node_boxes,
        node_rays, box_cases;
};

nlohmann::json table_json(const std::vector<Row>& rows, const Options& o, const Sizes& s)
{
    using nlohmann::json;
    json j;
    j["tool"] = "rayproof-bench-planar";
    j["seed"] = o.seed;
    j["quick"] = o.quick;
    j["sizes"] = {{"mesh_level", o.mesh_level},     {"mesh_triangles", s.mesh_triangles},
                  {"mesh_rays", s.mesh_rays},       {"aimed_level", kAimedLevel},
                  {"aimed_triangles", s.aimed_triangles}, {"aimed_rays_float", s.aimed_rays_float},
                  {"aimed_rays_double", s.aimed_rays_double},
                  {"node_boxes", s.node_boxes},     {"node_rays", s.node_rays},
                  {"box_cases", s.box_cases}};
    j["time"] = "cpu";
    j["ratio"] = "baseline_time / method_time (throughput ratio, >1 = faster than the baseline)";
    json baselines = json::object();
    json targets = json::array();
    for (const Family& f : kFamilies) {
        baselines[f.name] = baseline_of(f.kind);
        for (const char* m : methods_of(f.kind))
            if (const auto t = target_for(f.name, m)) targets.push_back({{"family", f.name}, {"method", m}, {"target", *t}});
    }
    j["baselines"] = baselines;
    j["targets"] = targets;
    json out = json::array();
    for (const Row& r : rows) {
        json row;
        row["family"] = r.id.family;
        row["precision"] = r.id.precision;
        row["method"] = r.id.method;
        row["baseline"] = r.baseline;
        row["ns_per_test"] = r.ns;
        row["ns_per_test_min"] = r.spread_known ? json(r.ns_min) : json(nullptr);
        row["ns_per_test_max"] = r.spread_known ? json(r.ns_max) : json(nullptr);
        row["repetitions"] = r.samples;
        row["ratio_vs_baseline"] = r.ratio ? json(*r.ratio) : json(nullptr);
        row["ratio_vs_baseline_min"] = r.ratio_min ? json(*r.ratio_min) : json(nullptr);
        row["target"] = r.target ? json(*r.target) : json(nullptr);
        row["status"] = r.target ? json(status_of(r)) : json(nullptr);
        out.push_back(row);
    }
    j["rows"] = out;
    return j;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<char*> rest;
    const Options opt = parse_own_flags(argc, argv, rest);

    // Defaults go first so that the user's own --benchmark_* flags (parsed later) win.
    static char reps_flag[] = "--benchmark_repetitions=5";
    static char interleave_flag[] = "--benchmark_enable_random_interleaving=true";
    std::vector<char*> args{rest[0]};
    if (!has_flag(rest, "--benchmark_repetitions")) args.push_back(reps_flag);
    if (!has_flag(rest, "--benchmark_enable_random_interleaving")) args.push_back(interleave_flag);
    args.insert(args.end(), rest.begin() + 1, rest.end());
    int bargc = static_cast<int>(args.size());
    args.push_back(nullptr);
    benchmark::Initialize(&bargc, args.data(), print_help);
    if (benchmark::ReportUnrecognizedArguments(bargc, args.data())) return 1;

    PrecisionData<float> f;
    PrecisionData<double> d;
    f.mesh = make_mesh_data<float>(opt);
    d.mesh = make_mesh_data<double>(opt);
    f.aimed = make_aimed_data<float>(opt);
    d.aimed = make_aimed_data<double>(opt);
    f.node = make_node_data<float>(opt);
    d.node = make_node_data<double>(opt);
    f.box = make_box_case_data<float>(opt);
    d.box = make_box_case_data<double>(opt);

    std::map<std::string, BenchId> ids;
    for (const Family& family : kFamilies) {
        register_precision<float>(family, "float", f, ids);
        register_precision<double>(family, "double", d, ids);
    }

    CollectingReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();

    const std::vector<Row> rows = build_table(reporter, ids);
    if (rows.empty()) return 0; // --benchmark_list_tests, or a filter that matched nothing
    // With --benchmark_format=json|csv stdout belongs to Google Benchmark; the table goes to
    // stderr then.
    const bool console = benchmark_format_is_console(rest);
    print_table(console ? stdout : stderr, rows);
    if (!opt.json_path.empty()) {
        // Both precisions have the same counts, except the aimed rays (exact_aim may fail).
        const Sizes sizes{f.mesh->triangles.size(), f.mesh->rays.size(),  f.aimed->triangles.size(),
                          f.aimed->rays.size(),     d.aimed->rays.size(), f.node->boxes.size(),
                          f.node->rays.size(),      f.box->rays.size()};
        std::ofstream out(opt.json_path);
        out << table_json(rows, opt, sizes).dump(2) << '\n';
        if (!out) {
            std::fprintf(stderr, "rayproof-bench-planar: cannot write %s\n", opt.json_path.c_str());
            return 1;
        }
    }
    return 0;
}
