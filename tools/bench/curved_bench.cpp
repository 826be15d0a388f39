// tools/bench/curved_bench.cpp — rayproof-bench-curved: nanoseconds per ray–shape test for the
// curved shapes (quadric forms, tori, bicubic Bézier patches) × method × precision, and each
// method's throughput ratio to its shape's baseline measured in the same run.
//
// Shapes and methods (the baseline, the simplest method, first):
//   quadric          a general quadric (a randomly rotated and translated hyperboloid of one
//                    sheet, all ten coefficients non-zero) — naive, press, geometric;
//   cylinder         infinite cylinder — naive, press, geometric;
//   cylinder_finite  finite open cylinder — naive, press, geometric;
//   cone             NFF's open truncated cone — naive, press, geometric;
//   ellipsoid        axis-aligned ellipsoid — naive, press, geometric;
//   torus            ring torus, non-unit axis — naive (Ferrari), yuksel, polished;
//   teapot           the 32 Bézier patches of the Utah teapot, each prepared once as a
//                    BezierPatchAccel (outside the timed loop) — newton, clipping. The baseline of
//                    the patches is newton (the library's default, one Newton run per leaf the
//                    ray meets): the library has no closed-form "naive" patch method.
// Families (one benchmark per shape × family × precision × method):
//   random        origin 3 bounding radii from the shape's bounding-ball centre, aimed at a
//                 uniform point of that ball: a mix of hits and misses;
//   near_tangent  a ray along a random tangent direction at a random surface point, offset
//                 along the normal by ±ρ·10^U(-7,-2) (ρ the bounding radius): grazing hits and
//                 near misses;
//   far           origin 10^U(3,5) bounding radii away, aimed at a uniform point of the ball.
// Quadric forms and tori: a set of cases, each its own random shape and ray, one intersect() per
// case, all cases per iteration. Teapot: one ray per iteration against all 32 patches, keeping
// the closest hit. items = ray–shape tests (ray–patch tests for the teapot), so
// ns/test = 1e9 / items_per_second (CPU time). Every case is generated in double from the seed
// before any timing and rounded once to float for the float runs (same geometry in both).
//
// Repetitions default to 5 with Google Benchmark's random interleaving (as rayproof-bench-sphere
// and -planar; tools/bench/ratio_table.hpp); both can be overridden with the usual --benchmark_*
// flags. After the run a table of median ns/test and baseline_time / method_time is printed (and
// written with --json, with the hit fraction of every shape × family × precision).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include <rayproof/bezier/intersect.hpp>
#include <rayproof/quadric/intersect.hpp>
#include <rayproof/scene/teapot.hpp>
#include <rayproof/torus/intersect.hpp>

#include "planar_cases.hpp" // cases::to_t (rounds to T and pins the result)
#include "ratio_table.hpp"
#include "rng.hpp"

