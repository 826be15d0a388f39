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
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "rng.hpp"
#include "sphere_cases.hpp"

namespace {

using rayproof::Hit;
using rayproof::Ray;
using rayproof::Sphere;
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

/// Hands a loop's result to benchmark::DoNotOptimize through a fresh copy. DoNotOptimize's
/// "+r,m" constraint makes clang keep its argument in memory for the argument's whole lifetime,
/// which would turn an accumulator into a store/reload chain inside the timed loop.
template <class V>
RAYPROOF_INLINE void sink(const V& v)
{
    V copy = v;
    benchmark::DoNotOptimize(copy);
}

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

struct BenchId {
    std::string family, precision, method;
};

const char* const kFamilies[] = {"flake", "flake_occluded", "far_tiny"};
const char* const kPrecisions[] = {"float", "double"};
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
void register_one(const std::string& family, const std::string& precision,
                  const PrecisionData<T>& d, std::map<std::string, BenchId>& ids)
{
    const std::string name = family + "/" + precision + "/" + Method::name;
    ids[name] = BenchId{family, precision, Method::name};
    if (family == "flake")
        benchmark::RegisterBenchmark(name.c_str(), bm_flake<T, Method>, d.flake);
    else if (family == "flake_occluded")
        benchmark::RegisterBenchmark(name.c_str(), bm_flake_occluded<T, Method>, d.flake);
    else
        benchmark::RegisterBenchmark(name.c_str(), bm_far_tiny<T, Method>, d.far_tiny);
}

template <class T>
void register_precision(const std::string& family, const std::string& precision,
                        const PrecisionData<T>& d, std::map<std::string, BenchId>& ids)
{
    // Methods adjacent, so even without random interleaving each method runs next to naive.
    register_one<T, sm::Naive>(family, precision, d, ids);
    register_one<T, sm::Geometric>(family, precision, d, ids);
    register_one<T, sm::Press>(family, precision, d, ids);
    register_one<T, sm::GeometricPress>(family, precision, d, ids);
    register_one<T, sm::Certified>(family, precision, d, ids);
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
    double ns = 0;
    std::size_t samples = 0;
    double ns_min = 0, ns_max = 0;
    bool spread_known = true;
    std::optional<double> ratio;     // median(naive) / median(method)
    std::optional<double> ratio_min; // min(naive) / min(method): the least-disturbed repetitions
    std::optional<double> target;
};

std::vector<Row> build_table(const CollectingReporter& rep, const std::map<std::string, BenchId>& ids)
{
    std::vector<Row> rows;
    std::map<std::string, std::pair<double, double>> by_name; // median, min
    for (const char* family : kFamilies)
        for (const char* precision : kPrecisions)
            for (const char* method : kMethods) {
                const std::string name = std::string(family) + "/" + precision + "/" + method;
                if (!ids.count(name)) continue;
                Row row;
                row.id = ids.at(name);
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
        const std::string naive = row.id.family + "/" + row.id.precision + "/" + sm::Naive::name;
        if (by_name.count(naive) && row.ns > 0) {
            row.ratio = by_name.at(naive).first / row.ns;
            if (row.spread_known && row.ns_min > 0) row.ratio_min = by_name.at(naive).second / row.ns_min;
        }
        row.target = target_for(row.id.method);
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
    std::fprintf(out, "\nrayproof sphere methods: median ns per ray-sphere test (CPU time); ratio = "
                "naive_time / method_time (>1: faster than naive)\n");
    std::fprintf(out, "%-15s %-9s %-16s %10s %8s %8s %7s %9s %7s %4s\n", "family", "precision", "method",
                "ns/test", "ratio", "target", "status", "min-ratio", "spread", "reps");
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
        std::fprintf(out, "%-15s %-9s %-16s %10.3f %8s %8s %7s %9s %7s %4zu\n", r.id.family.c_str(),
                    r.id.precision.c_str(), r.id.method.c_str(), r.ns, ratio, target, status_of(r),
                    ratio_min, spread, r.samples);
    }
    std::fprintf(out, "(status compares the median ratio with the target and is informational only; "
                "min-ratio = fastest naive / fastest method repetition; spread = (max - min) / "
                "median)\n");
    std::fflush(out);
}

nlohmann::json table_json(const std::vector<Row>& rows, const Options& o, std::size_t flake_spheres,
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
    json out = json::array();
    for (const Row& r : rows) {
        json row;
        row["family"] = r.id.family;
        row["precision"] = r.id.precision;
        row["method"] = r.id.method;
        row["ns_per_test"] = r.ns;
        row["ns_per_test_min"] = r.spread_known ? json(r.ns_min) : json(nullptr);
        row["ns_per_test_max"] = r.spread_known ? json(r.ns_max) : json(nullptr);
        row["repetitions"] = r.samples;
        row["ratio_vs_naive"] = r.ratio ? json(*r.ratio) : json(nullptr);
        row["ratio_vs_naive_min"] = r.ratio_min ? json(*r.ratio_min) : json(nullptr);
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
    f.flake = make_flake_data<float>(opt);
    d.flake = make_flake_data<double>(opt);
    f.far_tiny = make_far_tiny_data<float>(opt);
    d.far_tiny = make_far_tiny_data<double>(opt);

    std::map<std::string, BenchId> ids;
    for (const char* family : kFamilies) {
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
        std::ofstream out(opt.json_path);
        out << table_json(rows, opt, f.flake->spheres.size(), f.flake->rays.size()).dump(2) << '\n';
        if (!out) {
            std::fprintf(stderr, "rayproof-bench-sphere: cannot write %s\n", opt.json_path.c_str());
            return 1;
        }
    }
    return 0;
}
