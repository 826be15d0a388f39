// lib/tests/test_bezier.cpp — bicubic patches: de Casteljau evaluation and derivatives against
// Bernstein sums, halving (reproduces the surface; exact on dyadic data), the control box, the
// normal and its fallback at collapsed edges, the accel's boxes, and both ray–patch methods on
// a flat patch, a paraboloid piece, interval ends, invalid inputs, and occluded == intersect.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "test_bezier_support.hpp"

using namespace rayproof_bezier_test;
namespace bm = rayproof::bezier_method;
using rayproof::evaluate;

namespace {

template <class T>
T gam(int n)
{
    return rayproof::detail::gamma<T>(n);
}

// The plane z = 0 in Bézier form: P_ij = (i, j, 0), i.e. S(u, v) = (3u, 3v, 0), S_u × S_v = +z.
template <class T>
BicubicPatch<T> flat_patch()
{
    BicubicPatch<T> p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) p.P[i][j] = Vec3<T>(T(i), T(j), T(0));
    return p;
}

// z = x² + y² over [-1, 1]²: x = 2u - 1, y = 2v - 1 (linear, so control x_i = -1 + 2i/3) and
// z = f(u) + f(v), f(t) = (2t - 1)², whose cubic Bernstein coefficients are (1, -1/3, -1/3, 1);
// hence z_ij = a_i + a_j. (-1/3 and 2/3 round: the stored patch is the paraboloid up to u.)
template <class T>
BicubicPatch<T> paraboloid_patch()
{
    const double a[4] = {1, -1.0 / 3, -1.0 / 3, 1};
    BicubicPatch<T> p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            p.P[i][j] = Vec3<T>(T(-1 + 2.0 * i / 3), T(-1 + 2.0 * j / 3), T(a[i] + a[j]));
    return p;
}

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

} // namespace

TEMPLATE_TEST_CASE("bezier: de Casteljau evaluation and derivatives match the Bernstein sums", "[bezier]", float,
                   double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 401);
    for (int n = 0; n < 200; ++n) {
        const BicubicPatch<T> p = random_patch<T>(rng, rng.uniform(0.1, 100));
        const T bound = rayproof::evaluation_error_bound(p);
        const T m = rayproof::max_abs_coordinate(p);
        for (int k = 0; k < 20; ++k) {
            const T u = T(rng.uniform()), v = T(rng.uniform());
            CAPTURE(n, k, double(u), double(v));
            CHECK(max_norm(wide(evaluate(p, u, v)) - bernstein_eval(p, LD(u), LD(v))) <= LD(bound));
            // Derivatives: 3·(a 5-level net of differences |Δ| <= 2M) + the final product.
            const LD dbound = LD(6 * m * gam<T>(20));
            CHECK(max_norm(wide(rayproof::derivative_u(p, u, v)) - bernstein_eval(p, LD(u), LD(v), 1)) <= dbound);
            CHECK(max_norm(wide(rayproof::derivative_v(p, u, v)) - bernstein_eval(p, LD(u), LD(v), 2)) <= dbound);
        }
        // Corners are the control points, bit for bit.
        CHECK(evaluate(p, T(0), T(0)) == p.P[0][0]);
        CHECK(evaluate(p, T(1), T(0)) == p.P[3][0]);
        CHECK(evaluate(p, T(0), T(1)) == p.P[0][3]);
        CHECK(evaluate(p, T(1), T(1)) == p.P[3][3]);
        // A boundary shared with the same parametrisation evaluates identically in both patches.
        BicubicPatch<T> q = random_patch<T>(rng);
        for (int j = 0; j < 4; ++j) q.P[0][j] = p.P[3][j];
        for (int k = 0; k < 10; ++k) {
            const T v = T(rng.uniform());
            CHECK(evaluate(p, T(1), v) == evaluate(q, T(0), v));
        }
    }
}

