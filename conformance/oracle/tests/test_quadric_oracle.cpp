// conformance/oracle/tests/test_quadric_oracle.cpp — solve_/classify_ quadric, cylinder, cone and
// ellipsoid on cases with closed-form answers (rational roots, roots like 5 - sqrt 2, tangent
// rays, A = 0, finite-extent edges, origins on the surface), every invalid-input rule, the
// float32 clamp, and agreement with an independent slow reference on random and grid cases.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <functional>

#include <catch2/catch.hpp>

#include "quadric_oracle.hpp"
#include "test_planar_util.hpp"

using namespace planar_test;
namespace o = rayproof::oracle;
using o::ConeInput;
using o::CurvedVerdict;
using o::CylinderInput;
using o::EllipsoidInput;
using o::QuadricAnswer;
using o::QuadricInput;

namespace {

CylinderInput cylinder(Point3 base, Point3 axis, double radius, bool finite = false)
{
    return CylinderInput{{base[0], base[1], base[2]}, {axis[0], axis[1], axis[2]}, radius, finite};
}

ConeInput cone(Point3 base, double rb, Point3 apex, double ra)
{
    return ConeInput{{base[0], base[1], base[2]}, rb, {apex[0], apex[1], apex[2]}, ra};
}

EllipsoidInput ellipsoid(Point3 c, Point3 r)
{
    return EllipsoidInput{{c[0], c[1], c[2]}, {r[0], r[1], r[2]}};
}

QuadricInput quadric(double qxx, double qyy, double qzz, double qxy, double qxz, double qyz, Point3 b, double c)
{
    return QuadricInput{qxx, qyy, qzz, qxy, qxz, qyz, {b[0], b[1], b[2]}, c};
}

ExactRoot q5(int s, const Gmpq& x, const Gmpq& r)
{
    return ExactRoot::quadratic(x, s, r);
}

// A hit with exactly the root `want`, at root index `index`.
void check_hit(const QuadricAnswer& a, const ExactRoot& want, int index)
{
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK(compare(a.t, want) == 0);
    CHECK(a.t.is_rational() == want.is_rational());
    CHECK(a.root_index == index);
}

void check_hit(const QuadricAnswer& a, const Gmpq& want, int index)
{
    check_hit(a, ExactRoot(want), index);
}

} // namespace

// ---- closed forms -------------------------------------------------------------------------------

TEST_CASE("cylinder: axis-aligned, rational roots, non-unit vectors", "[quadric][cylinder]")
{
    const CylinderInput z1 = cylinder({0, 0, 0}, {0, 0, 1}, 1);
    const RayInput ray = make_ray({-5, 0, 0}, {1, 0, 0});
    QuadricAnswer a = o::solve_cylinder(ray, z1, f64);
    check_hit(a, Gmpq(4), 0);
    CHECK(a.slope == -1); // entering f < 0
    CHECK_FALSE(a.tangent);
    check_hit(o::solve_cylinder(ray, z1, f32), Gmpq(4), 0);
    RayInput inside = ray;
    inside.t_min = 4;
    a = o::solve_cylinder(inside, z1, f64);
    check_hit(a, Gmpq(6), 1);
    CHECK(a.slope == 1);
    CHECK(o::classify_cylinder(ray, z1, f64) == CurvedVerdict::hit);
    // The axis' length and sign play no part; the base anywhere on the axis line.
    check_hit(o::solve_cylinder(ray, cylinder({0, 0, 7}, {0, 0, -8}, 1), f64), Gmpq(4), 0);
    // Direction (2, 0, 0): t = 2, 3. Direction 3: t = 4/3.
    check_hit(o::solve_cylinder(make_ray({-5, 0, 0}, {2, 0, 0}), z1, f64), Gmpq(2), 0);
    check_hit(o::solve_cylinder(make_ray({-5, 0, 0}, {3, 0, 0}), z1, f64), Gmpq(4, 3), 0);
    // The exact quadratic: A = |d × a|², B = (d × a)·(q0 × a), C = |q0 × a|² - r²|a|².
    const o::RayQuadratic k = o::ray_quadratic(make_ray({-5, 0, 0}, {2, 0, 0}), cylinder({0, 0, 0}, {0, 0, 3}, 1));
    CHECK(k.a == Gmpq(36));
    CHECK(k.b == Gmpq(-90));
    CHECK(k.c == Gmpq(225 - 9));
    CHECK_FALSE(k.has_extent);
}

TEST_CASE("cylinder: irrational roots 5 - sqrt 2 (oblique axis too)", "[quadric][cylinder]")
{
    // (t - 5)² + 0.25 = 2.25.
    QuadricAnswer a = o::solve_cylinder(make_ray({-5, 0.5, 0}, {1, 0, 0}), cylinder({0, 0, 0}, {0, 0, 1}, 1.5), f64);
    check_hit(a, q5(-1, Gmpq(5), Gmpq(2)), 0);
    CHECK_FALSE(a.t.is_rational());
    CHECK(o::to_double(a.t) == 0x1.cafb0ccc0621ap+1);
    // Axis (1, 1, 0) through 0; ray along z through (1, -1): dist² = 2 + z², radius 2: z = ±sqrt 2.
    a = o::solve_cylinder(make_ray({1, -1, -5}, {0, 0, 1}), cylinder({0, 0, 0}, {1, 1, 0}, 2), f64);
    check_hit(a, q5(-1, Gmpq(5), Gmpq(2)), 0);
    RayInput far = make_ray({1, -1, -5}, {0, 0, 1});
    far.t_min = 4;
    check_hit(o::solve_cylinder(far, cylinder({0, 0, 0}, {1, 1, 0}, 2), f64), q5(1, Gmpq(5), Gmpq(2)), 1);
}