namespace {

using rayproof::BezierPatchAccel;
using rayproof::BicubicPatch;
using rayproof::Cone;
using rayproof::Cylinder;
using rayproof::Ellipsoid;
using rayproof::Hit;
using rayproof::Quadric;
using rayproof::Ray;
using rayproof::Torus;
using rayproof::Vec3;
namespace bench = rayproof::bench;
namespace cs = rayproof::cases;
namespace qm = rayproof::quadric_method;
namespace tm_ = rayproof::torus_method;
namespace bm = rayproof::bezier_method;
using bench::sink;

constexpr const char* kTool = "rayproof-bench-curved";

// ---- options --------------------------------------------------------------------------------

struct Options {
    std::uint64_t seed = 20190225; // fixed default: the same cases every run
    std::string json_path;
    bool quick = false;
    std::size_t cases = 4096;       // cases per quadric form and family
    std::size_t torus_cases = 2048; // cases per torus family
    std::size_t patch_rays = 256;   // rays per teapot family
};

void print_own_help()
{
    std::printf(
        "rayproof-bench-curved: ns per ray-shape test for the quadric forms, the torus and the\n"
        "teapot's Bezier patches, every method x precision x family.\n"
        "\n"
        "Own options (removed before Google Benchmark sees the command line):\n"
        "  --seed N          seed of every case set (default 20190225)\n"
        "  --json FILE       write the ratio table as JSON\n"
        "  --quick           tiny sizes (smoke test): 64 quadric and 32 torus cases, 4 teapot rays\n"
        "  --cases N         cases per quadric form and family (default 4096)\n"
        "  --torus-cases N   cases per torus family (default 2048)\n"
        "  --patch-rays N    rays per teapot family (default 256)\n"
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
    std::fprintf(stderr, "%s: %s (see --help)\n", kTool, msg.c_str());
    std::exit(2);
}

/// A count option in 1..2^26.
std::size_t parse_count(const std::string& flag, const std::string& v)
{
    constexpr unsigned long long max_count = 1ull << 26;
    char* end = nullptr;
    errno = 0;
    const unsigned long long x = std::strtoull(v.c_str(), &end, 0);
    if (v.empty() || *end != '\0' || errno != 0 || v[0] == '-' || x < 1 || x > max_count)
        usage_error("invalid value '" + v + "' for " + flag + " (must be in 1..2^26)");
    return static_cast<std::size_t>(x);
}

/// Removes the tool's own flags from argv (both "--flag value" and "--flag=value"); everything
/// else is left, in order, for benchmark::Initialize.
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
            char* end = nullptr;
            errno = 0;
            const unsigned long long s = std::strtoull(v.c_str(), &end, 0);
            if (v.empty() || *end != '\0' || errno != 0 || v[0] == '-') usage_error("invalid value '" + v + "' for --seed");
            o.seed = static_cast<std::uint64_t>(s);
        } else if (value_of("--json", v)) {
            if (v.empty()) usage_error("--json needs a file name");
            o.json_path = v;
        } else if (value_of("--cases", v)) {
            o.cases = parse_count("--cases", v);
        } else if (value_of("--torus-cases", v)) {
            o.torus_cases = parse_count("--torus-cases", v);
        } else if (value_of("--patch-rays", v)) {
            o.patch_rays = parse_count("--patch-rays", v);
        } else if (arg == "--quick") {
            o.quick = true;
        } else {
            rest.push_back(argv[i]);
        }
    }
    if (o.quick) {
        o.cases = std::min<std::size_t>(o.cases, 64);
        o.torus_cases = std::min<std::size_t>(o.torus_cases, 32);
        o.patch_rays = std::min<std::size_t>(o.patch_rays, 4);
    }
    return o;
}

// ---- geometry of the generated cases (double) -----------------------------------------------

using V = Vec3<double>;

constexpr double kTwoPi = 6.283185307179586; // 2π rounded to double

/// A shape generated in double with what the families need: its bounding ball and one surface
/// point with its unit normal (for near_tangent).
template <class Shape>
struct Generated {
    Shape shape;
    V ball_center;
    double ball_radius;
    V point, normal;
};

/// Two unit vectors completing the unit vector a to an orthonormal basis.
std::pair<V, V> complete_basis(const V& a)
{
    const V helper = std::fabs(a.x) < 0.6 ? V(1, 0, 0) : V(0, 1, 0);
    const V e1 = glm::normalize(glm::cross(a, helper));
    return {e1, glm::cross(a, e1)};
}

Generated<Quadric<double>> gen_quadric(cs::Rng& rng)
{
    // f(p) = (p - c)ᵀ M (p - c) - 1 with M = R diag(1/a², 1/b², -1/h²) Rᵀ: a hyperboloid of one
    // sheet around R's third column. Q = M, b = -M c, constant cᵀ M c - 1.
    const V c = rng.in_ball(0.5);
    const double a = rng.uniform(0.3, 1.0);
    const double b = rng.uniform(0.3, 1.0);
    const double h = rng.uniform(0.5, 1.5);
    const V w = rng.unit_vector();
    const auto [u, v] = complete_basis(w);
    const glm::dmat3 R(u, v, w); // columns
    const glm::dmat3 D(glm::dvec3(1 / (a * a), 0, 0), glm::dvec3(0, 1 / (b * b), 0), glm::dvec3(0, 0, -1 / (h * h)));
    const glm::dmat3 M = R * D * glm::transpose(R);
    Generated<Quadric<double>> g;
    Quadric<double>& q = g.shape;
    q.qxx = M[0][0];
    q.qyy = M[1][1];
    q.qzz = M[2][2];
    q.qxy = M[1][0];
    q.qxz = M[2][0];
    q.qyz = M[2][1];
    q.b = -(M * c);
    q.c = glm::dot(c, M * c) - 1;
    // Surface point (a coshη cosθ, b coshη sinθ, h sinhη) in the local frame, |η| <= 1.
    const double eta = rng.uniform(-1, 1);
    const double theta = rng.uniform(0, kTwoPi);
    const V local(a * std::cosh(eta) * std::cos(theta), b * std::cosh(eta) * std::sin(theta), h * std::sinh(eta));
    const V local_n(local.x / (a * a), local.y / (b * b), -local.z / (h * h));
    g.point = c + R * local;
    g.normal = glm::normalize(R * local_n);
    g.ball_center = c;
    g.ball_radius = std::max({a, b, h}) * std::cosh(1.0);
    return g;
}

