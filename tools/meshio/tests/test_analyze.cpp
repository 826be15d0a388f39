// tools/meshio/tests/test_analyze.cpp — analyze(): closed meshes, boundaries, non-manifold and
// misoriented edges, exact degeneracy, invalid indices, non-finite vertices, volume sign.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include <rayproof/scene/icosphere.hpp>

#include "meshio_test_support.hpp"

using namespace meshio_test;
using rayproof::meshio::analyze;
using rayproof::meshio::MeshStats;

namespace {

TriangleMesh<double> tetra()
{
    TriangleMesh<double> m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

} // namespace

TEST_CASE("analyze: icospheres and the tetrahedron are closed, outward", "[meshio]")
{
    for (int k = 0; k <= 3; ++k) {
        const auto s = analyze(rayproof::make_icosphere<double>(k, {1, 2, 3}, 2.0));
        CHECK(s.closed);
        CHECK(s.vertices == 10 * (std::size_t{1} << (2 * k)) + 2);
        CHECK(s.triangles == 20 * (std::size_t{1} << (2 * k)));
        CHECK(s.edges == 3 * s.triangles / 2);
        CHECK(s.degenerate == 0);
        CHECK(s.unreferenced_vertices == 0);
        CHECK(s.signed_volume > 0);
        CHECK(s.signed_volume < 4.0 / 3 * 3.14159265358979 * 8);
    }
    const auto s = analyze(tetra());
    CHECK(s.closed);
    CHECK(s.signed_volume == Approx(1.0 / 6));
}

TEST_CASE("analyze: a missing face leaves boundary edges; a flipped one misoriented edges", "[meshio]")
{
    auto m = tetra();
    m.triangles.pop_back();
    auto s = analyze(m);
    CHECK_FALSE(s.closed);
    CHECK(s.boundary_edges == 3);
    CHECK(s.misoriented_edges == 0);

    m = tetra();
    std::swap(m.triangles[3][0], m.triangles[3][1]);
    s = analyze(m);
    CHECK_FALSE(s.closed);
    CHECK(s.boundary_edges == 0);
    CHECK(s.misoriented_edges == 3);

    m = tetra();
    for (auto& t : m.triangles) std::swap(t[0], t[1]); // all flipped: closed, inward
    s = analyze(m);
    CHECK(s.closed);
    CHECK(s.signed_volume == Approx(-1.0 / 6));
}

TEST_CASE("analyze: three triangles on one edge make it non-manifold", "[meshio]")
{
    auto m = tetra();
    m.vertices.push_back({1, 1, -1});
    m.triangles.push_back({0, 1, 4}); // a fin on edge 0-1
    const auto s = analyze(m);
    CHECK(s.non_manifold_edges == 1);
    CHECK(s.boundary_edges == 2);
    CHECK_FALSE(s.closed);
}

TEST_CASE("analyze: degeneracy is exact", "[meshio]")
{
    TriangleMesh<double> m;
    const double e = std::ldexp(1.0, -52);
    m.vertices = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0.5, 0.25, 0.125}, {1.5, 0.75, 0.375},
                  {1, 1, 1 + e}, {0, 0, 0}, {1.5, 0.75, 0.375 + 0.375 * e}};
    m.triangles = {
        {0, 1, 2}, // exactly collinear
        {0, 3, 4}, // exactly collinear, not axis-symmetric
        {0, 1, 5}, // off the line by one ulp: not degenerate
        {0, 3, 7}, // off by one ulp of 0.375: not degenerate
        {0, 6, 1}, // two coincident vertices with different indices
        {0, 0, 1}, // repeated index
    };
    const auto s = analyze(m);
    CHECK(s.repeated_index == 1);
    CHECK(s.degenerate == 4);
    // Far beyond double's product range: the filter cannot decide, ExactFloat does.
    TriangleMesh<double> huge;
    huge.vertices = {{0, 0, 0}, {1e300, 1e300, 1e300}, {2e300, 2e300, 2e300}, {1e300, 1e300, -1e300}};
    huge.triangles = {{0, 1, 2}, {0, 1, 3}};
    CHECK(analyze(huge).degenerate == 1);
    // Subnormal coordinates: products underflow; still exact.
    const double tiny = std::numeric_limits<double>::denorm_min();
    TriangleMesh<double> sub;
    sub.vertices = {{0, 0, 0}, {tiny, tiny, 0}, {2 * tiny, 2 * tiny, 0}, {tiny, 0, 0}};
    sub.triangles = {{0, 1, 2}, {0, 1, 3}};
    CHECK(analyze(sub).degenerate == 1);
}

TEST_CASE("analyze: invalid indices and non-finite vertices are counted, never used", "[meshio]")
{
    auto m = tetra();
    m.triangles.push_back({0, 1, 99});
    m.vertices.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});
    m.vertices.push_back({7, 7, 7}); // unreferenced
    m.triangles.push_back({0, 4, 1});
    const auto s = analyze(m);
    CHECK(s.invalid_index == 1);
    CHECK(s.degenerate == 1);
    CHECK(s.unreferenced_vertices == 1);
    CHECK_FALSE(s.closed);
    CHECK(std::isfinite(s.signed_volume));
}

TEST_CASE("analyze: an empty mesh is not closed; stats print on one line", "[meshio]")
{
    const auto s = analyze(TriangleMesh<double>{});
    CHECK_FALSE(s.closed);
    CHECK(s.triangles == 0);
    std::ostringstream out;
    out << analyze(tetra());
    CHECK(out.str() == "4 vertices, 4 triangles (0 degenerate), 6 edges: 0 boundary, 0 non-manifold, 0 misoriented; closed");
}