TEST_CASE("tangent rays: exact double roots", "[quadric]")
{
    const CylinderInput z1 = cylinder({0, 0, 0}, {0, 0, 1}, 1);
    QuadricAnswer a = o::solve_cylinder(make_ray({-5, 1, 0}, {1, 0, 0}), z1, f64);
    check_hit(a, Gmpq(5), 0);
    CHECK(a.tangent);
    CHECK(a.slope == 0);
    CHECK(o::solve_cylinder(make_ray({-5, up(1.0), 0}, {1, 0, 0}), z1, f64).verdict == CurvedVerdict::miss);
    a = o::solve_cylinder(make_ray({-5, down(1.0), 0}, {1, 0, 0}), z1, f64);
    REQUIRE(a.verdict == CurvedVerdict::hit);
    CHECK_FALSE(a.tangent);
    // t_min at the double root excludes it; t_max at it includes it.
    RayInput at = make_ray({-5, 1, 0}, {1, 0, 0});
    at.t_min = 5;
    CHECK(o::solve_cylinder(at, z1, f64).verdict == CurvedVerdict::miss);
    at.t_min = 0;
    at.t_max = 5;
    check_hit(o::solve_cylinder(at, z1, f64), Gmpq(5), 0);
    // Ellipsoid (radii 2, 4, 0.5) touched at its y extreme; cone touched along a generator line.
    const EllipsoidInput e = ellipsoid({1, 2, 3}, {2, 4, 0.5});
    a = o::solve_ellipsoid(make_ray({-5, 6, 3}, {1, 0, 0}), e, f64);
    check_hit(a, Gmpq(6), 0);
    CHECK(a.tangent);
    // Cone: base radius 1 at z = 0, apex radius 0 at z = 2; at z = 1 the radius is 0.5.
    const ConeInput c = cone({0, 0, 0}, 1, {0, 0, 2}, 0);
    a = o::solve_cone(make_ray({-5, 0.5, 1}, {1, 0, 0}), c, f64);
    check_hit(a, Gmpq(5), 0);
    CHECK(a.tangent);
    // Through the apex point (radius 0, s = 1): f = 16 x², a tangent hit at the apex.
    a = o::solve_cone(make_ray({-5, 0, 2}, {1, 0, 0}), c, f64);
    check_hit(a, Gmpq(5), 0);
    CHECK(a.tangent);
}

TEST_CASE("A = 0: rays parallel to the axis or to a cone generator, paraboloids", "[quadric]")
{
    // Parallel to a cylinder's axis: no root, or the line lies in the surface (a miss, flagged).
    const CylinderInput z1 = cylinder({0, 0, 0}, {0, 0, 1}, 1);
    QuadricAnswer a = o::solve_cylinder(make_ray({0.5, 0, -5}, {0, 0, 1}), z1, f64);
    CHECK(a.verdict == CurvedVerdict::miss);
    CHECK_FALSE(a.in_surface);
    a = o::solve_cylinder(make_ray({1, 0, -5}, {0, 0, 3}), z1, f64);
    CHECK(a.verdict == CurvedVerdict::miss);
    CHECK(a.in_surface);
    a = o::solve_cylinder(make_ray({3, 4, -5}, {0, 0, 3}), cylinder({0, 0, 0}, {0, 0, 1}, 5, true), f64);
    CHECK(a.verdict == CurvedVerdict::miss);
    CHECK(a.in_surface);
    const o::RayQuadratic k = o::ray_quadratic(make_ray({0.5, 0, -5}, {0, 0, 1}), z1);
    CHECK(k.a == Gmpq(0));
    CHECK(k.b == Gmpq(0));
    // Parallel to a cone generator (1,0,0)->(0,0,2): d = (-1, 0, 2). From (0.5, 0, 0):
    // (0.5 - t)² = (1 - t)² -> t = 0.75 (s = 0.75).
    const ConeInput c = cone({0, 0, 0}, 1, {0, 0, 2}, 0);
    CHECK(o::ray_quadratic(make_ray({0.5, 0, 0}, {-1, 0, 2}), c).a == Gmpq(0));
    a = o::solve_cone(make_ray({0.5, 0, 0}, {-1, 0, 2}), c, f64);
    check_hit(a, Gmpq(3, 4), 0);
    CHECK_FALSE(a.tangent);
    // From (2, 0, 0) the same line meets the double cone at t = 1.5, s = 1.5: outside the extent.
    CHECK(o::solve_cone(make_ray({2, 0, 0}, {-1, 0, 2}), c, f64).verdict == CurvedVerdict::miss);
    // Along the generator itself: in the surface.
    a = o::solve_cone(make_ray({1, 0, 0}, {-1, 0, 2}), c, f64);
    CHECK(a.verdict == CurvedVerdict::miss);
    CHECK(a.in_surface);
    // Paraboloid z = x² + y²: f = x² + y² - z; along +z from (0.5, 0, -5): 0.25 - (t - 5) = 0.
    const QuadricInput para = quadric(1, 1, 0, 0, 0, 0, {0, 0, -0.5}, 0);
    a = o::solve_quadric(make_ray({0.5, 0, -5}, {0, 0, 1}), para, f64);
    check_hit(a, Gmpq(21, 4), 0);
    CHECK(a.slope == -1);
    // A plane as a quadric (Q = 0): z - 2 = 0.
    check_hit(o::solve_quadric(make_ray({0, 0, 0}, {0, 0, 4}), quadric(0, 0, 0, 0, 0, 0, {0, 0, 0.5}, -2), f64),
              Gmpq(1, 2), 0);
}

