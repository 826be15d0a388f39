// lib/tests/test_triangle_methods.cpp — every triangle method on constructed cases: known hits and
// barycentrics, interval ends, shared edges and vertices, edge-on and degenerate triangles, tiny
// and huge coordinates, invalid inputs, axis-parallel rays with ±0 components, and
// occluded == intersect.has_value().
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "test_triangle_support.hpp"

using Catch::Matchers::WithinULP;
using namespace rayproof_tri_test;
namespace tmethod = rayproof::triangle_method;

namespace {

template <class T>
Ray<T> ray(const Vec3<T>& o, const Vec3<T>& d, T t_min = T(0), T t_max = std::numeric_limits<T>::infinity())
{
    return Ray<T>{o, d, t_min, t_max};
}

template <class T>
Vec3<T> v3(double x, double y, double z)
{
    return Vec3<T>(T(x), T(y), T(z));
}

// A hit by every method at an exactly known t with barycentrics (u, v); checks normal,
// occluded, and (certified, watertight) the t_error claim against the exact reference.
template <class T>
void expect_hit_all(const Ray<T>& r, const Triangle<T>& tri, double t, double u, double v, const Vec3<T>& normal)
{
    INFO(describe(r, tri));
    for_each_triangle_method([&](auto m) {
        INFO(m.name);
        const auto h = rayproof::intersect(r, tri, m);
        REQUIRE(h.has_value());
        CHECK(rayproof::occluded(r, tri, m));
        CHECK_THAT(h->t, WithinULP(T(t), 2));
        CHECK(std::abs(double(h->u) - u) <= 4 * std::numeric_limits<T>::epsilon());
        CHECK(std::abs(double(h->v) - v) <= 4 * std::numeric_limits<T>::epsilon());
        CHECK(h->normal == normal);
        CHECK(h->primitive == rayproof::no_primitive);
        CHECK(ExactTriangle(r, tri).encloses(double(h->t), double(h->t_error)));
    });
}

template <class T, class M>
void expect_miss(const Ray<T>& r, const Triangle<T>& tri, M m)
{
    INFO(describe(r, tri) << " method " << m.name);
    CHECK_FALSE(rayproof::intersect(r, tri, m).has_value());
    CHECK_FALSE(rayproof::occluded(r, tri, m));
}

template <class T>
void expect_miss_all(const Ray<T>& r, const Triangle<T>& tri)
{
    for_each_triangle_method([&](auto m) { expect_miss(r, tri, m); });
}

template <class T, class M>
int hits(const Ray<T>& r, const std::vector<Triangle<T>>& tris, M m)
{
    int n = 0;
    for (const auto& t : tris) n += rayproof::intersect(r, t, m).has_value() ? 1 : 0;
    return n;
}

} // namespace

TEMPLATE_TEST_CASE("triangle: known hits, barycentrics, normal not flipped", "[triangle]", float, double)
{
    using T = TestType;
    const Triangle<T> tri{v3<T>(0, 0, 0), v3<T>(4, 0, 0), v3<T>(0, 4, 0)};
    const Vec3<T> up(0, 0, 1);
    expect_hit_all(ray(v3<T>(1, 2, 5), v3<T>(0, 0, -1)), tri, 5, 0.25, 0.5, up);
    expect_hit_all(ray(v3<T>(1, 2, 5), v3<T>(0, 0, -2)), tri, 2.5, 0.25, 0.5, up); // non-unit direction
    expect_hit_all(ray(v3<T>(3, -1, 2), v3<T>(-2, 2, -2)), tri, 1, 0.25, 0.25, up);  // oblique
    expect_hit_all(ray(v3<T>(1, 1, -3), v3<T>(0, 0, 1)), tri, 3, 0.25, 0.25, up);   // from the back
    // Clockwise vertices: the normal flips with the winding, not with the ray.
    const Triangle<T> cw{v3<T>(0, 0, 0), v3<T>(0, 4, 0), v3<T>(4, 0, 0)};
    expect_hit_all(ray(v3<T>(1, 2, 5), v3<T>(0, 0, -1)), cw, 5, 0.5, 0.25, -up);
    // A triangle in a general plane: the normal is the normalised (v1-v0)×(v2-v0).
    const Triangle<T> g{v3<T>(1, 0, 0), v3<T>(0, 2, 0), v3<T>(0, 0, 2)};
    for_each_triangle_method([&](auto m) {
        const auto h = rayproof::intersect(ray(v3<T>(0, 0, 0), v3<T>(1, 1, 1)), g, m);
        REQUIRE(h.has_value());
        CHECK_THAT(h->t, WithinULP(T(0.5), 2));
        const double n = std::sqrt(4.0 + 1 + 1);
        CHECK(std::abs(double(h->normal.x) - 2 / n) <= 8 * std::numeric_limits<T>::epsilon());
        CHECK(std::abs(double(h->normal.y) - 1 / n) <= 8 * std::numeric_limits<T>::epsilon());
        CHECK(std::abs(double(h->normal.z) - 1 / n) <= 8 * std::numeric_limits<T>::epsilon());
    });
}