TEMPLATE_TEST_CASE("bezier: halving reproduces the surface and is exact on dyadic data", "[bezier]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 402);
    for (int n = 0; n < 100; ++n) {
        const BicubicPatch<T> p = random_patch<T>(rng, rng.uniform(0.5, 50));
        const auto [lu, hu] = rayproof::split_u(p);
        const auto [lv, hv] = rayproof::split_v(p);
        // The halves' control points are within 3uM + 3η of the exact ones, so their surfaces are
        // within that of the exact halves; plus the evaluation bounds of both sides.
        const LD bound = LD(3 * rayproof::detail::unit_roundoff<T>() * rayproof::max_abs_coordinate(p)) +
                         2 * LD(rayproof::evaluation_error_bound(p)) + LD(1e-30);
        for (int k = 0; k < 10; ++k) {
            const T s = T(rng.uniform()), t = T(rng.uniform());
            CAPTURE(n, k, double(s), double(t));
            CHECK(max_norm(bernstein_eval(lu, LD(s), LD(t)) - bernstein_eval(p, LD(s) / 2, LD(t))) <= bound);
            CHECK(max_norm(bernstein_eval(hu, LD(s), LD(t)) - bernstein_eval(p, (1 + LD(s)) / 2, LD(t))) <= bound);
            CHECK(max_norm(bernstein_eval(lv, LD(s), LD(t)) - bernstein_eval(p, LD(s), LD(t) / 2)) <= bound);
            CHECK(max_norm(bernstein_eval(hv, LD(s), LD(t)) - bernstein_eval(p, LD(s), (1 + LD(t)) / 2)) <= bound);
        }
        CHECK(lu.P[3][1] == hu.P[0][1]); // the halves share their common boundary exactly
        CHECK(lv.P[2][3] == hv.P[2][0]);
    }
    // Integer control points |x| <= 2^10: every sum is exact (well below 2^(p-3)), so the halves
    // equal the real-arithmetic de Casteljau split, computed here exactly in integers scaled by 8.
    for (int n = 0; n < 100; ++n) {
        std::int64_t c[4][4][3];
        BicubicPatch<T> p;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                for (int k = 0; k < 3; ++k) c[i][j][k] = rng.integer(-1024, 1024);
                p.P[i][j] = Vec3<T>(T(c[i][j][0]), T(c[i][j][1]), T(c[i][j][2]));
            }
        const auto halves = rayproof::split_u(p);
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 3; ++k) {
                const std::int64_t a = c[0][j][k], b = c[1][j][k], d = c[2][j][k], e = c[3][j][k];
                // 8 × {a, (a+b)/2, (a+2b+d)/4, (a+3b+3d+e)/8} and the mirrored right half.
                const std::int64_t left[4] = {8 * a, 4 * (a + b), 2 * (a + 2 * b + d), a + 3 * b + 3 * d + e};
                const std::int64_t right[4] = {a + 3 * b + 3 * d + e, 2 * (b + 2 * d + e), 4 * (d + e), 8 * e};
                for (int i = 0; i < 4; ++i) {
                    CHECK(halves.first.P[i][j][k] == T(left[i]) / T(8));
                    CHECK(halves.second.P[i][j][k] == T(right[i]) / T(8));
                }
            }
    }
}

TEMPLATE_TEST_CASE("bezier: the control box contains the patch", "[bezier]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 403);
    for (int n = 0; n < 100; ++n) {
        const BicubicPatch<T> p = random_patch<T>(rng, rng.uniform(0.1, 100));
        const rayproof::Box<T> b = rayproof::bounding_box(p);
        for (int k = 0; k < 3; ++k) { // exactly the control points' extremes
            T lo = p.P[0][0][k], hi = lo;
            for (const auto& row : p.P)
                for (const auto& q : row) {
                    lo = std::min(lo, q[k]);
                    hi = std::max(hi, q[k]);
                }
            CHECK(b.lo[k] == lo);
            CHECK(b.hi[k] == hi);
        }
        for (int s = 0; s < 50; ++s) {
            const LD u = LD(rng.uniform()), v = LD(rng.uniform());
            const V3L x = bernstein_eval(p, u, v); // the exact surface point (to ~1e-18)
            const LD slack = LD(1e-15) * LD(rayproof::max_abs_coordinate(p));
            for (int k = 0; k < 3; ++k) {
                CHECK(x[k] >= LD(b.lo[k]) - slack);
                CHECK(x[k] <= LD(b.hi[k]) + slack);
            }
            // Computed points: inside up to the evaluation bound.
            const Vec3<T> y = evaluate(p, T(u), T(v));
            const T e = rayproof::evaluation_error_bound(p);
            for (int k = 0; k < 3; ++k) CHECK((y[k] >= b.lo[k] - e && y[k] <= b.hi[k] + e));
        }
    }
    BicubicPatch<T> bad = flat_patch<T>();
    bad.P[2][1].y = std::numeric_limits<T>::quiet_NaN();
    CHECK(rayproof::is_empty(rayproof::bounding_box(bad)));
    CHECK_FALSE(rayproof::is_valid(bad));
    CHECK(rayproof::is_valid(flat_patch<T>()));
}

