// lib/tests/test_polyhedron.cpp — the lecture's ray–polyhedron procedure on B-reps (a cube and an
// octahedron): entry faces from outside, rays from inside (front faces: miss; both: the exit
// face), the exact smallest-t face, the bounding-sphere early-out, invalid inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "test_planar_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_test;
namespace gm = rayproof::polygon_method;
namespace hm = rayproof::polyhedron_method;

namespace {

// The cube [lo, hi]^3, faces counter-clockwise seen from outside (outward Newell normals):
// 0: x = lo, 1: x = hi, 2: y = lo, 3: y = hi, 4: z = lo, 5: z = hi.
template <class T>
Polyhedron<T> cube(double lo, double hi)
{
    auto V = [](double x, double y, double z) { return v3<T>(x, y, z); };
    std::vector<Polygon<T>> f;
    f.push_back(rayproof::make_polygon<T>({V(lo, lo, lo), V(lo, lo, hi), V(lo, hi, hi), V(lo, hi, lo)}));
    f.push_back(rayproof::make_polygon<T>({V(hi, lo, lo), V(hi, hi, lo), V(hi, hi, hi), V(hi, lo, hi)}));
    f.push_back(rayproof::make_polygon<T>({V(lo, lo, lo), V(hi, lo, lo), V(hi, lo, hi), V(lo, lo, hi)}));
    f.push_back(rayproof::make_polygon<T>({V(lo, hi, lo), V(lo, hi, hi), V(hi, hi, hi), V(hi, hi, lo)}));
    f.push_back(rayproof::make_polygon<T>({V(lo, lo, lo), V(lo, hi, lo), V(hi, hi, lo), V(hi, lo, lo)}));
    f.push_back(rayproof::make_polygon<T>({V(lo, lo, hi), V(hi, lo, hi), V(hi, hi, hi), V(lo, hi, hi)}));
    return rayproof::make_polyhedron(std::move(f));
}

// The octahedron |x| + |y| + |z| <= s: one triangle per octant, outward.
template <class T>
Polyhedron<T> octahedron(double s)
{
    std::vector<Polygon<T>> f;
    for (int o = 0; o < 8; ++o) {
        const double sx = o & 1 ? -1 : 1, sy = o & 2 ? -1 : 1, sz = o & 4 ? -1 : 1;
        const Vec3<T> a = v3<T>(sx * s, 0, 0), b = v3<T>(0, sy * s, 0), c = v3<T>(0, 0, sz * s);
        if (sx * sy * sz > 0) f.push_back(rayproof::make_polygon<T>({a, b, c}));
        else f.push_back(rayproof::make_polygon<T>({a, c, b}));
    }
    return rayproof::make_polyhedron(std::move(f));
}

// The reference: the valid face with the exactly smallest t among the exact polygon hits, ties to
// the lowest index.
template <class T>
std::optional<std::uint32_t> reference_face(const Ray<T>& r, const Polyhedron<T>& p, Faces faces, Edges edges)
{
    std::optional<std::uint32_t> best;
    for (std::uint32_t i = 0; i < p.faces.size(); ++i) {
        if (!is_valid(p.faces[i].plane) || !reference_polygon_hit(r, p.faces[i], faces, edges)) continue;
        if (!best || reference_compare_t(r, p.faces[i].plane, p.faces[*best].plane) < 0) best = i;
    }
    return best;
}

// Certified polyhedron hit == reference (face, t enclosure, outward normal, occluded).
template <class T, class M>
void check_certified(const Ray<T>& r, const Polyhedron<T>& p, M method, Faces faces, Edges edges = Edges::closed)
{
    INFO(describe(r));
    const auto ref = reference_face(r, p, faces, edges);
    const auto h = rayproof::intersect(r, p, method);
    REQUIRE(h.has_value() == ref.has_value());
    CHECK(rayproof::occluded(r, p, method) == h.has_value());
    if (!h) return;
    CHECK(h->primitive == *ref);
    CHECK(encloses_plane_t(r, p.faces[*ref].plane, h->t, h->t_error));
    CHECK(h->normal == rayproof::detail::plane_unit_normal(p.faces[*ref].plane));
}

// The ball contains every vertex exactly: |v - c|^2 <= r^2.
template <class T>
bool bound_contains_vertices(const Polyhedron<T>& p)
{
    const X r(double(p.bound.radius));
    for (const Polygon<T>& f : p.faces) {
        for (const Vec3<T>& v : f.vertices) {
            X d2;
            for (int i = 0; i < 3; ++i) {
                const X di = X(double(v[i])) - X(double(p.bound.center[i]));
                d2 = d2 + di * di;
            }
            if ((r * r - d2).sign() < 0) return false;
        }
    }
    return true;
}

} // namespace

