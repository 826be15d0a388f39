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
#include <limits>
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
#include "ratio_table.hpp"
#include "rng.hpp"

namespace {

using rayproof::Box;
namespace bench = rayproof::bench;
using bench::sink;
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

enum class Kind { triangle, box };

struct Family {
    const char* name;
    Kind kind;
};

const Family kFamilies[] = {{"mesh", Kind::triangle}, {"mesh_occluded", Kind::triangle},
                            {"aimed", Kind::triangle}, {"node", Kind::box},
                            {"node_interval", Kind::box}, {"box", Kind::box}};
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

template <class T, class Method>
void register_triangle(const std::string& family, const std::string& precision, const PrecisionData<T>& d,
                       bench::Registry& reg)
{
    const std::string name = reg.add(bench::BenchId{family, precision, Method::name, ""},
                                     baseline_of(Kind::triangle), target_for(family, Method::name));
    if (family == "mesh")
        benchmark::RegisterBenchmark(name.c_str(), bm_triangles<T, Method>, d.mesh);
    else if (family == "mesh_occluded")
        benchmark::RegisterBenchmark(name.c_str(), bm_triangles_occluded<T, Method>, d.mesh);
    else
        benchmark::RegisterBenchmark(name.c_str(), bm_triangles<T, Method>, d.aimed);
}

template <class T, class Method>
void register_box(const std::string& family, const std::string& precision, const PrecisionData<T>& d,
                  bench::Registry& reg)
{
    const std::string name =
        reg.add(bench::BenchId{family, precision, Method::name, ""}, baseline_of(Kind::box), target_for(family, Method::name));
    if (family == "node")
        benchmark::RegisterBenchmark(name.c_str(), bm_node<T, Method>, d.node);
    else if (family == "node_interval")
        benchmark::RegisterBenchmark(name.c_str(), bm_node_interval<T, Method>, d.node);
    else
        benchmark::RegisterBenchmark(name.c_str(), bm_box<T, Method>, d.box);
}

template <class T>
void register_precision(const Family& family, const std::string& precision, const PrecisionData<T>& d,
                        bench::Registry& reg)
{
    // Methods adjacent, so even without random interleaving each method runs next to its baseline.
    if (family.kind == Kind::triangle) {
        register_triangle<T, trm::MollerTrumbore>(family.name, precision, d, reg);
        register_triangle<T, trm::Watertight>(family.name, precision, d, reg);
        register_triangle<T, trm::Certified>(family.name, precision, d, reg);
    } else {
        register_box<T, bxm::Naive>(family.name, precision, d, reg);
        register_box<T, bxm::Robust>(family.name, precision, d, reg);
    }
}

// ---- the table ------------------------------------------------------------------------------

bench::TableStyle table_style()
{
    bench::TableStyle s;
    s.title = "rayproof triangle and box methods: median ns per ray-primitive test (CPU time); "
              "ratio = baseline_time / method_time (>1: faster than the baseline)";
    s.family_width = 14;
    s.baseline_column = true;
    s.baseline_word = "baseline";
    s.ratio_key = "ratio_vs_baseline";
    return s;
}

struct Sizes {
    std::size_t mesh_triangles, mesh_rays, aimed_triangles, aimed_rays_float, aimed_rays_double, node_boxes,
        node_rays, box_cases;
};

nlohmann::json table_json(const std::vector<bench::Row>& rows, const Options& o, const Sizes& s)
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
    j["rows"] = bench::rows_json(rows, table_style());
    return j;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<char*> rest;
    const Options opt = parse_own_flags(argc, argv, rest);
    if (!bench::initialize_benchmark(rest, print_help)) return 1;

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

    bench::Registry reg;
    for (const Family& family : kFamilies) {
        register_precision<float>(family, "float", f, reg);
        register_precision<double>(family, "double", d, reg);
    }

    const std::vector<bench::Row> rows = bench::run_and_print(reg, rest, table_style());
    if (rows.empty()) return 0; // --benchmark_list_tests, or a filter that matched nothing
    if (!opt.json_path.empty()) {
        // Both precisions have the same counts, except the aimed rays (exact_aim may fail).
        const Sizes sizes{f.mesh->triangles.size(), f.mesh->rays.size(),  f.aimed->triangles.size(),
                          f.aimed->rays.size(),     d.aimed->rays.size(), f.node->boxes.size(),
                          f.node->rays.size(),      f.box->rays.size()};
        if (!bench::write_json(opt.json_path, table_json(rows, opt, sizes), "rayproof-bench-planar")) return 1;
    }
    return 0;
}
