// lib/tests/test_triangle_watertight.cpp — the watertight method's contract: its inside test is the
// exact predicate on the sheared coordinates it computes, and its t_error encloses the exact t of
// the original triangle's plane.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <rayproof/detail/triangle_watertight.hpp>

#include "test_triangle_support.hpp"

using namespace rayproof_tri_test;
namespace tmethod = rayproof::triangle_method;

namespace {

// The exact closed 2D point-in-triangle predicate of the origin against the sheared vertices
// (x_i, y_i) as the method rounds them: signs of x_k y_j - y_k x_j not mixed, not all zero.
template <class T>
bool sheared_inside(const Ray<T>& r, const Triangle<T>& tri)
{
    namespace d = rayproof::detail;
    const auto s = d::make_watertight_shear(r.direction);
    const Vec3<T> v[3] = {tri.v0, tri.v1, tri.v2};
    const auto w = d::make_watertight_vertices(r.origin, v, s);
    constexpr int j[3] = {1, 2, 0}, k[3] = {2, 0, 1};
    bool pos = false, neg = false;
    for (int i = 0; i < 3; ++i) {
        const int sg = (X(double(w.x[k[i]])) * X(double(w.y[j[i]])) - X(double(w.y[k[i]])) * X(double(w.x[j[i]]))).sign();
        pos = pos || sg > 0;
        neg = neg || sg < 0;
    }
    return !(pos && neg) && (pos || neg);
}

} // namespace

TEMPLATE_TEST_CASE("watertight: inside test is the exact sheared predicate; t_error encloses t", "[triangle][watertight]",
                   float, double)
{
    using T = TestType;
    Rng rng(rayproof_test::test_seed(), 51);
    int finite_bounds = 0, hits = 0;
    double worst_rel = 0;
    for (int n = 0; n < 20000; ++n) {
        const auto [r, tri] = random_triangle_case<T>(rng);
        if (!valid_inputs(r, tri)) continue;
        INFO(describe(r, tri));
        const auto h = rayproof::intersect(r, tri, tmethod::watertight);
        const bool inside = sheared_inside(r, tri);
        if (h) {
            ++hits;
            CHECK(inside);
            const ExactTriangle x(r, tri);
            CHECK(x.encloses(double(h->t), double(h->t_error)));
            if (std::isfinite(double(h->t_error))) {
                ++finite_bounds;
                if (h->t != T(0)) worst_rel = std::max(worst_rel, double(h->t_error) / std::abs(double(h->t)));
            }
        } else if (inside) {
            // A miss with the inside test passed must come from the interval test on the computed
            // t: the exact t is then near an interval end (or the projection nearly degenerate).
            const ExactTriangle x(r, tri);
            if (x.line_hits && x.hit(r)) {
                const double t = x.t_approx();
                const double margin = 1e-3 * std::abs(t) + 1e-30;
                const bool well_inside = t - margin > double(r.t_min) && t + margin <= double(r.t_max);
                const double mag = std::abs(x.m.approx());
                const double scale = glm::length(widen<double>(r.direction)) *
                                     glm::length(glm::cross(widen<double>(tri.v1 - tri.v0), widen<double>(tri.v2 - tri.v0)));
                if (well_inside && mag > 1e-3 * scale) CHECK(false);
            }
        }
    }
    CAPTURE(hits, finite_bounds, worst_rel);
    CHECK(finite_bounds > hits / 2);
}

TEMPLATE_TEST_CASE("watertight: t_error on a well-shaped hit is pbrt-sized", "[triangle][watertight]", float, double)
{
    using T = TestType;
    const Triangle<T> tri{Vec3<T>(0, 0, 0), Vec3<T>(4, 0, 0), Vec3<T>(0, 4, 0)};
    const Ray<T> r{Vec3<T>(T(1.25), T(0.75), T(3)), Vec3<T>(T(0.1), T(0.2), T(-1)), T(0), std::numeric_limits<T>::infinity()};
    const auto h = rayproof::intersect(r, tri, tmethod::watertight);
    REQUIRE(h.has_value());
    CHECK(ExactTriangle(r, tri).encloses(double(h->t), double(h->t_error)));
    // A few hundred u|t| at most for this unit-scale configuration.
    CHECK(h->t_error <= T(512) * std::numeric_limits<T>::epsilon() * h->t);
}

TEST_CASE("watertight double: edge functions whose products underflow take the exact fallback", "[triangle][watertight]")
{
    // Sheared coordinates ~2^-540: every product x·y underflows to 0 in double, so U = V = W = 0
    // and the exact (ExactFloat) fallback decides; t comes from the long double path.
    const double s = std::ldexp(1.0, -540);
    const Triangle<double> tri{Vec3<double>(0, 0, 0), Vec3<double>(4 * s, 0, 0), Vec3<double>(0, 4 * s, 0)};
    const Ray<double> in{Vec3<double>(s, s, 3 * s), Vec3<double>(0, 0, -1), 0.0, std::numeric_limits<double>::infinity()};
    const auto h = rayproof::intersect(in, tri, tmethod::watertight);
    REQUIRE(h.has_value());
    CHECK(h->t == 3 * s);
    CHECK(ExactTriangle(in, tri).encloses(h->t, h->t_error));
    const Ray<double> out{Vec3<double>(3 * s, 3 * s, 3 * s), Vec3<double>(0, 0, -1), 0.0,
                          std::numeric_limits<double>::infinity()};
    CHECK_FALSE(rayproof::occluded(out, tri, tmethod::watertight));
    const Ray<double> edge{Vec3<double>(2 * s, 2 * s, 3 * s), Vec3<double>(0, 0, -1), 0.0,
                           std::numeric_limits<double>::infinity()};
    CHECK(rayproof::occluded(edge, tri, tmethod::watertight)); // on the hypotenuse: closed
}