TEMPLATE_TEST_CASE("polyhedron: B-rep construction", "[polyhedron]", float, double)
{
    using T = TestType;
    const auto c = cube<T>(-1, 1);
    REQUIRE(c.faces.size() == 6);
    const Vec3<T> outward[6] = {v3<T>(-1, 0, 0), v3<T>(1, 0, 0),  v3<T>(0, -1, 0),
                                v3<T>(0, 1, 0),  v3<T>(0, 0, -1), v3<T>(0, 0, 1)};
    for (int i = 0; i < 6; ++i) {
        CHECK(c.faces[i].plane.normal == outward[i]);
        CHECK(c.faces[i].plane.d == T(-1));
    }
    CHECK(is_valid(c.bound));
    CHECK(c.bound.center == v3<T>(0, 0, 0));
    CHECK(c.bound.radius >= T(std::sqrt(3.0)));
    CHECK(c.bound.radius < T(std::sqrt(3.0) * 1.000001));
    CHECK(bound_contains_vertices(c));
    const auto o = octahedron<T>(2);
    for (const auto& f : o.faces) {
        // Outward: the normal points away from the centre (D < 0) with |n_i| = 1/sqrt 3.
        CHECK(f.plane.d < T(0));
        for (int i = 0; i < 3; ++i) CHECK(std::abs(std::abs(double(f.plane.normal[i])) - 1 / std::sqrt(3.0)) < 1e-6);
    }
    CHECK(bound_contains_vertices(o));
    // Empty input: an empty (invalid) bound.
    const auto none = rayproof::make_polyhedron(std::vector<Polygon<T>>{});
    CHECK_FALSE(is_valid(none.bound));
}

TEMPLATE_TEST_CASE("polyhedron: rays from outside hit the entry face", "[polyhedron]", float, double)
{
    using T = TestType;
    const auto c = cube<T>(0, 1);
    // Axis rays into each face: t = 2 exactly, the face index known.
    const struct {
        Vec3<T> o, d;
        std::uint32_t face;
    } cases[] = {{v3<T>(-2, 0.5, 0.5), v3<T>(1, 0, 0), 0},   {v3<T>(3, 0.5, 0.5), v3<T>(-1, 0, 0), 1},
                 {v3<T>(0.25, -2, 0.5), v3<T>(0, 1, 0), 2}, {v3<T>(0.25, 3, 0.75), v3<T>(0, -1, 0), 3},
                 {v3<T>(0.5, 0.5, -2), v3<T>(0, 0, 1), 4},  {v3<T>(0.5, 0.125, 3), v3<T>(0, 0, -1), 5}};
    for (const auto& k : cases) {
        const auto r = ray(k.o, k.d);
        for (const auto &h :
             {rayproof::intersect(r, c), rayproof::intersect(r, c, gm::certified),
              rayproof::intersect(r, c, gm::projected), rayproof::intersect(r, c, hm::lecture_projected),
              rayproof::intersect(r, c, hm::Lecture<gm::Certified>{Faces::both})}) {
            REQUIRE(h);
            CHECK(h->primitive == k.face);
            CHECK_THAT(h->t, WithinULP(T(2), 0));
            CHECK(h->normal == -k.d); // outward normal of the entry face
        }
        check_certified(r, c, hm::lecture, Faces::front);
    }
    // Random rays from outside toward the solids: the entry face with the exactly smallest t.
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 301);
    const Polyhedron<T> solids[] = {cube<T>(-1, 1), octahedron<T>(1.5), cube<T>(1000, 1000.5)};
    for (const Polyhedron<T>& p : solids) {
        const Vec3<double> centre = widen<double>(p.bound.center);
        const double rad = double(p.bound.radius);
        int hits = 0;
        for (int i = 0; i < 600; ++i) {
            const Vec3<double> e = centre + rng.unit_vector() * rad * rng.uniform(1.5, 20);
            const Vec3<double> target = centre + rng.in_ball(rad * 1.1);
            const auto r = ray(Vec3<T>(e), Vec3<T>(target - e));
            check_certified(r, p, hm::lecture, Faces::front);
            check_certified(r, p, hm::Lecture<gm::Certified>{Faces::both}, Faces::both);
            hits += rayproof::occluded(r, p);
            // A ray from outside meets its entry face first: both options agree.
            const auto hf = rayproof::intersect(r, p), hb = rayproof::intersect(r, p, hm::Lecture<>{Faces::both});
            CHECK(hf.has_value() == hb.has_value());
            if (hf && hb) CHECK(hf->primitive == hb->primitive);
            // The floating-point variant: occluded == intersect.
            CHECK(rayproof::occluded(r, p, gm::projected) == rayproof::intersect(r, p, gm::projected).has_value());
        }
        CHECK(hits > 100);
    }
}

