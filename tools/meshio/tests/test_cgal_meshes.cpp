// tools/meshio/tests/test_cgal_meshes.cpp — real meshes nobody here wrote: CGAL's data meshes
// (Debian's libcgal-demo, extracted at configure time into RAYPROOF_CGAL_MESH_DIR). The chosen
// meshes load with pinned counts and closedness; every file of the archive either loads or is
// rejected with a located MeshError; the sphere in OFF, PLY and STL is one mesh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "meshio_test_support.hpp"

using namespace meshio_test;
using rayproof::meshio::analyze;
using rayproof::meshio::read_mesh;

namespace {

struct Expected {
    const char* name;
    std::size_t vertices, triangles;
    bool closed;
    int volume_sign; // orientation of the closed ones: +1 outward
};

// Measured with analyze() on CGAL 5.5's data (libcgal-demo 5.5.1-2).
const Expected chosen[] = {
    // The six of issue 3.
    {"elephant.off", 2775, 5558, true, +1},
    {"armadillo.off", 26002, 52000, true, +1},
    {"bunny00.off", 37706, 75408, true, +1},
    {"refined_elephant.off", 44460, 88928, true, +1},
    {"cheese.off", 8629, 17786, true, +1},
    {"sphere.off", 162, 320, true, +1},
    // Further closed meshes: polygons (quads, up to decagons), colours, comments, genus > 0.
    {"blobby.off", 2027, 4050, true, +1},
    {"cactus.off", 620, 1236, true, +1},
    {"camel.off", 9770, 19536, true, +1},
    {"cow.off", 2904, 5804, true, +1},
    {"cube_quad.off", 8, 12, true, +1},
    {"double-torus-example.off", 231, 466, true, +1},
    {"fandisk.off", 6475, 12946, true, +1},
    {"knot1.off", 3200, 6400, true, +1},
    {"mpi.off", 90, 180, true, +1},
    {"sphere966.off", 926, 1848, true, +1},
    {"torus_quad.off", 25, 50, true, +1},
    {"tripod.off", 24, 44, true, +1},
    {"sphere.ply", 162, 320, true, +1},
    {"sphere.stl", 162, 320, true, +1},
    {"colored_tetra.ply", 4, 4, true, +1},
    // Closed but inside out.
    {"tetrahedron.off", 4, 4, true, -1},
    {"beam.off", 8, 12, true, -1},
    // Open ones, for contrast.
    {"elephant-with-holes.off", 2798, 4463, false, 0},
    {"cube-shuffled.off", 8, 12, false, 0},
    {"pig.stl", 8642, 16848, false, 0},
};

} // namespace

TEST_CASE("cgal meshes: the chosen meshes load with their counts and closedness", "[meshio][cgal]")
{
    for (const Expected& e : chosen) {
        CAPTURE(e.name);
        const auto m = read_mesh(cgal(e.name));
        const auto s = analyze(m);
        CHECK(s.vertices == e.vertices);
        CHECK(s.triangles == e.triangles);
        CHECK(s.closed == e.closed);
        CHECK(s.degenerate == 0);
        CHECK(s.invalid_index == 0);
        if (e.volume_sign > 0) CHECK(s.signed_volume > 0);
        if (e.volume_sign < 0) CHECK(s.signed_volume < 0);
    }
}

TEST_CASE("cgal meshes: every file of the archive loads or fails with a located error", "[meshio][cgal]")
{
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(RAYPROOF_CGAL_MESH_DIR))
        if (entry.is_regular_file()) files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() > 100);
    std::vector<std::string> failures;
    for (const std::string& f : files) {
        try {
            const auto m = read_mesh(f);
            const auto s = analyze(m);
            CHECK(s.invalid_index == 0);
        } catch (const MeshError& e) {
            failures.push_back(e.what());
            CHECK(e.where() != MeshError::Where::file); // a malformed file, with its position
        }
    }
    // prim.off lists 8 faces after declaring 7; nothing else in the archive is malformed.
    REQUIRE(failures.size() == 1);
    CHECK(failures[0] == cgal("prim.off") + ":24: trailing content '3' after the last face (the header declares 7 faces)");
}

TEST_CASE("cgal meshes: sphere.off, sphere.ply and sphere.stl are the same mesh", "[meshio][cgal]")
{
    const auto off = read_mesh(cgal("sphere.off"));
    const auto ply = read_mesh(cgal("sphere.ply"));
    const auto stl = read_mesh(cgal("sphere.stl"));
    REQUIRE(off.vertices.size() == ply.vertices.size());
    // PLY (written by CGAL from the same mesh) keeps the vertex order and the faces, each
    // rotated (15 0 12 for 0 12 15): equal after rotating each to start at its smallest index.
    auto canonical = [](std::vector<std::array<std::uint32_t, 3>> t) {
        for (auto& x : t) std::rotate(x.begin(), std::min_element(x.begin(), x.end()), x.end());
        return t;
    };
    CHECK(canonical(off.triangles) == canonical(ply.triangles));
    for (std::size_t i = 0; i < off.vertices.size(); ++i)
        for (int k = 0; k < 3; ++k)
            CHECK(static_cast<float>(off.vertices[i][k]) == static_cast<float>(ply.vertices[i][k]));
    // STL: merged vertices, same count.
    CHECK(stl.vertices.size() == off.vertices.size());
    CHECK(stl.triangles.size() == off.triangles.size());
}