TEST_CASE("general quadrics: sphere, hyperbolic cylinder with A < 0, cross terms", "[quadric]")
{
    const QuadricInput unit = quadric(1, 1, 1, 0, 0, 0, {0, 0, 0}, -1);
    check_hit(o::solve_quadric(make_ray({0, 0, -5}, {0, 0, 1}), unit, f64), Gmpq(4), 0);
    // x² - y² - 1 = 0 along y at x = 2: 3 - (t - 5)² = 0, A = -1; first root 5 - sqrt 3, where
    // f grows (-> slope +1: leaving f < 0).
    const QuadricAnswer a =
        o::solve_quadric(make_ray({2, -5, 0}, {0, 1, 0}), quadric(1, -1, 0, 0, 0, 0, {0, 0, 0}, -1), f64);
    check_hit(a, q5(-1, Gmpq(5), Gmpq(3)), 0);
    CHECK(a.slope == 1);
    CHECK(o::ray_quadratic(make_ray({2, -5, 0}, {0, 1, 0}), quadric(1, -1, 0, 0, 0, 0, {0, 0, 0}, -1)).a == Gmpq(-1));
    // xy = 1 (qxy = 1/2: f = 2·(1/2)·xy - 1): along x at y = 2 from x = -5: 2(t - 5) - 1 = 0.
    check_hit(o::solve_quadric(make_ray({-5, 2, 0}, {1, 0, 0}), quadric(0, 0, 0, 0.5, 0, 0, {0, 0, 0}, -1), f64),
              Gmpq(11, 2), 0);
}

TEST_CASE("ellipsoid: rational and irrational roots", "[quadric][ellipsoid]")
{
    const EllipsoidInput e = ellipsoid({1, 2, 3}, {2, 4, 0.5});
    check_hit(o::solve_ellipsoid(make_ray({-5, 2, 3}, {1, 0, 0}), e, f64), Gmpq(4), 0);
    RayInput r = make_ray({-5, 2, 3}, {1, 0, 0});
    r.t_min = 4;
    check_hit(o::solve_ellipsoid(r, e, f64), Gmpq(8), 1);
    check_hit(o::solve_ellipsoid(make_ray({1, 2, -5}, {0, 0, 1}), e, f64), Gmpq(15, 2), 0);
    // y - 2 = 2: ((x - 1)/2)² = 3/4: t = 6 - sqrt 3.
    check_hit(o::solve_ellipsoid(make_ray({-5, 4, 3}, {1, 0, 0}), e, f64), q5(-1, Gmpq(6), Gmpq(3)), 0);
    check_hit(o::solve_ellipsoid(make_ray({-5, 4, 3}, {1, 0, 0}), e, f32), q5(-1, Gmpq(6), Gmpq(3)), 0);
}

TEST_CASE("cone: closed-form roots and the double cone outside the extent", "[quadric][cone]")
{
    const ConeInput c = cone({0, 0, 0}, 1, {0, 0, 2}, 0);
    check_hit(o::solve_cone(make_ray({-5, 0, 1}, {1, 0, 0}), c, f64), Gmpq(9, 2), 0);
    // Beyond the apex (z = 3) the double cone has radius 0.5 but s = 1.5: a miss.
    CHECK(o::solve_cone(make_ray({-5, 0, 3}, {1, 0, 0}), c, f64).verdict == CurvedVerdict::miss);
    CHECK(o::solve_cone(make_ray({-5, 0, -1}, {1, 0, 0}), c, f64).verdict == CurvedVerdict::miss);
    // Equal radii: the finite cylinder.
    const ConeInput tube = cone({0, 0, 0}, 1, {0, 0, 2}, 1);
    check_hit(o::solve_cone(make_ray({-5, 0, 1}, {1, 0, 0}), tube, f64), Gmpq(4), 0);
    // Apex radius larger than the base radius, non-axis-aligned axis (0,3,4) (|a| = 5):
    // radius 1 + s at s; along x through the axis point s = 0.5 (y = 1.5, z = 2): x = ±1.5.
    const ConeInput wide = cone({0, 0, 0}, 1, {0, 3, 4}, 2);
    check_hit(o::solve_cone(make_ray({-5, 1.5, 2}, {1, 0, 0}), wide, f64), Gmpq(7, 2), 0);
    // Irrational: radii 10 and 20, through the axis point s = 0.5 (radius 15) offset by 5 along
    // the axis' normal (0, 4, -3) (s unchanged): x² + 25 = 225, x = ±sqrt 200.
    check_hit(o::solve_cone(make_ray({-50, 1.5 + 4, 2 - 3}, {1, 0, 0}), cone({0, 0, 0}, 10, {0, 3, 4}, 20), f64),
              q5(-1, Gmpq(50), Gmpq(200)), 0);
}

TEST_CASE("finite extent: roots exactly at s = 0 and s = 1 are hits (closed)", "[quadric][cylinder]")
{
    const CylinderInput fin = cylinder({0, 0, 0}, {0, 0, 2}, 1, true);
    check_hit(o::solve_cylinder(make_ray({-5, 0, 0}, {1, 0, 0}), fin, f64), Gmpq(4), 0);
    check_hit(o::solve_cylinder(make_ray({-5, 0, 2}, {1, 0, 0}), fin, f64), Gmpq(4), 0);
    CHECK(o::solve_cylinder(make_ray({-5, 0, up(2.0)}, {1, 0, 0}), fin, f64).verdict == CurvedVerdict::miss);
    CHECK(o::solve_cylinder(make_ray({-5, 0, -0x1p-1074}, {1, 0, 0}), fin, f64).verdict == CurvedVerdict::miss);
    CHECK(o::solve_cylinder(make_ray({-5, 0, up(2.0)}, {1, 0, 0}), cylinder({0, 0, 0}, {0, 0, 2}, 1), f64).verdict ==
          CurvedVerdict::hit);
    // Oblique: the near root at s = 0 exactly (z = -1 + 4/4 = 0), or outside with the far inside.
    check_hit(o::solve_cylinder(make_ray({-5, 0, -1}, {1, 0, 0.25}), fin, f64), Gmpq(4), 0);
    check_hit(o::solve_cylinder(make_ray({-5, 0, -1.25}, {1, 0, 0.25}), fin, f64), Gmpq(6), 1);
    // The far root exactly on the rim s = 1 (z(6) = 3.5 - 1.5 = 2), the near one above it.
    check_hit(o::solve_cylinder(make_ray({-5, 0, 3.5}, {1, 0, -0.25}), fin, f64), Gmpq(6), 1);
    CHECK(o::solve_cylinder(make_ray({-5, 0, up(3.5)}, {1, 0, -0.25}), fin, f64).verdict == CurvedVerdict::miss);
    // An irrational root against a cap at the double y = RN(5 - sqrt 2) > 5 - sqrt 2:
    // s = (t - y)/8 >= 0 excludes the near root; a cap one ulp lower includes it.
    const double y = 0x1.cafb0ccc0621ap+1;
    const CylinderInput fin8 = cylinder({0, 0, 0}, {0, 0, 8}, 1.5, true);
    check_hit(o::solve_cylinder(make_ray({-5, 0.5, -y}, {1, 0, 1}), fin8, f64), q5(1, Gmpq(5), Gmpq(2)), 1);
    check_hit(o::solve_cylinder(make_ray({-5, 0.5, -down(y)}, {1, 0, 1}), fin8, f64), q5(-1, Gmpq(5), Gmpq(2)), 0);
    // Cone rims: s = 0 (radius 1) and s = 1 (radius 0.5 for apex radius 0.5).
    const ConeInput c = cone({0, 0, 0}, 1, {0, 0, 2}, 0.5);
    check_hit(o::solve_cone(make_ray({-5, 0, 0}, {1, 0, 0}), c, f64), Gmpq(4), 0);
    check_hit(o::solve_cone(make_ray({-5, 0, 2}, {1, 0, 0}), c, f64), Gmpq(9, 2), 0);
    CHECK(o::solve_cone(make_ray({-5, 0, up(2.0)}, {1, 0, 0}), c, f64).verdict == CurvedVerdict::miss);
    CHECK(o::solve_cone(make_ray({-5, 0, -0x1p-1074}, {1, 0, 0}), c, f64).verdict == CurvedVerdict::miss);
}