Generated<Cylinder<double>> gen_cylinder(cs::Rng& rng, bool finite)
{
    Generated<Cylinder<double>> g;
    const V base = rng.in_ball(0.5);
    const V dir = rng.unit_vector();
    const double len = rng.uniform(1.0, 2.0);
    const double r = rng.uniform(0.3, 1.0);
    g.shape = Cylinder<double>{base, len * dir, r, finite};
    const auto [e1, e2] = complete_basis(dir);
    const double s = rng.uniform(0.05, 0.95);
    const double theta = rng.uniform(0, kTwoPi);
    const V radial = std::cos(theta) * e1 + std::sin(theta) * e2;
    g.point = base + s * len * dir + r * radial;
    g.normal = radial;
    g.ball_center = base + 0.5 * len * dir;
    g.ball_radius = std::sqrt(0.25 * len * len + r * r);
    return g;
}

Generated<Cone<double>> gen_cone(cs::Rng& rng)
{
    Generated<Cone<double>> g;
    const V base = rng.in_ball(0.5);
    const V dir = rng.unit_vector();
    const double len = rng.uniform(1.0, 2.0);
    const double rb = rng.uniform(0.3, 1.0);
    const double ra = rb * rng.uniform(0.0, 0.8);
    g.shape = Cone<double>{base, rb, base + len * dir, ra};
    const auto [e1, e2] = complete_basis(dir);
    const double s = rng.uniform(0.05, 0.95);
    const double theta = rng.uniform(0, kTwoPi);
    const V radial = std::cos(theta) * e1 + std::sin(theta) * e2;
    g.point = base + s * len * dir + (rb + s * (ra - rb)) * radial;
    g.normal = glm::normalize(len * radial - (ra - rb) * dir); // ∇f direction (cone.hpp)
    g.ball_center = base + 0.5 * len * dir;
    g.ball_radius = std::sqrt(0.25 * len * len + rb * rb);
    return g;
}

Generated<Ellipsoid<double>> gen_ellipsoid(cs::Rng& rng)
{
    Generated<Ellipsoid<double>> g;
    const V c = rng.in_ball(0.5);
    const double rx = rng.uniform(0.3, 1.0);
    const double ry = rng.uniform(0.3, 1.0);
    const double rz = rng.uniform(0.3, 1.0);
    const V radii(rx, ry, rz);
    g.shape = Ellipsoid<double>{c, radii};
    const V s = rng.unit_vector();
    g.point = c + radii * s;
    g.normal = glm::normalize(s / radii);
    g.ball_center = c;
    g.ball_radius = std::max({rx, ry, rz});
    return g;
}

Generated<Torus<double>> gen_torus(cs::Rng& rng)
{
    Generated<Torus<double>> g;
    const V c = rng.in_ball(0.5);
    const V n = rng.unit_vector();
    const double axis_len = rng.uniform(0.5, 2.0); // the axis need not be unit
    const double R = rng.uniform(0.6, 1.0);
    const double r = R * rng.uniform(0.1, 0.4);
    g.shape = Torus<double>{c, axis_len * n, R, r};
    const auto [e1, e2] = complete_basis(n);
    const double theta = rng.uniform(0, kTwoPi);
    const double phi = rng.uniform(0, kTwoPi);
    const V radial = std::cos(theta) * e1 + std::sin(theta) * e2;
    g.point = c + (R + r * std::cos(phi)) * radial + r * std::sin(phi) * n;
    g.normal = std::cos(phi) * radial + std::sin(phi) * n;
    g.ball_center = c;
    g.ball_radius = R + r;
    return g;
}