TEMPLATE_TEST_CASE("bezier: accel leaf boxes contain their exact sub-patches", "[bezier]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 404);
    std::vector<BicubicPatch<T>> patches = rayproof::make_teapot<T>();
    for (int n = 0; n < 8; ++n) patches.push_back(random_patch<T>(rng, rng.uniform(0.5, 20)));
    for (const auto& p : patches) {
        const BezierPatchAccel<T> acc(p);
        REQUIRE(acc.valid);
        REQUIRE(acc.leaf_count >= 1);
        CHECK(acc.nodes[0].u0 == 0);
        CHECK(acc.nodes[0].v1 == 1);
        for (const auto& node : acc.nodes) {
            if (!node.leaf()) {
                for (int c = 0; c < 4; ++c) {
                    const auto& ch = acc.nodes[node.first_child + c];
                    for (int k = 0; k < 3; ++k) CHECK((node.box.lo[k] <= ch.box.lo[k] && ch.box.hi[k] <= node.box.hi[k]));
                }
                continue;
            }
            for (int s = 0; s < 6; ++s) {
                const LD u = LD(node.u0) + LD(node.u1 - node.u0) * LD(rng.uniform());
                const LD v = LD(node.v0) + LD(node.v1 - node.v0) * LD(rng.uniform());
                const V3L x = bernstein_eval(p, u, v);
                for (int k = 0; k < 3; ++k)
                    CHECK((x[k] >= LD(node.box.lo[k]) && x[k] <= LD(node.box.hi[k])));
            }
        }
    }
}

TEMPLATE_TEST_CASE("bezier: the normal and its fallback at collapsed edges", "[bezier]", float, double)
{
    using T = TestType;
    const Vec3<T> fb(T(0), T(-1), T(0));
    CHECK(rayproof::normal(flat_patch<T>(), T(0.3), T(0.7), fb) == Vec3<T>(0, 0, 1));
    // Paraboloid: unit(-2x, -2y, 1) (S_u × S_v = (-8x, -8y, 4)).
    const BicubicPatch<T> par = paraboloid_patch<T>();
    for (const double u : {0.0, 0.2, 0.5, 0.9, 1.0})
        for (const double v : {0.0, 0.35, 1.0}) {
            const double x = 2 * u - 1, y = 2 * v - 1, l = std::sqrt(4 * x * x + 4 * y * y + 1);
            const Vec3<T> n = rayproof::normal(par, T(u), T(v), fb);
            CHECK(std::fabs(double(n.x) + 2 * x / l) <= 64 * std::numeric_limits<T>::epsilon());
            CHECK(std::fabs(double(n.y) + 2 * y / l) <= 64 * std::numeric_limits<T>::epsilon());
            CHECK(std::fabs(double(n.z) - 1 / l) <= 64 * std::numeric_limits<T>::epsilon());
        }
    // The teapot's collapsed edges (row 0 of the lid knob 20-23 and the bottom 28-31 is a single
    // point): at u = 0 the fallback gives the limit normal, ±z there, and it agrees with the
    // normal just inside the patch.
    const auto pot = rayproof::make_teapot<T>();
    for (const int k : {20, 21, 22, 23, 28, 29, 30, 31})
        for (const double v : {0.0, 0.3, 0.5, 1.0}) {
            CAPTURE(k, v);
            const Vec3<T> n0 = rayproof::normal(pot[k], T(0), T(v), fb);
            const Vec3<T> n1 = rayproof::normal(pot[k], T(1e-3), T(v), fb);
            CHECK(std::fabs(double(n0.x)) <= 1e-6);
            CHECK(std::fabs(double(n0.y)) <= 1e-6);
            CHECK(std::fabs(std::fabs(double(n0.z)) - 1) <= 1e-6);
            CHECK(double(glm::dot(n0, n1)) >= 0.999);
            CHECK(double(glm::dot(n0, n0)) == Approx(1).epsilon(1e-6));
        }
    // The same collapsed edge at u = 1 (the net reversed in u): the sign follows the limit too.
    BicubicPatch<T> rev;
    for (int i = 0; i < 4; ++i) rev.P[i] = pot[20].P[3 - i];
    const Vec3<T> a = rayproof::normal(rev, T(1), T(0.4), fb), b = rayproof::normal(rev, T(1 - 1e-3), T(0.4), fb);
    CHECK(double(glm::dot(a, b)) >= 0.999);
    // Fully degenerate patch (one point): the given fallback.
    BicubicPatch<T> point;
    for (auto& row : point.P)
        for (auto& q : row) q = v3<T>(1, 2, 3);
    CHECK(rayproof::normal(point, T(0.5), T(0.5), fb) == fb);
    CHECK(rayproof::normal(flat_patch<T>(), std::numeric_limits<T>::quiet_NaN(), T(0.5), fb) == fb);
}