TEST_CASE("origins on the surface with t_min = 0 exclude the root at 0", "[quadric]")
{
    const CylinderInput z1 = cylinder({0, 0, 0}, {0, 0, 1}, 1);
    check_hit(o::solve_cylinder(make_ray({-1, 0, 0}, {1, 0, 0}), z1, f64), Gmpq(2), 1);
    CHECK(o::solve_cylinder(make_ray({-1, 0, 0}, {-1, 0, 0}), z1, f64).verdict == CurvedVerdict::miss);
    check_hit(o::solve_cylinder(make_ray({-1, 0, 0}, {-1, 0, 0}, -inf), z1, f64), Gmpq(-2), 0);
    // Tangent at the origin: the double root 0 is excluded.
    CHECK(o::solve_cylinder(make_ray({-1, 0, 0}, {0, 1, 0}), z1, f64).verdict == CurvedVerdict::miss);
    const EllipsoidInput e = ellipsoid({0, 0, 0}, {2, 1, 1});
    check_hit(o::solve_ellipsoid(make_ray({-2, 0, 0}, {1, 0, 0}), e, f64), Gmpq(4), 1);
    CHECK(o::solve_ellipsoid(make_ray({-2, 0, 0}, {-1, 0, 0}), e, f32).verdict == CurvedVerdict::miss);
    const ConeInput c = cone({0, 0, 0}, 1, {0, 0, 2}, 0);
    check_hit(o::solve_cone(make_ray({-0.5, 0, 1}, {1, 0, 0}), c, f64), Gmpq(1), 1);
    const QuadricInput unit = quadric(1, 1, 1, 0, 0, 0, {0, 0, 0}, -1);
    check_hit(o::solve_quadric(make_ray({0, 0, -1}, {0, 0, 1}), unit, f64), Gmpq(2), 1);
    CHECK(o::solve_quadric(make_ray({0, 0, -1}, {0, 0, -1}), unit, f64).verdict == CurvedVerdict::miss);
}

// ---- invalid input ------------------------------------------------------------------------------

namespace {

// Every value slot of a shape set to NaN / ±inf gives invalid; so does every ray rule.
template <class Shape, class Solve>
void check_invalid_slots(const RayInput& ray, const Shape& good, std::vector<double Shape::*> scalars,
                         std::vector<double (Shape::*)[3]> vectors, Solve&& solve)
{
    REQUIRE(solve(ray, good).verdict == CurvedVerdict::hit);
    for (double bad : {qnan, inf, -inf}) {
        for (auto m : scalars) {
            Shape s = good;
            s.*m = bad;
            CHECK(solve(ray, s).verdict == CurvedVerdict::invalid);
        }
        for (auto m : vectors)
            for (int k = 0; k < 3; ++k) {
                Shape s = good;
                (s.*m)[k] = bad;
                CHECK(solve(ray, s).verdict == CurvedVerdict::invalid);
            }
        for (int k = 0; k < 3; ++k) {
            RayInput r = ray;
            r.origin[k] = bad;
            CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
            r = ray;
            r.direction[k] = bad;
            CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
        }
    }
    RayInput r = ray;
    r.t_min = qnan;
    CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
    r = ray;
    r.t_max = qnan;
    CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
    r = ray;
    r.direction[0] = r.direction[1] = r.direction[2] = -0.0;
    CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
    r = ray;
    r.t_min = r.t_max = 4;
    CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
    r.t_min = 5;
    CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
    r.t_min = r.t_max = inf;
    CHECK(solve(r, good).verdict == CurvedVerdict::invalid);
    r = ray;
    r.t_min = -inf; // infinite bounds are fine
    CHECK(solve(r, good).verdict == CurvedVerdict::hit);
    r = ray;
    r.t_min = std::numeric_limits<double>::max(); // valid, empty after the clamp
    CHECK(solve(r, good).verdict == CurvedVerdict::miss);
}

} // namespace

