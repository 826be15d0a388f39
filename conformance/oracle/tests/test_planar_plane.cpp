// conformance/oracle/tests/test_planar_plane.cpp — solve_plane / solve_polygon on cases with
// closed-form answers, the normative edge rule on tilings, and the filter against the pure
// exact point_in_polygon_exact.
#include <catch2/catch.hpp>

#include "test_planar_util.hpp"

using namespace planar_test;
using rayproof::oracle::classify_plane;
using rayproof::oracle::classify_polygon;
using rayproof::oracle::dominant_axis;
using rayproof::oracle::point_in_polygon_exact;
using rayproof::oracle::PolygonAnswer;
using rayproof::oracle::solve_plane;
using rayproof::oracle::solve_polygon;

namespace {

using Poly = std::vector<Point3>;

// A polygon in z = 0 from 2D vertices.
Poly flat(const std::vector<std::array<double, 2>>& v)
{
    Poly p;
    for (const auto& q : v) p.push_back({q[0], q[1], 0});
    return p;
}

const PlaneInput z0 = make_plane({0, 0, 1}, 0);

// A ray through the point (x, y, 0) of z = 0 from above, exactly at t = 1, along a slanted
// direction (dyadic offsets keep e exact).
RayInput down_at(double x, double y)
{
    return make_ray({x - 0.25, y - 0.5, 1}, {0.25, 0.5, -1});
}

bool hits(const RayInput& r, const PlaneInput& p, const Poly& v, Faces f = Faces::both)
{
    return classify_polygon(r, p, v, f, f64) == PlanarVerdict::hit;
}

} // namespace

// ---- planes -----------------------------------------------------------------------------------

TEST_CASE("axis-aligned planes: exact t, faces, non-unit vectors", "[planar][plane]")
{
    // z = 2 seen from below (back face: n·d > 0) and from above (front face).
    const PlaneInput z2 = make_plane({0, 0, 1}, -2);
    auto a = solve_plane(make_ray({0, 0, 0}, {0, 0, 1}), z2, Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(2)));
    CHECK_FALSE(a.front_face);
    CHECK(solve_plane(make_ray({0, 0, 0}, {0, 0, 1}), z2, Faces::front, f64).verdict == PlanarVerdict::miss);
    a = solve_plane(make_ray({1, 2, 5}, {0, 0, -1}), z2, Faces::front, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(3)));
    CHECK(a.front_face);
    // Non-unit direction and normal: x = 1 written 3x - 3 = 0, direction (3, 1, 0): t = 1/3.
    a = solve_plane(make_ray({0, 0, 0}, {3, 1, 0}), make_plane({3, 0, 0}, -3), Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1, 3)));
    CHECK(a.t.is_rational());
    // y = -7 from y = 0 along -y/5: t = 35.
    a = solve_plane(make_ray({4, 0, 4}, {0, -0.2, 0}), make_plane({0, 1, 0}, 7), Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(7) / Gmpq(0.2))); // 0.2 as the double it is
    CHECK(a.front_face);
    CHECK(classify_plane(make_ray({4, 0, 4}, {0, -0.2, 0}), make_plane({0, 1, 0}, 7), Faces::front, f64) ==
          PlanarVerdict::hit);
}

TEST_CASE("parallel rays and rays in the plane never hit", "[planar][plane]")
{
    const PlaneInput z2 = make_plane({0, 0, 1}, -2);
    CHECK(solve_plane(make_ray({0, 0, 0}, {1, 0, 0}), z2, Faces::both, f64).verdict == PlanarVerdict::miss);
    CHECK(solve_plane(make_ray({0, 0, 2}, {1, 1, 0}), z2, Faces::both, f64).verdict == PlanarVerdict::miss);
    CHECK(solve_plane(make_ray({0, 0, 2}, {1, 1, -0.0}), z2, Faces::both, f64).verdict == PlanarVerdict::miss);
    // n·d = 0 exactly with cancelling products, and one ulp away from it.
    const PlaneInput tilted = make_plane({1, 1, 0}, -10);
    CHECK(solve_plane(make_ray({0, 0, 0}, {0.1, -0.1, 0}), tilted, Faces::both, f64).verdict == PlanarVerdict::miss);
    const auto a = solve_plane(make_ray({0, 0, 0}, {0.1, up(-0.1), 0}), tilted, Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit); // t = 10 / (0.1 - |up(-0.1)|) > 0, huge
    CHECK(is_exactly(a.t, Gmpq(10) / (Gmpq(0.1) + Gmpq(up(-0.1)))));
}

