// tools/meshio/tests/test_formats.cpp — every format read from small files written for these
// tests (tests/data): the same tetrahedron in OFF, OBJ, ASCII and binary PLY (both byte orders),
// ASCII and binary STL; precision per format; polygons; the stream API; format choice by
// extension and by content.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

#include "meshio_test_support.hpp"

using namespace meshio_test;
using rayproof::meshio::analyze;
using rayproof::meshio::format_from_extension;
using rayproof::meshio::parse_mesh;
using rayproof::meshio::read_mesh;
using rayproof::meshio::sniff_format;

namespace {

using Corner = std::array<double, 3>;
using Tri = std::array<Corner, 3>;

// double(float(x)) that GCC 12.2 -O2 cannot fold away in vectorised code (the SLP bug of
// lib/tests/test_regressions.cpp, "narrowing is not optimised away"): this test failed with the
// plain cast in Release builds.
double to_float(double x)
{
    volatile float f = static_cast<float>(x);
    return static_cast<double>(f);
}

// The triangles as coordinate triples, each rotated to start at its smallest corner (keeping
// the orientation), sorted: equal for meshes with the same oriented triangles, whatever the
// vertex numbering. round_to_float first rounds every coordinate to float.
std::vector<Tri> soup(const TriangleMesh<double>& m, bool round_to_float = false)
{
    std::vector<Tri> out;
    for (const auto& t : m.triangles) {
        Tri c;
        for (int k = 0; k < 3; ++k) {
            const Vec3<double>& v = m.vertices[t[static_cast<std::size_t>(k)]];
            for (int a = 0; a < 3; ++a)
                c[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)] =
                    round_to_float ? to_float(v[a]) : v[a];
        }
        const auto first = std::min_element(c.begin(), c.end()) - c.begin();
        std::rotate(c.begin(), c.begin() + first, c.end());
        out.push_back(c);
    }
    std::sort(out.begin(), out.end());
    return out;
}

