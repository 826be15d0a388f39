// conformance/oracle/tests/test_planar_box.cpp — solve_box / box_overlaps_exact on closed-form
// cases and against CGAL's exact do_intersect(Ray_3 / Segment_3, Iso_cuboid_3).
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "test_planar_util.hpp"

using namespace planar_test;
using rayproof::oracle::box_overlaps_exact;
using rayproof::oracle::BoxAnswer;
using rayproof::oracle::classify_box;
using rayproof::oracle::solve_box;

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

const double lo1[3] = {0, 0, 0}, hi1[3] = {1, 1, 1};

constexpr unsigned face_lo(int k) { return 1u << (2 * k); }
constexpr unsigned face_hi(int k) { return 1u << (2 * k + 1); }

BoxAnswer box(const RayInput& r, const double* lo = lo1, const double* hi = hi1) { return solve_box(r, lo, hi, f64); }

bool finite_is(const rayproof::oracle::ExtendedRational& x, const Gmpq& q)
{
    return x.infinity == 0 && is_exactly(x.value, q);
}

K::Point_3 kp(const Point3& p) { return K::Point_3(p[0], p[1], p[2]); }
K::Vector_3 kv(const Point3& p) { return K::Vector_3(p[0], p[1], p[2]); }

} // namespace

TEST_CASE("box: faces, from outside and from inside", "[planar][box]")
{
    BoxAnswer a = box(make_ray({-1, 0.5, 0.25}, {1, 0, 0}));
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(a.line_meets);
    CHECK(finite_is(a.enter, Gmpq(1)));
    CHECK(finite_is(a.exit, Gmpq(2)));
    CHECK(a.boundary);
    CHECK_FALSE(a.from_inside);
    CHECK(is_exactly(a.t, Gmpq(1)));
    CHECK(a.faces == face_lo(0));
    // Non-unit, non-dyadic parameters: direction (0, -3, 0) from y = 2: enter 1/3, exit 2/3.
    a = box(make_ray({0.5, 2, 0.5}, {0, -3, 0}));
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1, 3)));
    CHECK(finite_is(a.exit, Gmpq(2, 3)));
    CHECK(a.faces == face_hi(1));
    // From inside: the exit.
    a = box(make_ray({0.5, 0.5, 0.5}, {0, 0, -2}));
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(a.from_inside);
    CHECK(finite_is(a.enter, Gmpq(-1, 4)));
    CHECK(is_exactly(a.t, Gmpq(1, 4)));
    CHECK(a.faces == face_lo(2));
    // From inside but t_max before the exit: meets, no boundary point.
    a = box(make_ray({0.5, 0.5, 0.5}, {0, 0, -2}, 0, 0.125));
    CHECK(a.verdict == PlanarVerdict::hit);
    CHECK(a.from_inside);
    CHECK_FALSE(a.boundary);
    // Pointing away, and passing beside.
    CHECK(classify_box(make_ray({-1, 0.5, 0.5}, {-1, 0, 0}), lo1, hi1, f64) == PlanarVerdict::miss);
    CHECK(classify_box(make_ray({-1, 1.5, 0.5}, {1, 0, 0}), lo1, hi1, f64) == PlanarVerdict::miss);
    CHECK_FALSE(box(make_ray({-1, 1.5, 0.5}, {1, 0, 0})).line_meets);
}