TEST_CASE("plane: t_min and t_max exactly at the hit", "[planar][plane]")
{
    const PlaneInput z2 = make_plane({0, 0, 1}, -2);
    const auto at = [&](double t_min, double t_max) {
        return classify_plane(make_ray({0, 0, 0}, {0, 0, 1}, t_min, t_max), z2, Faces::both, f64);
    };
    CHECK(at(0, 2) == PlanarVerdict::hit);
    CHECK(at(0, down(2)) == PlanarVerdict::miss);
    CHECK(at(2, 3) == PlanarVerdict::miss);
    CHECK(at(down(2), 3) == PlanarVerdict::hit);
    CHECK(at(-inf, inf) == PlanarVerdict::hit);
    CHECK(classify_plane(make_ray({0, 0, 0}, {0, 0, 1}, 0, std::nextafter(2.0f, 0.0f)), z2, Faces::both, f32) ==
          PlanarVerdict::miss);
    // Behind the origin.
    CHECK(classify_plane(make_ray({0, 0, 5}, {0, 0, 1}), z2, Faces::both, f64) == PlanarVerdict::miss);
    CHECK(classify_plane(make_ray({0, 0, 5}, {0, 0, 1}, -inf, 0), z2, Faces::both, f64) == PlanarVerdict::hit);
}

TEST_CASE("plane: every invalid-input rule", "[planar][plane]")
{
    const RayInput r0 = make_ray({0, 0, 0}, {0, 0, 1});
    const PlaneInput p0 = make_plane({0, 0, 1}, -2);
    for (int field = 0; field < 12; ++field) {
        for (double bad : {qnan, inf, -inf}) {
            RayInput r = r0;
            PlaneInput p = p0;
            double* slot[12] = {&r.origin[0], &r.origin[1], &r.origin[2], &r.direction[0], &r.direction[1],
                                &r.direction[2], &r.t_min, &r.t_max, &p.normal[0], &p.normal[1], &p.normal[2], &p.d};
            *slot[field] = bad;
            const bool allowed = (field == 6 && bad == -inf) || (field == 7 && bad == inf);
            const PlanarVerdict v = solve_plane(r, p, Faces::both, f64).verdict;
            if (allowed) CHECK(v == PlanarVerdict::hit);
            else CHECK(v == PlanarVerdict::invalid);
        }
    }
    CHECK(solve_plane(make_ray({0, 0, 0}, {0, -0.0, 0}), p0, Faces::both, f64).verdict == PlanarVerdict::invalid);
    CHECK(solve_plane(r0, make_plane({0, -0.0, 0}, 1), Faces::both, f64).verdict == PlanarVerdict::invalid);
    CHECK(solve_plane(make_ray({0, 0, 0}, {0, 0, 1}, 1, 1), p0, Faces::both, f64).verdict == PlanarVerdict::invalid);
    CHECK(solve_plane(make_ray({0, 0, 0}, {0, 0, 1}, 3, 1), p0, Faces::both, f64).verdict == PlanarVerdict::invalid);
    CHECK_THROWS_AS(solve_plane(make_ray({0, 0, 0.1}, {0, 0, 1}), p0, Faces::both, f32), std::invalid_argument);
    CHECK_THROWS_AS(solve_plane(r0, make_plane({0, 0, 1}, 0.1), Faces::both, f32), std::invalid_argument);
}

