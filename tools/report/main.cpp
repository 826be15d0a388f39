// tools/report/main.cpp — rayproof-report, the main job: every ray–sphere method × precision
// measured against the exact oracle on the sphereflake and the stress families, and every plane,
// polygon, triangle and box method on the planar families and the closed meshes
// (watertightness); the table on screen; conformance.json/.csv, stability.csv,
// watertightness.csv, error-image data and the four charts (PNG and SVG) in the output folder. Exit 1 if a method broke its declared contract.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "accel_conformance.hpp"
#include "bezier_conformance.hpp"
#include "cell_conformance.hpp"
#include "contracts.hpp"
#include "conformance_paths.hpp"
#include "csg_conformance.hpp"
#include "output.hpp"
#include "planar_conformance.hpp"
#include "quadric_conformance.hpp"
#include "report_paths.hpp"
#include "sphere_conformance.hpp"
#include "torus_conformance.hpp"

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
    std::string mesh_dir = rayproof::conformance::paths::cgal_mesh_dir;
    std::vector<std::string> mesh_names = default_mesh_names();
    app.add_option("--out", out_dir, "Folder for data and charts")->capture_default_str();
    app.add_option("--seed", o.seed, "Seed of every case family")->capture_default_str();
    app.add_option("--scale", o.scale,
                   "Case-count multiplier (1 = full: 1.12M sphere and 1M planar cases, 200k rays per mesh, per precision)")
        ->capture_default_str();
    app.add_option("--flake-width", o.flake_width, "Primary rays per side for the flake family")->capture_default_str();
    app.add_option("--levels", levels, "Sphereflake levels")->capture_default_str();
    app.add_option("--image-size", o.image_size, "Error image resolution")->capture_default_str();
    app.add_option("--image-level", o.image_level, "Sphereflake level of the error image")->capture_default_str();
    app.add_option("--threads", o.threads, "Worker threads for the oracle passes")->capture_default_str();
    app.add_option("--min-time", o.min_timing_seconds, "Minimum seconds per timing loop")->capture_default_str();
    app.add_option("--mesh-dir", mesh_dir, "Directory of the closed meshes for the watertightness families")
        ->capture_default_str();
    app.add_option("--meshes", mesh_names, "Mesh names (files NAME.off|ply|obj|stl in --mesh-dir)")->delimiter(',');
    app.add_flag("--no-charts", no_charts, "Write data only");
    CLI11_PARSE(app, argc, argv);
    const auto dash = levels.find('-');
    o.flake_levels_lo = std::stoi(levels.substr(0, dash));
    o.flake_levels_hi = dash == std::string::npos ? o.flake_levels_lo : std::stoi(levels.substr(dash + 1));

    try {
        std::filesystem::create_directories(out_dir);
        std::cout << "rayproof report: sphere, planar, triangle and box methods vs the exact CGAL oracle (seed "
                  << o.seed << ", scale " << o.scale << ")\n";
        std::vector<std::string> skipped;
        const auto meshes = load_closed_meshes(mesh_dir, mesh_names, skipped);
        if (!skipped.empty()) { // a named mesh that cannot be used is an error, never a silent skip
            for (const auto& sk : skipped) std::cerr << "rayproof-report: mesh " << sk << "\n";
            return 2;
        }
        Results res = run_sphere_conformance(o);
        run_planar_conformance(o, meshes, res);
        run_csg_conformance(o, res);
        std::vector<StabilityBin> cone_apex_bins; // quadrics: cone_apex_stability.csv
        run_quadric_conformance(o, res, &cone_apex_bins);
        run_torus_conformance(o, res);
        run_bezier_conformance(o, res); // Bézier patches; teapot error image at --image-size
        run_cell_conformance(o, res);   // grid and octree cell sequences (issue 5)
        const AccelResults accel = run_accel_conformance(o, meshes, res); // structures and Embree (issue 5)
        const auto checks = check_contracts(res);
        print_table(std::cout, res);
        print_watertightness(std::cout, res);
        std::cout << "\n";
        print_contracts(std::cout, checks);
        write_json(out_dir + "/conformance.json", res);
        write_csv(out_dir + "/conformance.csv", res);
        write_contract_json(out_dir + "/contract.json", res, checks);
        write_stability_csv(out_dir + "/stability.csv", res);
        write_cone_apex_stability_csv(out_dir + "/cone_apex_stability.csv", cone_apex_bins);
        write_torus_stability_csv(out_dir + "/torus_stability.csv", res);
        write_watertightness_csv(out_dir + "/watertightness.csv", res);
        write_cell_mismatch_csv(out_dir + "/cell_mismatch.csv", res); // grid/octree families
        if (!accel.rows.empty()) write_accel_csv(out_dir + "/accel.csv", accel);
        write_error_images(out_dir, res);
        write_bezier_error_images(out_dir, res); // teapot_error_<prec>.csv
        int chart_rc = 0;
        if (!no_charts) {
            const std::string cmd = quote(rayproof::report::python) + " " + quote(rayproof::report::charts_script) +
                                    " " + quote(out_dir);
            chart_rc = std::system(cmd.c_str());
            if (chart_rc != 0) std::cerr << "warning: chart script failed (" << chart_rc << "): " << cmd << "\n";
        }
        const auto abs_out = std::filesystem::absolute(out_dir).lexically_normal().string();
        std::cout << "\nwrote data and charts to " << abs_out << "/ (" << res.seconds << " s)\n"
                  << "  speed_vs_accuracy.{png,svg}  stability.{png,svg}  error_image.{png,svg}  watertightness.{png,svg}\n"
                  << "  conformance.json  conformance.csv  contract.json  stability.csv  watertightness.csv  error_image_*.csv\n";
        if (!all_passed(checks)) return 1;
        return chart_rc == 0 ? 0 : 3;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
}
