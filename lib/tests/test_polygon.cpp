// lib/tests/test_polygon.cpp — ray–polygon methods: Newell planes, convex and concave polygons
// (square, L, star, 144-vertex comb) in every dominant-axis projection, orientation independence,
// degenerate polygons, the half-open edge rule on shared edges and vertices, and the closed
// edge option (Edges::closed).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "test_planar_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_test;
namespace gm = rayproof::polygon_method;

namespace {

// Both methods' answers for a ray whose exact outcome is `hit` (points well away from edges:
// the projected method must agree too); checks occluded == intersect and the certified t.
template <class T>
void expect_outcome(const Ray<T>& r, const Polygon<T>& poly, bool hit, bool check_projected = true)
{
    INFO(describe(r) << " plane " << describe(poly.plane));
    REQUIRE(reference_polygon_hit(r, poly) == hit);
    const auto c = rayproof::intersect(r, poly, gm::certified);
    CHECK(c.has_value() == hit);
    CHECK(rayproof::occluded(r, poly, gm::certified) == c.has_value());
    if (c) {
        CHECK(encloses_plane_t(r, poly.plane, c->t, c->t_error));
        CHECK(exact_dot_sign(c->normal, r.direction) < 0);
        CHECK(c->primitive == rayproof::no_primitive);
    }
    const auto p = rayproof::intersect(r, poly, gm::projected);
    CHECK(rayproof::occluded(r, poly, gm::projected) == p.has_value());
    if (check_projected) CHECK(p.has_value() == hit);
}

template <class T>
Polygon<T> in_plane(const std::vector<P2>& pts, int k, double c, double alpha = 0, double beta = 0)
{
    return rayproof::make_polygon(embed<T>(pts, k, c, alpha, beta));
}

// A ray from `dist` away along -dir (rounded to T) toward the 3D point of polygon `poly` whose
// projection is (x, y) — the k coordinate from the exact plane equation, in double.
template <class T>
Ray<T> aimed(const Polygon<T>& poly, double x, double y, const Vec3<double>& dir, double dist)
{
    const int k = dominant_axis(poly.plane.normal);
    const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
    const Vec3<double> n = widen<double>(poly.plane.normal);
    Vec3<double> p(0);
    p[ix] = x;
    p[iy] = y;
    p[k] = -(double(poly.plane.d) + n[ix] * x + n[iy] * y) / n[k];
    const Vec3<double> e = p - dist * dir;
    return ray(Vec3<T>(e), Vec3<T>(dir));
}

} // namespace

TEMPLATE_TEST_CASE("polygon: Newell plane", "[polygon]", float, double)
{
    using T = TestType;
    // Counter-clockwise seen from +z: normal +z; clockwise: -z; the plane passes through the vertices.
    const auto ccw = rayproof::make_polygon(embed<T>(square2(0, 0, 2, 1), 2, 3));
    CHECK(ccw.plane.normal == v3<T>(0, 0, 1));
    CHECK(ccw.plane.d == T(-3));
    auto pts = square2(0, 0, 2, 1);
    std::reverse(pts.begin(), pts.end());
    const auto cw = rayproof::make_polygon(embed<T>(pts, 2, 3));
    CHECK(cw.plane.normal == v3<T>(0, 0, -1));
    CHECK(cw.plane.d == T(3));
    // Tilted: unit normal within a few ULP of the exact (-alpha, -beta, 1)/|.|; vertices on the plane.
    const auto tilt = rayproof::make_polygon(embed<T>(star2(), 2, 1.5, 0.25, -0.5));
    const Vec3<double> expect = glm::normalize(Vec3<double>(-0.25, 0.5, 1));
    for (int i = 0; i < 3; ++i)
        CHECK(std::abs(double(tilt.plane.normal[i]) - expect[i]) < 8 * double(std::numeric_limits<T>::epsilon()));
    for (const auto& v : tilt.vertices)
        CHECK(std::abs(glm::dot(widen<double>(tilt.plane.normal), widen<double>(v)) + double(tilt.plane.d)) <
              64 * double(std::numeric_limits<T>::epsilon()));
    // Huge and tiny coordinates: still a unit normal (the scaling keeps products finite).
    const double big = std::is_same_v<T, float> ? 1e37 : 1e300, tiny = std::is_same_v<T, float> ? 1e-37 : 1e-300;
    for (double s : {big, tiny}) {
        std::vector<Vec3<T>> v;
        for (const P2& p : square2(0, 0, 1, 1)) v.push_back(Vec3<T>(T(p.first * s), T(p.second * s), T(0)));
        const auto poly = rayproof::make_polygon(v);
        CHECK(poly.plane.normal == v3<T>(0, 0, 1));
        CHECK(poly.plane.d == T(0));
    }
}

