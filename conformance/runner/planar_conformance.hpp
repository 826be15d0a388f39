// conformance/runner/planar_conformance.hpp — planes, polygons, triangles, boxes and the
// watertightness of closed meshes, against the exact planar oracle.
#pragma once

#include <string>
#include <vector>

#include <rayproof/mesh/triangle_mesh.hpp>

#include "results.hpp"

namespace rayproof::conformance {

/// A closed mesh for the watertightness families.
struct NamedMesh {
    std::string name;
    TriangleMesh<double> mesh;
};

/// Family base sizes at scale 1 (per precision): plane 200k, polygon 200k, triangle 300k,
/// box 300k (node test and primitive), and per mesh 100k vertex-aimed + 100k edge-aimed rays.
void run_planar_conformance(const Options& options, const std::vector<NamedMesh>& meshes, Results& results);

/// The CGAL data meshes the report uses (issue 3): elephant, armadillo, bunny00,
/// refined_elephant, cheese, sphere.
inline std::vector<std::string> default_mesh_names()
{
    return {"elephant", "armadillo", "bunny00", "refined_elephant", "cheese", "sphere"};
}

/// The closed meshes the report uses: generated icospheres (levels 1 and 3) plus every mesh
/// file found in `dir` (OFF/OBJ/PLY/STL, via tools/meshio) that analyze() calls closed; the
/// names of skipped files go to `skipped`.
std::vector<NamedMesh> load_closed_meshes(const std::string& dir, const std::vector<std::string>& names,
                                          std::vector<std::string>& skipped);

} // namespace rayproof::conformance