TEMPLATE_TEST_CASE("triangle: the half-open interval from t_min to t_max", "[triangle]", float, double)
{
    using T = TestType;
    const Triangle<T> tri{v3<T>(0, 0, 0), v3<T>(4, 0, 0), v3<T>(0, 4, 0)};
    const Vec3<T> o = v3<T>(1, 1, 3), d = v3<T>(0, 0, -1);
    for_each_triangle_method([&](auto m) {
        INFO(m.name);
        CHECK(rayproof::intersect(ray(o, d, T(0), T(3)), tri, m).has_value()); // t == t_max counts
        expect_miss(ray(o, d, T(3), T(10)), tri, m);                          // t == t_min does not
        expect_miss(ray(o, d, T(0), std::nextafter(T(3), T(0))), tri, m);
        expect_miss(ray(o, -d, T(0)), tri, m); // behind
        CHECK(rayproof::intersect(ray(o, -d, -std::numeric_limits<T>::infinity()), tri, m).has_value());
        CHECK(rayproof::intersect(ray(o, d, std::nextafter(T(3), T(0)), T(3)), tri, m).has_value());
    });
}

TEMPLATE_TEST_CASE("triangle: rays crossing an edge shared by two triangles", "[triangle][watertight]", float, double)
{
    using T = TestType;
    Rng rng(rayproof_test::test_seed(), 31);
    int crossing = 0, mt_holes = 0, mt_double = 0;
    for (int k = 0; k < 4000; ++k) {
        // A non-planar quad split along the diagonal q0-q2 (two triangles, same winding): dyadic
        // (then the aimed edge point is exact) or random.
        Vec3<T> q0(0, 0, 0), q1(8, 0, 1), q2(8, 8, 0), q3(0, 8, 2), p;
        if (k % 2 == 0) {
            const T s = T(rng.integer(1, 63)) / T(8);
            p = Vec3<T>(s, s, 0);
        } else {
            q0 = to_t<T>(rng.in_ball(1));
            q1 = to_t<T>(rng.in_ball(1) + Vec3<double>(1.5, -2, 0));
            q2 = to_t<T>(rng.in_ball(1) + Vec3<double>(3, 0, 0));
            q3 = to_t<T>(rng.in_ball(1) + Vec3<double>(1.5, 2, 0));
            p = q0 + T(rng.uniform()) * (q2 - q0); // on the edge up to rounding
        }
        const std::vector<Triangle<T>> pair = {{q0, q1, q2}, {q0, q2, q3}};
        const Vec3<T> off = to_t<T>(rng.unit_vector() * rng.uniform(1, 10));
        const Ray<T> r = ray(p + off, -off);
        const ExactTriangle xa(r, pair[0]), xb(r, pair[1]);
        // Crossing: both triangles face the ray the same way, so their projections lie on
        // opposite sides of the shared edge (otherwise the ray grazes a fold: a silhouette).
        if (!(xa.m.sign() != 0 && xa.m.sign() == xb.m.sign())) continue;
        ++crossing;
        INFO(describe(r, pair[0]) << " q3=" << str(q3));
        const int exact = int(xa.hit(r)) + int(xb.hit(r));
        CHECK(exact >= 1);
        CHECK(hits(r, pair, tmethod::certified) == exact);
        CHECK(hits(r, pair, tmethod::watertight) >= 1);
        const int mt = hits(r, pair, tmethod::moller_trumbore);
        mt_holes += mt == 0;
        mt_double += mt == 2;
    }
    // Moller-Trumbore is recorded, not asserted (about 7% holes and 40% double hits with this
    // seed; see "moller_trumbore: a crack" for literal cases).
    CAPTURE(crossing, mt_holes, mt_double);
    CHECK(crossing > 1000);
}

