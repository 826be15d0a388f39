// tools/bench/ratio_table.hpp — the machinery the rayproof-bench-* tools share: Google Benchmark
// start-up with the project's defaults (5 repetitions, random interleaving), a reporter that
// records every repetition, and the table of median ns/test and baseline_time / method_time
// (printed, and as JSON rows) measured in the same run.
//
// A tool registers each benchmark through a Registry (its id, the method its ratio is taken
// against, an informational target); the table lists the rows in registration order, a blank line
// between (shape,) family and precision groups. Speed is measured and reported, never tested:
// targets are reported as PASS/MISS and never change an exit status.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <rayproof/config.hpp>

namespace rayproof::bench {

// ---- command line ---------------------------------------------------------------------------

/// Whether `name` was given, as "name" or "name=value" (args[0], the program, is skipped).
inline bool has_flag(const std::vector<char*>& args, const char* name)
{
    const std::string n = name;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string a = args[i];
        if (a == n || a.rfind(n + "=", 0) == 0) return true;
    }
    return false;
}

/// Whether the display format is the console one (the last --benchmark_format wins).
inline bool benchmark_format_is_console(const std::vector<char*>& args)
{
    std::string format = "console";
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string a = args[i];
        const std::string prefix = "--benchmark_format=";
        if (a.rfind(prefix, 0) == 0) format = a.substr(prefix.size());
    }
    return format == "console";
}

/// benchmark::Initialize on `rest` (the command line without the tool's own flags) with the
/// defaults --benchmark_repetitions=5 and --benchmark_enable_random_interleaving=true injected
/// first, so that the user's own --benchmark_* flags (parsed later) win. `help` prints --help.
/// Returns false (the caller exits 1) when arguments remain unrecognised.
inline bool initialize_benchmark(const std::vector<char*>& rest, void (*help)())
{
    static char reps_flag[] = "--benchmark_repetitions=5";
    static char interleave_flag[] = "--benchmark_enable_random_interleaving=true";
    std::vector<char*> args{rest[0]};
    if (!has_flag(rest, "--benchmark_repetitions")) args.push_back(reps_flag);
    if (!has_flag(rest, "--benchmark_enable_random_interleaving")) args.push_back(interleave_flag);
    args.insert(args.end(), rest.begin() + 1, rest.end());
    int bargc = static_cast<int>(args.size());
    args.push_back(nullptr);
    benchmark::Initialize(&bargc, args.data(), help);
    return !benchmark::ReportUnrecognizedArguments(bargc, args.data());
}

// ---- benchmark bodies -----------------------------------------------------------------------

/// Hands a loop's result to benchmark::DoNotOptimize through a fresh copy. DoNotOptimize's
/// "+r,m" constraint makes clang keep its argument in memory for the argument's whole lifetime,
/// which would turn an accumulator into a store/reload chain inside the timed loop.
template <class V>
RAYPROOF_INLINE void sink(const V& v)
{
    V copy = v;
    benchmark::DoNotOptimize(copy);
}

// ---- registry -------------------------------------------------------------------------------

/// A benchmark's coordinates; `shape` is empty for tools with one shape per family.
struct BenchId {
    std::string family, precision, method, shape;
};

/// The benchmark name: "[shape/]family/precision/method".
inline std::string bench_name(const BenchId& id)
{
    return (id.shape.empty() ? "" : id.shape + "/") + id.family + "/" + id.precision + "/" + id.method;
}

/// The benchmarks of one run, in registration order (= table order).
class Registry {
public:
    struct Entry {
        BenchId id;
        std::string baseline;          // the method this row's ratio is taken against
        std::optional<double> target;  // informational throughput target (ratio >= target)
    };

    /// Records the benchmark and returns its name (pass it to benchmark::RegisterBenchmark).
    std::string add(BenchId id, std::string baseline, std::optional<double> target = std::nullopt)
    {
        const std::string name = bench_name(id);
        entries_.push_back(Entry{std::move(id), std::move(baseline), target});
        return name;
    }

    const std::vector<Entry>& entries() const { return entries_; }

private:
    std::vector<Entry> entries_;
};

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

