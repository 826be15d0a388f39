// conformance/oracle/tests/test_planar_filter.cpp — soundness of the planar oracle's interval
// filters on inputs with extreme exponents (overflow, underflow, subnormals) against slow
// references written out here in Gmpq with different formulas (Möller–Trumbore for triangles,
// rational slab parameters for boxes); independence of the caller's FP environment; threads.
#include <algorithm>
#include <thread>

#include <catch2/catch.hpp>

#if defined(__SSE2__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "test_planar_mesh_support.hpp"

using namespace planar_test;
namespace o = rayproof::oracle;

namespace {

using Q3 = std::array<Gmpq, 3>;

Q3 q3(const Point3& p) { return {Gmpq(p[0]), Gmpq(p[1]), Gmpq(p[2])}; }
Q3 sub(const Q3& a, const Q3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Q3 cross(const Q3& a, const Q3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Gmpq dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Small integers times 2^E with a per-case E over the whole exponent range, sometimes with a
// perturbation 2^(E - k): exact ties and edge contacts at magnitudes where intervals overflow
// or underflow.
class Extreme {
public:
    explicit Extreme(Rng& rng) : rng_(rng), e_(rng.integer(-1074 + 70, 1023 - 10)) {}
    double value()
    {
        double v = std::ldexp(double(rng_.integer(-6, 6)), e_);
        if (rng_.integer(0, 3) == 0) v += std::ldexp(double(rng_.integer(-3, 3)), e_ - rng_.integer(1, 60));
        return v;
    }
    Point3 point() { return {value(), value(), value()}; }

private:
    Rng& rng_;
    int e_;
};

struct MtReference {
    PlanarVerdict verdict = PlanarVerdict::miss;
    Gmpq t, u, v;
};

// Möller–Trumbore (1997) in exact rationals: det = e1·(d × e2), u = (e - v0)·P / det,
// v = d·Q / det, t = e2·Q / det with P = d × e2, Q = (e - v0) × e1.
MtReference moller_trumbore(const RayInput& r, const Point3& a, const Point3& b, const Point3& c, Precision p)
{
    MtReference out;
    const double big = p == f32 ? double(std::numeric_limits<float>::max()) : std::numeric_limits<double>::max();
    const double t0 = std::max(r.t_min, -big), t1 = std::min(r.t_max, big);
    const Q3 v0 = q3(a), e1 = sub(q3(b), v0), e2 = sub(q3(c), v0);
    const Q3 d = q3({r.direction[0], r.direction[1], r.direction[2]});
    const Q3 tv = sub(q3({r.origin[0], r.origin[1], r.origin[2]}), v0);
    const Q3 pv = cross(d, e2);
    const Gmpq det = dot(e1, pv);
    if (det == Gmpq(0)) return out;
    const Q3 qv = cross(tv, e1);
    out.u = dot(tv, pv) / det;
    out.v = dot(d, qv) / det;
    out.t = dot(e2, qv) / det;
    if (out.u < Gmpq(0) || out.v < Gmpq(0) || out.u + out.v > Gmpq(1)) return out;
    if (!(out.t > Gmpq(t0)) || out.t > Gmpq(t1)) return out;
    out.verdict = PlanarVerdict::hit;
    return out;
}

// Rational slab reference: [enter, exit] = [max of the nears, min of the fars] (the closed
// box's parameter interval, ±inf where unconstrained) meets (t0, t1].
bool box_reference(const RayInput& r, const double lo[3], const double hi[3])
{
    const Gmpq t0(std::max(r.t_min, -std::numeric_limits<double>::max()));
    const Gmpq t1(std::min(r.t_max, std::numeric_limits<double>::max()));
    bool have_enter = false, have_exit = false;
    Gmpq enter, exit;
    for (int k = 0; k < 3; ++k) {
        if (lo[k] > hi[k]) return false;
        if (r.direction[k] == 0) {
            if (lo[k] > r.origin[k] || r.origin[k] > hi[k]) return false;
            continue;
        }
        Gmpq a = (Gmpq(lo[k]) - Gmpq(r.origin[k])) / Gmpq(r.direction[k]);
        Gmpq b = (Gmpq(hi[k]) - Gmpq(r.origin[k])) / Gmpq(r.direction[k]);
        if (b < a) std::swap(a, b);
        if (!have_enter || a > enter) enter = a;
        if (!have_exit || b < exit) exit = b;
        have_enter = have_exit = true;
    }
    if (have_enter && have_exit && enter > exit) return false;
    if (have_exit && !(exit > t0)) return false;
    if (have_enter && enter > t1) return false;
    return true;
}

} // namespace

TEST_CASE("triangle filter: exact against Möller–Trumbore in rationals at extreme exponents", "[planar][filter]")
{
    Rng rng(seed(101));
    int hits = 0, edges = 0;
    for (int k = 0; k < 4000; ++k) {
        Extreme x(rng);
        const Point3 a = x.point(), b = x.point(), c = x.point();
        Point3 e = x.point(), d;
        if (k % 2) { // aimed at a vertex or an edge point (exact when representable)
            const Point3& p = k % 4 == 1 ? a : b;
            d = {0.5 * (p[0] + c[0]) - e[0], 0.5 * (p[1] + c[1]) - e[1], 0.5 * (p[2] + c[2]) - e[2]};
        } else {
            Extreme y(rng); // an independent direction scale
            d = y.point();
        }
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
        const RayInput r = make_ray(e, d, k % 3 == 0 ? -inf : 0);
        const o::TriangleAnswer got = o::solve_triangle(r, a, b, c, f64);
        REQUIRE(o::classify_triangle(r, a, b, c, f64) == got.verdict);
        const MtReference want = moller_trumbore(r, a, b, c, f64);
        REQUIRE(got.verdict == want.verdict);
        if (want.verdict == PlanarVerdict::hit) {
            REQUIRE(is_exactly(got.t, want.t));
            REQUIRE(is_exactly(got.u, want.u));
            REQUIRE(is_exactly(got.v, want.v));
            ++hits;
            edges += want.u == Gmpq(0) || want.v == Gmpq(0) || want.u + want.v == Gmpq(1);
        }
    }
    CHECK(hits > 300);
    CHECK(edges > 50);
}

TEST_CASE("plane and box filters: exact against rational references at extreme exponents", "[planar][filter]")
{
    Rng rng(seed(103));
    int plane_hits = 0, box_hits = 0;
    for (int k = 0; k < 4000; ++k) {
        Extreme x(rng);
        const Point3 e = x.point(), d = x.point(), n = x.point();
        if ((d[0] == 0 && d[1] == 0 && d[2] == 0) || (n[0] == 0 && n[1] == 0 && n[2] == 0)) continue;
        const RayInput r = make_ray(e, d, k % 3 == 0 ? -inf : 0);
        const PlaneInput pl = make_plane(n, x.value());
        const Gmpq den = dot(q3(n), q3(d));
        bool want = false;
        Gmpq t;
        if (den != Gmpq(0)) {
            t = -(Gmpq(pl.d) + dot(q3(n), q3(e))) / den;
            want = t > Gmpq(r.t_min == -inf ? -std::numeric_limits<double>::max() : r.t_min) &&
                   t <= Gmpq(std::numeric_limits<double>::max());
        }
        const o::PlaneAnswer a = o::solve_plane(r, pl, Faces::both, f64);
        REQUIRE((a.verdict == PlanarVerdict::hit) == want);
        if (want) {
            REQUIRE(is_exactly(a.t, t));
            REQUIRE(a.front_face == (den < Gmpq(0)));
            ++plane_hits;
        }
        // Boxes from two extreme points (lo <= hi), sometimes flat or inverted.
        Point3 p = x.point(), q = x.point();
        double lo[3], hi[3];
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(p[std::size_t(i)], q[std::size_t(i)]);
            hi[i] = std::max(p[std::size_t(i)], q[std::size_t(i)]);
        }
        if (k % 7 == 0) std::swap(lo[k % 3], hi[k % 3]);
        const bool bw = box_reference(r, lo, hi);
        REQUIRE((o::classify_box(r, lo, hi, f64) == PlanarVerdict::hit) == bw);
        REQUIRE((o::solve_box(r, lo, hi, f64).verdict == PlanarVerdict::hit) == bw);
        box_hits += bw;
    }
    CHECK(plane_hits > 1000);
    CHECK(box_hits > 300);
}

#if defined(__SSE2__) || defined(__x86_64__)
TEST_CASE("planar: the caller's FTZ/DAZ and rounding mode are neither used nor changed", "[planar][filter]")
{
    const double s = 0x1p-1060; // subnormal products everywhere
    const Point3 a = {0, 0, 0}, b = {3 * s, 0, 0}, c = {0, 3 * s, 0};
    const RayInput r = make_ray({s, s, s}, {0, 0, -3 * s});
    const double lo[3] = {0, 0, 0}, hi[3] = {s, s, s};
    MeshInput m = icosahedron();
    for (double& v : m.xyz) v *= s;
    const MeshIndex index(m);
    const RayInput mr = make_ray({0, 0, 0}, {s, 1.625 * s, 0});
    auto run = [&]() {
        std::vector<ExactRoot> out;
        out.push_back(o::solve_triangle(r, a, b, c, f64).t);
        out.push_back(o::solve_plane(r, make_plane({0, 0, 1}, 0), Faces::both, f64).t);
        out.push_back(o::solve_polygon(r, make_plane({0, 0, 1}, 0), {a, b, c}, Faces::both, f64).t);
        out.push_back(o::solve_box(make_ray({-s, 0.5 * s, 0.25 * s}, {3 * s, 0, 0}), lo, hi, f64).t);
        out.push_back(o::solve_mesh(mr, index, f64).t);
        return out;
    };
    const std::vector<ExactRoot> want = run();
    CHECK(is_exactly(want[0], Gmpq(1, 3)));
    CHECK(is_exactly(want[3], Gmpq(1, 3)));
    const unsigned saved = _mm_getcsr();
    const unsigned hostile = (saved & ~0x6000u) | 0x8040u | _MM_ROUND_DOWN; // FTZ, DAZ, round down
    _mm_setcsr(hostile);
    const std::vector<ExactRoot> got = run();
    const bool filter_hit = o::classify_triangle(r, a, b, c, f64) == PlanarVerdict::hit;
    const unsigned after = _mm_getcsr();
    _mm_setcsr(saved);
    CHECK((after & ~0x3Fu) == (hostile & ~0x3Fu)); // control bits restored (status flags aside)
    CHECK(filter_hit);
    for (std::size_t i = 0; i < want.size(); ++i) CHECK(compare(got[i], want[i]) == 0);
}
#endif

TEST_CASE("planar: concurrent solve_mesh calls on one index give the sequential answers", "[planar][filter]")
{
    Rng rng(seed(107));
    const MeshInput m = subdivide(icosahedron());
    const MeshIndex index(m);
    std::vector<RayInput> rays;
    for (int k = 0; k < 1500; ++k) {
        const Point3 v = vertex(m, std::uint32_t(rng.integer(0, int(m.xyz.size() / 3) - 1)));
        rays.push_back(k % 2 ? make_ray({0, 0, 0}, v) : make_ray(scaled(rng.in_box(-1, 1), 4), rng.in_box(-1, 1)));
    }
    std::vector<MeshAnswer> want;
    for (const RayInput& r : rays) want.push_back(o::solve_mesh(r, index, f64));
    bool same[2] = {true, true};
    auto work = [&](int id) {
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const MeshAnswer a = o::solve_mesh(rays[i], index, f64);
            if (a.index != want[i].index || a.hits_at_t != want[i].hits_at_t || a.crosses != want[i].crosses ||
                (a.index >= 0 && compare(a.t, want[i].t) != 0))
                same[id] = false;
        }
    };
    std::thread other(work, 1);
    work(0);
    other.join();
    CHECK(same[0]);
    CHECK(same[1]);
}