TEMPLATE_TEST_CASE("polyhedron: rays through edges and vertices follow the exact rule", "[polyhedron][edge-rule]",
                   float, double)
{
    using T = TestType;
    // Rays aimed exactly at points of the cube's edges and corners (t = 1 exactly). The default
    // closed faces contain their edges and corners, so every such ray hits (each incident face at
    // t = 1, the lowest index wins). The half-open rule decides each face separately (its own
    // projection), so such a ray may hit 2, 1 or 0 of the incident faces (docs/numerics_planar.md,
    // "polyhedra"). Either way certified must equal the exact reference.
    const auto c = cube<T>(0, 1);
    const double vals[] = {0, 0.5, 1};
    for (double x : vals)
        for (double y : vals)
            for (double z : vals) {
                const int on = (x != 0.5) + (y != 0.5) + (z != 0.5);
                if (on < 2) continue; // edges and corners only
                for (const Vec3<double> &d : {Vec3<double>(1, 1, 1), Vec3<double>(-1, 0.5, 0.25),
                                              Vec3<double>(0.5, -1, -0.75), Vec3<double>(-0.25, -0.5, 1)}) {
                    const auto r = ray(Vec3<T>(Vec3<double>(x, y, z) - d), Vec3<T>(d));
                    check_certified(r, c, hm::lecture, Faces::front);
                    check_certified(r, c, hm::Lecture<>{Faces::both}, Faces::both);
                    check_certified(r, c, hm::Lecture<>{Faces::front, {}, Edges::half_open}, Faces::front,
                                    Edges::half_open);
                    check_certified(r, c, hm::Lecture<>{Faces::both, {}, Edges::half_open}, Faces::both,
                                    Edges::half_open);
                    // Closed faces: the aimed point is on the boundary at t = 1, so both faces options hit.
                    CHECK(rayproof::intersect(r, c, hm::Lecture<>{Faces::both}).has_value());
                }
            }
}

TEMPLATE_TEST_CASE("polyhedron: rays from inside", "[polyhedron]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 302);
    for (const Polyhedron<T>& p : {cube<T>(-1, 1), octahedron<T>(2)}) {
        for (int i = 0; i < 300; ++i) {
            const auto r = ray(Vec3<T>(rng.in_ball(0.5)), Vec3<T>(rng.unit_vector() * rng.uniform(0.1, 10)));
            // Front faces only: every face ahead is an exit face — a miss.
            CHECK_FALSE(rayproof::intersect(r, p).has_value());
            CHECK_FALSE(rayproof::occluded(r, p));
            CHECK_FALSE(rayproof::occluded(r, p, gm::certified));
            // Both faces: the exit face (outward normal along the ray).
            const hm::Lecture<gm::Certified> both{Faces::both};
            const auto h = rayproof::intersect(r, p, both);
            check_certified(r, p, both, Faces::both);
            REQUIRE(h);
            CHECK(exact_dot_sign(h->normal, r.direction) > 0);
            CHECK(h->t > T(0));
        }
    }
    // Exact: from the cube's centre along +x, the exit face x = 1 at t = 1.
    const auto c = cube<T>(-1, 1);
    const auto h = rayproof::intersect(ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0)), c, hm::Lecture<>{Faces::both});
    REQUIRE(h);
    CHECK(h->primitive == 1);
    CHECK(h->t == T(1));
    CHECK(h->normal == v3<T>(1, 0, 0));
    const auto hp =
        rayproof::intersect(ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0)), c, hm::Lecture<gm::Projected>{Faces::both});
    REQUIRE(hp);
    CHECK(hp->primitive == 1);
}

TEMPLATE_TEST_CASE("polyhedron: the bounding-sphere early-out never loses a hit", "[polyhedron]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 303);
    for (Polyhedron<T> p : {cube<T>(-1, 1), octahedron<T>(1), cube<T>(-0.001, 0.001)}) {
        Polyhedron<T> unbounded = p;
        unbounded.bound = rayproof::Sphere<T>{}; // invalid: no early-out
        const Vec3<double> c = widen<double>(p.bound.center);
        const double rad = double(p.bound.radius);
        for (int i = 0; i < 1000; ++i) {
            // Rays passing the ball at distances around its radius, from far and near; some with
            // t_max near the ball.
            const Vec3<double> e = c + rng.unit_vector() * rad * std::pow(10.0, rng.uniform(0.05, 3));
            const Vec3<double> target = c + rng.unit_vector() * rad * rng.uniform(0.5, 1.05);
            Ray<T> r = ray(Vec3<T>(e), Vec3<T>(target - e));
            if (rng.coin()) r.t_max = T(rng.uniform(0.5, 1.5));
            for (Faces faces : {Faces::front, Faces::both}) {
                const hm::Lecture<gm::Certified> m{faces};
                const auto a = rayproof::intersect(r, p, m), b = rayproof::intersect(r, unbounded, m);
                REQUIRE(a.has_value() == b.has_value());
                if (a) {
                    CHECK(a->primitive == b->primitive);
                    CHECK(a->t == b->t);
                }
                CHECK(rayproof::occluded(r, p, m) == a.has_value());
                CHECK(rayproof::occluded(r, unbounded, m) == a.has_value());
                const hm::Lecture<gm::Projected> mp{faces};
                CHECK(rayproof::intersect(r, p, mp).has_value() == rayproof::intersect(r, unbounded, mp).has_value());
            }
        }
    }
}

