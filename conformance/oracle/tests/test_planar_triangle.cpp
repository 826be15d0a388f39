// conformance/oracle/tests/test_planar_triangle.cpp — solve_triangle on closed-form cases and
// against CGAL's exact do_intersect on random lattice cases.
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "test_planar_util.hpp"

using namespace planar_test;
using rayproof::oracle::classify_triangle;
using rayproof::oracle::solve_triangle;
using rayproof::oracle::triangle_meets_exact;
using rayproof::oracle::TriangleAnswer;

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

const Point3 A = {0, 0, 0}, B = {1, 0, 0}, C = {0, 1, 0};

// A ray reaching (x, y, 0) at t = 1 from above (slanted; exact for dyadic x, y).
RayInput down_at(double x, double y) { return make_ray({x - 0.25, y + 0.5, 1}, {0.25, -0.5, -1}); }

// The hit point from the barycentrics equals the point on the ray, exactly.
void check_barycentric_point(const RayInput& r, const Point3& v0, const Point3& v1, const Point3& v2,
                             const TriangleAnswer& a)
{
    REQUIRE(a.verdict == PlanarVerdict::hit);
    REQUIRE(a.t.is_rational());
    REQUIRE(a.u.is_rational());
    REQUIRE(a.v.is_rational());
    const Gmpq& u = a.u.rational_part();
    const Gmpq& v = a.v.rational_part();
    const auto p = point_at(r, a.t.rational_part());
    for (int k = 0; k < 3; ++k) {
        const Gmpq q = (Gmpq(1) - u - v) * Gmpq(v0[k]) + u * Gmpq(v1[k]) + v * Gmpq(v2[k]);
        CHECK(q == p[k]);
    }
    CHECK(u >= Gmpq(0));
    CHECK(v >= Gmpq(0));
    CHECK(u + v <= Gmpq(1));
}

K::Point_3 kp(const Point3& p) { return K::Point_3(p[0], p[1], p[2]); }
K::Vector_3 kv(const Point3& p) { return K::Vector_3(p[0], p[1], p[2]); }

} // namespace

TEST_CASE("triangle: interior hits with exact t and barycentrics", "[planar][triangle]")
{
    const RayInput r = down_at(0.25, 0.5);
    const TriangleAnswer a = solve_triangle(r, A, B, C, f64);
    check_barycentric_point(r, A, B, C, a);
    CHECK(is_exactly(a.t, Gmpq(1)));
    CHECK(is_exactly(a.u, Gmpq(0.25)));
    CHECK(is_exactly(a.v, Gmpq(0.5)));
    CHECK(a.front_face); // N = +z, d·N = -1
    CHECK_FALSE(a.edge_on);
    CHECK_FALSE(a.degenerate);
    // From below: back face, same point.
    const TriangleAnswer b = solve_triangle(make_ray({0.25, 0.5, -2}, {0, 0, 1}), A, B, C, f64);
    REQUIRE(b.verdict == PlanarVerdict::hit);
    CHECK_FALSE(b.front_face);
    CHECK(is_exactly(b.t, Gmpq(2)));
    // Non-dyadic t, u, v: the triangle (0,0,0), (3,0,0), (0,3,0) at (1, 1) with direction -3z.
    const Point3 B3 = {3, 0, 0}, C3 = {0, 3, 0};
    const RayInput r3 = make_ray({1, 1, 1}, {0, 0, -3});
    const TriangleAnswer c = solve_triangle(r3, A, B3, C3, f64);
    check_barycentric_point(r3, A, B3, C3, c);
    CHECK(is_exactly(c.t, Gmpq(1, 3)));
    CHECK(is_exactly(c.u, Gmpq(1, 3)));
    CHECK(is_exactly(c.v, Gmpq(1, 3)));
    // A general position triangle and ray.
    const Point3 p0 = {0.3, -1.7, 2.2}, p1 = {4.1, 0.2, -0.6}, p2 = {-1.3, 3.3, 0.9};
    const RayInput rg = make_ray({-5, -4, 7}, {6, 4.625, -6.125});
    const TriangleAnswer g = solve_triangle(rg, p0, p1, p2, f64);
    check_barycentric_point(rg, p0, p1, p2, g);
    CHECK(classify_triangle(rg, p0, p1, p2, f64) == PlanarVerdict::hit);
}

