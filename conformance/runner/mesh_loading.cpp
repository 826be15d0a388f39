// conformance/runner/mesh_loading.cpp — the closed meshes of the watertightness families.
#include <filesystem>

#include <rayproof/meshio/meshio.hpp>
#include <rayproof/scene/icosphere.hpp>

#include "planar_conformance.hpp"

namespace rayproof::conformance {

std::vector<NamedMesh> load_closed_meshes(const std::string& dir, const std::vector<std::string>& names,
                                          std::vector<std::string>& skipped)
{
    std::vector<NamedMesh> out;
    // Generated: an 80-triangle icosphere (the sphereflake's tessellation, issue 5) and a finer one.
    out.push_back({"icosphere1", make_icosphere<double>(1, Vec3<double>(0), 1.0)});
    out.push_back({"icosphere4", make_icosphere<double>(4, Vec3<double>(0.25, -0.5, 0.125), 3.0)});
    namespace fs = std::filesystem;
    for (const std::string& name : names) {
        std::string path;
        for (const char* ext : {".off", ".ply", ".obj", ".stl"}) {
            const fs::path p = fs::path(dir) / (name + ext);
            if (fs::exists(p)) {
                path = p.string();
                break;
            }
        }
        if (path.empty()) {
            skipped.push_back(name + " (not found in " + dir + ")");
            continue;
        }
        try {
            TriangleMesh<double> m = meshio::read_mesh(path);
            const meshio::MeshStats st = meshio::analyze(m);
            if (!st.closed) {
                skipped.push_back(name + " (not closed)");
                continue;
            }
            out.push_back({name, std::move(m)});
        } catch (const meshio::MeshError& e) {
            skipped.push_back(name + " (" + e.what() + ")");
        }
    }
    return out;
}

} // namespace rayproof::conformance