TEMPLATE_TEST_CASE("polyhedron: invalid inputs", "[polyhedron][invalid]", float, double)
{
    using T = TestType;
    using L = std::numeric_limits<T>;
    const auto c = cube<T>(0, 1);
    const auto base = ray(v3<T>(0.5, 0.5, -2), v3<T>(0, 0, 1));
    REQUIRE(rayproof::occluded(base, c));
    for (int field = 0; field < 6; ++field) {
        for (T s : {L::quiet_NaN(), L::infinity(), -L::infinity()}) {
            Ray<T> r = base;
            if (field < 3) r.origin[field] = s;
            else r.direction[field - 3] = s;
            CHECK_FALSE(rayproof::intersect(r, c).has_value());
            CHECK_FALSE(rayproof::occluded(r, c));
            CHECK_FALSE(rayproof::occluded(r, c, gm::projected));
        }
    }
    CHECK_FALSE(rayproof::occluded(ray(v3<T>(0.5, 0.5, -2), v3<T>(0, 0, 0)), c));
    Ray<T> nan_interval = base;
    nan_interval.t_max = L::quiet_NaN();
    CHECK_FALSE(rayproof::occluded(nan_interval, c));
    // No faces.
    const Polyhedron<T> empty = rayproof::make_polyhedron(std::vector<Polygon<T>>{});
    CHECK_FALSE(rayproof::intersect(base, empty).has_value());
    CHECK_FALSE(rayproof::occluded(base, empty));
    // An invalid face (zero normal) is never hit: the ray then enters through nothing on z = 0
    // and (Faces::both) reports the exit face z = 1.
    Polyhedron<T> broken = c;
    broken.faces[4].plane = Plane<T>{};
    CHECK_FALSE(rayproof::occluded(base, broken));
    const auto h = rayproof::intersect(base, broken, hm::Lecture<>{Faces::both});
    REQUIRE(h);
    CHECK(h->primitive == 5);
    CHECK(h->t == T(3));
}

TEMPLATE_TEST_CASE("polyhedron: the exactly nearest face wins when t rounds equal", "[polyhedron]", float, double)
{
    using T = TestType;
    // Two overlapping squares on the planes z = 1 + ulp (face 0) and z = 1 (face 1), a ray from
    // z = -2^k along +z: both t round to the same T (2^k + 1), the exact order says face 1.
    const T one = T(1), above = std::nextafter(one, T(2));
    const int k = std::numeric_limits<T>::digits - 4;
    std::vector<Polygon<T>> f;
    f.push_back(Polygon<T>{Plane<T>{v3<T>(0, 0, 1), -above}, embed<T>(square2(-1, -1, 1, 1), 2, double(above))});
    f.push_back(Polygon<T>{Plane<T>{v3<T>(0, 0, 1), -one}, embed<T>(square2(-1, -1, 1, 1), 2, 1)});
    const Polyhedron<T> p = rayproof::make_polyhedron(f);
    const auto r = ray(v3<T>(0.25, 0.5, -std::ldexp(1.0, k)), v3<T>(0, 0, 1));
    for (const Faces faces : {Faces::both}) {
        const auto a = rayproof::intersect(r, p, hm::Lecture<gm::Certified>{faces});
        REQUIRE(a);
        CHECK(a->primitive == 1);
        check_certified(r, p, hm::Lecture<gm::Certified>{faces}, faces);
        // Reversed order: still the face on z = 1.
        const Polyhedron<T> q = rayproof::make_polyhedron(std::vector<Polygon<T>>{f[1], f[0]});
        const auto b = rayproof::intersect(r, q, hm::Lecture<gm::Certified>{faces});
        REQUIRE(b);
        CHECK(b->primitive == 0);
    }
    // Seen from above (front faces: normal +z, ray along -z): face 0 is nearer.
    const auto down = ray(v3<T>(0.25, 0.5, std::ldexp(1.0, k)), v3<T>(0, 0, -1));
    const auto c = rayproof::intersect(down, p);
    REQUIRE(c);
    CHECK(c->primitive == 0);
    check_certified(down, p, hm::lecture, Faces::front);
}