TEMPLATE_TEST_CASE("polygon: degenerate polygons never hit", "[polygon][invalid]", float, double)
{
    using T = TestType;
    const auto r = ray(v3<T>(0.25, 0.25, -1), v3<T>(0, 0, 1));
    const Plane<T> z0{v3<T>(0, 0, 1), T(0)};
    auto miss = [&](const Polygon<T>& p) {
        CHECK_FALSE(rayproof::intersect(r, p, gm::certified).has_value());
        CHECK_FALSE(rayproof::occluded(r, p, gm::certified));
        CHECK_FALSE(rayproof::intersect(r, p, gm::projected).has_value());
        CHECK_FALSE(rayproof::occluded(r, p, gm::projected));
    };
    miss(Polygon<T>{z0, {}});
    miss(Polygon<T>{z0, {v3<T>(0, 0, 0)}});
    miss(Polygon<T>{z0, {v3<T>(0, 0, 0), v3<T>(1, 0, 0)}});
    const std::vector<Vec3<T>> sq = embed<T>(square2(0, 0, 1, 1), 2, 0);
    miss(Polygon<T>{Plane<T>{v3<T>(0, 0, 0), T(0)}, sq}); // zero normal
    // make_polygon of fewer than 3 vertices, of coincident and of collinear vertices.
    miss(rayproof::make_polygon(std::vector<Vec3<T>>{v3<T>(0, 0, 0), v3<T>(1, 0, 0)}));
    miss(rayproof::make_polygon(std::vector<Vec3<T>>{v3<T>(1, 1, 1), v3<T>(1, 1, 1), v3<T>(1, 1, 1)}));
    CHECK_FALSE(
        is_valid(rayproof::make_polygon(std::vector<Vec3<T>>{v3<T>(0, 0, 0), v3<T>(1, 1, 1), v3<T>(2, 2, 2)}).plane));
    // Collinear in projection but with a valid plane: zero area, never hit (ray along the line).
    const Polygon<T> flat{z0, {v3<T>(0, 0, 0), v3<T>(0.5, 0.5, 0), v3<T>(1, 1, 0)}};
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const auto rr = ray(v3<T>(s, s, -1), v3<T>(0, 0, 1));
        CHECK_FALSE(rayproof::occluded(rr, flat, gm::certified));
        CHECK_FALSE(reference_inside(rr, flat));
    }
    // Non-finite vertex coordinates.
    for (T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
        Polygon<T> p{z0, sq};
        p.vertices[2].z = bad; // even off the projection: the polygon is invalid
        miss(p);
        p.vertices[2].z = T(0);
        p.vertices[1].x = bad;
        miss(p);
    }
}

TEMPLATE_TEST_CASE("polygon: convex and concave in every projection", "[polygon]", float, double)
{
    using T = TestType;
    struct Probe {
        double x, y;
        bool inside;
    };
    const std::vector<std::pair<std::vector<P2>, std::vector<Probe>>> shapes = {
        {square2(0, 0, 2, 1),
         {{1, 0.5, true}, {1.9, 0.9, true}, {2.1, 0.5, false}, {1, -0.1, false}, {-1, 0.5, false}}},
        {ell2(),
         {{0.5, 0.5, true}, {3.5, 0.5, true}, {0.5, 3.5, true}, {2, 2, false}, {3.5, 3.5, false}, {1.5, 1.5, false}}},
        {star2(), {{0, 0, true}, {0, 3.5, true}, {0, -2, false}, {3, 3, false}, {2.5, 0.5, true}}},
        {comb2(36),
         {{0.5, 3, true},
          {1.5, 3, false},
          {70.5, 4.9, true},
          {69.5, 4.9, false},
          {35, 0.5, true},
          {71.5, 3, false},
          {-0.5, 0.5, false}}},
    };
    REQUIRE(comb2(36).size() == 144);
    for (int k = 0; k < 3; ++k) {
        for (const auto& tilt : {std::pair<double, double>{0, 0}, {0.375, -0.25}}) {
            for (const auto& [pts, probes] : shapes) {
                const Polygon<T> poly = in_plane<T>(pts, k, 2, tilt.first, tilt.second);
                REQUIRE(dominant_axis(poly.plane.normal) == k);
                for (const Probe& pr : probes) {
                    // Along the dominant axis (both ways), and oblique.
                    for (const Vec3<double> &dir :
                         {Vec3<double>(axis<double>(k, 1)), Vec3<double>(axis<double>(k, -1)),
                          glm::normalize(Vec3<double>(0.3, -0.2, 0.1) + Vec3<double>(axis<double>(k, 1)))}) {
                        INFO("k " << k << " probe " << pr.x << "," << pr.y << " n=" << pts.size());
                        expect_outcome(aimed(poly, pr.x, pr.y, dir, 10), poly, pr.inside);
                    }
                }
            }
        }
    }
}