TEMPLATE_TEST_CASE("triangle: rays crossing the apex of a fan", "[triangle][watertight]", float, double)
{
    using T = TestType;
    // Eight triangles around the apex (0, 0, 3) of a pyramid over an octagon-like ring.
    const Vec3<T> apex = v3<T>(0, 0, 3);
    const Vec3<T> ring[8] = {v3<T>(4, 0, 0),  v3<T>(3, 3, 0),   v3<T>(0, 4, 0),  v3<T>(-3, 3, 0),
                             v3<T>(-4, 0, 0), v3<T>(-3, -3, 0), v3<T>(0, -4, 0), v3<T>(3, -3, 0)};
    std::vector<Triangle<T>> fan;
    for (int i = 0; i < 8; ++i) fan.push_back({apex, ring[i], ring[(i + 1) % 8]});
    Rng rng(rayproof_test::test_seed(), 32);
    for (int k = 0; k < 1000; ++k) {
        // Through the apex exactly, inside the solid cone at the apex (|xy| < z): the ray crosses
        // the surface there (from above going down, or from inside going up).
        Vec3<T> off(T(rng.integer(-12, 12)) / T(4), T(rng.integer(-12, 12)) / T(4), T(rng.integer(5, 12)));
        if (k % 2) off = -off;
        const Ray<T> r = ray(apex + off, -off);
        INFO(describe(r, fan[0]));
        CHECK(hits(r, fan, tmethod::watertight) >= 1);
        // Certified: exactly the triangles the exact reference says (all eight unless edge-on).
        int expected = 0;
        for (const auto& t : fan) expected += ExactTriangle(r, t).hit(r) ? 1 : 0;
        CHECK(expected >= 1);
        CHECK(hits(r, fan, tmethod::certified) == expected);
    }
}

TEMPLATE_TEST_CASE("triangle: edge-on rays and degenerate triangles never hit", "[triangle]", float, double)
{
    using T = TestType;
    const Triangle<T> tri{v3<T>(0, 0, 0), v3<T>(4, 0, 0), v3<T>(0, 4, 0)};
    expect_miss_all(ray(v3<T>(-1, 1, 0), v3<T>(1, 0, 0)), tri);   // in the plane, across the triangle
    expect_miss_all(ray(v3<T>(-1, -1, 0), v3<T>(1, 1, 0)), tri);  // in the plane, through v0
    expect_miss_all(ray(v3<T>(-1, 1, 1), v3<T>(1, 0, 0)), tri);   // parallel, above
    // Degenerate: collinear, two coincident, all coincident.
    const Triangle<T> line{v3<T>(0, 0, 0), v3<T>(1, 1, 0), v3<T>(2, 2, 0)};
    const Triangle<T> two{v3<T>(0, 0, 0), v3<T>(0, 0, 0), v3<T>(2, 2, 0)};
    const Triangle<T> point{v3<T>(1, 1, 0), v3<T>(1, 1, 0), v3<T>(1, 1, 0)};
    for (const auto& t : {line, two, point}) {
        expect_miss_all(ray(v3<T>(1, 1, 1), v3<T>(0, 0, -1)), t);
        expect_miss_all(ray(v3<T>(1, 1, 1), v3<T>(T(0.25), T(0.5), T(-1))), t);
        expect_miss_all(ray(v3<T>(2, 2, 2), v3<T>(-1, -1, -1)), t);
    }
    // Nearly edge-on (certified: exact; it is a hit).
    const T tiny = std::numeric_limits<T>::denorm_min();
    const auto h = rayproof::intersect(ray(v3<T>(-1, 1, tiny), v3<T>(1, 0, -tiny)), tri, tmethod::certified);
    CHECK(h.has_value());
}

