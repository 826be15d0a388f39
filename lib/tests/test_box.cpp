// lib/tests/test_box.cpp — the slab tests (naive, robust) and the box as a primitive, against an
// exact rational (ExactFloat) segment–box check: corner-aimed rays, origins on slab planes with
// ±0 direction components, inverted/empty/NaN boxes, infinite boxes, interval enclosure.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "test_triangle_support.hpp"

using namespace rayproof_tri_test;
namespace bm = rayproof::box_method;
using rayproof::make_ray_slabs;
using rayproof::slab_interval;
using rayproof::slab_test;

namespace {

template <class T>
Ray<T> ray(const Vec3<T>& o, const Vec3<T>& d, T t_min = T(0), T t_max = std::numeric_limits<T>::infinity())
{
    return Ray<T>{o, d, t_min, t_max};
}

template <class T>
Box<T> box(double lx, double ly, double lz, double hx, double hy, double hz)
{
    return Box<T>{Vec3<T>(T(lx), T(ly), T(lz)), Vec3<T>(T(hx), T(hy), T(hz))};
}

template <class T>
Rational rat(T t)
{
    return {X(double(t)), X(1.0), 0};
}

// A ray aimed exactly at a corner (or at an edge point) of a random box from a random origin.
template <class T>
std::pair<Ray<T>, Box<T>> corner_case(Rng& rng)
{
    const Vec3<double> a = rng.in_ball(10);
    const Vec3<double> b = a + Vec3<double>(rng.uniform(0.1, 5), rng.uniform(0.1, 5), rng.uniform(0.1, 5));
    const Box<T> bx{to_t<T>(a), to_t<T>(b)};
    Vec3<T> c(rng.coin() ? bx.lo.x : bx.hi.x, rng.coin() ? bx.lo.y : bx.hi.y, rng.coin() ? bx.lo.z : bx.hi.z);
    if (rng.below(3) == 0) { // an edge point instead: one coordinate inside its slab
        const int i = rng.integer(0, 2);
        c[i] = T(bx.lo[i] + (bx.hi[i] - bx.lo[i]) * T(rng.uniform()));
    }
    const Vec3<T> o = c + to_t<T>(rng.unit_vector() * rng.uniform(1, 100));
    Ray<T> r = ray(o, c - o);
    if (rng.below(4) == 0) r.t_max = T(1); // the segment ends at the corner
    return {r, bx};
}

// The robust contract: exact meet of the closed segment => slab_test, and the interval encloses
// the exact one.
template <class T>
void check_robust(const Ray<T>& r, const Box<T>& b)
{
    INFO(describe_box(r, b));
    const auto s = make_ray_slabs(r);
    const ExactSlabs<T> x(r, b);
    const auto iv = slab_interval(s, b, bm::robust);
    CHECK(slab_test(s, b, bm::robust) == iv.nonempty());
    CHECK(slab_test(s, b, bm::naive) == slab_interval(s, b, bm::naive).nonempty());
    if (!x.meets()) return;
    CHECK(slab_test(s, b, bm::robust));
    // [t_near, t_far] contains [max(t_min, entry), min(t_max, exit)].
    const Rational& en = x.entry();
    const Rational& ex = x.exit();
    const Rational tmin = rat(s.t_min), tmax = rat(s.t_max);
    CHECK((le(rat(iv.t_near), en) || le(rat(iv.t_near), tmin))); // t_near <= max(t_min, entry)
    CHECK((le(ex, rat(iv.t_far)) || le(tmax, rat(iv.t_far))));    // min(t_max, exit) <= t_far
}

} // namespace

TEMPLATE_TEST_CASE("box: robust never misses corner-aimed rays; naive does", "[box][robust]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = rayproof_test::test_seed();
    CAPTURE(seed);
    Rng rng(seed, 61);
    int meets = 0, naive_false_misses = 0;
    std::string first;
    for (int k = 0; k < 20000; ++k) {
        const auto [r, b] = corner_case<T>(rng);
        check_robust(r, b);
        const ExactSlabs<T> x(r, b);
        if (!x.meets()) continue;
        ++meets;
        if (!slab_test(make_ray_slabs(r), b, bm::naive)) {
            if (naive_false_misses++ == 0) first = describe_box(r, b);
        }
    }
    INFO("first naive false miss: " << first);
    CAPTURE(meets, naive_false_misses);
    CHECK(naive_false_misses >= 1); // the textbook test does miss corners (about 10% here)
}