TEST_CASE("triangle: edges and vertices are closed, a shared edge hits both triangles", "[planar][triangle]")
{
    const Point3 D = {1, 1, 0}; // (B, D, C) shares the edge B-C with (A, B, C)
    for (auto [x, y] : {std::pair{0.5, 0.5}, {0.25, 0.75}, {1.0, 0.0}, {0.0, 1.0}}) {
        const RayInput r = down_at(x, y);
        const TriangleAnswer a = solve_triangle(r, A, B, C, f64), b = solve_triangle(r, B, D, C, f64);
        REQUIRE(a.verdict == PlanarVerdict::hit);
        REQUIRE(b.verdict == PlanarVerdict::hit);
        CHECK(compare(a.t, b.t) == 0);
        CHECK(a.u.rational_part() + a.v.rational_part() == Gmpq(1)); // on the edge v1-v2
        check_barycentric_point(r, A, B, C, a);
        check_barycentric_point(r, B, D, C, b);
    }
    // Vertices and the other edges of (A, B, C).
    for (auto [x, y] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.5}})
        CHECK(classify_triangle(down_at(x, y), A, B, C, f64) == PlanarVerdict::hit);
    // One ulp outside each edge; one ulp inside.
    CHECK(classify_triangle(make_ray({-0x1p-60, 0.5, 1}, {0, 0, -1}), A, B, C, f64) == PlanarVerdict::miss);
    CHECK(classify_triangle(make_ray({0.5, -0x1p-60, 1}, {0, 0, -1}), A, B, C, f64) == PlanarVerdict::miss);
    CHECK(classify_triangle(make_ray({0.5, up(0.5), 1}, {0, 0, -1}), A, B, C, f64) == PlanarVerdict::miss);
    CHECK(classify_triangle(make_ray({0.5, down(0.5), 1}, {0, 0, -1}), A, B, C, f64) == PlanarVerdict::hit);
    // A ray through an edge point not representable as a double: it passes (1/3, 2/3, 0).
    const RayInput third = make_ray({0, 0, 1}, {1, 2, -3}); // at t = 1/3
    const TriangleAnswer a = solve_triangle(third, A, B, C, f64), b = solve_triangle(third, B, D, C, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    REQUIRE(b.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1, 3)));
    CHECK(is_exactly(b.t, Gmpq(1, 3)));
    CHECK(is_exactly(a.u, Gmpq(1, 3)));
    CHECK(is_exactly(a.v, Gmpq(2, 3)));
}