TEMPLATE_TEST_CASE("triangle: tiny and huge coordinates", "[triangle][range]", float, double)
{
    using T = TestType;
    constexpr bool is_float = std::is_same_v<T, float>;
    const int k_lo = is_float ? -140 : -1070, k_hi = is_float ? 120 : 1015;
    for (int k = k_lo; k <= k_hi; k += 1) {
        // Exact scaling by 2^k of a fixed configuration; t scales by 2^k (direction unchanged).
        const auto s = [&](double x) { return T(std::ldexp(x, k)); };
        const Triangle<T> tri{Vec3<T>(s(1), s(0.5), s(0)), Vec3<T>(s(3), s(0.5), s(0.25)), Vec3<T>(s(1), s(2.5), s(0.5))};
        const Ray<T> r = ray(Vec3<T>(s(1.5), s(1), s(4)), v3<T>(0, 0, -1));
        const ExactTriangle x(r, tri);
        const bool exact_hit = x.hit(r);
        INFO("k = " << k << " " << describe(r, tri));
        const auto h = rayproof::intersect(r, tri, tmethod::certified);
        CHECK(h.has_value() == exact_hit);
        if (h) {
            CHECK(x.encloses(double(h->t), double(h->t_error)));
            CHECK(h->t_error <= std::ldexp(std::abs(h->t), -45) + std::ldexp(std::abs(h->t), -std::numeric_limits<T>::digits) +
                                    std::numeric_limits<T>::denorm_min());
            CHECK(std::abs(h->normal.z) > T(0.5));
        }
        for_each_triangle_method([&](auto m) {
            const auto g = rayproof::intersect(r, tri, m);
            if (g) CHECK(std::abs(g->t) <= std::numeric_limits<T>::max()); // never NaN/inf
        });
        // Watertight is exact on the sheared coordinates; with this axis-aligned ray they are the
        // exact translated ones (dyadic data), so it must hit for every k (the edge functions
        // under- or overflow at the extremes: the exact fallback decides).
        if (exact_hit) {
            const auto w = rayproof::intersect(r, tri, tmethod::watertight);
            CHECK(w.has_value());
            if (w) CHECK(x.encloses(double(w->t), double(w->t_error)));
        }
    }
    // Far from the origin: a triangle at 2^20 (float) / 2^45 (double) with unit-size features.
    const T far = is_float ? T(1 << 20) : T(std::ldexp(1.0, 45));
    const Triangle<T> tri{Vec3<T>(far, far, far), Vec3<T>(far + 4, far, far), Vec3<T>(far, far + 4, far)};
    for_each_triangle_method([&](auto m) {
        INFO(m.name);
        const auto h = rayproof::intersect(ray(v3<T>(0, 0, 0), Vec3<T>(far + 1, far + 1, far)), tri, m);
        CHECK(h.has_value());
    });
}

TEMPLATE_TEST_CASE("triangle: NaN and Inf inputs are misses", "[triangle][invalid]", float, double)
{
    using T = TestType;
    using L = std::numeric_limits<T>;
    const Triangle<T> tri0{v3<T>(0, 0, 0), v3<T>(4, 0, 0), v3<T>(0, 4, 0)};
    const Ray<T> r0 = ray(v3<T>(1, 1, 3), v3<T>(0, 0, -1));
    const T specials[] = {L::quiet_NaN(), -L::quiet_NaN(), L::infinity(), -L::infinity()};
    for (int field = 0; field < 17; ++field) {
        for (const T x : specials) {
            Ray<T> r = r0;
            Triangle<T> tri = tri0;
            T* slot = field < 3 ? &r.origin[field] : field < 6 ? &r.direction[field - 3]
                    : field < 9 ? &tri.v0[field - 6] : field < 12 ? &tri.v1[field - 9]
                    : field < 15 ? &tri.v2[field - 12] : field == 15 ? &r.t_min : &r.t_max;
            *slot = x;
            if (field == 15 && x == -L::infinity()) continue; // t_min = -inf is valid
            if (field == 16 && x == L::infinity()) continue;  // t_max = +inf is valid
            INFO("field " << field << " value " << double(x));
            expect_miss_all(r, tri);
        }
    }
    expect_miss_all(ray(v3<T>(1, 1, 3), v3<T>(0, 0, 0)), tri0);            // zero direction
    expect_miss_all(ray(v3<T>(1, 1, 3), v3<T>(-0.0, 0, -0.0)), tri0);       // -0 direction is zero
    expect_miss_all(ray(v3<T>(1, 1, 3), v3<T>(0, 0, -1), T(5), T(5)), tri0); // empty interval
    expect_miss_all(ray(v3<T>(1, 1, 3), v3<T>(0, 0, -1), T(5), T(1)), tri0);
}