TEMPLATE_TEST_CASE("polygon: exact t and front-face option", "[polygon]", float, double)
{
    using T = TestType;
    const Polygon<T> poly = in_plane<T>(ell2(), 2, 3); // z = 3, normal +z
    const auto down = ray(v3<T>(0.5, 0.5, 7), v3<T>(0, 0, -2));
    const auto up = ray(v3<T>(0.5, 0.5, -1), v3<T>(0, 0, 0.5));
    for (const auto& [r, t] : {std::pair<Ray<T>, T>{down, T(2)}, {up, T(8)}}) {
        const auto c = rayproof::intersect(r, poly, gm::certified);
        const auto p = rayproof::intersect(r, poly, gm::projected);
        REQUIRE(c);
        REQUIRE(p);
        CHECK_THAT(c->t, WithinULP(t, 0));
        CHECK_THAT(p->t, WithinULP(t, 0));
        CHECK(c->t_error <= std::ldexp(double(t), -45));
        CHECK(std::isinf(p->t_error));
        CHECK(c->normal == (r.direction.z < 0 ? v3<T>(0, 0, 1) : v3<T>(0, 0, -1)));
        CHECK(p->normal == c->normal);
    }
    CHECK(rayproof::occluded(down, poly, gm::Certified{Faces::front}));
    CHECK_FALSE(rayproof::occluded(up, poly, gm::Certified{Faces::front}));
    CHECK(rayproof::occluded(down, poly, gm::Projected{Faces::front}));
    CHECK_FALSE(rayproof::occluded(up, poly, gm::Projected{Faces::front}));
    CHECK_FALSE(rayproof::intersect(up, poly, gm::Certified{Faces::front}).has_value());
}

TEMPLATE_TEST_CASE("polygon: orientation independence", "[polygon]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 201);
    for (int k = 0; k < 3; ++k) {
        const Polygon<T> poly = in_plane<T>(star2(), k, 1, 0.125, 0.25);
        Polygon<T> rev = poly;
        std::reverse(rev.vertices.begin(), rev.vertices.end());
        Polygon<T> neg = poly;
        neg.plane = Plane<T>{-poly.plane.normal, -poly.plane.d};
        Polygon<T> rot = poly;
        std::rotate(rot.vertices.begin(), rot.vertices.begin() + 3, rot.vertices.end());
        for (int i = 0; i < 300; ++i) {
            const auto r = aimed(poly, rng.uniform(-4.5, 4.5), rng.uniform(-4.5, 4.5), rng.unit_vector(), 5);
            const auto h = rayproof::intersect(r, poly, gm::certified);
            for (const Polygon<T>* other : {&rev, &neg, &rot}) {
                const auto g = rayproof::intersect(r, *other, gm::certified);
                REQUIRE(g.has_value() == h.has_value());
                if (h) {
                    CHECK(g->t == h->t);
                    CHECK(g->normal == h->normal); // faces the origin either way
                }
            }
        }
    }
}

