// tools/report/main.cpp — rayproof-report, the main job: every ray–sphere method × precision
// measured against the exact oracle on the sphereflake and the stress families; the table on
// screen; conformance.json/.csv, stability.csv, error-image data and the three charts (PNG and
// SVG) in the output folder. Exit 1 if a method broke its declared contract.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "contracts.hpp"
#include "output.hpp"
#include "report_paths.hpp"
#include "sphere_conformance.hpp"

namespace {

std::string quote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace

int main(int argc, char** argv)
{
    using namespace rayproof::conformance;
    CLI::App app{"rayproof-report: the sphereflake speed-vs-accuracy report"};
    Options o;
    o.flake_width = 128;
    o.image_size = 256;
    o.image_level = 4;
    o.min_timing_seconds = 0.2;
    std::string out_dir = "report";
    std::string levels = "1-5";
    bool no_charts = false;
    app.add_option("--out", out_dir, "Folder for data and charts")->capture_default_str();
    app.add_option("--seed", o.seed, "Seed of every case family")->capture_default_str();
    app.add_option("--scale", o.scale, "Case-count multiplier (1 = full: 1.12M single cases per precision)")
        ->capture_default_str();
    app.add_option("--flake-width", o.flake_width, "Primary rays per side for the flake family")->capture_default_str();
    app.add_option("--levels", levels, "Sphereflake levels")->capture_default_str();
    app.add_option("--image-size", o.image_size, "Error image resolution")->capture_default_str();
    app.add_option("--image-level", o.image_level, "Sphereflake level of the error image")->capture_default_str();
    app.add_option("--threads", o.threads, "Worker threads for the oracle passes")->capture_default_str();
    app.add_option("--min-time", o.min_timing_seconds, "Minimum seconds per timing loop")->capture_default_str();
    app.add_flag("--no-charts", no_charts, "Write data only");
    CLI11_PARSE(app, argc, argv);
    const auto dash = levels.find('-');
    o.flake_levels_lo = std::stoi(levels.substr(0, dash));
    o.flake_levels_hi = dash == std::string::npos ? o.flake_levels_lo : std::stoi(levels.substr(dash + 1));

    try {
        std::filesystem::create_directories(out_dir);
        std::cout << "rayproof report: sphere methods vs the exact CGAL oracle (seed " << o.seed << ", scale "
                  << o.scale << ")\n";
        const Results res = run_sphere_conformance(o);
        const auto checks = check_sphere_contracts(res);
        print_table(std::cout, res);
        std::cout << "\n";
        print_contracts(std::cout, checks);
        write_json(out_dir + "/conformance.json", res);
        write_csv(out_dir + "/conformance.csv", res);
        write_contract_json(out_dir + "/contract.json", res, checks);
        write_stability_csv(out_dir + "/stability.csv", res);
        write_error_images(out_dir, res);
        int chart_rc = 0;
        if (!no_charts) {
            const std::string cmd = quote(rayproof::report::python) + " " + quote(rayproof::report::charts_script) +
                                    " " + quote(out_dir);
            chart_rc = std::system(cmd.c_str());
            if (chart_rc != 0) std::cerr << "warning: chart script failed (" << chart_rc << "): " << cmd << "\n";
        }
        const auto abs_out = std::filesystem::absolute(out_dir).lexically_normal().string();
        std::cout << "\nwrote data and charts to " << abs_out << "/ (" << res.seconds << " s)\n"
                  << "  speed_vs_accuracy.{png,svg}  stability.{png,svg}  error_image.{png,svg}\n"
                  << "  conformance.json  conformance.csv  contract.json  stability.csv  error_image_*.csv\n";
        if (!all_passed(checks)) return 1;
        return chart_rc == 0 ? 0 : 3;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
}