TEMPLATE_TEST_CASE("bezier: a flat patch is hit exactly where the plane is", "[bezier]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 405);
    // The plane z = 0 (P_ij = (i, j, 0)) and a tilted one c + i a + j b.
    const BicubicPatch<T> flat = flat_patch<T>();
    BicubicPatch<T> tilted;
    const Vec3<double> c(0.5, -1, 2), a(0.75, 0.25, -0.5), b(-0.25, 1, 0.5);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) tilted.P[i][j] = Vec3<T>(c + double(i) * a + double(j) * b);
    const Vec3<double> tn = glm::normalize(glm::cross(a, b));
    const BicubicPatch<T>* cases[2] = {&flat, &tilted};
    for (const BicubicPatch<T>* p : cases) {
        const BezierPatchAccel<T> acc(*p);
        CHECK(acc.leaf_count == 1); // flat: no subdivision
        const bool is_flat = p == &flat;
        for (int n = 0; n < 300; ++n) {
            const double u = rng.uniform(), v = rng.uniform();
            const Vec3<double> target = is_flat ? Vec3<double>(3 * u, 3 * v, 0) : c + 3 * u * a + 3 * v * b;
            const Vec3<double> nrm = is_flat ? Vec3<double>(0, 0, 1) : tn;
            Vec3<double> w = random_unit(rng);
            if (std::fabs(glm::dot(w, nrm)) < 0.2) w = glm::normalize(w + nrm * (glm::dot(w, nrm) < 0 ? -1.0 : 1.0));
            const Vec3<T> o(target + rng.uniform(0.5, 20) * w);
            const Ray<T> r = ray(o, Vec3<T>(target) - o);
            for_each_bezier_method([&](auto m) {
                INFO(m.name << " " << describe(r));
                BezierDiagnostics d;
                const auto h = rayproof::intersect(r, acc, m, &d);
                REQUIRE(h.has_value());
                CHECK(rayproof::occluded(r, acc, m));
                CHECK_FALSE(d.unresolved());
                const T tol = rayproof::bezier_tolerance(r, acc);
                CHECK(double(tol) == d.tolerance);
                CHECK(hit_residual(r, *p, *h) <= 4 * LD(tol));
                // The exact plane point: t = 1 (target = o + d) within the tolerance along the ray.
                const double cosang = std::fabs(glm::dot(glm::normalize(widen<double>(r.direction)), nrm));
                CHECK(std::fabs(double(h->t) - 1) * glm::length(widen<double>(r.direction)) * cosang <= 4 * double(tol));
                CHECK(std::fabs(double(h->u) - u) <= 1e-3);
                CHECK(std::fabs(double(h->v) - v) <= 1e-3);
                CHECK(double(glm::dot(widen<double>(h->normal), nrm)) >= 1 - 1e-5);
                CHECK(h->primitive == rayproof::no_primitive);
                CHECK(h->t_error == std::numeric_limits<T>::infinity());
            });
        }
        // Rays beside the patch (the plane outside [0,1]²) miss.
        for (int n = 0; n < 100; ++n) {
            const double u = rng.coin() ? rng.uniform(1.05, 2) : rng.uniform(-1, -0.05), v = rng.uniform(-1, 2);
            const Vec3<double> target = is_flat ? Vec3<double>(3 * u, 3 * v, 0) : c + 3 * u * a + 3 * v * b;
            const Vec3<double> nrm = is_flat ? Vec3<double>(0, 0, 1) : tn;
            const Vec3<T> o(target + rng.uniform(0.5, 20) * nrm);
            const Ray<T> r = ray(o, Vec3<T>(target) - o);
            for_each_bezier_method([&](auto m) {
                INFO(m.name << " " << describe(r));
                CHECK_FALSE(rayproof::intersect(r, acc, m).has_value());
                CHECK_FALSE(rayproof::occluded(r, acc, m));
            });
        }
    }
}

