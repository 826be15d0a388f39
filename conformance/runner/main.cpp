// conformance/runner/main.cpp — rayproof-conformance: run the conformance suite (spheres, planar shapes, meshes),
// print the table, write JSON/CSV, and fail (exit 1) when a method breaks its declared contract.
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "conformance_paths.hpp"
#include "accel_conformance.hpp"
#include "bezier_conformance.hpp"
#include "cell_conformance.hpp"
#include "contracts.hpp"
#include "csg_conformance.hpp"
#include "output.hpp"
#include "planar_conformance.hpp"
#include "quadric_conformance.hpp"
#include "sphere_conformance.hpp"
#include "torus_conformance.hpp"

int main(int argc, char** argv)
{
    using namespace rayproof::conformance;
    CLI::App app{"rayproof-conformance: every method against the exact CGAL oracle"};
    Options o;
    std::string out_dir;
    std::string levels = "1-5";
    bool no_check = false, quiet = false;
    std::string mesh_dir = rayproof::conformance::paths::cgal_mesh_dir;
    std::vector<std::string> mesh_names = default_mesh_names();
    app.add_option("--seed", o.seed, "Seed of every case family")->capture_default_str();
    app.add_option("--scale", o.scale, "Case-count multiplier (1 = the full report)")->capture_default_str();
    app.add_option("--flake-width", o.flake_width, "Primary rays per side for the flake family")->capture_default_str();
    app.add_option("--levels", levels, "Sphereflake levels, e.g. 1-5 or 3")->capture_default_str();
    app.add_option("--image-size", o.image_size, "Error image resolution (0: none)")->capture_default_str();
    app.add_option("--image-level", o.image_level, "Sphereflake level of the error image")->capture_default_str();
    app.add_option("--threads", o.threads, "Worker threads for the oracle passes")->capture_default_str();
    app.add_option("--min-time", o.min_timing_seconds, "Minimum seconds per timing loop")->capture_default_str();
    app.add_option("--families", o.families, "Only these families (far_tiny grazing surface random degenerate flake flake_L<n> plane polygon triangle box mesh csg quadric quadric_random quadric_tangent quadric_axis quadric_far_tiny quadric_surface quadric_general cone_apex ellipsoid_aspect torus_tangent torus_axis torus_far torus_thin torus_surface torus_random bezier bezier_teapot_random bezier_teapot_silhouette bezier_teapot_crack bezier_teapot_camera bezier_random_patch bezier_image accel accel_flake accel_mesh accel_<scene> accel_<scene>_<kind> cells grid octree grid_<n> grid_<n>_aimed (n = 1 2 8 64 256 1024) grid_nonuniform grid_flat octree_6 octree_10)")
        ->delimiter(',');
    app.add_option("--methods", o.methods, "Only these methods")->delimiter(',');
    app.add_option("--out", out_dir, "Directory for conformance.json/.csv, contract.json, stability.csv, error images");
    app.add_option("--mesh-dir", mesh_dir, "Directory of the closed meshes for the watertightness families")
        ->capture_default_str();
    app.add_option("--meshes", mesh_names, "Mesh names (files NAME.off|ply|obj|stl in --mesh-dir)")->delimiter(',');
    app.add_flag("--no-check", no_check, "Report only; exit 0 even if a contract is broken");
    app.add_flag("--quiet", quiet, "No progress on stderr");
    CLI11_PARSE(app, argc, argv);
    o.verbose = !quiet;
    const auto dash = levels.find('-');
    try {
        o.flake_levels_lo = std::stoi(levels.substr(0, dash));
        o.flake_levels_hi = dash == std::string::npos ? o.flake_levels_lo : std::stoi(levels.substr(dash + 1));
    } catch (const std::exception&) {
        std::cerr << "error: --levels expects N or N-M, got '" << levels << "'\n";
        return 2;
    }
    try {
        Results res = run_sphere_conformance(o);
        std::vector<std::string> skipped;
        const auto meshes = load_closed_meshes(mesh_dir, mesh_names, skipped);
        if (!skipped.empty()) { // a named mesh that cannot be used is an error, never a silent skip
            for (const auto& sk : skipped) std::cerr << "rayproof-conformance: mesh " << sk << "\n";
            return 2;
        }
        run_planar_conformance(o, meshes, res);
        run_csg_conformance(o, res);
        std::vector<StabilityBin> cone_apex_bins; // quadrics: cone_apex_stability.csv
        run_quadric_conformance(o, res, &cone_apex_bins);
        run_torus_conformance(o, res);
        run_bezier_conformance(o, res); // Bézier patches, teapot error image
        run_cell_conformance(o, res);   // grid and octree cell sequences (issue 5)
        const AccelResults accel = run_accel_conformance(o, meshes, res); // structures and Embree (issue 5)
        auto checks = check_contracts(res);
        const auto accel_checks = check_accel_contracts(accel);
        checks.insert(checks.end(), accel_checks.begin(), accel_checks.end());
        print_table(std::cout, res);
        print_watertightness(std::cout, res);
        print_accel(std::cout, accel);
        std::cout << "\n";
        print_contracts(std::cout, checks);
        std::cout << "seed " << o.seed << ", scale " << o.scale << ", " << res.seconds << " s\n";
        if (!out_dir.empty()) {
            std::filesystem::create_directories(out_dir);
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
            write_bezier_error_images(out_dir, res);
            std::cout << "wrote " << out_dir << "/{conformance.json,conformance.csv,contract.json,stability.csv}\n";
        }
        return (no_check || all_passed(checks)) ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
}