TEST_CASE("plane: float clamping of t_max = +inf", "[planar][plane]")
{
    // z = 2^100 along 2^-60: t = 2^160 > FLT_MAX; all values are floats.
    const RayInput r = make_ray({0, 0, 0}, {0, 0, 0x1p-60});
    const PlaneInput p = make_plane({0, 0, 1}, -0x1p100);
    CHECK(solve_plane(r, p, Faces::both, f32).verdict == PlanarVerdict::miss);
    const auto a = solve_plane(r, p, Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(0x1p100) / Gmpq(0x1p-60)));
    // Just below FLT_MAX: 2^127 is a float hit.
    CHECK(solve_plane(make_ray({0, 0, 0}, {0, 0, 0x1p-27}), p, Faces::both, f32).verdict == PlanarVerdict::hit);
    // t_min = -inf clamps to -FLT_MAX.
    const RayInput back = make_ray({0, 0, 0}, {0, 0, -0x1p-60}, -inf, 0); // t = -2^160
    CHECK(solve_plane(back, p, Faces::both, f32).verdict == PlanarVerdict::miss);
    CHECK(solve_plane(back, p, Faces::both, f64).verdict == PlanarVerdict::hit);
}

TEST_CASE("plane: exact under scaling by 2^±500 and into subnormal products", "[planar][plane]")
{
    const Point3 e = {1, 2, -3}, d = {0.5, 0.25, -1}, n = {3, -5, 7};
    const double c = 11;
    const auto base = solve_plane(make_ray(e, d, -inf), make_plane(n, c), Faces::both, f64);
    REQUIRE(base.verdict == PlanarVerdict::hit);
    // t = -(11 + 3 - 10 - 21)/(1.5 - 1.25 - 7) = 17/(-6.75) < 0: hence t_min = -inf.
    const Gmpq want = -(Gmpq(c) + Gmpq(3) - Gmpq(10) - Gmpq(21)) / (Gmpq(1.5) - Gmpq(1.25) - Gmpq(7));
    REQUIRE(compare(base.t, ExactRoot(want)) == 0);
    for (auto [s, r] : {std::pair{0x1p500, 1.0}, {0x1p-500, 1.0}, {0x1p500, 0x1p-500}, {0x1p-500, 0x1p-500},
                        {0x1p-530, 0x1p-530}, {0x1p500, 0x1p10}, {0x1p-1000, 0x1p20}}) {
        // Points scaled by s, the plane equation by r: n' = r n, d' = r s d; t is invariant.
        const auto a = solve_plane(make_ray(scaled(e, s), scaled(d, s), -inf), make_plane(scaled(n, r), c * s * r),
                                   Faces::both, f64);
        REQUIRE(a.verdict == PlanarVerdict::hit);
        CHECK(compare(a.t, base.t) == 0);
        CHECK(a.front_face == base.front_face);
    }
    // Direction scaled alone: t scales inversely.
    const auto a = solve_plane(make_ray(e, scaled(d, 0x1p-500), -inf), make_plane(n, c), Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, want * Gmpq(0x1p500)));
}

// ---- polygons ---------------------------------------------------------------------------------