TEST_CASE("box: edges and corners are closed", "[planar][box]")
{
    // Along the edge y = z = 0.
    BoxAnswer a = box(make_ray({-1, 0, 0}, {1, 0, 0}));
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1)));
    CHECK(a.faces == (face_lo(0) | face_lo(1) | face_lo(2)));
    // Through a corner diagonally, and touching only the corner.
    a = box(make_ray({-1, -1, -1}, {1, 1, 1}));
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1)));
    CHECK(finite_is(a.exit, Gmpq(2)));
    CHECK(a.faces == (face_lo(0) | face_lo(1) | face_lo(2)));
    a = box(make_ray({0, -1, 0.5}, {1, 1, 0})); // p(t) = (t, t - 1): only (1, 0, 0.5) at t = 1
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(finite_is(a.enter, Gmpq(1)));
    CHECK(finite_is(a.exit, Gmpq(1)));
    CHECK(a.faces == (face_hi(0) | face_lo(1)));
    CHECK(classify_box(make_ray({0, down(-1), 0.5}, {1, 1, 0}), lo1, hi1, f64) == PlanarVerdict::miss);
    CHECK(classify_box(make_ray({0, up(-1), 0.5}, {1, 1, 0}), lo1, hi1, f64) == PlanarVerdict::hit);
    // The single touching point excluded by t_min, included by a closed segment.
    const RayInput at1 = make_ray({0, -1, 0.5}, {1, 1, 0}, 1, 5);
    CHECK(classify_box(at1, lo1, hi1, f64) == PlanarVerdict::miss);
    CHECK_FALSE(box_overlaps_exact(at1, lo1, hi1, f64));
    CHECK(box_overlaps_exact(at1, lo1, hi1, f64, true));
    // A corner at a non-representable parameter: (0,0,0) reached at t = 1/3.
    a = box(make_ray({-1, -1, -1}, {3, 3, 3}));
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1, 3)));
}

TEST_CASE("box: rays along faces and zero / -0 direction components on slab planes", "[planar][box]")
{
    for (double z : {0.0, -0.0}) {
        // In the face y = 1 (hi), direction y component ±0.
        BoxAnswer a = box(make_ray({-1, 1, 0.5}, {2, z, z}));
        REQUIRE(a.verdict == PlanarVerdict::hit);
        CHECK(is_exactly(a.t, Gmpq(1, 2)));
        CHECK(a.faces == (face_lo(0) | face_hi(1)));
        CHECK(classify_box(make_ray({-1, up(1), 0.5}, {2, z, z}), lo1, hi1, f64) == PlanarVerdict::miss);
        CHECK(classify_box(make_ray({-1, down(1), 0.5}, {2, z, z}), lo1, hi1, f64) == PlanarVerdict::hit);
        CHECK(classify_box(make_ray({-1, 0, 0}, {1, z, z}), lo1, hi1, f64) == PlanarVerdict::hit);
        CHECK(classify_box(make_ray({-1, -0.0, 0}, {1, z, z}), lo1, hi1, f64) == PlanarVerdict::hit);
        CHECK(classify_box(make_ray({-1, -0x1p-1074, 0}, {1, z, z}), lo1, hi1, f64) == PlanarVerdict::miss);
        // From inside the face plane.
        a = box(make_ray({0.5, 0, 0.5}, {z, z, 1}));
        REQUIRE(a.verdict == PlanarVerdict::hit);
        CHECK(a.from_inside);
        CHECK(is_exactly(a.t, Gmpq(1, 2)));
        CHECK(a.faces == (face_lo(1) | face_hi(2)));
        CHECK(a.enter.infinity == 0);
    }
}

