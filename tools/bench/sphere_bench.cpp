// tools/bench/sphere_bench.cpp — rayproof-bench-sphere: nanoseconds per ray–sphere test for
// every sphere method × precision, and each method's throughput ratio to `naive` measured in
// the same run.
//
// Families (one benchmark per family × precision × method):
//   flake          one primary ray of the SPD sphereflake view against every sphere of the
//                  level-4 flake (7381 spheres), intersect() keeping the closest hit;
//   flake_occluded the same loop with occluded(), counting occluders (brute force, no early exit,
//                  so the work per ray is identical for every method);
//   far_tiny       cases::far_tiny: one intersect() per case, all cases per iteration.
// items = ray–sphere tests, so ns/test = 1e9 / items_per_second (CPU time).
//
// Repetitions default to 5 with Google Benchmark's random interleaving (each repetition of every
// benchmark is run in a shuffled order, so drift on a shared machine hits all methods alike);
// both can be overridden with the usual --benchmark_* flags. After the run a table of median
// ns/test and naive_time / method_time is printed (and written with --json); targets are reported
// as PASS/MISS but never change the exit status.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "ratio_table.hpp"
#include "rng.hpp"
#include "sphere_cases.hpp"

namespace {

using rayproof::Hit;
using rayproof::Ray;
using rayproof::Sphere;
namespace bench = rayproof::bench;
using bench::sink;
namespace sm = rayproof::sphere_method;

// ---- options --------------------------------------------------------------------------------

struct Options {
    std::uint64_t seed = 20190225; // fixed default: the same cases and ray order every run
    std::string json_path;
    bool quick = false;
    int flake_level = 4;
    int rays = 64;                  // rays x rays primary rays
    std::size_t far_tiny_n = 65536; // far_tiny cases
};

void print_own_help()
{
    std::printf(
        "rayproof-bench-sphere: ns per ray-sphere test for every method x precision.\n"
        "\n"
        "Own options (removed before Google Benchmark sees the command line):\n"
        "  --seed N          seed for far_tiny cases and the primary-ray order (default 20190225)\n"
        "  --json FILE       write the ratio table as JSON\n"
        "  --quick           tiny sizes (smoke test): level-2 flake, 8x8 rays, 256 far_tiny cases\n"
        "  --flake-level N   sphereflake size factor 0..6 (default 4: 7381 spheres)\n"
        "  --rays N          N x N primary rays (default 64)\n"
        "  --far-tiny-n N    number of far_tiny cases (default 65536)\n"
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
    std::fprintf(stderr, "rayproof-bench-sphere: %s (see --help)\n", msg.c_str());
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

/// Removes rayproof-bench's own flags from argv (both "--flag value" and "--flag=value");
/// everything else is left, in order, for benchmark::Initialize.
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
            if (n > 6) usage_error("--flake-level must be in 0..6");
            o.flake_level = static_cast<int>(n);
        } else if (value_of("--rays", v)) {
            const std::uint64_t n = parse_u64("--rays", v);
            if (n < 1 || n > 4096) usage_error("--rays must be in 1..4096");
            o.rays = static_cast<int>(n);
        } else if (value_of("--far-tiny-n", v)) {
            const std::uint64_t n = parse_u64("--far-tiny-n", v);
            if (n < 1 || n > (std::uint64_t(1) << 26)) usage_error("--far-tiny-n must be in 1..2^26");
            o.far_tiny_n = static_cast<std::size_t>(n);
        } else if (arg == "--quick") {
            o.quick = true;
        } else {
            rest.push_back(argv[i]);
        }
    }
    if (o.quick) {
        o.flake_level = std::min(o.flake_level, 2);
        o.rays = std::min(o.rays, 8);
        o.far_tiny_n = std::min<std::size_t>(o.far_tiny_n, 256);
    }
    return o;
}

// ---- data -----------------------------------------------------------------------------------