TEST_CASE("triangle: edge-on rays and degenerate triangles never hit", "[planar][triangle]")
{
    // In the plane, through the interior.
    TriangleAnswer a = solve_triangle(make_ray({-1, 0.25, 0}, {1, 0, 0}), A, B, C, f64);
    CHECK(a.verdict == PlanarVerdict::miss);
    CHECK(a.edge_on);
    CHECK_FALSE(a.degenerate);
    CHECK(triangle_meets_exact(make_ray({-1, 0.25, 0}, {1, 0, 0}), A, B, C, f64));
    // Parallel above the plane.
    a = solve_triangle(make_ray({-1, 0.25, 1}, {1, 0.5, -0.0}), A, B, C, f64);
    CHECK(a.verdict == PlanarVerdict::miss);
    CHECK(a.edge_on);
    CHECK_FALSE(triangle_meets_exact(make_ray({-1, 0.25, 1}, {1, 0.5, -0.0}), A, B, C, f64));
    // Cancelling products: d·N = 0 exactly for a tilted triangle.
    const Point3 t0 = {0, 0, 0}, t1 = {1, 0, 0.1}, t2 = {0, 1, 0.1};
    a = solve_triangle(make_ray({0.25, 0.25, -1}, {1, -1, 0}), t0, t1, t2, f64); // N = (-0.1, -0.1, 1)
    CHECK(a.verdict == PlanarVerdict::miss);
    CHECK(a.edge_on);
    const RayInput in_plane = make_ray({0.5, 0, 0.1 * 0.5}, {-1, 1, 0}); // -0.1x - 0.1y + z = 0 exactly
    a = solve_triangle(in_plane, t0, t1, t2, f64);
    CHECK(a.verdict == PlanarVerdict::miss);
    CHECK(a.edge_on);
    CHECK(triangle_meets_exact(in_plane, t0, t1, t2, f64));
    // In-plane coplanar contacts: through a vertex only, along an edge, missing.
    CHECK(triangle_meets_exact(make_ray({-1, 1, 0}, {1, -1, 0}), A, B, C, f64)); // touches the vertex A at t = 1
    CHECK(triangle_meets_exact(make_ray({-1, 0, 0}, {1, 0, 0}), A, B, C, f64));  // along the edge A-B
    CHECK_FALSE(triangle_meets_exact(make_ray({-1, 0, 0}, {1, 0, 0}, 2, 3), A, B, C, f64));
    CHECK(triangle_meets_exact(make_ray({-1, 0, 0}, {1, 0, 0}, down(2), 3), A, B, C, f64));
    CHECK(triangle_meets_exact(make_ray({-1, -1, 0}, {1, 1, 0}), A, B, C, f64)); // enters at the vertex A
    CHECK_FALSE(triangle_meets_exact(make_ray({-1, -1, 0}, {1, 1, 0}, 0, down(1)), A, B, C, f64));
    CHECK(triangle_meets_exact(make_ray({-1, -1, 0}, {1, 1, 0}, 0, 1), A, B, C, f64));
    CHECK_FALSE(triangle_meets_exact(make_ray({-1, -1, 0}, {1, 1, 0}, 1.5, 3), A, B, C, f64));
    CHECK_FALSE(triangle_meets_exact(make_ray({2, -1, 0}, {0, 1, 0}), A, B, C, f64));
    CHECK(triangle_meets_exact(make_ray({1, -1, 0}, {0, 1, 0}), A, B, C, f64)); // touches B
    CHECK_FALSE(triangle_meets_exact(make_ray({up(1), -1, 0}, {0, 1, 0}), A, B, C, f64));
    // Degenerate: collinear, repeated vertex, all equal.
    const Point3 P = {1, 1, 1}, Q = {2, 2, 2};
    for (const auto& tri : {std::array<Point3, 3>{A, P, Q}, {A, A, B}, {B, B, B}, {A, B, A}}) {
        const TriangleAnswer g = solve_triangle(make_ray({0.5, 0.5, 2}, {0, 0, -1}), tri[0], tri[1], tri[2], f64);
        CHECK(g.verdict == PlanarVerdict::miss);
        CHECK(g.degenerate);
        CHECK_FALSE(g.edge_on);
        // Even a ray exactly through the segment.
        CHECK(classify_triangle(make_ray({-1, -1, -1}, {1, 1, 1}), tri[0], tri[1], tri[2], f64) == PlanarVerdict::miss);
        CHECK_FALSE(triangle_meets_exact(make_ray({-1, -1, -1}, {1, 1, 1}), tri[0], tri[1], tri[2], f64));
    }
    // Nearly collinear but not: a hit.
    const Point3 Qn = {2, 2, up(2)};
    CHECK_FALSE(solve_triangle(make_ray({0.5, 0.5, 2}, {0, 0, -1}), A, P, Qn, f64).degenerate);
}