TEST_CASE("box: empty, inverted and infinite boxes, invalid input", "[planar][box]")
{
    const RayInput r = make_ray({-1, 0.5, 0.5}, {1, 0, 0});
    const double inv_lo[3] = {0, 1, 0}, inv_hi[3] = {1, 0, 1};
    CHECK(classify_box(r, inv_lo, inv_hi, f64) == PlanarVerdict::miss);
    CHECK_FALSE(box(r, inv_lo, inv_hi).line_meets);
    const double e_lo[3] = {inf, inf, inf}, e_hi[3] = {-inf, -inf, -inf}; // the default Box
    CHECK(classify_box(r, e_lo, e_hi, f64) == PlanarVerdict::miss);
    const double pt[3] = {0, 0.5, 0.5};
    CHECK(classify_box(r, pt, pt, f64) == PlanarVerdict::hit); // a single point
    CHECK(is_exactly(box(r, pt, pt).t, Gmpq(1)));
    // A slab infinite along the ray: inside all the way, no boundary point.
    const double s_lo[3] = {-inf, 0, 0}, s_hi[3] = {inf, 1, 1};
    BoxAnswer a = box(r, s_lo, s_hi);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(a.enter.infinity == -1);
    CHECK(a.exit.infinity == 1);
    CHECK(a.from_inside);
    CHECK_FALSE(a.boundary);
    // Across the slab.
    a = box(make_ray({5, -1, 0.5}, {0, 0.5, 0}), s_lo, s_hi);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(2)));
    CHECK(finite_is(a.exit, Gmpq(4)));
    CHECK(a.faces == face_lo(1));
    // Half-space x >= 0: entered at t = 1, never left.
    const double h_lo[3] = {0, -inf, -inf}, h_hi[3] = {inf, inf, inf};
    a = box(r, h_lo, h_hi);
    REQUIRE(a.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(a.t, Gmpq(1)));
    CHECK(a.exit.infinity == 1);
    CHECK(a.faces == face_lo(0));
    // lo = hi = +inf: no finite point.
    const double i_lo[3] = {inf, 0, 0}, i_hi[3] = {inf, 1, 1};
    CHECK(classify_box(r, i_lo, i_hi, f64) == PlanarVerdict::miss);
    CHECK(classify_box(make_ray({0, 0.5, 0.5}, {0, 1, 0}), i_lo, i_hi, f64) == PlanarVerdict::miss);
    // Invalid input.
    for (int k = 0; k < 3; ++k) {
        double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
        lo[k] = qnan;
        CHECK(classify_box(r, lo, hi, f64) == PlanarVerdict::invalid);
        lo[k] = 0;
        hi[k] = qnan;
        CHECK(classify_box(r, lo, hi, f64) == PlanarVerdict::invalid);
        CHECK_FALSE(box_overlaps_exact(r, lo, hi, f64, true));
    }
    CHECK(classify_box(make_ray({-1, 0.5, 0.5}, {0, -0.0, 0}), lo1, hi1, f64) == PlanarVerdict::invalid);
    CHECK(classify_box(make_ray({-inf, 0.5, 0.5}, {1, 0, 0}), lo1, hi1, f64) == PlanarVerdict::invalid);
    CHECK(classify_box(make_ray({-1, 0.5, 0.5}, {1, 0, 0}, 2, 2), lo1, hi1, f64) == PlanarVerdict::invalid);
    CHECK_THROWS_AS(classify_box(make_ray({-1, 0.1, 0.5}, {1, 0, 0}), lo1, hi1, f32), std::invalid_argument);
}

TEST_CASE("box: interval ends, float clamping, extreme magnitudes", "[planar][box]")
{
    auto v = [](double t_min, double t_max) {
        return classify_box(make_ray({-1, 0.5, 0.5}, {1, 0, 0}, t_min, t_max), lo1, hi1, f64);
    };
    CHECK(v(0, 1) == PlanarVerdict::hit);
    CHECK(v(0, down(1)) == PlanarVerdict::miss);
    CHECK(v(down(2), 5) == PlanarVerdict::hit);
    CHECK(v(2, 5) == PlanarVerdict::miss);
    CHECK(box_overlaps_exact(make_ray({-1, 0.5, 0.5}, {1, 0, 0}, 2, 5), lo1, hi1, f64, true));
    CHECK(v(-inf, -1) == PlanarVerdict::miss);
    // Entry at 2^160: float32 miss, float64 hit.
    const double f_lo[3] = {0x1p100, -1, -1}, f_hi[3] = {0x1p101, 1, 1};
    const RayInput fr = make_ray({0, 0, 0}, {0x1p-60, 0, 0});
    CHECK(classify_box(fr, f_lo, f_hi, f32) == PlanarVerdict::miss);
    const BoxAnswer fa = solve_box(fr, f_lo, f_hi, f64);
    REQUIRE(fa.verdict == PlanarVerdict::hit);
    CHECK(is_exactly(fa.t, Gmpq(0x1p100) * Gmpq(0x1p60)));
    // Scaled copies: parameters are invariant when origin, box and direction scale together.
    for (double s : {0x1p500, 0x1p-500, 0x1p-1070}) {
        const double lo[3] = {0, 0, 0}, hi[3] = {s, s, s};
        const BoxAnswer a = solve_box(make_ray({-s, 0.5 * s, 0}, {s, 0, s}), lo, hi, f64);
        REQUIRE(a.verdict == PlanarVerdict::hit);
        CHECK(is_exactly(a.t, Gmpq(1)));
        CHECK(a.faces == (face_lo(0) | face_hi(2)));
        CHECK(classify_box(make_ray({-s, 0.5 * s, 0}, {s, 0, 2 * s}), lo, hi, f64) == PlanarVerdict::miss);
        CHECK(classify_box(make_ray({-s, 0.5 * s, 0}, {s, 0, up(s)}), lo, hi, f64) == PlanarVerdict::miss);
        CHECK(classify_box(make_ray({-s, 0.5 * s, 0}, {s, 0, down(s)}), lo, hi, f64) == PlanarVerdict::hit);
    }
}