TEST_CASE("unit square: interior, outside, and the half-open edge rule", "[planar][polygon]")
{
    const Poly sq = flat({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const auto a = solve_polygon(down_at(0.5, 0.25), z0, sq, Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1)));
    CHECK(a.front_face);
    CHECK(a.axis == 2);
    CHECK(a.point[0] == Gmpq(0.5));
    CHECK(a.point[1] == Gmpq(0.25));
    CHECK(a.point[2] == Gmpq(0));
    CHECK_FALSE(hits(down_at(1.5, 0.5), z0, sq));
    CHECK_FALSE(hits(down_at(0.5, -0.25), z0, sq));
    // Franklin's rule on this square: left and bottom edges (and vertex (0, 0)) are inside,
    // right and top edges (and the other vertices) outside.
    CHECK(hits(down_at(0, 0.5), z0, sq));
    CHECK(hits(down_at(0.5, 0), z0, sq));
    CHECK(hits(down_at(0, 0), z0, sq));
    CHECK_FALSE(hits(down_at(1, 0.5), z0, sq));
    CHECK_FALSE(hits(down_at(0.5, 1), z0, sq));
    CHECK_FALSE(hits(down_at(1, 0), z0, sq));
    CHECK_FALSE(hits(down_at(1, 1), z0, sq));
    CHECK_FALSE(hits(down_at(0, 1), z0, sq));
    // One ulp inside / outside the right edge.
    CHECK(hits(down_at(down(1), 0.5), z0, sq));
    CHECK_FALSE(hits(down_at(up(1), 0.5), z0, sq));
    // The same square clockwise and starting elsewhere: the same region and rule.
    const Poly cw = flat({{1, 1}, {1, 0}, {0, 0}, {0, 1}});
    for (double x : {0.0, 0.5, 1.0})
        for (double y : {0.0, 0.5, 1.0}) CHECK(hits(down_at(x, y), z0, cw) == hits(down_at(x, y), z0, sq));
    // Faces::front from below is a miss; fewer than 3 vertices is invalid.
    CHECK(classify_polygon(make_ray({0.5, 0.5, -1}, {0, 0, 1}), z0, sq, Faces::front, f64) == PlanarVerdict::miss);
    CHECK(classify_polygon(make_ray({0.5, 0.5, -1}, {0, 0, 1}), z0, sq, Faces::both, f64) == PlanarVerdict::hit);
    CHECK(classify_polygon(down_at(0.5, 0.5), z0, flat({{0, 0}, {1, 0}}), Faces::both, f64) == PlanarVerdict::invalid);
    Poly bad = sq;
    bad[2][2] = qnan;
    CHECK(classify_polygon(down_at(0.5, 0.5), z0, bad, Faces::both, f64) == PlanarVerdict::invalid);
    bad[2][2] = inf;
    CHECK(classify_polygon(down_at(0.5, 0.5), z0, bad, Faces::both, f64) == PlanarVerdict::invalid);
}