template <class T>
struct FlakeData {
    std::vector<Sphere<T>> spheres;
    std::vector<Ray<T>> rays; // shuffled: any prefix of the cyclic order is a fair sample
};

template <class T>
struct FarTinyData {
    std::vector<Ray<T>> rays;
    std::vector<Sphere<T>> spheres;
};

template <class T>
std::shared_ptr<const FlakeData<T>> make_flake_data(const Options& o)
{
    auto data = std::make_shared<FlakeData<T>>();
    const rayproof::SphereFlake<T> flake = rayproof::make_sphereflake<T>(o.flake_level);
    data->spheres = flake.spheres;
    data->rays = rayproof::cases::flake_primary_rays<T>(flake.view, o.rays, o.rays);
    // Fisher–Yates with the portable generator. An iteration tests one ray; a benchmark runs a
    // number of iterations that is not a multiple of the ray count, and the image rows differ a
    // lot in cost (sky vs flake), so the cyclic order must not be row-major.
    rayproof::cases::Rng rng(rayproof::cases::sub_seed(o.seed, 100));
    for (std::size_t i = data->rays.size(); i > 1; --i)
        std::swap(data->rays[i - 1], data->rays[rng.below(i)]);
    return data;
}

template <class T>
std::shared_ptr<const FarTinyData<T>> make_far_tiny_data(const Options& o)
{
    auto data = std::make_shared<FarTinyData<T>>();
    const auto cases = rayproof::cases::far_tiny<T>(o.far_tiny_n, o.seed);
    data->rays.reserve(cases.size());
    data->spheres.reserve(cases.size());
    for (const auto& k : cases) {
        data->rays.push_back(k.ray);
        data->spheres.push_back(k.sphere);
    }
    return data;
}

// ---- benchmarks -----------------------------------------------------------------------------

/// One ray (fixed for the inner loop) against every sphere, keeping the closest hit.
template <class T, class Method>
void bm_flake(benchmark::State& state, std::shared_ptr<const FlakeData<T>> data)
{
    const Sphere<T>* const spheres = data->spheres.data();
    const std::size_t ns = data->spheres.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const Ray<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        Hit<T> best;
        best.t = ray.t_max;
        for (std::size_t i = 0; i < ns; ++i) {
            const std::optional<Hit<T>> h = rayproof::intersect(ray, spheres[i], Method{});
            if (h && h->t < best.t) {
                best = *h;
                best.primitive = static_cast<std::uint32_t>(i);
            }
        }
        sink(best);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(ns));
}

/// One ray against every sphere with occluded(), counting occluders (no early exit).
template <class T, class Method>
void bm_flake_occluded(benchmark::State& state, std::shared_ptr<const FlakeData<T>> data)
{
    const Sphere<T>* const spheres = data->spheres.data();
    const std::size_t ns = data->spheres.size();
    const std::size_t nr = data->rays.size();
    std::size_t k = 0;
    for (auto _ : state) {
        const Ray<T> ray = data->rays[k];
        if (++k == nr) k = 0;
        std::size_t count = 0;
        for (std::size_t i = 0; i < ns; ++i)
            count += rayproof::occluded(ray, spheres[i], Method{}) ? 1u : 0u;
        sink(count);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(ns));
}