TriangleMesh<double> reference_tetra()
{
    TriangleMesh<double> m;
    m.vertices = {{0.1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

struct TetraFile {
    const char* file;
    bool float_precision; // the format (or this file's PLY properties) holds floats
};

const TetraFile tetra_files[] = {
    {"tetra.off", false},        {"tetra_crlf.off", false},     {"colours.off", false},
    {"tetra.obj", false},        {"tetra_ascii.ply", false},    {"tetra_binary_le.ply", false},
    {"tetra_binary_be.ply", true}, {"tetra_ascii.stl", true},   {"tetra_binary.stl", true},
};

} // namespace

TEST_CASE("meshio: the tetrahedron loads identically from every format", "[meshio]")
{
    const auto ref = reference_tetra();
    for (const TetraFile& f : tetra_files) {
        CAPTURE(f.file);
        const auto m = read_mesh(data(f.file));
        CHECK(m.vertices.size() == 4);
        CHECK(m.triangles.size() == 4);
        CHECK(soup(m, f.float_precision) == soup(ref, f.float_precision));
        const auto s = analyze(m);
        CHECK(s.closed);
        CHECK(s.degenerate == 0);
        CHECK(s.signed_volume > 0);
    }
}

TEST_CASE("meshio: the vertex order of indexed formats is the file's", "[meshio]")
{
    const auto ref = reference_tetra();
    for (const char* f : {"tetra.off", "tetra.obj", "tetra_ascii.ply", "tetra_binary_le.ply"}) {
        CAPTURE(f);
        const auto m = read_mesh(data(f));
        CHECK(m.vertices == ref.vertices);
        CHECK(m.triangles == ref.triangles);
    }
}

TEST_CASE("meshio: text coordinates keep double precision; STL and float PLY are float", "[meshio]")
{
    // OFF, OBJ, ASCII PLY: the decimal 0.1 correctly rounded to double (OpenMesh alone would
    // give float(0.1)); binary PLY with double properties: the stored double.
    for (const char* f : {"tetra.off", "tetra.obj", "tetra_ascii.ply", "tetra_binary_le.ply"}) {
        CAPTURE(f);
        CHECK(read_mesh(data(f)).vertices[0].x == 0.1);
    }
    // Float formats: 0.1f exactly, widened.
    const double f01 = static_cast<double>(0.1f);
    CHECK(f01 != 0.1);
    CHECK(read_mesh(data("tetra_binary_be.ply")).vertices[0].x == f01);
    for (const char* f : {"tetra_ascii.stl", "tetra_binary.stl"}) {
        CAPTURE(f);
        const auto m = read_mesh(data(f));
        CHECK(std::count_if(m.vertices.begin(), m.vertices.end(), [&](const Vec3<double>& v) { return v.x == f01; }) == 1);
    }
}

TEST_CASE("meshio: ASCII and binary STL give the same mesh, vertices merged as OpenMesh merges them", "[meshio]")
{
    const auto a = read_mesh(data("tetra_ascii.stl"));
    const auto b = read_mesh(data("tetra_binary.stl"));
    CHECK(a.vertices == b.vertices);
    CHECK(a.triangles == b.triangles);
    // First-seen order: facet 1 gives 0.1-vertex, (0,1,0), (1,0,0); facet 2 adds (0,0,1).
    CHECK(a.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2});
    CHECK(a.vertices[3] == Vec3<double>(0, 0, 1));
}

TEST_CASE("meshio: convex quads are fanned from their first vertex", "[meshio]")
{
    const auto m = read_mesh(data("cube_quads.off"));
    REQUIRE(m.triangles.size() == 12);
    CHECK(m.triangles[0] == std::array<std::uint32_t, 3>{0, 3, 2});
    CHECK(m.triangles[1] == std::array<std::uint32_t, 3>{0, 2, 1});
    const auto s = analyze(m);
    CHECK(s.closed);
    CHECK(s.signed_volume == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("meshio: non-convex polygons are ear-clipped, not fanned", "[meshio]")
{
    // The L-shaped hexagons would be fanned into a triangle sticking out of the L.
    const auto m = read_mesh(data("l_prism.off"));
    CHECK(m.triangles.size() == 2 * 4 + 6 * 2);
    const auto s = analyze(m);
    CHECK(s.closed);
    CHECK(s.degenerate == 0);
    CHECK(s.signed_volume == Approx(3.0).epsilon(1e-15));
    // No triangle of the caps covers the notch: every cap triangle's centroid is inside the L.
    for (const auto& t : m.triangles) {
        const Vec3<double> c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
        CHECK_FALSE((c.x > 1 && c.y > 1));
    }
}

TEST_CASE("meshio: the stream API reads what the path API reads", "[meshio]")
{
    for (const TetraFile& f : tetra_files) {
        CAPTURE(f.file);
        const std::string path = data(f.file);
        std::istringstream in(read_file(path), std::ios::binary);
        const auto via_stream = read_mesh(in, *format_from_extension(path), "stream");
        const auto via_path = read_mesh(path);
        CHECK(via_stream.vertices == via_path.vertices);
        CHECK(via_stream.triangles == via_path.triangles);
    }
}

TEST_CASE("meshio: the format comes from the extension, any case, or from the content", "[meshio]")
{
    CHECK(format_from_extension("a/b/mesh.off") == Format::off);
    CHECK(format_from_extension("MESH.OFF") == Format::off);
    CHECK(format_from_extension("x.Obj") == Format::obj);
    CHECK(format_from_extension("x.pLy") == Format::ply);
    CHECK(format_from_extension("x.STL") == Format::stl);
    CHECK_FALSE(format_from_extension("x.mesh").has_value());
    CHECK_FALSE(format_from_extension("off").has_value());
    CHECK_FALSE(format_from_extension("dir.off/file").has_value());
    CHECK_FALSE(format_from_extension(".off").has_value());

    TempDir dir;
    for (const TetraFile& f : tetra_files) {
        CAPTURE(f.file);
        const std::string content = read_file(data(f.file));
        const auto expected = read_mesh(data(f.file));
        // Upper-case extension.
        std::string upper = f.file;
        std::transform(upper.begin(), upper.end(), upper.begin(), [](char c) { return static_cast<char>(std::toupper(c)); });
        CHECK(read_mesh(dir.write(upper, content)).triangles == expected.triangles);
        // Unknown extension: sniffed.
        const std::string sniffed = dir.write(std::string(f.file) + ".mesh", content);
        CHECK(sniff_format(content) == format_from_extension(f.file));
        CHECK(read_mesh(sniffed).triangles == expected.triangles);
    }
    CHECK_FALSE(sniff_format("hello world\n").has_value());
    CHECK(sniff_format("# comment\n\nOFF\n") == Format::off);
    CHECK(sniff_format("# comment\nv 1 2 3\n") == Format::obj);
}

TEST_CASE("meshio: degenerate faces are kept and counted", "[meshio]")
{
    // OFF triangle with a repeated index, OBJ likewise (OpenMesh drops both: compared modulo
    // its filters), STL facet with two equal corners (OpenMesh drops it too).
    const std::string off = "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 2\n3 0 1 1\n3 0 1 3\n";
    const auto m = parse_mesh(off, Format::off, "deg.off");
    CHECK(m.triangles.size() == 3);
    auto s = analyze(m);
    CHECK(s.degenerate == 2); // the repeated index and the collinear (0,0,0) (1,0,0) (2,0,0)
    CHECK(s.repeated_index == 1);

    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n";
    s = analyze(parse_mesh(obj, Format::obj, "deg.obj"));
    CHECK(s.triangles == 2);
    CHECK(s.repeated_index == 1);

    const std::string stl = "solid d\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                            "endloop\nendfacet\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                            "vertex 1 0 0\nendloop\nendfacet\nendsolid d\n";
    const auto t = parse_mesh(stl, Format::stl, "deg.stl");
    CHECK(t.triangles.size() == 2);
    CHECK(analyze(t).repeated_index == 1);
}

TEST_CASE("meshio: MeshError carries the file, the position and the bare message", "[meshio]")
{
    try {
        (void)parse_mesh("OFF\n1 0 0\n0 0\n", Format::off, "m.off");
        FAIL("no error");
    } catch (const MeshError& e) {
        CHECK(std::string(e.what()) == "m.off:3: vertex 0 has 2 values, expected 3 coordinates");
        CHECK(e.file() == "m.off");
        CHECK(e.where() == MeshError::Where::line);
        CHECK(e.position() == 3);
        CHECK(e.message() == "vertex 0 has 2 values, expected 3 coordinates");
    }
    const MeshError b = MeshError::at_byte("f.stl", 84, "x");
    CHECK(std::string(b.what()) == "f.stl:byte 84: x");
    const MeshError f = MeshError::in_file("f.stl", "y");
    CHECK(std::string(f.what()) == "f.stl: y");
}