// ---- families -------------------------------------------------------------------------------

const char* const kFamilies[] = {"random", "near_tangent", "far"};

/// The family's ray (in double) for a shape with the given bounding ball and surface point.
Ray<double> family_ray(cs::Rng& rng, const std::string& family, const V& bc, double rho, const V& p, const V& n)
{
    Ray<double> ray;
    if (family == "near_tangent") {
        const V t = rng.unit_vector();
        const V d = glm::normalize(t - glm::dot(t, n) * n);
        const double offset = (rng.coin() ? 1.0 : -1.0) * rho * std::pow(10.0, rng.uniform(-7, -2));
        ray.origin = p + offset * n - 3 * rho * d;
        ray.direction = d;
        return ray;
    }
    const double distance = family == "far" ? std::pow(10.0, rng.uniform(3, 5)) : 3.0;
    const V origin = bc + distance * rho * rng.unit_vector();
    const V target = bc + rng.in_ball(rho);
    ray.origin = origin;
    ray.direction = glm::normalize(target - origin);
    return ray;
}

// ---- conversion to T (each value rounded once, pinned) --------------------------------------

template <class T>
T round_to(double x)
{
    T r = static_cast<T>(x);
    rayproof::detail::pin(r);
    return r;
}

template <class T>
Ray<T> to_t(const Ray<double>& r)
{
    Ray<T> out;
    out.origin = cs::to_t<T>(r.origin);
    out.direction = cs::to_t<T>(r.direction);
    return out; // t_min = 0, t_max = +inf (the largest finite T)
}

template <class T>
Quadric<T> to_t(const Quadric<double>& q)
{
    Quadric<T> o;
    o.qxx = round_to<T>(q.qxx);
    o.qyy = round_to<T>(q.qyy);
    o.qzz = round_to<T>(q.qzz);
    o.qxy = round_to<T>(q.qxy);
    o.qxz = round_to<T>(q.qxz);
    o.qyz = round_to<T>(q.qyz);
    o.b = cs::to_t<T>(q.b);
    o.c = round_to<T>(q.c);
    return o;
}

template <class T>
Cylinder<T> to_t(const Cylinder<double>& c)
{
    return Cylinder<T>{cs::to_t<T>(c.base), cs::to_t<T>(c.axis), round_to<T>(c.radius), c.finite};
}

template <class T>
Cone<T> to_t(const Cone<double>& c)
{
    return Cone<T>{cs::to_t<T>(c.base), round_to<T>(c.base_radius), cs::to_t<T>(c.apex), round_to<T>(c.apex_radius)};
}

template <class T>
Ellipsoid<T> to_t(const Ellipsoid<double>& e)
{
    return Ellipsoid<T>{cs::to_t<T>(e.center), cs::to_t<T>(e.radii)};
}

template <class T>
Torus<T> to_t(const Torus<double>& t)
{
    return Torus<T>{cs::to_t<T>(t.center), cs::to_t<T>(t.axis), round_to<T>(t.major), round_to<T>(t.minor)};
}

// ---- data -----------------------------------------------------------------------------------

/// Cases of one shape kind and family: case i is rays[i] against shapes[i].
template <class T, class Shape>
struct CaseData {
    std::vector<Shape> shapes;
    std::vector<Ray<T>> rays;
};

/// The double cases of a shape kind and family (stream selects the kind), then both precisions.
template <template <class> class S>
std::pair<std::shared_ptr<const CaseData<float, S<float>>>, std::shared_ptr<const CaseData<double, S<double>>>>
make_cases(std::uint64_t seed, std::uint64_t stream, const std::string& family, std::size_t n,
           Generated<S<double>> (*gen)(cs::Rng&))
{
    cs::Rng rng(cs::sub_seed(seed, stream));
    auto f = std::make_shared<CaseData<float, S<float>>>();
    auto d = std::make_shared<CaseData<double, S<double>>>();
    for (std::size_t i = 0; i < n; ++i) {
        const Generated<S<double>> g = gen(rng);
        const Ray<double> ray = family_ray(rng, family, g.ball_center, g.ball_radius, g.point, g.normal);
        d->shapes.push_back(g.shape);
        d->rays.push_back(to_t<double>(ray));
        f->shapes.push_back(to_t<float>(g.shape));
        f->rays.push_back(to_t<float>(ray));
    }
    return {f, d};
}