TEST_CASE("L-shape, star and a 144-vertex concave comb", "[planar][polygon]")
{
    const Poly L = flat({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    CHECK(hits(down_at(0.5, 0.5), z0, L));
    CHECK(hits(down_at(1.5, 0.5), z0, L));
    CHECK(hits(down_at(0.5, 1.5), z0, L));
    CHECK_FALSE(hits(down_at(1.5, 1.5), z0, L));
    CHECK_FALSE(hits(down_at(1.25, 1.25), z0, L));
    CHECK(hits(down_at(down(1), 1.5), z0, L));
    CHECK_FALSE(hits(down_at(1, 1.5), z0, L)); // inner right edge x = 1 (right edges are outside)
    CHECK_FALSE(hits(down_at(1.5, 1), z0, L)); // inner top edge y = 1

    // Five-pointed star (concave decagon) with dyadic vertices; the centre and the tips' insides
    // are in, the notches between tips out.
    const Poly star = flat({{0, 4},     {1, 1.25},  {4, 1.25},   {1.5, -0.5}, {2.5, -3.5},
                            {0, -1.5},  {-2.5, -3.5}, {-1.5, -0.5}, {-4, 1.25}, {-1, 1.25}});
    CHECK(hits(down_at(0, 0), z0, star));
    CHECK(hits(down_at(0, 3), z0, star));
    CHECK(hits(down_at(3, 1), z0, star));
    CHECK(hits(down_at(2, -2.5), z0, star));
    CHECK(hits(down_at(-2, -2.5), z0, star));
    CHECK_FALSE(hits(down_at(2, 2), z0, star));
    CHECK_FALSE(hits(down_at(0, -2.5), z0, star));
    CHECK_FALSE(hits(down_at(-2.5, 0), z0, star));
    CHECK_FALSE(hits(down_at(5, 0), z0, star));

    // Comb: base [0, 70] x [0, 1], 35 teeth [2i, 2i+1] x [1, 3], one collinear vertex on the base.
    std::vector<std::array<double, 2>> c2 = {{0, 0}, {35, 0}, {70, 0}, {70, 1}};
    for (int i = 34; i >= 0; --i) {
        c2.push_back({2.0 * i + 1, 1});
        c2.push_back({2.0 * i + 1, 3});
        c2.push_back({2.0 * i, 3});
        c2.push_back({2.0 * i, 1});
    }
    REQUIRE(c2.size() == 144);
    const Poly comb = flat(c2);
    for (int i = 0; i < 35; ++i) {
        CHECK(hits(down_at(2.0 * i + 0.5, 2), z0, comb));      // in a tooth
        CHECK_FALSE(hits(down_at(2.0 * i + 1.5, 2), z0, comb)); // in a gap
        CHECK(hits(down_at(2.0 * i + 1.5, 0.5), z0, comb));     // in the base
        CHECK_FALSE(hits(down_at(2.0 * i + 0.5, 3.5), z0, comb));
        CHECK(hits(down_at(2.0 * i, 2), z0, comb));             // a tooth's left edge: inside
        CHECK_FALSE(hits(down_at(2.0 * i + 1, 2), z0, comb));   // its right edge: outside
    }
    CHECK_FALSE(hits(down_at(70, 0.5), z0, comb));
    CHECK(hits(down_at(35, 0), z0, comb)); // on the bottom edge at the collinear vertex
}

TEST_CASE("tilings: every shared edge and vertex point hits exactly one polygon", "[planar][polygon]")
{
    // A 6 x 6 grid with dyadically perturbed interior vertices, each cell split into either a
    // quad, two triangles (either diagonal) or a triangle fan, in random orientations.
    Rng rng(seed(31));
    const int n = 6;
    std::array<double, 2> v[n + 1][n + 1];
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const bool border = i == 0 || j == 0 || i == n || j == n;
            v[i][j] = {i + (border ? 0 : rng.integer(-3, 3) * 0.0625), j + (border ? 0 : rng.integer(-3, 3) * 0.0625)};
        }
    std::vector<Poly> tiles;
    auto add = [&](std::vector<std::array<double, 2>> p) {
        if (rng.integer(0, 1)) std::reverse(p.begin(), p.end());
        std::rotate(p.begin(), p.begin() + rng.integer(0, int(p.size()) - 1), p.end());
        tiles.push_back(flat(p));
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const auto a = v[i][j], b = v[i + 1][j], c = v[i + 1][j + 1], d = v[i][j + 1];
            switch (rng.integer(0, 2)) {
            case 0: add({a, b, c, d}); break;
            case 1: add({a, b, c}); add({a, c, d}); break;
            default: add({a, b, d}); add({b, c, d}); break;
            }
        }
    // Query points: every vertex, every edge midpoint (exact dyadics), random interior points.
    std::vector<std::array<double, 2>> pts;
    for (const Poly& t : tiles)
        for (std::size_t k = 0; k < t.size(); ++k) {
            const Point3& p = t[k];
            const Point3& q = t[(k + 1) % t.size()];
            pts.push_back({p[0], p[1]});
            pts.push_back({0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])});
            pts.push_back({0.75 * p[0] + 0.25 * q[0], 0.75 * p[1] + 0.25 * q[1]});
        }
    for (int k = 0; k < 200; ++k) pts.push_back({rng.uniform(0, n), rng.uniform(0, n)});
    int checked = 0;
    for (const auto& q : pts) {
        if (q[0] <= 0 || q[1] <= 0 || q[0] >= n || q[1] >= n) continue; // the tiling's own boundary
        int count = 0;
        for (const Poly& t : tiles) {
            const RayInput r = make_ray({q[0], q[1], 1}, {0, 0, -1}); // exactly through (q, 0)
            const bool h = hits(r, z0, t);
            count += h;
            // The filtered path agrees with the pure exact test on the exact hit point.
            CHECK(h == point_in_polygon_exact(std::array<Gmpq, 3>{Gmpq(q[0]), Gmpq(q[1]), Gmpq(0)}, z0.normal, t));
        }
        CHECK(count == 1);
        ++checked;
    }
    CHECK(checked > 500);
}