TEMPLATE_TEST_CASE("box: literal naive corner miss", "[box][naive]", float, double)
{
    using T = TestType;
    // Found by the search above (seed 20240607): the ray aims at the corner (hi.x, lo.y, hi.z)...
    const bool f = std::is_same_v<T, float>;
    const Ray<T> r = f ? ray(Vec3<T>(T(-0x1.0c8ap+3), T(0x1.584e5cp+5), T(0x1.e8f3fp+3)),
                             Vec3<T>(T(0x1.ad4d6p+3), T(-0x1.8cd138p+5), T(-0x1.4169e4p+3)))
                       : ray(Vec3<T>(T(0x1.4206e8740dd6ap+5), T(0x1.2d18829863d54p+3), T(0x1.0a77e6eb5c9d1p+6)),
                             Vec3<T>(T(-0x1.47ccab0e40019p+5), T(-0x1.8f95ec2dd4c2ep+3), T(-0x1.124a772d2d374p+6)));
    const Box<T> b = f ? Box<T>{Vec3<T>(T(0x1.4186bep+2), T(-0x1.a416e8p+2), T(0x1.4f1418p+2)),
                                Vec3<T>(T(0x1.6cf092p+2), T(-0x1.6cc01p+2), T(0x1.2a486cp+3))}
                       : Box<T>{Vec3<T>(T(-0x1.261b8044deeeap+2), T(-0x1.89f5a655c3b69p+1), T(-0x1.f4a41074268dap+0)),
                                Vec3<T>(T(-0x1.7170a68c8aba4p-1), T(0x1.45d35073d79f4p-1), T(-0x1.17d0b5dd05b1fp+0))};
    INFO(describe_box(r, b));
    CHECK(ExactSlabs<T>(r, b).meets());
    CHECK_FALSE(slab_test(make_ray_slabs(r), b, bm::naive));
    CHECK(slab_test(make_ray_slabs(r), b, bm::robust));
}

TEMPLATE_TEST_CASE("box: generic rays; robust false hits are rare", "[box][robust]", float, double)
{
    using T = TestType;
    Rng rng(rayproof_test::test_seed(), 62);
    int false_hits = 0, misses = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec3<double> a = rng.in_ball(10);
        const Box<T> b{to_t<T>(a), to_t<T>(a + Vec3<double>(rng.uniform(0, 5), rng.uniform(0, 5), rng.uniform(0, 5)))};
        Ray<T> r = ray(to_t<T>(rng.in_ball(30)), to_t<T>(rng.unit_vector() * std::pow(10.0, rng.uniform(-3, 3))));
        if (rng.coin()) r.t_min = T(rng.uniform(-50, 5));
        if (rng.coin()) r.t_max = r.t_min + T(rng.uniform(0.1, 50));
        check_robust(r, b);
        const bool m = ExactSlabs<T>(r, b).meets();
        misses += !m;
        false_hits += !m && slab_test(make_ray_slabs(r), b, bm::robust);
    }
    CAPTURE(misses, false_hits);
    CHECK(false_hits * 1000 <= misses); // only within the padding (a few ULP)
}

TEMPLATE_TEST_CASE("box: origin on a slab plane with a zero direction component", "[box][zero]", float, double)
{
    using T = TestType;
    const Box<T> b = box<T>(0, 0, 0, 1, 1, 1);
    for (const T zero : {T(0), -T(0)}) {
        // On the lo and hi x-planes, moving along z: the ray lies in a face of the closed box.
        for (const T x : {T(0), T(1)}) {
            for (const T y : {T(0), T(0.5), T(1)}) {
                const Ray<T> r = ray(Vec3<T>(x, y, T(-1)), Vec3<T>(zero, zero, T(1)));
                INFO(describe_box(r, b));
                CHECK(ExactSlabs<T>(r, b).meets());
                CHECK(slab_test(make_ray_slabs(r), b, bm::robust));
                CHECK(rayproof::occluded(r, b, bm::robust));
                // naive: the documented NaN trouble — the lo plane works, the hi plane is lost.
                const bool on_hi = x == T(1) || y == T(1);
                CHECK(slab_test(make_ray_slabs(r), b, bm::naive) == !on_hi);
            }
        }
        // Outside a slab with a zero component: a miss for both.
        const Ray<T> out = ray(Vec3<T>(T(2), T(0.5), T(-1)), Vec3<T>(zero, zero, T(1)));
        CHECK_FALSE(slab_test(make_ray_slabs(out), b, bm::robust));
        CHECK_FALSE(slab_test(make_ray_slabs(out), b, bm::naive));
        // -0 and +0 directions give the same answers everywhere inside the slabs.
        const Ray<T> inside = ray(Vec3<T>(T(0.5), T(0.5), T(-1)), Vec3<T>(zero, -zero, T(1)));
        CHECK(slab_test(make_ray_slabs(inside), b, bm::robust));
        CHECK(slab_test(make_ray_slabs(inside), b, bm::naive));
        const auto h = rayproof::intersect(inside, b, bm::robust);
        REQUIRE(h.has_value());
        CHECK(h->t == T(1));
        CHECK(h->normal == Vec3<T>(0, 0, -1));
    }
    // The sign bits of RaySlabs follow the inverse direction, -0 included.
    const auto s = make_ray_slabs(ray(Vec3<T>(0, 0, 0), Vec3<T>(-T(0), T(0), T(-2))));
    CHECK(s.negative[0] == 1);
    CHECK(s.negative[1] == 0);
    CHECK(s.negative[2] == 1);
    CHECK(s.inv_direction.x == -std::numeric_limits<T>::infinity());
}