TEST_CASE("every invalid-input rule (quadrics)", "[quadric]")
{
    const RayInput ray = make_ray({-5, 0, 0.5}, {1, 0, 0});
    check_invalid_slots<CylinderInput>(
        ray, cylinder({0, 0, 0}, {0, 0, 1}, 1, true), {&CylinderInput::radius},
        {&CylinderInput::base, &CylinderInput::axis},
        [](const RayInput& r, const CylinderInput& s) { return o::solve_cylinder(r, s, f64); });
    check_invalid_slots<ConeInput>(ray, cone({0, 0, 0}, 1, {0, 0, 2}, 0.5),
                                   {&ConeInput::base_radius, &ConeInput::apex_radius},
                                   {&ConeInput::base, &ConeInput::apex},
                                   [](const RayInput& r, const ConeInput& s) { return o::solve_cone(r, s, f64); });
    check_invalid_slots<EllipsoidInput>(
        ray, ellipsoid({0, 0, 0}, {2, 1, 1}), {}, {&EllipsoidInput::center, &EllipsoidInput::radii},
        [](const RayInput& r, const EllipsoidInput& s) { return o::solve_ellipsoid(r, s, f64); });
    check_invalid_slots<QuadricInput>(
        ray, quadric(1, 1, 1, 0, 0, 0, {0, 0, 0}, -1),
        {&QuadricInput::qxx, &QuadricInput::qyy, &QuadricInput::qzz, &QuadricInput::qxy, &QuadricInput::qxz,
         &QuadricInput::qyz, &QuadricInput::c},
        {&QuadricInput::b}, [](const RayInput& r, const QuadricInput& s) { return o::solve_quadric(r, s, f64); });

    auto cyl = [&](const CylinderInput& s) { return o::classify_cylinder(ray, s, f64); };
    CHECK(cyl(cylinder({0, 0, 0}, {0, -0.0, 0}, 1)) == CurvedVerdict::invalid);
    for (double r : {0.0, -0.0, -1.0, -0x1p-1074})
        CHECK(cyl(cylinder({0, 0, 0}, {0, 0, 1}, r)) == CurvedVerdict::invalid);
    // Tiny but valid: the ray through the axis meets the radius-2^-1074 cylinder at 5 ∓ 2^-1074.
    const QuadricAnswer tiny = o::solve_cylinder(ray, cylinder({0, 0, 0}, {0, 0, 0x1p-1074}, 0x1p-1074, false), f64);
    check_hit(tiny, Gmpq(5) - Gmpq(0x1p-1074), 0);

    auto cn = [&](const ConeInput& s) { return o::classify_cone(ray, s, f64); };
    CHECK(cn(cone({1, 2, 3}, 1, {1, 2, 3}, 0.5)) == CurvedVerdict::invalid); // apex == base
    CHECK(cn(cone({0, 0, 0}, 0, {0, 0, 2}, 0)) == CurvedVerdict::invalid);   // both radii 0
    CHECK(cn(cone({0, 0, 0}, -0.0, {0, 0, 2}, 0.0)) == CurvedVerdict::invalid);
    CHECK(cn(cone({0, 0, 0}, -1, {0, 0, 2}, 1)) == CurvedVerdict::invalid);
    CHECK(cn(cone({0, 0, 0}, 1, {0, 0, 2}, -0x1p-1074)) == CurvedVerdict::invalid);
    CHECK(cn(cone({0, 0, 0}, -0.0, {0, 0, 2}, 1)) == CurvedVerdict::hit); // -0 is a radius >= 0

    auto el = [&](const EllipsoidInput& s) { return o::classify_ellipsoid(ray, s, f64); };
    for (int k = 0; k < 3; ++k)
        for (double r : {0.0, -0.0, -2.0}) {
            EllipsoidInput e = ellipsoid({0, 0, 0}, {2, 1, 1});
            e.radii[k] = r;
            CHECK(el(e) == CurvedVerdict::invalid);
        }
    // Q = 0 and b = 0: constant f.
    CHECK(o::classify_quadric(ray, quadric(0, 0, 0, 0, 0, 0, {0, 0, 0}, -1), f64) == CurvedVerdict::invalid);
    CHECK(o::classify_quadric(ray, quadric(0, 0, 0, 0, 0, 0, {0, 0, 0}, 0), f64) == CurvedVerdict::invalid);
    CHECK(o::classify_quadric(ray, quadric(0, 0, 0, 0, 0, 0, {-0.0, 0, 0}, 0), f64) == CurvedVerdict::invalid);
    CHECK(o::classify_quadric(ray, quadric(0, 0, 0, 0, 0, 0, {0.5, 0, 0}, 0), f64) == CurvedVerdict::hit);
    CHECK_THROWS_AS(o::ray_quadratic(make_ray({qnan, 0, 0}, {1, 0, 0}), cylinder({0, 0, 0}, {0, 0, 1}, 1)),
                    std::invalid_argument);
}

TEST_CASE("float32: values must be floats; t_max = inf clamps to FLT_MAX", "[quadric]")
{
    CHECK_THROWS_AS(o::solve_cylinder(make_ray({-5, 0, 0}, {1, 0, 0}), cylinder({0, 0, 0}, {0, 0, 1}, 0.1), f32),
                    std::invalid_argument);
    CHECK_THROWS_AS(o::classify_ellipsoid(make_ray({-5, 0.1, 0}, {1, 0, 0}), ellipsoid({0, 0, 0}, {1, 1, 1}), f32),
                    std::invalid_argument);
    CHECK_NOTHROW(o::solve_cylinder(make_ray({-5, 0, 0}, {1, 0, 0}), cylinder({0, 0, 0}, {0, 0, 1}, 0.1), f64));
    // Roots (2^100 ∓ 1)·2^100 ≈ 2^200 > FLT_MAX: a float32 miss, a float64 hit. All values floats.
    const RayInput far = make_ray({-0x1p100, 0, 0}, {0x1p-100, 0, 0});
    const CylinderInput z1 = cylinder({0, 0, 0}, {0, 0, 1}, 1);
    CHECK(o::solve_cylinder(far, z1, f32).verdict == CurvedVerdict::miss);
    check_hit(o::solve_cylinder(far, z1, f64), (Gmpq(0x1p100) - Gmpq(1)) * Gmpq(0x1p100), 0);
    const EllipsoidInput e = ellipsoid({0, 0, 0}, {1, 1, 1});
    CHECK(o::classify_ellipsoid(far, e, f32) == CurvedVerdict::miss);
    CHECK(o::classify_ellipsoid(far, e, f64) == CurvedVerdict::hit);
}