Generated<Cylinder<double>> gen_cylinder_infinite(cs::Rng& rng) { return gen_cylinder(rng, false); }
Generated<Cylinder<double>> gen_cylinder_finite(cs::Rng& rng) { return gen_cylinder(rng, true); }

/// The teapot prepared for ray queries, and the rays of one family.
template <class T>
struct TeapotData {
    std::vector<BezierPatchAccel<T>> patches;
    std::vector<Ray<T>> rays;
};

template <class T>
std::vector<BezierPatchAccel<T>> teapot_accels()
{
    std::vector<BezierPatchAccel<T>> out;
    for (const BicubicPatch<T>& p : rayproof::make_teapot<T>()) out.emplace_back(p);
    return out;
}

std::pair<std::shared_ptr<const TeapotData<float>>, std::shared_ptr<const TeapotData<double>>>
make_teapot_data(std::uint64_t seed, std::uint64_t stream, const std::string& family, std::size_t n,
                 const std::vector<BezierPatchAccel<float>>& accel_f,
                 const std::vector<BezierPatchAccel<double>>& accel_d)
{
    const std::vector<BicubicPatch<double>> patches = rayproof::make_teapot<double>();
    V lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const BicubicPatch<double>& p : patches) {
        const rayproof::Box<double> b = rayproof::bounding_box(p);
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    const V bc = 0.5 * (lo + hi);
    const double rho = 0.5 * glm::length(hi - lo);
    cs::Rng rng(cs::sub_seed(seed, stream));
    auto f = std::make_shared<TeapotData<float>>();
    auto d = std::make_shared<TeapotData<double>>();
    f->patches = accel_f;
    d->patches = accel_d;
    for (std::size_t i = 0; i < n; ++i) {
        const BicubicPatch<double>& p = patches[rng.below(patches.size())];
        const double u = rng.uniform(0.05, 0.95);
        const double v = rng.uniform(0.05, 0.95);
        const V point = rayproof::evaluate(p, u, v);
        const V normal = rayproof::normal(p, u, v, V(0, 0, 1));
        const Ray<double> ray = family_ray(rng, family, bc, rho, point, normal);
        d->rays.push_back(to_t<double>(ray));
        f->rays.push_back(to_t<float>(ray));
    }
    return {f, d};
}

// ---- benchmarks -----------------------------------------------------------------------------