TEMPLATE_TEST_CASE("box: empty, inverted, NaN and flat boxes", "[box][invalid]", float, double)
{
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const Ray<T> r = ray(Vec3<T>(T(0.5), T(0.5), T(-2)), Vec3<T>(T(0), T(0), T(1)));
    const auto s = make_ray_slabs(r);
    const std::vector<Box<T>> empties = {Box<T>{}, box<T>(0, 1, 0, 1, 0, 1), box<T>(0, 0, 0, 1, 1, std::nextafter(T(0), T(-1))),
                                         box<T>(nan, 0, 0, 1, 1, 1), box<T>(0, 0, 0, 1, nan, 1)};
    for (const auto& b : empties) {
        INFO(describe_box(r, b));
        CHECK(rayproof::is_empty(b));
        CHECK_FALSE(slab_test(s, b, bm::naive));
        CHECK_FALSE(slab_test(s, b, bm::robust));
        CHECK_FALSE(rayproof::intersect(r, b, bm::naive).has_value());
        CHECK_FALSE(rayproof::intersect(r, b, bm::robust).has_value());
    }
    // A flat box (lo.z == hi.z) is not empty: the ray crosses it.
    const Box<T> flat = box<T>(0, 0, 0, 1, 1, 0);
    CHECK_FALSE(rayproof::is_empty(flat));
    CHECK(slab_test(s, flat, bm::robust));
    CHECK(slab_test(s, flat, bm::naive));
    const auto h = rayproof::intersect(r, flat, bm::robust);
    REQUIRE(h.has_value());
    CHECK(h->t == T(2));
    // Invalid rays: NaN anywhere, zero direction, empty interval.
    const Box<T> unit = box<T>(0, 0, 0, 1, 1, 1);
    for (const auto& bad : {ray(Vec3<T>(nan, 0, 0), Vec3<T>(0, 0, 1)), ray(Vec3<T>(0, 0, -1), Vec3<T>(0, nan, 1)),
                            ray(Vec3<T>(0, 0, -1), Vec3<T>(0, 0, 0)), ray(Vec3<T>(0, 0, -1), Vec3<T>(0, 0, 1), T(3), T(3)),
                            ray(Vec3<T>(0, 0, -1), Vec3<T>(0, 0, 1), nan, T(3))}) {
        CHECK_FALSE(slab_test(make_ray_slabs(bad), unit, bm::naive));
        CHECK_FALSE(slab_test(make_ray_slabs(bad), unit, bm::robust));
        CHECK_FALSE(rayproof::occluded(bad, unit, bm::robust));
        CHECK_FALSE(rayproof::occluded(bad, unit, bm::naive));
    }
}

TEMPLATE_TEST_CASE("box: infinite boxes", "[box][infinite]", float, double)
{
    using T = TestType;
    const T inf = std::numeric_limits<T>::infinity();
    const Box<T> slab{Vec3<T>(-inf, -inf, T(0)), Vec3<T>(inf, inf, T(1))}; // 0 <= z <= 1
    const Box<T> all{Vec3<T>(-inf), Vec3<T>(inf)};
    for (const auto& d : {Vec3<T>(0, 0, 1), Vec3<T>(T(3), -T(0), T(1)), Vec3<T>(-T(0), T(0), T(1)), Vec3<T>(1, 2, 3)}) {
        const Ray<T> r = ray(Vec3<T>(T(5), T(-7), T(-2)), d);
        const auto s = make_ray_slabs(r);
        INFO(describe_box(r, slab));
        CHECK(ExactSlabs<T>(r, slab).meets());
        CHECK(slab_test(s, slab, bm::robust));
        CHECK(slab_test(s, slab, bm::naive));
        CHECK(slab_test(s, all, bm::robust));
        const auto h = rayproof::intersect(r, slab, bm::robust);
        REQUIRE(h.has_value());
        CHECK(h->normal == Vec3<T>(0, 0, -1));
        CHECK(std::abs(h->t * d.z - T(2)) <= T(4) * std::numeric_limits<T>::epsilon() * T(2));
        // Inside the all-space box there is no boundary: the primitive is never hit.
        CHECK_FALSE(rayproof::occluded(r, all, bm::robust));
    }
    // Parallel to the slab, outside it.
    const Ray<T> par = ray(Vec3<T>(0, 0, T(2)), Vec3<T>(1, 0, 0));
    CHECK_FALSE(slab_test(make_ray_slabs(par), slab, bm::robust));
    CHECK_FALSE(slab_test(make_ray_slabs(par), slab, bm::naive));
}