TEST_CASE("extreme magnitudes: scaled copies give the scaled roots", "[quadric]")
{
    for (int k : {-1000, -500, -100, -20, 0, 20, 100, 300}) {
        const double s = std::ldexp(1.0, k);
        const Gmpq gs(s);
        // Cylinder radius 1.5 s, ray at y = 0.5 s from x = -5 s: t = (5 ∓ sqrt 2)·s.
        check_hit(
            o::solve_cylinder(make_ray({-5 * s, 0.5 * s, 0}, {1, 0, 0}), cylinder({0, 0, 0}, {0, 0, s}, 1.5 * s), f64),
            q5(-1, Gmpq(5) * gs, Gmpq(2) * gs * gs), 0);
        // Ellipsoid radii (2, 4, 0.5)·s: t = (6 - sqrt 3)·s.
        check_hit(o::solve_ellipsoid(make_ray({-5 * s, 2 * s, 0}, {1, 0, 0}),
                                     ellipsoid({s, 0, 0}, {2 * s, 4 * s, 0.5 * s}), f64),
                  q5(-1, Gmpq(6) * gs, Gmpq(3) * gs * gs), 0);
        // Cone, direction scaled by 1/s instead: t = 4.5·s.
        if (k >= -300 && k <= 300)
            check_hit(o::solve_cone(make_ray({-5, 0, 1}, {1 / s, 0, 0}), cone({0, 0, 0}, 1, {0, 0, 2}, 0), f64),
                      Gmpq(9, 2) * gs, 0);
    }
}

// ---- independent reference ----------------------------------------------------------------------