TEMPLATE_TEST_CASE("bezier: interval ends on a flat patch", "[bezier]", float, double)
{
    using T = TestType;
    const BezierPatchAccel<T> acc(flat_patch<T>());
    const Vec3<T> o = v3<T>(1.25, 1.5, 2), d = v3<T>(0, 0, -1); // hits at t = 2, (u, v) = (5/12, 1/2)
    for_each_bezier_method([&](auto m) {
        INFO(m.name);
        auto h = rayproof::intersect(ray(o, d), acc, m);
        REQUIRE(h.has_value());
        CHECK_THAT(h->t, Catch::Matchers::WithinULP(T(2), 4));
        CHECK(std::fabs(double(h->u) - 5.0 / 12) <= 1e-5);
        CHECK(std::fabs(double(h->v) - 0.5) <= 1e-5);
        CHECK(rayproof::intersect(ray(o, d, T(1.5), T(2.5)), acc, m).has_value());
        CHECK_FALSE(rayproof::intersect(ray(o, d, T(0), T(1.9)), acc, m).has_value());
        CHECK_FALSE(rayproof::intersect(ray(o, d, T(2.1), T(5)), acc, m).has_value());
        CHECK_FALSE(rayproof::occluded(ray(o, d, T(2.1), T(5)), acc, m));
        CHECK_FALSE(rayproof::intersect(ray(o, -d), acc, m).has_value()); // pointing away
        CHECK(rayproof::intersect(ray(o, -d, -std::numeric_limits<T>::infinity(), T(0)), acc, m).has_value());
        // Direction need not be unit: t scales.
        auto h2 = rayproof::intersect(ray(o, T(4) * d), acc, m);
        REQUIRE(h2.has_value());
        CHECK_THAT(h2->t, Catch::Matchers::WithinULP(T(0.5), 4));
    });
}