TEST_CASE("triangle: interval ends, invalid input, float clamping", "[planar][triangle]")
{
    auto v = [&](double t_min, double t_max) {
        RayInput r = down_at(0.25, 0.25);
        r.t_min = t_min;
        r.t_max = t_max;
        return classify_triangle(r, A, B, C, f64);
    };
    CHECK(v(0, 1) == PlanarVerdict::hit);
    CHECK(v(0, down(1)) == PlanarVerdict::miss);
    CHECK(v(1, 2) == PlanarVerdict::miss);
    CHECK(v(down(1), 2) == PlanarVerdict::hit);
    CHECK(v(-inf, inf) == PlanarVerdict::hit);
    CHECK(v(2, 1) == PlanarVerdict::invalid);
    CHECK(v(qnan, 1) == PlanarVerdict::invalid);
    for (int k = 0; k < 9; ++k)
        for (double bad : {qnan, inf, -inf}) {
            Point3 t[3] = {A, B, C};
            t[k / 3][std::size_t(k % 3)] = bad;
            CHECK(solve_triangle(down_at(0.25, 0.25), t[0], t[1], t[2], f64).verdict == PlanarVerdict::invalid);
        }
    for (int k = 0; k < 6; ++k)
        for (double bad : {qnan, inf}) {
            RayInput r = down_at(0.25, 0.25);
            (k < 3 ? r.origin : r.direction)[k % 3] = bad;
            CHECK(solve_triangle(r, A, B, C, f64).verdict == PlanarVerdict::invalid);
        }
    CHECK(solve_triangle(make_ray({0, 0, 1}, {0, -0.0, 0}), A, B, C, f64).verdict == PlanarVerdict::invalid);
    CHECK_THROWS_AS(solve_triangle(make_ray({0.1, 0, 1}, {0, 0, -1}), A, B, C, f32), std::invalid_argument);
    // t = 2^160: a float64 hit, a float32 miss.
    const Point3 far0 = {0, 0, 0x1p100}, far1 = {0x1p101, 0, 0x1p100}, far2 = {0, 0x1p101, 0x1p100};
    const RayInput r = make_ray({1, 1, 0}, {0, 0, 0x1p-60});
    CHECK(solve_triangle(r, far0, far1, far2, f32).verdict == PlanarVerdict::miss);
    const TriangleAnswer a = solve_triangle(r, far0, far1, far2, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(0x1p100) * Gmpq(0x1p60)));
}

TEST_CASE("triangle: exact under scaling by 2^±500", "[planar][triangle]")
{
    const Point3 p0 = {0.3, -1.7, 2.2}, p1 = {4.1, 0.2, -0.6}, p2 = {-1.3, 3.3, 0.9};
    const RayInput r = make_ray({-5, -4, 7}, {6, 4.625, -6.125});
    const TriangleAnswer base = solve_triangle(r, p0, p1, p2, f64);
    REQUIRE(base.verdict == PlanarVerdict::hit);
    // A ray from 0 toward (p1 + p2) rounded: on or next to the edge p1-p2.
    const RayInput mid = make_ray({0, 0, 0}, {p1[0] + p2[0], p1[1] + p2[1], p1[2] + p2[2]});
    const TriangleAnswer bm = solve_triangle(mid, p0, p1, p2, f64);
    for (double s : {0x1p500, 0x1p-500, 0x1p-520}) {
        for (double ds : {1.0, s}) {
            const RayInput rs = make_ray(scaled({r.origin[0], r.origin[1], r.origin[2]}, s),
                                         scaled({r.direction[0], r.direction[1], r.direction[2]}, ds));
            const TriangleAnswer a = solve_triangle(rs, scaled(p0, s), scaled(p1, s), scaled(p2, s), f64);
            REQUIRE(a.verdict == PlanarVerdict::hit);
            CHECK(is_exactly(a.t, base.t.rational_part() * Gmpq(s) / Gmpq(ds)));
            CHECK(compare(a.u, base.u) == 0);
            CHECK(compare(a.v, base.v) == 0);
            CHECK(a.front_face == base.front_face);
        }
        const RayInput ms = make_ray({0, 0, 0}, scaled({mid.direction[0], mid.direction[1], mid.direction[2]}, s));
        const TriangleAnswer am = solve_triangle(ms, scaled(p0, s), scaled(p1, s), scaled(p2, s), f64);
        REQUIRE(am.verdict == bm.verdict);
        if (am.verdict == PlanarVerdict::hit) CHECK(compare(am.u, bm.u) == 0);
    }
}