TEMPLATE_TEST_CASE("triangle: axis-parallel rays with +0 and -0 components", "[triangle][zero]", float, double)
{
    using T = TestType;
    const T z = T(0), nz = -T(0);
    // Triangles in the three coordinate planes; rays along the normal axis with signed zeros.
    const Triangle<T> txy{v3<T>(0, 0, 0), v3<T>(4, 0, 0), v3<T>(0, 4, 0)};
    const Triangle<T> tyz{v3<T>(0, 0, 0), v3<T>(0, 4, 0), v3<T>(0, 0, 4)};
    const Triangle<T> tzx{v3<T>(0, 0, 0), v3<T>(0, 0, 4), v3<T>(4, 0, 0)};
    for (const T a : {z, nz}) {
        for (const T b : {z, nz}) {
            for (const T sgn : {T(1), T(-1)}) {
                const Vec3<T> dz(a, b, -sgn), dx(-sgn, a, b), dy(a, -sgn, b);
                for_each_triangle_method([&](auto m) {
                    INFO(m.name << " a=" << double(a) << " b=" << double(b) << " sgn=" << double(sgn));
                    // Interior points.
                    CHECK(rayproof::occluded(ray(v3<T>(1, 1, 2 * sgn), dz), txy, m));
                    CHECK(rayproof::occluded(ray(v3<T>(2 * sgn, 1, 1), dx), tyz, m));
                    CHECK(rayproof::occluded(ray(v3<T>(1, 2 * sgn, 1), dy), tzx, m));
                    // Off the triangle.
                    CHECK_FALSE(rayproof::occluded(ray(v3<T>(3, 3, 2 * sgn), dz), txy, m));
                    CHECK_FALSE(rayproof::occluded(ray(v3<T>(-1, 1, 2 * sgn), dz), txy, m));
                });
                // Edges and vertices (closed triangle): certified and watertight hit.
                for (const auto& o : {v3<T>(0, 1, 2 * sgn), v3<T>(1, 0, 2 * sgn), v3<T>(2, 2, 2 * sgn),
                                      v3<T>(0, 0, 2 * sgn), v3<T>(4, 0, 2 * sgn), v3<T>(0, 4, 2 * sgn)}) {
                    INFO(str(o) << " dir " << str(dz));
                    CHECK(rayproof::occluded(ray(o, dz), txy, tmethod::certified));
                    CHECK(rayproof::occluded(ray(o, dz), txy, tmethod::watertight));
                    const auto h = rayproof::intersect(ray(o, dz), txy, tmethod::certified);
                    REQUIRE(h.has_value());
                    CHECK(h->t == T(2));
                    CHECK(h->t_error <= std::ldexp(T(2), -45));
                }
            }
        }
    }
}

TEMPLATE_TEST_CASE("triangle: occluded equals intersect.has_value()", "[triangle][consistency]", float, double)
{
    using T = TestType;
    Rng rng(rayproof_test::test_seed(), 33);
    for (int k = 0; k < 4000; ++k) {
        const auto [r, tri] = random_triangle_case<T>(rng);
        for_each_triangle_method([&, &r = r, &tri = tri](auto m) {
            INFO(m.name << " " << describe(r, tri));
            const auto h = rayproof::intersect(r, tri, m);
            CHECK(h.has_value() == rayproof::occluded(r, tri, m));
            if (h) {
                CHECK(std::abs(h->t) <= std::numeric_limits<T>::max());
                CHECK(h->t >= r.t_min);
                CHECK(h->t <= r.t_max);
                CHECK(std::abs(glm::length(widen<double>(h->normal)) - 1.0) < 1e-5);
            }
        });
    }
}

TEMPLATE_TEST_CASE("moller_trumbore: a crack between two triangles sharing an edge", "[triangle][moller_trumbore]",
                   float, double)
{
    using T = TestType;
    // Found by search with the construction of "triangle: rays crossing an edge shared by two
    // triangles" (aimed at the edge point (7.75, 7.75, 0) of the diagonal q0-q2): the exact
    // line crosses the quad through one of the triangles, Moller-Trumbore misses both.
    const Vec3<T> q0(0, 0, 0), q1(8, 0, 1), q2(8, 8, 0), q3(0, 8, 2);
    const Triangle<T> a{q0, q1, q2}, b{q0, q2, q3};
    const Ray<T> r = std::is_same_v<T, float>
        ? ray(Vec3<T>(T(0x1.c4ca8ep+2), T(0x1.00676p+3), T(0x1.27d926p+1)),
              Vec3<T>(T(0x1.59ab96p-1), T(-0x1.0cebf8p-2), T(-0x1.27d926p+1)))
        : ray(Vec3<T>(T(0x1.c4ca8d2cc2d0ep+2), T(0x1.00675fb9a438ep+3), T(0x1.27d926e74fd71p+1)),
              Vec3<T>(T(0x1.59ab9699e978ep-1), T(-0x1.0cebf734871c9p-2), T(-0x1.27d926e74fd71p+1)));
    INFO(describe(r, a));
    CHECK(int(ExactTriangle(r, a).hit(r)) + int(ExactTriangle(r, b).hit(r)) == 1);
    CHECK_FALSE(rayproof::occluded(r, a, tmethod::moller_trumbore));
    CHECK_FALSE(rayproof::occluded(r, b, tmethod::moller_trumbore));
    CHECK(int(rayproof::occluded(r, a, tmethod::certified)) + int(rayproof::occluded(r, b, tmethod::certified)) == 1);
    CHECK((rayproof::occluded(r, a, tmethod::watertight) || rayproof::occluded(r, b, tmethod::watertight)));
}