/// Every far_tiny case once per iteration; hits feed a checksum so the Hit is really built.
template <class T, class Method>
void bm_far_tiny(benchmark::State& state, std::shared_ptr<const FarTinyData<T>> data)
{
    const Ray<T>* const rays = data->rays.data();
    const Sphere<T>* const spheres = data->spheres.data();
    const std::size_t n = data->rays.size();
    for (auto _ : state) {
        std::size_t hits = 0;
        T sum = T(0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::optional<Hit<T>> h = rayproof::intersect(rays[i], spheres[i], Method{});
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

const char* const kFamilies[] = {"flake", "flake_occluded", "far_tiny"};
const char* const kMethods[] = {sm::Naive::name, sm::Geometric::name, sm::Press::name,
                                sm::GeometricPress::name, sm::Certified::name};

/// Throughput targets relative to naive (informational only).
std::optional<double> target_for(const std::string& method)
{
    if (method == sm::Geometric::name) return 0.95;
    if (method == sm::Certified::name) return 0.77;
    return std::nullopt;
}

template <class T>
struct PrecisionData {
    std::shared_ptr<const FlakeData<T>> flake;
    std::shared_ptr<const FarTinyData<T>> far_tiny;
};

template <class T, class Method>
void register_one(const std::string& family, const std::string& precision, const PrecisionData<T>& d,
                  bench::Registry& reg)
{
    const std::string name =
        reg.add(bench::BenchId{family, precision, Method::name, ""}, sm::Naive::name, target_for(Method::name));
    if (family == "flake")
        benchmark::RegisterBenchmark(name.c_str(), bm_flake<T, Method>, d.flake);
    else if (family == "flake_occluded")
        benchmark::RegisterBenchmark(name.c_str(), bm_flake_occluded<T, Method>, d.flake);
    else
        benchmark::RegisterBenchmark(name.c_str(), bm_far_tiny<T, Method>, d.far_tiny);
}

template <class T>
void register_precision(const std::string& family, const std::string& precision, const PrecisionData<T>& d,
                        bench::Registry& reg)
{
    // Methods adjacent, so even without random interleaving each method runs next to naive.
    register_one<T, sm::Naive>(family, precision, d, reg);
    register_one<T, sm::Geometric>(family, precision, d, reg);
    register_one<T, sm::Press>(family, precision, d, reg);
    register_one<T, sm::GeometricPress>(family, precision, d, reg);
    register_one<T, sm::Certified>(family, precision, d, reg);
}

// ---- the table ------------------------------------------------------------------------------

bench::TableStyle table_style()
{
    bench::TableStyle s;
    s.title = "rayproof sphere methods: median ns per ray-sphere test (CPU time); ratio = "
              "naive_time / method_time (>1: faster than naive)";
    s.family_width = 15;
    s.baseline_column = false;
    s.baseline_word = "naive";
    s.ratio_key = "ratio_vs_naive";
    return s;
}

nlohmann::json table_json(const std::vector<bench::Row>& rows, const Options& o, std::size_t flake_spheres,
                          std::size_t flake_rays)
{
    using nlohmann::json;
    json j;
    j["tool"] = "rayproof-bench-sphere";
    j["seed"] = o.seed;
    j["quick"] = o.quick;
    j["sizes"] = {{"flake_level", o.flake_level},
                  {"flake_spheres", flake_spheres},
                  {"flake_rays", flake_rays},
                  {"far_tiny_cases", o.far_tiny_n}};
    j["time"] = "cpu";
    j["ratio"] = "naive_time / method_time (throughput ratio, >1 = faster than naive)";
    json targets = json::object();
    for (const char* m : kMethods)
        if (const auto t = target_for(m)) targets[m] = *t;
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
    f.flake = make_flake_data<float>(opt);
    d.flake = make_flake_data<double>(opt);
    f.far_tiny = make_far_tiny_data<float>(opt);
    d.far_tiny = make_far_tiny_data<double>(opt);

    bench::Registry reg;
    for (const char* family : kFamilies) {
        register_precision<float>(family, "float", f, reg);
        register_precision<double>(family, "double", d, reg);
    }

    const std::vector<bench::Row> rows = bench::run_and_print(reg, rest, table_style());
    if (rows.empty()) return 0; // --benchmark_list_tests, or a filter that matched nothing
    if (!opt.json_path.empty() &&
        !bench::write_json(opt.json_path, table_json(rows, opt, f.flake->spheres.size(), f.flake->rays.size()),
                           "rayproof-bench-sphere"))
        return 1;
    return 0;
}