TEMPLATE_TEST_CASE("polygon: shared edges and vertices are hit exactly once", "[polygon][edge-rule]", float, double)
{
    using T = TestType;
    // A 2x2 grid of unit squares and a fan of 6 triangles around (0, 0), sharing one plane.
    std::vector<std::vector<P2>> grid;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) grid.push_back(square2(i, j, i + 1, j + 1));
    std::vector<P2> rim;
    for (int i = 0; i < 6; ++i) {
        const double a = 0.1 + i * 3.14159265358979323846 / 3;
        // Multiples of 2^-10: every probe, direction and origin below is then exact in T.
        rim.push_back({std::round(3 * std::cos(a) * 1024) / 1024, std::round(3 * std::sin(a) * 1024) / 1024});
    }
    std::vector<std::vector<P2>> fan;
    for (int i = 0; i < 6; ++i) {
        std::vector<P2> tri{{0, 0}, rim[i], rim[(i + 1) % 6]};
        if (i % 2) std::reverse(tri.begin(), tri.end()); // mixed orientations
        fan.push_back(tri);
    }
    // Probe points: grid lattice with step 1/4 strictly inside [0, 2]^2; the fan centre and points
    // lambda·rim[i] (exact: dyadic lambda) on its internal edges.
    std::vector<P2> grid_probes, fan_probes{{0, 0}};
    for (int i = 1; i < 8; ++i)
        for (int j = 1; j < 8; ++j) grid_probes.push_back({i / 4.0, j / 4.0});
    for (const P2& v : rim)
        for (double l : {0.25, 0.5, 0.75}) fan_probes.push_back({l * v.first, l * v.second});

    auto run = [&](const std::vector<std::vector<P2>>& tiles, const std::vector<P2>& probes) {
        for (int k = 0; k < 3; ++k) {
            // (a) the axis-aligned plane x_k = 1 with oblique rays hitting at exactly t = 1;
            // (b) a tilted shared plane with rays along the dominant axis (projection exact).
            for (int variant = 0; variant < 2; ++variant) {
                Plane<T> pl{axis<T>(k, 1), T(-1)};
                if (variant == 1) {
                    pl.normal = axis<T>(k, 1);
                    pl.normal[k == 0 ? 1 : 0] = T(0.375);
                    pl.normal[k == 2 ? 1 : 2] = T(-0.625);
                    pl.d = T(0.8125);
                }
                std::vector<Polygon<T>> polys;
                for (const auto& t : tiles) polys.push_back(Polygon<T>{pl, embed<T>(t, k, 1, 0.5, 0.25)});
                for (const P2& q : probes) {
                    for (int di = 0; di < 4; ++di) {
                        Ray<T> r;
                        if (variant == 0) {
                            const double dx = std::vector<double>{0, 0.5, -0.25, 1.5}[di];
                            const double dy = std::vector<double>{0, -0.75, 0.125, 0.5}[di];
                            const double dk = di % 2 ? 1 : -1;
                            const Vec3<T> d = point3<T>(k, dx, dy, dk);
                            const Vec3<T> target = point3<T>(k, q.first, q.second, 1);
                            r = ray(target - d, d); // exact: dyadic values
                        } else {
                            const double s = di % 2 ? 1 : -1;
                            r = ray(point3<T>(k, q.first, q.second, -10 * s), axis<T>(k, s * (di + 1)));
                        }
                        int certified_hits = 0, closed_hits = 0;
                        const gm::Certified closed{Faces::both, Edges::closed};
                        for (const Polygon<T>& p : polys) {
                            const bool ref = reference_polygon_hit(r, p);
                            const bool c = rayproof::occluded(r, p, gm::certified);
                            CHECK(c == ref);
                            CHECK(rayproof::intersect(r, p, gm::certified).has_value() == c);
                            certified_hits += c;
                            // Closed edges: every tile containing the point, the half-open one among them.
                            const bool ref_closed = reference_polygon_hit(r, p, Faces::both, Edges::closed);
                            const bool cc = rayproof::occluded(r, p, closed);
                            CHECK(cc == ref_closed);
                            CHECK(rayproof::intersect(r, p, closed).has_value() == cc);
                            CHECK((!c || cc));
                            closed_hits += cc;
                        }
                        INFO("k " << k << " variant " << variant << " probe " << q.first << "," << q.second << " "
                                  << describe(r));
                        CHECK(certified_hits == 1);
                        CHECK(closed_hits >= 1);
                    }
                }
            }
        }
    };
    run(grid, grid_probes);
    run(fan, fan_probes);
}