TEST_CASE("triangle: agrees with CGAL do_intersect on random lattice cases", "[planar][triangle]")
{
    Rng rng(seed(51));
    int hits = 0, coplanar_meets = 0, compared = 0, edge_cases = 0;
    for (int k = 0; k < 6000; ++k) {
        // Small lattices make exact edge, vertex and coplanar contacts common.
        const Point3 v0 = rng.grid(-3, 3), v1 = rng.grid(-3, 3), v2 = rng.grid(-3, 3);
        const Point3 e = rng.grid(-4, 4);
        Point3 d;
        switch (k % 3) {
        case 0: d = rng.grid(-3, 3); break;
        case 1: { // aimed at a vertex or an edge midpoint
            const Point3& a = k % 2 ? v0 : v1;
            const Point3& b = rng.integer(0, 1) ? v2 : a;
            d = {0.5 * (a[0] + b[0]) - e[0], 0.5 * (a[1] + b[1]) - e[1], 0.5 * (a[2] + b[2]) - e[2]};
            break;
        }
        default: d = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
        }
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
        const K::Triangle_3 tri(kp(v0), kp(v1), kp(v2));
        if (tri.is_degenerate()) {
            CHECK(solve_triangle(make_ray(e, d), v0, v1, v2, f64).degenerate);
            continue;
        }
        const RayInput r = make_ray(e, d);
        const TriangleAnswer a = solve_triangle(r, v0, v1, v2, f64);
        REQUIRE(classify_triangle(r, v0, v1, v2, f64) == a.verdict);
        // The ray test includes its source, ours excludes t = 0: skip origins in the plane.
        const bool origin_in_plane = CGAL::orientation(kp(v0), kp(v1), kp(v2), kp(e)) == CGAL::COPLANAR;
        const K::Ray_3 ray(kp(e), kv(d));
        if (!origin_in_plane) {
            const bool cg = CGAL::do_intersect(ray, tri);
            if (a.edge_on) CHECK_FALSE(cg); // parallel and off the plane
            else REQUIRE((a.verdict == PlanarVerdict::hit) == cg);
            hits += cg;
            ++compared;
            if (a.verdict == PlanarVerdict::hit) {
                check_barycentric_point(r, v0, v1, v2, a);
                const Gmpq& u = a.u.rational_part();
                const Gmpq& v = a.v.rational_part();
                edge_cases += u == Gmpq(0) || v == Gmpq(0) || u + v == Gmpq(1);
            }
        }
        // Segments (t0, t1] including coplanar overlaps: triangle_meets_exact vs
        // do_intersect(Segment_3, Triangle_3) (closed), skipping a start point on the triangle.
        const double t0 = rng.integer(-2, 1) * 0.5, t1 = t0 + rng.integer(1, 4) * 0.5;
        const RayInput rs = make_ray(e, d, t0, t1);
        const K::Point_3 s0 = kp(e) + kv(d) * K::FT(t0), s1 = kp(e) + kv(d) * K::FT(t1);
        if (tri.has_on(s0)) continue;
        const bool cg = CGAL::do_intersect(K::Segment_3(s0, s1), tri);
        REQUIRE(triangle_meets_exact(rs, v0, v1, v2, f64) == cg);
        coplanar_meets += cg && a.edge_on;
    }
    CHECK(compared > 3000);
    CHECK(hits > 500);
    CHECK(edge_cases > 100);
    CHECK(coplanar_meets > 10);
}