namespace {

// The reference evaluates each shape's defining function f(p) straight from its definition (with
// divisions: dist² - r², Σ (q_i/r_i)² - 1, the cone's |q - s a|² - (rb + sΔ)²) at t = -1, 0, 1,
// interpolates the quadratic, builds both roots with ExactRoot and checks the interval and the
// extent s = (q·a)/(a·a) in [0, 1] by comparing ExactRoots. Valid inputs only.
using FDef = std::function<Gmpq(const std::array<Gmpq, 3>&)>;
using SDef = std::function<std::array<Gmpq, 2>()>; // s(t) = s0 + s1 t, or empty for no extent

struct RefAnswer {
    CurvedVerdict verdict = CurvedVerdict::miss;
    ExactRoot t;
};

RefAnswer reference(const RayInput& ray, const FDef& f, const std::array<Gmpq, 2>* s, Precision p)
{
    auto at = [&](int t) { return f(point_at(ray, Gmpq(t))); };
    const Gmpq fm = at(-1), f0 = at(0), fp = at(1);
    const Gmpq A = (fp + fm) / Gmpq(2) - f0, B2 = (fp - fm) / Gmpq(2), C = f0; // A t² + B2 t + C
    std::vector<ExactRoot> roots;
    if (A == Gmpq(0)) {
        if (B2 != Gmpq(0)) roots.push_back(ExactRoot(-C / B2));
    } else {
        const Gmpq disc = B2 * B2 - Gmpq(4) * A * C;
        if (disc >= Gmpq(0)) {
            const Gmpq x = -B2 / (Gmpq(2) * A), r = disc / (Gmpq(4) * A * A);
            roots.push_back(ExactRoot::quadratic(x, -1, r));
            if (r != Gmpq(0)) roots.push_back(ExactRoot::quadratic(x, 1, r));
        }
    }
    const double big = p == f32 ? double(std::numeric_limits<float>::max()) : std::numeric_limits<double>::max();
    const double t0 = std::max(ray.t_min, -big), t1 = std::min(ray.t_max, big);
    RefAnswer out;
    if (!(t0 < t1)) return out;
    for (const ExactRoot& r : roots) {
        if (compare(r, t0) <= 0 || compare(r, t1) > 0) continue;
        if (s) {
            const Gmpq& s0 = (*s)[0];
            const Gmpq& s1 = (*s)[1];
            const int ss = s1 > Gmpq(0) ? 1 : (s1 < Gmpq(0) ? -1 : 0);
            const ExactRoot sv = r.is_rational() ? ExactRoot(s0 + s1 * r.rational_part())
                                                 : ExactRoot::quadratic(s0 + s1 * r.rational_part(), r.sqrt_sign() * ss,
                                                                        s1 * s1 * r.radicand());
            if (compare(sv, 0.0) < 0 || compare(sv, 1.0) > 0) continue;
        }
        out.verdict = CurvedVerdict::hit;
        out.t = r;
        return out;
    }
    return out;
}

std::array<Gmpq, 3> sub(const std::array<Gmpq, 3>& p, const double* c)
{
    return {p[0] - Gmpq(c[0]), p[1] - Gmpq(c[1]), p[2] - Gmpq(c[2])};
}
Gmpq dotq(const std::array<Gmpq, 3>& u, const std::array<Gmpq, 3>& v)
{
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}
std::array<Gmpq, 3> vq(const double* v)
{
    return {Gmpq(v[0]), Gmpq(v[1]), Gmpq(v[2])};
}

// Extent s(t) = ((e - base)·a + t d·a)/(a·a).
std::array<Gmpq, 2> extent(const RayInput& ray, const double* base, const std::array<Gmpq, 3>& a)
{
    const Gmpq aa = dotq(a, a);
    return {dotq(sub(vq(ray.origin), base), a) / aa, dotq(vq(ray.direction), a) / aa};
}

RefAnswer ref_cylinder(const RayInput& ray, const CylinderInput& c, Precision p)
{
    const std::array<Gmpq, 3> a = vq(c.axis);
    FDef f = [&](const std::array<Gmpq, 3>& pt) {
        const std::array<Gmpq, 3> q = sub(pt, c.base);
        const Gmpq s = dotq(q, a) / dotq(a, a);
        const std::array<Gmpq, 3> r = {q[0] - s * a[0], q[1] - s * a[1], q[2] - s * a[2]};
        return dotq(r, r) - Gmpq(c.radius) * Gmpq(c.radius);
    };
    const std::array<Gmpq, 2> s = extent(ray, c.base, a);
    return reference(ray, f, c.finite ? &s : nullptr, p);
}

RefAnswer ref_cone(const RayInput& ray, const ConeInput& c, Precision p)
{
    const std::array<Gmpq, 3> a = sub(vq(c.apex), c.base);
    FDef f = [&](const std::array<Gmpq, 3>& pt) {
        const std::array<Gmpq, 3> q = sub(pt, c.base);
        const Gmpq s = dotq(q, a) / dotq(a, a);
        const std::array<Gmpq, 3> r = {q[0] - s * a[0], q[1] - s * a[1], q[2] - s * a[2]};
        const Gmpq rad = Gmpq(c.base_radius) + s * (Gmpq(c.apex_radius) - Gmpq(c.base_radius));
        return dotq(r, r) - rad * rad;
    };
    const std::array<Gmpq, 2> s = extent(ray, c.base, a);
    return reference(ray, f, &s, p);
}

RefAnswer ref_ellipsoid(const RayInput& ray, const EllipsoidInput& e, Precision p)
{
    FDef f = [&](const std::array<Gmpq, 3>& pt) {
        Gmpq sum(-1);
        for (int i = 0; i < 3; ++i) {
            const Gmpq u = (pt[i] - Gmpq(e.center[i])) / Gmpq(e.radii[i]);
            sum += u * u;
        }
        return sum;
    };
    return reference(ray, f, nullptr, p);
}

RefAnswer ref_quadric(const RayInput& ray, const QuadricInput& s, Precision p)
{
    FDef f = [&](const std::array<Gmpq, 3>& pt) {
        const Gmpq &x = pt[0], &y = pt[1], &z = pt[2];
        return Gmpq(s.qxx) * x * x + Gmpq(s.qyy) * y * y + Gmpq(s.qzz) * z * z + Gmpq(2) * Gmpq(s.qxy) * x * y +
               Gmpq(2) * Gmpq(s.qxz) * x * z + Gmpq(2) * Gmpq(s.qyz) * y * z +
               Gmpq(2) * (Gmpq(s.b[0]) * x + Gmpq(s.b[1]) * y + Gmpq(s.b[2]) * z) + Gmpq(s.c);
    };
    return reference(ray, f, nullptr, p);
}

template <class Shape>
void agree(const RayInput& ray, const Shape& s, Precision p,
           QuadricAnswer (*solve)(const RayInput&, const Shape&, Precision),
           CurvedVerdict (*classify)(const RayInput&, const Shape&, Precision),
           RefAnswer (*ref)(const RayInput&, const Shape&, Precision), int& hits)
{
    const QuadricAnswer a = solve(ray, s, p);
    REQUIRE(classify(ray, s, p) == a.verdict);
    if (!o::is_valid(s) || !o::is_valid(ray)) {
        REQUIRE(a.verdict == CurvedVerdict::invalid);
        return;
    }
    const RefAnswer r = ref(ray, s, p);
    INFO("oracle " << int(a.verdict) << " " << (a.verdict == CurvedVerdict::hit ? o::describe(a.t) : std::string()));
    INFO("reference " << int(r.verdict) << " " << (r.verdict == CurvedVerdict::hit ? o::describe(r.t) : std::string()));
    REQUIRE(a.verdict == r.verdict);
    if (a.verdict == CurvedVerdict::hit) {
        REQUIRE(compare(a.t, r.t) == 0);
        ++hits;
    }
}

// Probes around a hit: t_min / t_max at the rounded root and its neighbours (the filter's
// hardest cases), and the same ray from the rounded hit point.
template <class Shape, class Check>
void probe_around(const RayInput& ray, const Shape& s, QuadricAnswer (*solve)(const RayInput&, const Shape&, Precision),
                  Check&& check)
{
    const QuadricAnswer a = solve(ray, s, f64);
    check(ray);
    if (a.verdict != CurvedVerdict::hit) return;
    const double t = o::to_double(a.t);
    for (double x : {down(t), t, up(t)}) {
        RayInput r = ray;
        r.t_max = x;
        check(r);
        r = ray;
        r.t_min = x;
        check(r);
    }
    const double f = double(o::to_float(a.t));
    RayInput r = ray;
    r.t_max = f;
    check(r);
}

double pick(Rng& rng, bool grid, double lo, double hi)
{
    if (grid) return std::ldexp(double(rng.integer(int(lo * 2), int(hi * 2))), -1); // halves
    return rng.uniform(lo, hi);
}

Point3 pick3(Rng& rng, bool grid, double lo, double hi)
{
    return {pick(rng, grid, lo, hi), pick(rng, grid, lo, hi), pick(rng, grid, lo, hi)};
}

// A ray from a random origin toward a point near `target`; grid rays sometimes run parallel to
// a coordinate axis (A = 0 for axis-aligned shapes).
RayInput random_ray(Rng& rng, bool grid, const Point3& target)
{
    const Point3 e = pick3(rng, grid, -6, 6);
    const Point3 t = {target[0] + pick(rng, grid, -1.5, 1.5), target[1] + pick(rng, grid, -1.5, 1.5),
                      target[2] + pick(rng, grid, -1.5, 1.5)};
    Point3 d = {t[0] - e[0], t[1] - e[1], t[2] - e[2]};
    if (grid && rng.integer(0, 3) == 0) {
        const int k = rng.integer(0, 2);
        d = {0, 0, 0};
        d[static_cast<std::size_t>(k)] = rng.integer(0, 1) ? 1 : -1;
    }
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) d = {1, 0, 0};
    RayInput r = make_ray(e, d);
    if (rng.integer(0, 4) == 0) r.t_min = -inf;
    return r;
}

} // namespace