TEMPLATE_TEST_CASE("polygon: certified equals the exact reference near edges and vertices", "[polygon][random]",
                   float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 202);
    const std::vector<std::vector<P2>> shapes = {square2(-1, -1, 2, 1), ell2(), star2(), comb2(36)};
    long hits = 0, cases = 0, projected_wrong = 0;
    for (int round = 0; round < 6; ++round) {
        for (int k = 0; k < 3; ++k) {
            for (const auto& pts : shapes) {
                const double scale = std::pow(10.0, rng.uniform(-3, 4));
                std::vector<P2> scaled;
                for (const P2& p : pts) scaled.push_back({p.first * scale, p.second * scale});
                const Polygon<T> poly = in_plane<T>(scaled, k, rng.uniform(-2, 2) * scale, rng.uniform(-0.7, 0.7),
                                                    rng.uniform(-0.7, 0.7));
                const std::size_t n = poly.vertices.size();
                const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
                for (int i = 0; i < 120; ++i) {
                    // A point on an edge or at a vertex of the rounded polygon, nudged by 0 to ~1e-6
                    // of the scale (often 0: exactly on the boundary before rounding the ray).
                    const std::size_t a = rng.below(n), b = (a + 1) % n;
                    const double l = rng.coin() ? 0.0 : rng.uniform();
                    double x = double(poly.vertices[a][ix]) +
                               l * (double(poly.vertices[b][ix]) - double(poly.vertices[a][ix]));
                    double y = double(poly.vertices[a][iy]) +
                               l * (double(poly.vertices[b][iy]) - double(poly.vertices[a][iy]));
                    if (rng.coin()) {
                        x += scale * std::pow(10.0, rng.uniform(-12, -6)) * (rng.coin() ? 1 : -1);
                        y += scale * std::pow(10.0, rng.uniform(-12, -6)) * (rng.coin() ? 1 : -1);
                    }
                    Ray<T> r = aimed(poly, x, y, rng.unit_vector(), scale * std::pow(10.0, rng.uniform(-2, 2)));
                    if (rng.below(4) == 0) r.direction *= T(std::pow(2.0, rng.integer(-20, 20)));
                    if (r.direction == Vec3<T>(0, 0, 0)) continue;
                    const Faces faces = rng.coin() ? Faces::both : Faces::front;
                    const bool ref = reference_polygon_hit(r, poly, faces);
                    const auto h = rayproof::intersect(r, poly, gm::Certified{faces});
                    INFO(describe(r) << " k " << k << " n " << n);
                    REQUIRE(h.has_value() == ref);
                    CHECK(rayproof::occluded(r, poly, gm::Certified{faces}) == ref);
                    const bool proj = rayproof::occluded(r, poly, gm::Projected{faces});
                    CHECK(rayproof::intersect(r, poly, gm::Projected{faces}).has_value() == proj);
                    projected_wrong += proj != ref;
                    ++cases;
                    if (h) {
                        ++hits;
                        CHECK(encloses_plane_t(r, poly.plane, h->t, h->t_error));
                        CHECK(h->t_error <= std::ldexp(std::abs(h->t), -45) +
                                                std::ldexp(std::abs(h->t), -std::numeric_limits<T>::digits) +
                                                std::numeric_limits<T>::denorm_min());
                    }
                }
            }
        }
    }
    INFO("projected method (no claim) misclassified " << projected_wrong << " of " << cases << " near-edge cases");
    CHECK(hits > cases / 5);
}