/// Every case once per iteration; hits feed a checksum so the Hit is really built.
template <class T, class Shape, class Method>
void bm_cases(benchmark::State& state, std::shared_ptr<const CaseData<T, Shape>> data)
{
    const Ray<T>* const rays = data->rays.data();
    const Shape* const shapes = data->shapes.data();
    const std::size_t n = data->rays.size();
    for (auto _ : state) {
        std::size_t hits = 0;
        T sum = T(0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::optional<Hit<T>> h = rayproof::intersect(rays[i], shapes[i], Method{});
            if (h) {
                ++hits;
                sum += h->t + h->normal.x;
            }
        }
        sink(hits);
        sink(sum);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

/// One ray per iteration (cycling through the family's rays) against every teapot patch,
/// keeping the closest hit (the full ray interval for every patch, so the work per ray does not
/// depend on the order of the patches).
template <class T, class Method>
void bm_teapot(benchmark::State& state, std::shared_ptr<const TeapotData<T>> data)
{
    const BezierPatchAccel<T>* const patches = data->patches.data();
    const std::size_t np = data->patches.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const Ray<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        Hit<T> best;
        best.t = ray.t_max;
        for (std::size_t i = 0; i < np; ++i) {
            const std::optional<Hit<T>> h = rayproof::intersect(ray, patches[i], Method{});
            if (h && h->t < best.t) {
                best = *h;
                best.primitive = static_cast<std::uint32_t>(i);
            }
        }
        sink(best);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(np));
}

// ---- hit fractions (reported in the JSON; computed before timing, with the default method) ---

template <class T, class Shape>
double hit_fraction(const CaseData<T, Shape>& c)
{
    std::size_t hits = 0;
    for (std::size_t i = 0; i < c.rays.size(); ++i) hits += rayproof::occluded(c.rays[i], c.shapes[i]) ? 1u : 0u;
    return double(hits) / double(c.rays.size());
}

template <class T>
double hit_fraction(const TeapotData<T>& c)
{
    std::size_t hits = 0;
    for (const Ray<T>& r : c.rays) {
        bool any = false;
        for (const BezierPatchAccel<T>& p : c.patches) any = any || rayproof::occluded(r, p);
        hits += any ? 1u : 0u;
    }
    return double(hits) / double(c.rays.size());
}

// ---- registration ---------------------------------------------------------------------------

struct Setup {
    bench::Registry reg;
    std::map<std::string, double> hit_fractions; // "shape/family/precision"
    std::map<std::string, std::string> baselines; // shape -> baseline method
    std::map<std::string, std::size_t> cases;      // shape -> cases (rays for the teapot) per family
};

template <class Method, class Data, class Fn>
void add(Setup& s, const std::string& shape, const std::string& family, const char* precision,
         const char* baseline, const Data& data, Fn fn)
{
    const std::string name = s.reg.add(bench::BenchId{family, precision, Method::name, shape}, baseline);
    benchmark::RegisterBenchmark(name.c_str(), fn, data);
}

/// One quadric form: every family × precision × {naive, press, geometric}.
template <template <class> class S>
void register_quadric(Setup& s, const Options& o, const std::string& shape, std::uint64_t stream,
                      Generated<S<double>> (*gen)(cs::Rng&))
{
    s.baselines[shape] = qm::Naive::name;
    s.cases[shape] = o.cases;
    std::uint64_t k = 0;
    for (const char* family : kFamilies) {
        const auto [f, d] = make_cases<S>(o.seed, 16 * stream + k++, family, o.cases, gen);
        s.hit_fractions[shape + "/" + family + "/float"] = hit_fraction(*f);
        s.hit_fractions[shape + "/" + family + "/double"] = hit_fraction(*d);
        // Methods adjacent, so even without random interleaving each method runs next to naive.
        add<qm::Naive>(s, shape, family, "float", qm::Naive::name, f, bm_cases<float, S<float>, qm::Naive>);
        add<qm::Press>(s, shape, family, "float", qm::Naive::name, f, bm_cases<float, S<float>, qm::Press>);
        add<qm::Geometric>(s, shape, family, "float", qm::Naive::name, f, bm_cases<float, S<float>, qm::Geometric>);
        add<qm::Naive>(s, shape, family, "double", qm::Naive::name, d, bm_cases<double, S<double>, qm::Naive>);
        add<qm::Press>(s, shape, family, "double", qm::Naive::name, d, bm_cases<double, S<double>, qm::Press>);
        add<qm::Geometric>(s, shape, family, "double", qm::Naive::name, d,
                           bm_cases<double, S<double>, qm::Geometric>);
    }
}

void register_torus(Setup& s, const Options& o, std::uint64_t stream)
{
    const std::string shape = "torus";
    s.baselines[shape] = tm_::Naive::name;
    s.cases[shape] = o.torus_cases;
    std::uint64_t k = 0;
    for (const char* family : kFamilies) {
        const auto [f, d] = make_cases<Torus>(o.seed, 16 * stream + k++, family, o.torus_cases, gen_torus);
        s.hit_fractions[shape + "/" + family + "/float"] = hit_fraction(*f);
        s.hit_fractions[shape + "/" + family + "/double"] = hit_fraction(*d);
        const char* base = tm_::Naive::name;
        add<tm_::Naive>(s, shape, family, "float", base, f, bm_cases<float, Torus<float>, tm_::Naive>);
        add<tm_::Yuksel>(s, shape, family, "float", base, f, bm_cases<float, Torus<float>, tm_::Yuksel>);
        add<tm_::Polished>(s, shape, family, "float", base, f, bm_cases<float, Torus<float>, tm_::Polished>);
        add<tm_::Naive>(s, shape, family, "double", base, d, bm_cases<double, Torus<double>, tm_::Naive>);
        add<tm_::Yuksel>(s, shape, family, "double", base, d, bm_cases<double, Torus<double>, tm_::Yuksel>);
        add<tm_::Polished>(s, shape, family, "double", base, d, bm_cases<double, Torus<double>, tm_::Polished>);
    }
}

void register_teapot(Setup& s, const Options& o, std::uint64_t stream)
{
    const std::string shape = "teapot";
    s.baselines[shape] = bm::Newton::name;
    s.cases[shape] = o.patch_rays;
    const std::vector<BezierPatchAccel<float>> accel_f = teapot_accels<float>();
    const std::vector<BezierPatchAccel<double>> accel_d = teapot_accels<double>();
    std::uint64_t k = 0;
    for (const char* family : kFamilies) {
        const auto [f, d] = make_teapot_data(o.seed, 16 * stream + k++, family, o.patch_rays, accel_f, accel_d);
        s.hit_fractions[shape + "/" + family + "/float"] = hit_fraction(*f);
        s.hit_fractions[shape + "/" + family + "/double"] = hit_fraction(*d);
        const char* base = bm::Newton::name;
        add<bm::Newton>(s, shape, family, "float", base, f, bm_teapot<float, bm::Newton>);
        add<bm::Clipping>(s, shape, family, "float", base, f, bm_teapot<float, bm::Clipping>);
        add<bm::Newton>(s, shape, family, "double", base, d, bm_teapot<double, bm::Newton>);
        add<bm::Clipping>(s, shape, family, "double", base, d, bm_teapot<double, bm::Clipping>);
    }
}

// ---- the table ------------------------------------------------------------------------------

bench::TableStyle table_style()
{
    bench::TableStyle s;
    s.title = "rayproof curved-shape methods: median ns per ray-shape test (CPU time; teapot: per "
              "ray-patch test); ratio = baseline_time / method_time (>1: faster than the baseline)";
    s.shape_width = 15;
    s.family_width = 12;
    s.baseline_column = true;
    s.baseline_word = "baseline";
    s.ratio_key = "ratio_vs_baseline";
    return s;
}

nlohmann::json table_json(const std::vector<bench::Row>& rows, const Options& o, const Setup& s)
{
    using nlohmann::json;
    json j;
    j["tool"] = kTool;
    j["seed"] = o.seed;
    j["quick"] = o.quick;
    j["sizes"] = {{"cases_per_family", s.cases}, {"teapot_patches", rayproof::teapot_patch_count}};
    j["families"] = {{"random", "origin 3 bounding radii from the ball centre, aimed at a uniform point of the ball"},
                     {"near_tangent", "along a random tangent at a random surface point, offset along the normal "
                                      "by +-rho*10^U(-7,-2)"},
                     {"far", "origin 10^U(3,5) bounding radii away, aimed at a uniform point of the ball"}};
    j["hit_fraction"] = s.hit_fractions;
    j["hit_fraction_method"] = "each shape's default method (geometric, polished, newton)";
    j["time"] = "cpu";
    j["ratio"] = "baseline_time / method_time (throughput ratio, >1 = faster than the baseline)";
    j["baselines"] = s.baselines;
    j["targets"] = json::array();
    j["rows"] = bench::rows_json(rows, table_style());
    return j;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<char*> rest;
    const Options opt = parse_own_flags(argc, argv, rest);
    if (!bench::initialize_benchmark(rest, print_help)) return 1;

    // All data is generated (and the teapot's hierarchies built) here, before any timing.
    Setup s;
    register_quadric<Quadric>(s, opt, "quadric", 1, gen_quadric);
    register_quadric<Cylinder>(s, opt, "cylinder", 2, gen_cylinder_infinite);
    register_quadric<Cylinder>(s, opt, "cylinder_finite", 3, gen_cylinder_finite);
    register_quadric<Cone>(s, opt, "cone", 4, gen_cone);
    register_quadric<Ellipsoid>(s, opt, "ellipsoid", 5, gen_ellipsoid);
    register_torus(s, opt, 6);
    register_teapot(s, opt, 7);

    const std::vector<bench::Row> rows = bench::run_and_print(s.reg, rest, table_style());
    if (rows.empty()) return 0; // --benchmark_list_tests, or a filter that matched nothing
    if (!opt.json_path.empty() && !bench::write_json(opt.json_path, table_json(rows, opt, s), kTool)) return 1;
    return 0;
}
