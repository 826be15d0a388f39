// conformance/oracle/tests/test_planar_timing.cpp — hidden timing checks of the planar oracle
// ([.timing]; run by hand: rayproof_oracle_tests "[.timing][planar]" -s). Reports averages per
// case and per mesh ray; checks the stated targets loosely (speed is never a CTest gate).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <catch2/catch.hpp>

#include "test_planar_mesh_support.hpp"

using namespace planar_test;
using Clock = std::chrono::steady_clock;
namespace o = rayproof::oracle;

namespace {

double micros_since(Clock::time_point start, std::size_t n)
{
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count() / double(n);
}

// Times f over every case and prints "name: x us".
template <class Cases, class F>
double time_cases(const char* name, const Cases& cases, F&& f)
{
    std::size_t hits = 0;
    const auto start = Clock::now();
    for (const auto& c : cases) hits += f(c);
    const double us = micros_since(start, cases.size());
    std::printf("  %-34s %7zu cases %7zu hits  %6.2f us\n", name, cases.size(), hits, us);
    return us;
}

Point3 random_dir(Rng& rng)
{
    for (;;) {
        const Point3 p = rng.in_box(-1, 1);
        if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > 1e-3) return p;
    }
}

// A ray from about `dist` away toward `target` (rounded direction).
RayInput toward(Rng& rng, const Point3& target, double dist)
{
    const Point3 d = random_dir(rng);
    const Point3 e = {target[0] - dist * d[0], target[1] - dist * d[1], target[2] - dist * d[2]};
    return make_ray(e, {target[0] - e[0], target[1] - e[1], target[2] - e[2]});
}

MeshInput load_armadillo()
{
    const char* env = std::getenv("RAYPROOF_ARMADILLO");
    const std::string path = env && *env ? env : "/tmp/data/meshes/armadillo.off";
    if (!std::ifstream(path)) {
        const int rc = std::system("tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C /tmp data/meshes/armadillo.off");
        (void)rc;
    }
    return read_off(path);
}

void time_mesh(const char* name, const MeshInput& m, std::size_t nrays, std::size_t brute_every)
{
    auto start = Clock::now();
    const MeshIndex index(m);
    const double build_ms = micros_since(start, 1) / 1000;
    double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
    for (std::size_t i = 0; i < m.xyz.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], m.xyz[i]);
        hi[i % 3] = std::max(hi[i % 3], m.xyz[i]);
    }
    const double diag = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    Rng rng(seed(91));
    std::vector<RayInput> rays, vertex_rays;
    for (std::size_t k = 0; k < nrays; ++k) {
        const Point3 target = {rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1]), rng.uniform(lo[2], hi[2])};
        rays.push_back(toward(rng, target, diag));
    }
    for (std::size_t k = 0; k < nrays / 10; ++k) {
        // Aimed exactly at a vertex from the vertex + a dyadic offset: exact multi-triangle ties.
        const Point3 v = vertex(m, std::uint32_t(rng.integer(0, int(m.xyz.size() / 3) - 1)));
        const Point3 off = scaled(random_dir(rng), diag);
        const Point3 e = {v[0] + std::ldexp(std::round(std::ldexp(off[0], 10)), -10),
                          v[1] + std::ldexp(std::round(std::ldexp(off[1], 10)), -10),
                          v[2] + std::ldexp(std::round(std::ldexp(off[2], 10)), -10)};
        vertex_rays.push_back(make_ray(e, {v[0] - e[0], v[1] - e[1], v[2] - e[2]}));
    }
    std::size_t hits = 0, ties = 0, crosses = 0;
    start = Clock::now();
    for (const RayInput& r : rays) {
        const MeshAnswer a = o::solve_mesh(r, index, f64);
        hits += a.index >= 0;
        crosses += a.crosses;
    }
    const double per_ray = micros_since(start, rays.size());
    start = Clock::now();
    std::size_t vhits = 0;
    for (const RayInput& r : vertex_rays) {
        const MeshAnswer a = o::solve_mesh(r, index, f64);
        vhits += a.index >= 0;
        ties += a.hits_at_t.size() > 1;
    }
    const double per_vray = micros_since(start, vertex_rays.size());
    std::printf("[%s] %zu triangles, %zu nodes, index %.0f ms\n", name, index.size(), index.node_count(), build_ms);
    std::printf("  random rays  %6zu (%zu hits, %zu crosses): solve_mesh %.2f us/ray\n", rays.size(), hits, crosses,
                per_ray);
    std::printf("  vertex rays  %6zu (%zu hits, %zu exact ties): solve_mesh %.2f us/ray\n", vertex_rays.size(), vhits,
                ties, per_vray);
    CHECK(per_ray < 50);
    // Spot check against the brute-force reference.
    for (std::size_t k = 0; k < rays.size(); k += brute_every) {
        const MeshAnswer a = o::solve_mesh(rays[k], index, f64);
        const BruteMesh b = brute_force(rays[k], m, f64);
        REQUIRE(a.index == b.index);
        REQUIRE(a.hits_at_t == b.hits_at_t);
        REQUIRE(a.crosses == b.crosses);
        if (b.index >= 0) REQUIRE(compare(a.t, b.t) == 0);
    }
    for (std::size_t k = 0; k < vertex_rays.size(); k += brute_every / 4) {
        const MeshAnswer a = o::solve_mesh(vertex_rays[k], index, f64);
        const BruteMesh b = brute_force(vertex_rays[k], m, f64);
        REQUIRE(a.index == b.index);
        REQUIRE(a.hits_at_t == b.hits_at_t);
    }
}

} // namespace