TEMPLATE_TEST_CASE("polygon: closed edges contain edges and vertices", "[polygon][edge-rule]", float, double)
{
    using T = TestType;
    // The unit square in each projection, on an axis plane (oblique rays, t = 1 exactly) and on a
    // tilted plane (rays along the dominant axis): every value below is exact in T, so the
    // projected method computes the hit point exactly and must agree with the exact answer too.
    const gm::Certified c_closed{Faces::both, Edges::closed}, c_half{Faces::both, Edges::half_open};
    const gm::Projected p_closed{Faces::both, Edges::closed};
    struct Probe {
        double x, y;
        bool half_open, closed;
    };
    const Probe probes[] = {
        {0.5, 0.5, true, true},   {0.25, 0.75, true, true},  // interior
        {0, 0.5, true, true},     {0.5, 0, true, true},       // left, bottom edges
        {1, 0.5, false, true},    {0.5, 1, false, true},      // right, top edges
        {0, 0, true, true},       {1, 0, false, true},        // vertices
        {1, 1, false, true},      {0, 1, false, true},
        {1.5, 0.5, false, false}, {0.5, -0.25, false, false}, // outside
        {1, 1.25, false, false},  {-0.125, 0, false, false},  // on an edge's line, beyond its extent
        {1.25, 1.25, false, false},
    };
    const T u = std::numeric_limits<T>::epsilon();
    for (int k = 0; k < 3; ++k) {
        for (int variant = 0; variant < 2; ++variant) {
            Plane<T> pl{axis<T>(k, 1), T(-1)};
            if (variant == 1) {
                pl.normal[k == 0 ? 1 : 0] = T(0.375);
                pl.normal[k == 2 ? 1 : 2] = T(-0.625);
                pl.d = T(0.8125);
            }
            const Polygon<T> sq{pl, embed<T>(square2(0, 0, 1, 1), k, 1)};
            REQUIRE(dominant_axis(sq.plane.normal) == k);
            auto probe_ray = [&](double x, double y) {
                if (variant == 0) {
                    const Vec3<T> d = point3<T>(k, 0.25, -0.5, -1);
                    return ray(point3<T>(k, x, y, 1) - d, d);
                }
                return ray(point3<T>(k, x, y, 10), axis<T>(k, -2));
            };
            for (const Probe& pr : probes) {
                const auto r = probe_ray(pr.x, pr.y);
                INFO("k " << k << " variant " << variant << " probe " << pr.x << "," << pr.y);
                REQUIRE(reference_polygon_hit(r, sq, Faces::both, Edges::closed) == pr.closed);
                REQUIRE(reference_polygon_hit(r, sq) == pr.half_open);
                CHECK(rayproof::occluded(r, sq, c_half) == pr.half_open);
                CHECK(rayproof::occluded(r, sq) == pr.half_open); // the default is half-open
                const auto h = rayproof::intersect(r, sq, c_closed);
                CHECK(h.has_value() == pr.closed);
                CHECK(rayproof::occluded(r, sq, c_closed) == pr.closed);
                if (h) {
                    CHECK(encloses_plane_t(r, sq.plane, h->t, h->t_error));
                    if (variant == 0) CHECK(h->t == T(1));
                }
                CHECK(rayproof::occluded(r, sq, p_closed) == pr.closed);
                CHECK(rayproof::intersect(r, sq, p_closed).has_value() == pr.closed);
                CHECK(rayproof::occluded(r, sq, gm::Certified{Faces::front, Edges::closed}) ==
                      (pr.closed && exact_dot_sign(sq.plane.normal, r.direction) < 0));
            }
            // One ulp outside the right and top edges and beyond the corner (1, 1): outside.
            for (const auto& [x, y] : {P2{1 + 2 * double(u), 0.5}, P2{0.5, 1 + 2 * double(u)}, P2{1 + 2 * double(u), 1},
                                       P2{-double(u) / 4, 0.5}}) {
                const auto r = probe_ray(x, y);
                INFO("k " << k << " variant " << variant << " probe " << x << "," << y);
                REQUIRE_FALSE(reference_polygon_hit(r, sq, Faces::both, Edges::closed));
                CHECK_FALSE(rayproof::occluded(r, sq, c_closed));
            }
        }
    }
    // Zero-area polygons (collinear vertices, a valid plane): no interior, so never hit half-open;
    // closed, exactly their edge segments.
    const Plane<T> z0{v3<T>(0, 0, 1), T(0)};
    const Polygon<T> flat{z0, {v3<T>(0, 0, 0), v3<T>(0.5, 0.5, 0), v3<T>(1, 1, 0)}};
    const Polygon<T> dup{z0, {v3<T>(0.25, 0.5, 0), v3<T>(0.25, 0.5, 0), v3<T>(0.25, 0.5, 0)}};
    for (double s : {-0.25, 0.0, 0.25, 0.5, 1.0, 1.25}) {
        const auto rr = ray(v3<T>(s, s, -1), v3<T>(0, 0, 1));
        const bool on = s >= 0 && s <= 1;
        CHECK_FALSE(rayproof::occluded(rr, flat, gm::certified));
        CHECK(rayproof::occluded(rr, flat, c_closed) == on);
        CHECK(reference_polygon_hit(rr, flat, Faces::both, Edges::closed) == on);
        CHECK(rayproof::occluded(rr, flat, p_closed) == on);
        const auto off = ray(v3<T>(s, s + 0.125, -1), v3<T>(0, 0, 1));
        CHECK_FALSE(rayproof::occluded(off, flat, c_closed));
    }
    CHECK(rayproof::occluded(ray(v3<T>(0.25, 0.5, -1), v3<T>(0, 0, 1)), dup, c_closed));
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0.25, 0.5, -1), v3<T>(0, 0, 1)), dup, gm::certified));
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0.25, 0.625, -1), v3<T>(0, 0, 1)), dup, c_closed));
}