TEST_CASE("polygon: each dominant axis, ties, and off-plane vertices", "[planar][polygon]")
{
    const double n0[3] = {1, 1, 0}, n1[3] = {1, -2, 0.5}, n2[3] = {-1, 1, -1}, n3[3] = {0, -3, 3};
    CHECK(dominant_axis(n0) == 0);
    CHECK(dominant_axis(n1) == 1);
    CHECK(dominant_axis(n2) == 0);
    CHECK(dominant_axis(n3) == 1);
    // The square [0,1]^2 in the plane x = 3 (axis 0: (y, z)), y = 3 (axis 1: (x, z)), z = 3.
    for (int k = 0; k < 3; ++k) {
        Point3 nrm = {0, 0, 0};
        nrm[k] = -2; // -2 p_k + 6 = 0
        const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
        Poly sq;
        for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) {
            Point3 p = {0, 0, 0};
            p[k] = 3;
            p[ix] = x;
            p[iy] = y;
            sq.push_back(p);
        }
        auto ray_to = [&](double x, double y) {
            Point3 e = {0, 0, 0}, d = {0, 0, 0};
            e[k] = 1;
            e[ix] = x - 0.5;
            e[iy] = y + 0.25;
            d[k] = 2;
            d[ix] = 0.5;
            d[iy] = -0.25;
            return make_ray(e, d); // at t = 1 exactly on (x, y) in the plane p_k = 3
        };
        const PlaneInput pl = make_plane(nrm, 6);
        const auto a = solve_polygon(ray_to(0.5, 0.5), pl, sq, Faces::both, f64);
        REQUIRE(a.verdict == PlanarVerdict::hit);
        CHECK(a.axis == k);
        CHECK(is_exactly(a.t, Gmpq(1)));
        CHECK(a.front_face); // n·d = -4 < 0
        CHECK(hits(ray_to(0, 0.5), pl, sq));
        CHECK_FALSE(hits(ray_to(1, 0.5), pl, sq));
        CHECK(hits(ray_to(0.5, 0), pl, sq));
        CHECK_FALSE(hits(ray_to(0.5, 1), pl, sq));
        // Vertices off the plane along the dropped axis change nothing (only their projection counts).
        Poly off = sq;
        for (std::size_t i = 0; i < off.size(); ++i) off[i][k] = 3 + double(i) * 0.375;
        CHECK(hits(ray_to(0.5, 0.5), pl, off));
        CHECK(hits(ray_to(0, 0.5), pl, off));
        CHECK_FALSE(hits(ray_to(1, 0.5), pl, off));
    }
    // A tilted plane x + y = 2 (tie: axis 0, project to (y, z)); the polygon's (y, z) square
    // [0,1]^2 at the point y = 0.5, z = 0.5 -> x = 1.5.
    const PlaneInput tilt = make_plane({1, 1, 0}, -2);
    const Poly tq = {{2, 0, 0}, {1, 1, 0}, {1, 1, 1}, {2, 0, 1}};
    const auto a = solve_polygon(make_ray({0, 0.5, 0.5}, {1, 0, 0}), tilt, tq, Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(a.axis == 0);
    CHECK(is_exactly(a.t, Gmpq(1.5)));
    CHECK_FALSE(hits(make_ray({0, 1.5, 0.5}, {1, 0, 0}), tilt, tq));
}