TEST_CASE("box: classify, solve and box_overlaps_exact agree with CGAL on random lattice cases",
          "[planar][box]")
{
    Rng rng(seed(61));
    int hits = 0, compared = 0;
    for (int k = 0; k < 6000; ++k) {
        Point3 lo = rng.grid(-3, 2), hi;
        for (int i = 0; i < 3; ++i) hi[std::size_t(i)] = lo[std::size_t(i)] + rng.integer(0, 3);
        const Point3 e = rng.grid(-4, 4);
        Point3 d = k % 2 ? rng.grid(-2, 2) : Point3{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.integer(-1, 1) * 0.5};
        if (k % 5 == 0) d = {hi[0] - e[0], lo[1] - e[1], rng.integer(-1, 1) * 0.5}; // aimed at an edge
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
        const K::Iso_cuboid_3 cub(kp(lo), kp(hi));
        const RayInput r = make_ray(e, d);
        const bool closed = box_overlaps_exact(r, lo.data(), hi.data(), f64, true);
        REQUIRE(closed == CGAL::do_intersect(K::Ray_3(kp(e), kv(d)), cub));
        const BoxAnswer a = solve_box(r, lo.data(), hi.data(), f64);
        REQUIRE((a.verdict == PlanarVerdict::hit) ==
                (classify_box(r, lo.data(), hi.data(), f64) == PlanarVerdict::hit));
        REQUIRE(box_overlaps_exact(r, lo.data(), hi.data(), f64) == (a.verdict == PlanarVerdict::hit));
        // (0, inf] differs from [0, inf] only when the origin is the only common point.
        if (closed != (a.verdict == PlanarVerdict::hit)) {
            REQUIRE(cub.has_on_boundary(kp(e)));
            REQUIRE(finite_is(a.exit, Gmpq(0)));
        }
        // Segments with finite ends.
        const double t0 = rng.integer(-2, 2) * 0.5, t1 = t0 + rng.integer(1, 4) * 0.5;
        const RayInput rs = make_ray(e, d, t0, t1);
        const K::Point_3 s0 = kp(e) + kv(d) * K::FT(t0), s1 = kp(e) + kv(d) * K::FT(t1);
        REQUIRE(box_overlaps_exact(rs, lo.data(), hi.data(), f64, true) ==
                CGAL::do_intersect(K::Segment_3(s0, s1), cub));
        const BoxAnswer b = solve_box(rs, lo.data(), hi.data(), f64);
        if (b.boundary) {
            // The boundary point is on the box boundary, at enter (outside start) or exit.
            const K::Point_3 p = kp(e) + kv(d) * K::FT(mpq_class(b.t.rational_part().mpq()));
            REQUIRE(cub.has_on_boundary(p));
            REQUIRE(b.faces != 0);
            REQUIRE(compare(b.t, t0) > 0);
            REQUIRE(compare(b.t, t1) <= 0);
        }
        hits += a.verdict == PlanarVerdict::hit;
        ++compared;
    }
    CHECK(compared > 5000);
    CHECK(hits > 300);
}