TEMPLATE_TEST_CASE("polygon: closed edges equal the exact reference near edges and vertices", "[polygon][random]",
                   float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 204);
    const std::vector<std::vector<P2>> shapes = {square2(-1, -1, 2, 1), ell2(), star2(), comb2(36)};
    long cases = 0, boundary = 0, projected_wrong = 0, projected_boundary_missed = 0;
    for (int round = 0; round < 4; ++round) {
        for (int k = 0; k < 3; ++k) {
            for (const auto& pts : shapes) {
                const double scale = std::pow(10.0, rng.uniform(-3, 4));
                std::vector<P2> scaled;
                for (const P2& p : pts) scaled.push_back({p.first * scale, p.second * scale});
                const Polygon<T> poly = in_plane<T>(scaled, k, rng.uniform(-2, 2) * scale, rng.uniform(-0.7, 0.7),
                                                    rng.uniform(-0.7, 0.7));
                const std::size_t n = poly.vertices.size();
                const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
                for (int i = 0; i < 100; ++i) {
                    // A vertex, an edge point (exactly on the boundary only by luck of rounding:
                    // then the ray is aimed along the dominant axis, which keeps the projection),
                    // or either nudged by up to ~1e-6 of the scale.
                    const std::size_t a = rng.below(n), b = (a + 1) % n;
                    const double l = rng.coin() ? 0.0 : rng.uniform();
                    double x = double(poly.vertices[a][ix]) +
                               l * (double(poly.vertices[b][ix]) - double(poly.vertices[a][ix]));
                    double y = double(poly.vertices[a][iy]) +
                               l * (double(poly.vertices[b][iy]) - double(poly.vertices[a][iy]));
                    if (rng.coin()) {
                        x += scale * std::pow(10.0, rng.uniform(-12, -6)) * (rng.coin() ? 1 : -1);
                        y += scale * std::pow(10.0, rng.uniform(-12, -6)) * (rng.coin() ? 1 : -1);
                    }
                    const bool along_axis = rng.coin();
                    Vec3<double> dir = along_axis ? Vec3<double>(axis<double>(k, rng.coin() ? 1 : -1)) : rng.unit_vector();
                    Ray<T> r = aimed(poly, x, y, dir, scale * std::pow(10.0, rng.uniform(-2, 2)));
                    if (along_axis) { // exactly through (x, y) rounded to T
                        r.origin[ix] = T(x);
                        r.origin[iy] = T(y);
                    }
                    if (rng.below(4) == 0) r.direction *= T(std::pow(2.0, rng.integer(-20, 20)));
                    if (r.direction == Vec3<T>(0, 0, 0)) continue;
                    const Faces faces = rng.coin() ? Faces::both : Faces::front;
                    const bool ref = reference_polygon_hit(r, poly, faces, Edges::closed);
                    const bool ref_half = reference_polygon_hit(r, poly, faces);
                    const gm::Certified m{faces, Edges::closed};
                    const auto h = rayproof::intersect(r, poly, m);
                    INFO(describe(r) << " k " << k << " n " << n);
                    REQUIRE(h.has_value() == ref);
                    CHECK(rayproof::occluded(r, poly, m) == ref);
                    CHECK((!ref_half || ref)); // closed contains half-open
                    const gm::Projected mp{faces, Edges::closed};
                    const bool proj = rayproof::occluded(r, poly, mp);
                    CHECK(rayproof::intersect(r, poly, mp).has_value() == proj);
                    projected_wrong += proj != ref;
                    ++cases;
                    if (ref && !ref_half) {
                        ++boundary;
                        projected_boundary_missed += !proj;
                    }
                    if (h) CHECK(encloses_plane_t(r, poly.plane, h->t, h->t_error));
                }
            }
        }
    }
    WARN("closed edges, projected method (no claim): " << projected_wrong << " of " << cases
                                                       << " near-edge cases misclassified; " << projected_boundary_missed
                                                       << " of " << boundary << " exact boundary hits missed");
    CHECK(boundary > cases / 40);
}