TEMPLATE_TEST_CASE("box as a primitive: entry, exit, normals, t_error", "[box][primitive]", float, double)
{
    using T = TestType;
    const Box<T> b = box<T>(-1, -1, -1, 1, 1, 1);
    for (const auto m : {0, 1}) {
        const auto hit = [&](const Ray<T>& r) {
            return m == 0 ? rayproof::intersect(r, b, bm::naive) : rayproof::intersect(r, b, bm::robust);
        };
        // From outside: the entry face.
        auto h = hit(ray(Vec3<T>(-4, 0, 0), Vec3<T>(2, 0, 0)));
        REQUIRE(h.has_value());
        CHECK(h->t == T(1.5));
        CHECK(h->normal == Vec3<T>(-1, 0, 0));
        h = hit(ray(Vec3<T>(0, 5, 0), Vec3<T>(0, -1, 0)));
        REQUIRE(h.has_value());
        CHECK(h->t == T(4));
        CHECK(h->normal == Vec3<T>(0, 1, 0));
        // From inside: the exit face, outward normal (along the ray).
        h = hit(ray(Vec3<T>(0, 0, 0), Vec3<T>(0, 0, -4)));
        REQUIRE(h.has_value());
        CHECK(h->t == T(0.25));
        CHECK(h->normal == Vec3<T>(0, 0, -1));
        // The segment lies inside: no boundary point. Behind: miss. Ends before the box: miss.
        CHECK_FALSE(hit(ray(Vec3<T>(0, 0, 0), Vec3<T>(0, 0, 1), T(0), T(0.5))).has_value());
        CHECK_FALSE(hit(ray(Vec3<T>(0, 0, 3), Vec3<T>(0, 0, 1))).has_value());
        CHECK_FALSE(hit(ray(Vec3<T>(0, 0, 3), Vec3<T>(0, 0, -1), T(0), T(1.5))).has_value());
        CHECK(hit(ray(Vec3<T>(0, 0, 3), Vec3<T>(0, 0, -1), T(0), T(2))).has_value()); // t == t_max
        // t_min at the entry: the exit is the first boundary point after t_min.
        h = hit(ray(Vec3<T>(0, 0, 3), Vec3<T>(0, 0, -1), T(2)));
        REQUIRE(h.has_value());
        CHECK(h->t == T(4));
        CHECK(h->normal == Vec3<T>(0, 0, -1));
    }
    // Robust: conservative against the exact first boundary point; t_error encloses when finite.
    Rng rng(rayproof_test::test_seed(), 63);
    for (int k = 0; k < 20000; ++k) {
        const auto [r0, bx] = corner_case<T>(rng);
        Ray<T> r = r0;
        if (k % 3 == 0) r.origin = (bx.lo + bx.hi) / T(2); // inside: the exit
        if (k % 5 == 0) r.t_min = T(rng.uniform(-2, 1));
        INFO(describe_box(r, bx));
        const ExactSlabs<T> x(r, bx);
        const Rational tmin = rat(make_ray_slabs(r).t_min), tmax = rat(make_ray_slabs(r).t_max);
        const Rational& en = x.entry();
        const Rational& ex = x.exit();
        const bool entry_first = x.meets() && !le(en, tmin) && le(en, tmax);
        const bool exit_first = x.meets() && le(en, tmin) && !le(ex, tmin) && le(ex, tmax);
        const auto h = rayproof::intersect(r, bx, bm::robust);
        CHECK(h.has_value() == rayproof::occluded(r, bx, bm::robust));
        CHECK(rayproof::intersect(r, bx, bm::naive).has_value() == rayproof::occluded(r, bx, bm::naive));
        if (entry_first || exit_first) CHECK(h.has_value());
        if (h && std::isfinite(double(h->t_error))) {
            CHECK((entry_first || exit_first));
            CHECK(rational_encloses(entry_first ? en : ex, double(h->t), double(h->t_error)));
        }
    }
}