TEST_CASE("polygon: extreme magnitudes stay exact", "[planar][polygon]")
{
    const Poly L = flat({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    for (double s : {0x1p500, 0x1p-500, 0x1p-1000}) {
        Poly Ls;
        for (const Point3& p : L) Ls.push_back(scaled(p, s));
        for (auto [x, y] : {std::pair{0.5, 0.5}, {1.0, 1.5}, {down(1.0), 1.5}, {0.0, 0.0}, {1.5, 1.0}, {1.5, down(1.0)}}) {
            const RayInput r = down_at(x, y);
            const RayInput rs = make_ray(scaled({r.origin[0], r.origin[1], r.origin[2]}, s),
                                         scaled({r.direction[0], r.direction[1], r.direction[2]}, s));
            const PolygonAnswer a = solve_polygon(r, z0, L, Faces::both, f64);
            const PolygonAnswer b = solve_polygon(rs, z0, Ls, Faces::both, f64);
            REQUIRE(a.verdict == b.verdict);
            if (a.verdict == PlanarVerdict::hit) {
                CHECK(compare(a.t, b.t) == 0);
                CHECK(b.point[0] == a.point[0] * Gmpq(s));
            }
        }
    }
}

TEST_CASE("polygon: filtered classification equals the exact test on random near-edge points",
          "[planar][polygon]")
{
    Rng rng(seed(41));
    const Poly star = flat({{0, 4},     {1, 1.25},  {4, 1.25},   {1.5, -0.5}, {2.5, -3.5},
                            {0, -1.5},  {-2.5, -3.5}, {-1.5, -0.5}, {-4, 1.25}, {-1, 1.25}});
    const PlaneInput pl = make_plane({0.125, -0.0625, 1}, 0.5); // tilted: the hit point is computed
    int hitsn = 0;
    for (int k = 0; k < 3000; ++k) {
        // Random origins and directions aimed near a vertex or edge (a few ulps off).
        const Point3& a = star[std::size_t(rng.integer(0, 9))];
        const Point3& b = star[std::size_t(rng.integer(0, 9))];
        const double w = rng.uniform();
        Point3 target = {a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), 0};
        target[2] = -(pl.d + pl.normal[0] * target[0] + pl.normal[1] * target[1]);
        const Point3 e = rng.in_box(-8, 8);
        const RayInput r = make_ray(e, {target[0] - e[0], target[1] - e[1], target[2] - e[2]}, -inf, inf);
        const PolygonAnswer ans = solve_polygon(r, pl, star, Faces::both, f64);
        const auto pv = rayproof::oracle::solve_plane(r, pl, Faces::both, f64);
        if (pv.verdict != PlanarVerdict::hit) {
            CHECK(ans.verdict == PlanarVerdict::miss);
            continue;
        }
        const auto p = point_at(r, pv.t.rational_part());
        const bool in = point_in_polygon_exact(p, pl.normal, star);
        REQUIRE((ans.verdict == PlanarVerdict::hit) == in);
        CHECK(classify_polygon(r, pl, star, Faces::both, f64) == ans.verdict);
        if (in) {
            ++hitsn;
            CHECK(compare(ans.t, pv.t) == 0);
            for (int i = 0; i < 3; ++i) CHECK(ans.point[i] == p[i]);
        }
    }
    CHECK(hitsn > 300);
}

TEST_CASE("ULP errors and within() on rational t", "[planar][plane]")
{
    // t = 1/3 exactly: both correctly rounded candidates are 1/3 ULP away.
    const auto a = solve_plane(make_ray({0, 0, 0}, {3, 0, 0}), make_plane({1, 0, 0}, -1), Faces::both, f64);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    REQUIRE(is_exactly(a.t, Gmpq(1, 3)));
    const double d = rayproof::oracle::to_double(a.t);
    const float f = rayproof::oracle::to_float(a.t);
    CHECK(d == 1.0 / 3.0);
    CHECK(rayproof::oracle::ulp_error(a.t, d, f64) == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(rayproof::oracle::ulp_error(a.t, double(f), f32) == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(rayproof::oracle::ulp_error(a.t, up(d), f64) == Approx(2.0 / 3.0).epsilon(1e-15));
    // |d - 1/3| = 2^-54 / 3: within 2^-55, not within 2^-56.
    CHECK(rayproof::oracle::within(a.t, d, 0x1p-55));
    CHECK_FALSE(rayproof::oracle::within(a.t, d, 0x1p-56));
    CHECK(rayproof::oracle::within(a.t, up(d), 0x1p-54)); // up(d) - 1/3 = 2^-54 · 2/3
    CHECK_FALSE(rayproof::oracle::within(a.t, up(d), 0x1p-55));
    // A float32 polygon case: float values, clamped t.
    const std::vector<Point3> sq = {{-1, -1, 0x1p100}, {1, -1, 0x1p100}, {1, 1, 0x1p100}, {-1, 1, 0x1p100}};
    const RayInput r = make_ray({0, 0, 0}, {0, 0, 0x1p-60});
    CHECK(classify_polygon(r, make_plane({0, 0, 1}, -0x1p100), sq, Faces::both, f32) == PlanarVerdict::miss);
    CHECK(classify_polygon(r, make_plane({0, 0, 1}, -0x1p100), sq, Faces::both, f64) == PlanarVerdict::hit);
}