TEST_CASE("oracle agrees with an independent slow reference on random and grid cases", "[quadric]")
{
    Rng rng(seed(41));
    int hits = 0;
    for (int i = 0; i < 600; ++i) {
        const bool grid = i % 2 == 1;
        const Point3 c = pick3(rng, grid, -2, 2);
        // Cylinder.
        {
            Point3 axis = pick3(rng, grid, -1, 1);
            if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) axis = {0, 0, 1};
            const CylinderInput s = cylinder(c, axis, pick(rng, grid, 0.5, 2), rng.integer(0, 1) == 1);
            probe_around(random_ray(rng, grid, c), s, o::solve_cylinder, [&](const RayInput& r) {
                agree<CylinderInput>(r, s, f64, o::solve_cylinder, o::classify_cylinder, ref_cylinder, hits);
            });
        }
        // Cone.
        {
            Point3 apex = pick3(rng, grid, -2, 2);
            if (apex == c) apex[2] += 1;
            const ConeInput s = cone(c, pick(rng, grid, 0, 2), apex, pick(rng, grid, 0, 2));
            probe_around(random_ray(rng, grid, c), s, o::solve_cone, [&](const RayInput& r) {
                agree<ConeInput>(r, s, f64, o::solve_cone, o::classify_cone, ref_cone, hits);
            });
        }
        // Ellipsoid.
        {
            const EllipsoidInput s =
                ellipsoid(c, {pick(rng, grid, 0.5, 2), pick(rng, grid, 0.5, 2), pick(rng, grid, 0.5, 2)});
            probe_around(random_ray(rng, grid, c), s, o::solve_ellipsoid, [&](const RayInput& r) {
                agree<EllipsoidInput>(r, s, f64, o::solve_ellipsoid, o::classify_ellipsoid, ref_ellipsoid, hits);
            });
        }
        // General quadric (any signature, cross terms).
        {
            const QuadricInput s = quadric(pick(rng, grid, -1, 1), pick(rng, grid, -1, 1), pick(rng, grid, -1, 1),
                                           pick(rng, grid, -1, 1), pick(rng, grid, -1, 1), pick(rng, grid, -1, 1),
                                           pick3(rng, grid, -1, 1), pick(rng, grid, -2, 2));
            probe_around(random_ray(rng, grid, c), s, o::solve_quadric, [&](const RayInput& r) {
                agree<QuadricInput>(r, s, f64, o::solve_quadric, o::classify_quadric, ref_quadric, hits);
            });
        }
    }
    CHECK(hits > 2000);
}

TEST_CASE("float32 cases agree with the reference", "[quadric]")
{
    Rng rng(seed(43));
    int hits = 0;
    auto fl = [](double x) { return double(float(x)); };
    for (int i = 0; i < 500; ++i) {
        const Point3 c = {fl(rng.uniform(-2, 2)), fl(rng.uniform(-2, 2)), fl(rng.uniform(-2, 2))};
        const Point3 e = {fl(rng.uniform(-6, 6)), fl(rng.uniform(-6, 6)), fl(rng.uniform(-6, 6))};
        const RayInput r = make_ray(e, {fl(c[0] - e[0] + rng.uniform(-1, 1)), fl(c[1] - e[1]), fl(c[2] - e[2])});
        const CylinderInput s =
            cylinder(c, {fl(rng.uniform(-1, 1)), fl(rng.uniform(-1, 1)), 1}, fl(rng.uniform(0.5, 2)), true);
        agree<CylinderInput>(r, s, f32, o::solve_cylinder, o::classify_cylinder, ref_cylinder, hits);
        const EllipsoidInput el =
            ellipsoid(c, {fl(rng.uniform(0.5, 2)), fl(rng.uniform(0.5, 2)), fl(rng.uniform(0.5, 2))});
        agree<EllipsoidInput>(r, el, f32, o::solve_ellipsoid, o::classify_ellipsoid, ref_ellipsoid, hits);
    }
    CHECK(hits > 300);
}

// ---- timing (hidden) ------------------------------------------------------------------------------

TEST_CASE("quadric oracle timing", "[.timing][quadric]")
{
    using Clock = std::chrono::steady_clock;
    Rng rng(seed(47));
    const int n = 20000;
    std::vector<RayInput> rays;
    std::vector<CylinderInput> cyl;
    std::vector<ConeInput> cones;
    std::vector<EllipsoidInput> ells;
    for (int i = 0; i < n; ++i) {
        const Point3 c = pick3(rng, false, -2, 2);
        rays.push_back(random_ray(rng, false, c));
        cyl.push_back(cylinder(c, pick3(rng, false, -1, 1), pick(rng, false, 0.5, 2), true));
        cones.push_back(cone(c, pick(rng, false, 0, 2), {c[0] + 1, c[1] - 1, c[2] + 2}, pick(rng, false, 0, 2)));
        ells.push_back(ellipsoid(c, pick3(rng, false, 0.5, 2)));
    }
    auto run = [&](const char* name, auto&& f) {
        int hits = 0;
        const auto start = Clock::now();
        const std::clock_t cpu0 = std::clock();
        for (int i = 0; i < n; ++i) hits += f(i);
        const double cpu = 1e6 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / n;
        const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count() / n;
        std::printf("  %-22s %6d cases %6d hits  %7.2f us/case wall  %7.2f us/case CPU  (%.0f cases/s CPU)\n", name, n,
                    hits, us, cpu, 1e6 / cpu);
    };
    run("solve_cylinder", [&](int i) { return o::solve_cylinder(rays[i], cyl[i], f64).verdict == CurvedVerdict::hit; });
    run("classify_cylinder", [&](int i) { return o::classify_cylinder(rays[i], cyl[i], f64) == CurvedVerdict::hit; });
    run("solve_cone", [&](int i) { return o::solve_cone(rays[i], cones[i], f64).verdict == CurvedVerdict::hit; });
    run("solve_ellipsoid",
        [&](int i) { return o::solve_ellipsoid(rays[i], ells[i], f64).verdict == CurvedVerdict::hit; });
    run("solve_cylinder+ulp", [&](int i) {
        const QuadricAnswer a = o::solve_cylinder(rays[i], cyl[i], f64);
        if (a.verdict != CurvedVerdict::hit) return false;
        return o::ulp_error(a.t, o::to_double(a.t), f64) <= 0.5;
    });
}