TEMPLATE_TEST_CASE("polygon: certified equals the exact reference on random polygons", "[polygon][random]", float,
                   double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 203);
    int extreme_hits = 0;
    for (int i = 0; i < 400; ++i) {
        // A random star-shaped (often concave) polygon around a random centre in a random plane;
        // random vertices deliberately slightly off their plane (only the projection counts).
        // A quarter at extreme magnitudes (double: beyond the double filter's domain, down to
        // subnormals; float: 2^-120 .. 2^100).
        const int n = rng.integer(3, 40);
        const bool extreme = rng.below(4) == 0;
        const double m = !extreme ? 1.0
                         : std::is_same_v<T, double> ? std::ldexp(1.0, rng.integer(-1040, 900))
                                                     : std::ldexp(1.0, rng.integer(-120, 100));
        const Vec3<double> c = rng.in_ball(10) * m, nn = rng.unit_vector();
        Vec3<double> u = glm::normalize(glm::cross(nn, rng.unit_vector()));
        const Vec3<double> w = glm::cross(nn, u);
        std::vector<Vec3<T>> v;
        for (int j = 0; j < n; ++j) {
            const double a = 2 * 3.14159265358979323846 * j / n, rad = rng.uniform(0.2, 3);
            v.push_back(Vec3<T>(c + m * (rad * (std::cos(a) * u + std::sin(a) * w) + nn * rng.uniform(-1e-3, 1e-3))));
        }
        const Polygon<T> poly = rayproof::make_polygon(v);
        if (!is_valid(poly.plane)) continue;
        for (int j = 0; j < 30; ++j) {
            const Vec3<double> target =
                c + m * rng.uniform(0, 3.2) * glm::normalize(u * rng.uniform(-1, 1) + w * rng.uniform(-1, 1));
            Vec3<double> e = target + rng.unit_vector() * rng.uniform(0.5, 20) * m;
            if (rng.below(8) == 0) e = Vec3<double>(v[rng.below(n)]) + rng.unit_vector() * 5.0 * m; // toward a vertex
            Vec3<double> dir = rng.below(8) == 0 ? Vec3<double>(v[rng.below(n)]) - e : target - e;
            if (extreme && rng.coin())
                dir *= std::is_same_v<T, double> ? std::ldexp(1.0, rng.integer(-200, 200))
                                                 : std::ldexp(1.0, rng.integer(-20, 20));
            const Ray<T> r = ray(Vec3<T>(e), Vec3<T>(dir));
            if (r.direction == Vec3<T>(0, 0, 0)) continue;
            INFO(describe(r) << " n " << n);
            const auto h = rayproof::intersect(r, poly, gm::certified);
            REQUIRE(h.has_value() == reference_polygon_hit(r, poly));
            CHECK(rayproof::occluded(r, poly, gm::certified) == h.has_value());
            if (h) CHECK(encloses_plane_t(r, poly.plane, h->t, h->t_error));
            if (h && extreme) ++extreme_hits;
        }
    }
    CHECK(extreme_hits > 200);
}

TEMPLATE_TEST_CASE("polygon: invalid rays are misses", "[polygon][invalid]", float, double)
{
    using T = TestType;
    using L = std::numeric_limits<T>;
    const Polygon<T> poly = in_plane<T>(square2(0, 0, 1, 1), 2, 0);
    const auto base = ray(v3<T>(0.5, 0.5, -1), v3<T>(0, 0, 1));
    for (int field = 0; field < 8; ++field) {
        for (T s : {L::quiet_NaN(), L::infinity(), -L::infinity()}) {
            Ray<T> r = base;
            if (field < 3) r.origin[field] = s;
            else if (field < 6) r.direction[field - 3] = s;
            else if (field == 6) { if (!std::isnan(s)) continue; r.t_min = s; }
            else { if (!std::isnan(s)) continue; r.t_max = s; }
            INFO("field " << field);
            CHECK_FALSE(rayproof::occluded(r, poly, gm::certified));
            CHECK_FALSE(rayproof::occluded(r, poly, gm::projected));
            CHECK_FALSE(rayproof::intersect(r, poly, gm::certified).has_value());
            CHECK_FALSE(rayproof::intersect(r, poly, gm::projected).has_value());
        }
    }
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0.5, 0.5, -1), v3<T>(0, 0, 0)), poly, gm::certified));
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0.5, 0.5, -1), v3<T>(0, 0, 0)), poly, gm::projected));
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0.5, 0.5, -1), v3<T>(0, 0, 1), T(2), T(2)), poly, gm::certified));
}