TEST_CASE("timing: planar single-shape classify and solve", "[.timing][planar]")
{
    Rng rng(seed(81));
    const std::size_t n = 100000;
    std::printf("[planar single shapes, float64]\n");
    // Planes: random normals and offsets; rays toward a point near the plane.
    struct PlaneCase {
        RayInput r;
        PlaneInput p;
    };
    std::vector<PlaneCase> planes;
    for (std::size_t k = 0; k < n; ++k) {
        const Point3 nn = random_dir(rng);
        const PlaneCase c{toward(rng, rng.in_box(-1, 1), 10), make_plane(nn, rng.uniform(-1, 1))};
        planes.push_back(c);
    }
    time_cases("plane classify", planes, [](const PlaneCase& c) {
        return o::classify_plane(c.r, c.p, Faces::both, f64) == PlanarVerdict::hit;
    });
    time_cases("plane solve", planes, [](const PlaneCase& c) {
        return o::solve_plane(c.r, c.p, Faces::both, f64).verdict == PlanarVerdict::hit;
    });
    // Polygons: the star and the 144-vertex comb in tilted planes, rays aimed at their boxes.
    struct PolyCase {
        RayInput r;
        PlaneInput p;
        const std::vector<Point3>* v;
    };
    const std::vector<Point3> star = {{0, 4, 0},      {1, 1.25, 0},   {4, 1.25, 0},  {1.5, -0.5, 0}, {2.5, -3.5, 0},
                                      {0, -1.5, 0},   {-2.5, -3.5, 0}, {-1.5, -0.5, 0}, {-4, 1.25, 0},  {-1, 1.25, 0}};
    std::vector<Point3> comb = {{0, 0, 0}, {35, 0, 0}, {70, 0, 0}, {70, 1, 0}};
    for (int i = 34; i >= 0; --i)
        for (auto [x, y] : {std::pair{2.0 * i + 1, 1.0}, {2.0 * i + 1, 3.0}, {2.0 * i, 3.0}, {2.0 * i, 1.0}})
            comb.push_back({x, y, 0});
    std::vector<PolyCase> stars, combs;
    const PlaneInput tilt = make_plane({0.125, -0.0625, 1}, 0.5);
    for (std::size_t k = 0; k < n / 5; ++k) {
        Point3 t = {rng.uniform(-4, 4), rng.uniform(-4, 4), 0};
        t[2] = -(0.5 + 0.125 * t[0] - 0.0625 * t[1]);
        stars.push_back({toward(rng, t, 10), tilt, &star});
        Point3 u = {rng.uniform(0, 70), rng.uniform(0, 3), 0};
        u[2] = -(0.5 + 0.125 * u[0] - 0.0625 * u[1]);
        combs.push_back({toward(rng, u, 10), tilt, &comb});
    }
    for (auto* set : {&stars, &combs}) {
        const bool is_star = set == &stars;
        time_cases(is_star ? "polygon(10) classify" : "polygon(144) classify", *set, [](const PolyCase& c) {
            return o::classify_polygon(c.r, c.p, *c.v, Faces::both, f64) == PlanarVerdict::hit;
        });
        time_cases(is_star ? "polygon(10) solve" : "polygon(144) solve", *set, [](const PolyCase& c) {
            return o::solve_polygon(c.r, c.p, *c.v, Faces::both, f64).verdict == PlanarVerdict::hit;
        });
    }
    // Triangles: random triangles, rays toward points of their bounding region (about half hit),
    // plus rays aimed exactly at lattice vertices / edge midpoints (exact fallback).
    struct TriCase {
        RayInput r;
        Point3 a, b, c;
    };
    std::vector<TriCase> tris, lattice, near_edge;
    for (std::size_t k = 0; k < n; ++k) {
        const Point3 a = rng.in_box(-1, 1), b = rng.in_box(-1, 1), c = rng.in_box(-1, 1);
        const double w0 = rng.uniform(-0.2, 1), w1 = rng.uniform(-0.2, 1 - w0);
        const Point3 t = {a[0] + w0 * (b[0] - a[0]) + w1 * (c[0] - a[0]), a[1] + w0 * (b[1] - a[1]) + w1 * (c[1] - a[1]),
                          a[2] + w0 * (b[2] - a[2]) + w1 * (c[2] - a[2])};
        tris.push_back({toward(rng, t, 5), a, b, c});
        const Point3 la = rng.grid(-3, 3), lb = rng.grid(-3, 3), lc = rng.grid(-3, 3), e = rng.grid(-5, 5);
        const Point3 m = {0.5 * (la[0] + lb[0]) - e[0], 0.5 * (la[1] + lb[1]) - e[1], 0.5 * (la[2] + lb[2]) - e[2]};
        lattice.push_back({make_ray(e, m[0] == 0 && m[1] == 0 && m[2] == 0 ? Point3{1, 0, 0} : m), la, lb, lc});
        // Rays at the rounded midpoint of an edge of a general triangle: within rounding of the
        // edge, so the filter cannot decide and the exact path runs.
        const Point3 mid = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
        near_edge.push_back({toward(rng, mid, 5), a, b, c});
    }
    const std::pair<const char*, std::vector<TriCase>*> tri_sets[] = {
        {"triangle", &tris}, {"triangle(lattice edge)", &lattice}, {"triangle(near edge)", &near_edge}};
    for (const auto& [name, set] : tri_sets) {
        time_cases((std::string(name) + " classify").c_str(), *set, [](const TriCase& c) {
            return o::classify_triangle(c.r, c.a, c.b, c.c, f64) == PlanarVerdict::hit;
        });
        time_cases((std::string(name) + " solve").c_str(), *set, [](const TriCase& c) {
            return o::solve_triangle(c.r, c.a, c.b, c.c, f64).verdict == PlanarVerdict::hit;
        });
    }
    // Boxes.
    struct BoxCase {
        RayInput r;
        double lo[3], hi[3];
    };
    std::vector<BoxCase> boxes;
    for (std::size_t k = 0; k < n; ++k) {
        const Point3 a = rng.in_box(-1, 1), b = rng.in_box(-1, 1);
        BoxCase c{toward(rng, rng.in_box(-1, 1), 10), {}, {}};
        for (int i = 0; i < 3; ++i) {
            c.lo[i] = std::min(a[std::size_t(i)], b[std::size_t(i)]);
            c.hi[i] = std::max(a[std::size_t(i)], b[std::size_t(i)]);
        }
        boxes.push_back(c);
    }
    time_cases("box classify", boxes, [](const BoxCase& c) {
        return o::classify_box(c.r, c.lo, c.hi, f64) == PlanarVerdict::hit;
    });
    time_cases("box solve", boxes, [](const BoxCase& c) {
        return o::solve_box(c.r, c.lo, c.hi, f64).verdict == PlanarVerdict::hit;
    });
    // ulp_error / within on rational t.
    std::vector<std::pair<ExactRoot, double>> roots;
    for (const TriCase& c : tris) {
        const auto a = o::solve_triangle(c.r, c.a, c.b, c.c, f64);
        if (a.verdict == PlanarVerdict::hit) roots.emplace_back(a.t, o::to_double(a.t));
    }
    double sum = 0;
    time_cases("ulp_error (rational t)", roots, [&](const std::pair<ExactRoot, double>& r) {
        sum += o::ulp_error(r.first, up(r.second), f64);
        return true;
    });
    time_cases("within (rational t)", roots, [&](const std::pair<ExactRoot, double>& r) {
        return o::within(r.first, up(r.second), std::abs(r.second) * 0x1p-52);
    });
    CHECK(sum > 0);
}

TEST_CASE("timing: solve_mesh on the CGAL armadillo and its 4x subdivision", "[.timing][planar]")
{
    const MeshInput arm = load_armadillo();
    if (arm.tri.empty()) {
        WARN("armadillo.off not found (set RAYPROOF_ARMADILLO)");
        return;
    }
    time_mesh("armadillo", arm, 20000, 2000);
    time_mesh("armadillo x4", subdivide(arm), 20000, 5000);
}