TEMPLATE_TEST_CASE("bezier: a paraboloid piece against the implicit surface", "[bezier]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 406);
    const BicubicPatch<T> p = paraboloid_patch<T>();
    const BezierPatchAccel<T> acc(p);
    int checked = 0;
    for (int n = 0; n < 400; ++n) {
        // Rays toward a point of the bowl from above or from the side (two crossings).
        const double x0 = rng.uniform(-0.95, 0.95), y0 = rng.uniform(-0.95, 0.95);
        const Vec3<double> target(x0, y0, x0 * x0 + y0 * y0);
        const Vec3<double> grad(-2 * x0, -2 * y0, 1);
        Vec3<double> w = random_unit(rng);
        if (glm::dot(w, grad) < 0) w = -w; // from the inside of the bowl (the side S_u × S_v points to)
        const Vec3<T> o(target + rng.uniform(0.5, 5) * w);
        const Ray<T> r = ray(o, Vec3<T>(target) - o);
        // The exact first root of |x|,|y| <= 1 on the implicit z = x² + y², in long double.
        const V3L O = wide(r.origin), D = wide(r.direction);
        const LD A = D.x * D.x + D.y * D.y, B = 2 * (O.x * D.x + O.y * D.y) - D.z, C = O.x * O.x + O.y * O.y - O.z;
        std::vector<LD> roots;
        if (A == 0) roots.push_back(-C / B);
        else if (B * B - 4 * A * C >= 0) {
            const LD s = std::sqrt(B * B - 4 * A * C);
            roots.push_back((-B - s) / (2 * A));
            roots.push_back((-B + s) / (2 * A));
        }
        LD t_exact = -1;
        for (const LD t : roots) {
            const V3L q = O + t * D;
            if (t > 0 && std::fabs(q.x) <= 1 && std::fabs(q.y) <= 1) {
                t_exact = t;
                break;
            }
        }
        if (!(t_exact > 0)) continue; // rounding of the target made a grazing ray miss
        const V3L q = O + t_exact * D;
        const V3L g(-2 * q.x, -2 * q.y, 1);
        const LD cosang = std::fabs(glm::dot(g, D)) / (std::sqrt(glm::dot(g, g)) * std::sqrt(glm::dot(D, D)));
        if (cosang < 0.1) continue; // grazing: tolerance along the ray unbounded
        ++checked;
        for_each_bezier_method([&](auto m) {
            INFO(m.name << " " << describe(r) << " t_exact " << double(t_exact));
            const auto h = rayproof::intersect(r, acc, m);
            REQUIRE(h.has_value());
            CHECK(rayproof::occluded(r, acc, m));
            const T tol = rayproof::bezier_tolerance(r, acc);
            CHECK(hit_residual(r, p, *h) <= 4 * LD(tol));
            // Distance to the implicit surface along the ray: the patch tolerance (4·tol in the
            // max-norm, so 4√3·tol) plus the rounding of the stored control points (~u), over the
            // incidence.
            const LD along = std::fabs(LD(h->t) - t_exact) * std::sqrt(glm::dot(D, D));
            CHECK(along * cosang <= 8 * LD(tol));
            CHECK(std::fabs(LD(h->u) - (q.x + 1) / 2) <= 1e-3);
            CHECK(std::fabs(LD(h->v) - (q.y + 1) / 2) <= 1e-3);
            const V3L gn = g / std::sqrt(glm::dot(g, g));
            CHECK(glm::dot(wide(h->normal), gn) >= LD(1 - 1e-4));
        });
    }
    CHECK(checked > 300);
}

TEMPLATE_TEST_CASE("bezier: invalid inputs are misses", "[bezier]", float, double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const BezierPatchAccel<T> acc(flat_patch<T>());
    const Vec3<T> o = v3<T>(1.25, 1.5, 2), d = v3<T>(0, 0, -1);
    std::vector<Ray<T>> bad = {
        ray(Vec3<T>(nan, o.y, o.z), d),    ray(Vec3<T>(o.x, inf, o.z), d), ray(o, Vec3<T>(0, nan, -1)),
        ray(o, Vec3<T>(0, 0, -inf)),       ray(o, Vec3<T>(0, 0, 0)),       ray(o, d, nan, T(5)),
        ray(o, d, T(0), nan),              ray(o, d, T(3), T(3)),          ray(o, d, T(3), T(1)),
        ray(o, Vec3<T>(-T(0), T(0), -T(0)))};
    for_each_bezier_method([&](auto m) {
        INFO(m.name);
        REQUIRE(rayproof::intersect(ray(o, d), acc, m).has_value());
        for (const auto& r : bad) {
            INFO(describe(r));
            BezierDiagnostics diag;
            CHECK_FALSE(rayproof::intersect(r, acc, m, &diag).has_value());
            CHECK_FALSE(rayproof::occluded(r, acc, m));
            CHECK_FALSE(diag.unresolved());
        }
        for (const T x : {nan, inf, -inf}) {
            BicubicPatch<T> p = flat_patch<T>();
            p.P[1][2].z = x;
            const BezierPatchAccel<T> a(p);
            CHECK_FALSE(a.valid);
            CHECK_FALSE(rayproof::intersect(ray(o, d), a, m).has_value());
            CHECK_FALSE(rayproof::occluded(ray(o, d), a, m));
            CHECK_FALSE(rayproof::intersect(ray(o, d), p, m).has_value()); // the one-off overload
        }
        const BezierPatchAccel<T> empty; // default-constructed: never hit
        CHECK_FALSE(rayproof::intersect(ray(o, d), empty, m).has_value());
    });
    CHECK(std::isnan(rayproof::bezier_tolerance(ray(o, Vec3<T>(0, 0, 0)), acc)));
    CHECK_THROWS_AS(BezierPatchAccel<T>(flat_patch<T>(), rayproof::BezierAccelOptions{0.0, 6}), std::invalid_argument);
    CHECK_THROWS_AS(BezierPatchAccel<T>(flat_patch<T>(), rayproof::BezierAccelOptions{0.1, 11}), std::invalid_argument);
}