inline double median_of(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---- the table ------------------------------------------------------------------------------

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

/// One row per registered benchmark that produced results, in registration order; the ratio is
/// taken against the benchmark with the same shape, family and precision and the entry's baseline
/// method (none if that one was filtered out or failed).
inline std::vector<Row> build_table(const CollectingReporter& rep, const Registry& reg)
{
    std::vector<Row> rows;
    std::map<std::string, std::pair<double, double>> by_name; // median, min
    for (const Registry::Entry& e : reg.entries()) {
        const std::string name = bench_name(e.id);
        Row row;
        row.id = e.id;
        row.baseline = e.baseline;
        row.target = e.target;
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
        BenchId base_id = row.id;
        base_id.method = row.baseline;
        const std::string base = bench_name(base_id);
        if (by_name.count(base) && row.ns > 0) {
            row.ratio = by_name.at(base).first / row.ns;
            if (row.spread_known && row.ns_min > 0) row.ratio_min = by_name.at(base).second / row.ns_min;
        }
    }
    return rows;
}

inline const char* status_of(const Row& r)
{
    if (!r.target) return "-";
    if (!r.ratio) return "n/a";
    return *r.ratio >= *r.target ? "PASS" : "MISS";
}

/// How a tool's table looks (its console text and JSON keys are part of its output format).
struct TableStyle {
    std::string title;            // the line above the column heads
    int shape_width = 0;          // > 0: a leading "shape" column (and a "shape" JSON key)
    int family_width = 15;
    bool baseline_column = false; // a "baseline" column (and a "baseline" JSON key)
    std::string baseline_word = "naive";         // footer: "fastest <word> / fastest method"
    std::string ratio_key = "ratio_vs_naive";    // JSON key of the ratio (+ "_min")
};

inline void print_table(std::FILE* out, const std::vector<Row>& rows, const TableStyle& style)
{
    std::fprintf(out, "\n%s\n", style.title.c_str());
    if (style.shape_width > 0) std::fprintf(out, "%-*s ", style.shape_width, "shape");
    std::fprintf(out, "%-*s %-9s %-16s ", style.family_width, "family", "precision", "method");
    if (style.baseline_column) std::fprintf(out, "%-16s ", "baseline");
    std::fprintf(out, "%10s %8s %8s %7s %9s %7s %4s\n", "ns/test", "ratio", "target", "status", "min-ratio",
                 "spread", "reps");
    std::string last;
    for (const Row& r : rows) {
        const std::string group = r.id.shape + "/" + r.id.family + "/" + r.id.precision;
        if (!last.empty() && group != last) std::fprintf(out, "\n");
        last = group;
        char ratio[32] = "n/a", target[32] = "-", ratio_min[32] = "-", spread[32] = "-";
        if (r.ratio) std::snprintf(ratio, sizeof ratio, "%.3f", *r.ratio);
        if (r.target) std::snprintf(target, sizeof target, ">=%.2f", *r.target);
        if (r.ratio_min) std::snprintf(ratio_min, sizeof ratio_min, "%.3f", *r.ratio_min);
        if (r.spread_known && r.samples > 1)
            std::snprintf(spread, sizeof spread, "%.1f%%", 100.0 * (r.ns_max - r.ns_min) / r.ns);
        if (style.shape_width > 0) std::fprintf(out, "%-*s ", style.shape_width, r.id.shape.c_str());
        std::fprintf(out, "%-*s %-9s %-16s ", style.family_width, r.id.family.c_str(), r.id.precision.c_str(),
                     r.id.method.c_str());
        if (style.baseline_column) std::fprintf(out, "%-16s ", r.baseline.c_str());
        std::fprintf(out, "%10.3f %8s %8s %7s %9s %7s %4zu\n", r.ns, ratio, target, status_of(r), ratio_min,
                     spread, r.samples);
    }
    std::fprintf(out,
                 "(status compares the median ratio with the target and is informational only; "
                 "min-ratio = fastest %s / fastest method repetition; spread = (max - min) / median)\n",
                 style.baseline_word.c_str());
    std::fflush(out);
}

/// The rows as a JSON array (one object per row; null where a value is unknown).
inline nlohmann::json rows_json(const std::vector<Row>& rows, const TableStyle& style)
{
    using nlohmann::json;
    json out = json::array();
    for (const Row& r : rows) {
        json row;
        if (style.shape_width > 0) row["shape"] = r.id.shape;
        row["family"] = r.id.family;
        row["precision"] = r.id.precision;
        row["method"] = r.id.method;
        if (style.baseline_column) row["baseline"] = r.baseline;
        row["ns_per_test"] = r.ns;
        row["ns_per_test_min"] = r.spread_known ? json(r.ns_min) : json(nullptr);
        row["ns_per_test_max"] = r.spread_known ? json(r.ns_max) : json(nullptr);
        row["repetitions"] = r.samples;
        row[style.ratio_key] = r.ratio ? json(*r.ratio) : json(nullptr);
        row[style.ratio_key + "_min"] = r.ratio_min ? json(*r.ratio_min) : json(nullptr);
        row["target"] = r.target ? json(*r.target) : json(nullptr);
        row["status"] = r.target ? json(status_of(r)) : json(nullptr);
        out.push_back(row);
    }
    return out;
}

/// Runs every registered benchmark (Google Benchmark's display reporter on stdout), then prints
/// the table — on stdout with the console format, else on stderr (stdout then belongs to Google
/// Benchmark's json/csv). `rest` is the command line Google Benchmark saw. Returns the rows
/// (empty for --benchmark_list_tests or a filter that matched nothing: then nothing is printed).
inline std::vector<Row> run_and_print(const Registry& reg, const std::vector<char*>& rest, const TableStyle& style)
{
    CollectingReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    std::vector<Row> rows = build_table(reporter, reg);
    if (!rows.empty()) print_table(benchmark_format_is_console(rest) ? stdout : stderr, rows, style);
    return rows;
}

/// Writes `j` (indented by 2, a final newline) to `path`; false (with a message naming `tool`)
/// if the file cannot be written.
inline bool write_json(const std::string& path, const nlohmann::json& j, const char* tool)
{
    std::ofstream out(path);
    out << j.dump(2) << '\n';
    if (!out) {
        std::fprintf(stderr, "%s: cannot write %s\n", tool, path.c_str());
        return false;
    }
    return true;
}

} // namespace rayproof::bench