TEMPLATE_TEST_CASE("bezier: occluded == intersect().has_value() and the diagnostics add up", "[bezier]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 407);
    std::vector<BicubicPatch<T>> patches;
    for (int n = 0; n < 12; ++n) patches.push_back(random_patch<T>(rng, rng.uniform(0.5, 10)));
    const auto pot = rayproof::make_teapot<T>();
    for (const int k : {0, 5, 12, 17, 20, 26, 30}) patches.push_back(pot[k]);
    for (const auto& p : patches) {
        const BezierPatchAccel<T> acc(p);
        const rayproof::Box<T> b = rayproof::bounding_box(p);
        const Vec3<double> lo = widen<double>(b.lo), hi = widen<double>(b.hi);
        const double size = glm::length(hi - lo);
        for (int n = 0; n < 150; ++n) {
            // One draw per statement: argument evaluation order differs between compilers.
            Vec3<double> target;
            target.x = rng.uniform(lo.x, hi.x);
            target.y = rng.uniform(lo.y, hi.y);
            target.z = rng.uniform(lo.z, hi.z);
            const double dist = size * rng.uniform(0.1, 3);
            const Vec3<T> o(target + dist * random_unit(rng));
            Ray<T> r = ray(o, Vec3<T>(target) - o);
            if (rng.below(4) == 0) r.t_max = T(rng.uniform(0.5, 1.5));
            if (rng.below(4) == 0) r.t_min = T(rng.uniform(0.2, 0.9));
            for_each_bezier_method([&](auto m) {
                INFO(m.name << " " << describe(r));
                BezierDiagnostics d;
                const auto h = rayproof::intersect(r, acc, m, &d);
                CHECK(rayproof::occluded(r, acc, m) == h.has_value());
                if (h) {
                    CHECK(d.accepted >= 1);
                    CHECK(h->t > r.t_min);
                    CHECK(h->t <= r.t_max);
                    CHECK((h->u >= 0 && h->u <= 1 && h->v >= 0 && h->v <= 1));
                    CHECK(hit_residual(r, p, *h) <= 4 * LD(d.tolerance));
                    CHECK(double(glm::dot(h->normal, h->normal)) == Approx(1).epsilon(1e-5));
                } else {
                    CHECK(d.accepted == 0);
                }
                if (std::string(m.name) == "newton") // every leaf run ends in exactly one way
                    CHECK(d.accepted + d.rejected + d.no_root + d.not_converged + d.excluded == d.leaves_entered);
            });
        }
    }
}

TEMPLATE_TEST_CASE("bezier: a failing iteration is reported and never a silent miss", "[bezier]", float, double)
{
    using T = TestType;
    // A ray tangent to the paraboloid at its vertex (a double root at t = 2): Newton converges
    // only linearly there, clipping cannot separate the two coinciding roots. Either method must
    // report the hit or flag the query as unresolved.
    const BezierPatchAccel<T> acc(paraboloid_patch<T>());
    for (const double y : {0.0, 0.25, -0.5}) {
        const Ray<T> r = ray(v3<T>(-2, y, y * y), v3<T>(1, 0, 0));
        for_each_bezier_method([&](auto m) {
            INFO(m.name << " " << describe(r));
            BezierDiagnostics d;
            const auto h = rayproof::intersect(r, acc, m, &d);
            CHECK((h.has_value() || d.unresolved()));
            if (h) CHECK(hit_residual(r, acc.patch, *h) <= 4 * LD(d.tolerance));
        });
    }
}
