// lib/tests/test_accel_query.cpp — the traversal protocol's queries (accel/query.hpp) over
// trivial brute-force structures defined here: closest_hit's tie rule and interval shrinking,
// any_hit's stop, all_hits' de-duplication for a may_repeat structure, and the accelerated()
// intersect/occluded pair against plain brute force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/accel/query.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "test_support.hpp"

using namespace rayproof_test;

namespace {

// Offers primitives in the given order (repeats allowed), re-reading nothing: the simplest
// conforming structure (every primitive offered, no pruning).
template <bool Repeat>
struct ListStructure {
    std::vector<std::uint32_t> order;
    static constexpr bool may_repeat = Repeat;
    using Visit = std::uint32_t;
};

template <bool Repeat, class T, class Leaf, class Visitor>
void traverse(const ListStructure<Repeat>& s, rayproof::Ray<T>& ray, Leaf&& leaf, Visitor&& visitor)
{
    if (!rayproof::is_valid(ray)) return;
    for (std::uint32_t i : s.order) {
        visitor(i);
        if (leaf(i, ray)) return;
    }
}

template <class T>
Hit<T> hit_at(T t)
{
    Hit<T> h;
    h.t = t;
    return h;
}

} // namespace

TEMPLATE_TEST_CASE("accel query: closest hit, equal t goes to the lowest index", "[accel]", float, double)
{
    using T = TestType;
    const std::vector<T> t_of = {T(3), T(2), T(2), T(5)};
    const ListStructure<false> s{{3, 2, 1, 0}}; // the tie offered high index first
    std::vector<T> seen_t_max;
    const auto h = rayproof::closest_hit(s, ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0)),
                                         [&](std::uint32_t i, const Ray<T>& r) -> std::optional<Hit<T>> {
                                             seen_t_max.push_back(r.t_max);
                                             if (t_of[i] > r.t_max) return std::nullopt;
                                             return hit_at(t_of[i]);
                                         });
    REQUIRE(h);
    CHECK(h->primitive == 1);
    CHECK(h->t == T(2));
    // The interval shrank to the best hit so far (t_max inclusive, so the tie still arrived).
    REQUIRE(seen_t_max.size() == 4);
    CHECK(seen_t_max[0] == std::numeric_limits<T>::infinity());
    CHECK(seen_t_max[1] == T(5));
    CHECK(seen_t_max[2] == T(2));
    CHECK(seen_t_max[3] == T(2));
}

TEMPLATE_TEST_CASE("accel query: a hit at t_min does not shrink the interval", "[accel]", float, double)
{
    using T = TestType;
    const ListStructure<false> s{{0, 1}};
    std::vector<T> seen;
    const auto h = rayproof::closest_hit(s, ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0), T(1)),
                                         [&](std::uint32_t i, const Ray<T>& r) -> std::optional<Hit<T>> {
                                             seen.push_back(r.t_max);
                                             return hit_at(i == 0 ? T(1) : T(4)); // rounding onto t_min
                                         });
    REQUIRE(h);
    CHECK(h->primitive == 0);
    CHECK(seen[1] == std::numeric_limits<T>::infinity());
}

TEMPLATE_TEST_CASE("accel query: any hit stops at the first occluder", "[accel]", float, double)
{
    using T = TestType;
    const ListStructure<false> s{{0, 1, 2, 3}};
    int calls = 0;
    const bool occ = rayproof::any_hit(s, ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0)), [&](std::uint32_t i, const Ray<T>&) {
        ++calls;
        return i == 1;
    });
    CHECK(occ);
    CHECK(calls == 2);
    calls = 0;
    CHECK_FALSE(rayproof::any_hit(s, ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0)), [&](std::uint32_t, const Ray<T>&) {
        ++calls;
        return false;
    }));
    CHECK(calls == 4);
}

TEMPLATE_TEST_CASE("accel query: all hits reports repeated primitives once", "[accel]", float, double)
{
    using T = TestType;
    const ListStructure<true> s{{2, 0, 2, 1, 0, 2, 3}};
    std::vector<std::uint32_t> sunk;
    int tested = 0;
    const std::size_t n = rayproof::all_hits(
        s, ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0)),
        [&](std::uint32_t i, const Ray<T>&) -> std::optional<Hit<T>> {
            ++tested;
            if (i == 1) return std::nullopt;
            return hit_at(T(i + 1));
        },
        [&](std::uint32_t i, const Hit<T>& h) {
            CHECK(h.primitive == i);
            sunk.push_back(i);
        });
    CHECK(n == 3);
    CHECK(sunk == std::vector<std::uint32_t>{2, 0, 3});
    CHECK(tested == 4); // each distinct primitive intersected once
}

TEMPLATE_TEST_CASE("accel query: invalid rays offer nothing", "[accel]", float, double)
{
    using T = TestType;
    const ListStructure<false> s{{0}};
    const T nan = std::numeric_limits<T>::quiet_NaN();
    int calls = 0;
    auto count = [&](std::uint32_t, const Ray<T>&) -> std::optional<Hit<T>> { return ++calls, hit_at(T(1)); };
    CHECK_FALSE(rayproof::closest_hit(s, ray(v3<T>(nan, 0, 0), v3<T>(1, 0, 0)), count));
    CHECK_FALSE(rayproof::closest_hit(s, ray(v3<T>(0, 0, 0), v3<T>(0, 0, 0)), count));
    CHECK(rayproof::all_hits(s, ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0), T(2), T(1)), count,
                             [](std::uint32_t, const Hit<T>&) {}) == 0);
    CHECK(calls == 0);
}

TEMPLATE_TEST_CASE("accel query: accelerated intersect and occluded equal brute force", "[accel]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 51);
    std::vector<Sphere<T>> spheres;
    for (int k = 0; k < 40; ++k) spheres.push_back(sphere(Vec3<T>(rng.in_cube() * 4.0), T(rng.uniform(0.1, 0.6))));
    ListStructure<false> s;
    for (std::uint32_t i = spheres.size(); i-- > 0;) s.order.push_back(i); // reverse order
    for (int k = 0; k < 300; ++k) {
        const Ray<T> r = ray(Vec3<T>(rng.in_cube() * 6.0), Vec3<T>(rng.unit_vector()));
        std::optional<Hit<T>> best;
        for (std::uint32_t i = 0; i < spheres.size(); ++i) {
            const auto h = rayproof::intersect(r, spheres[i]);
            if (h && (!best || h->t < best->t)) {
                best = h;
                best->primitive = i;
            }
        }
        const auto a = rayproof::accelerated(s, spheres);
        const auto h = rayproof::intersect(r, a);
        REQUIRE(h.has_value() == best.has_value());
        if (h) {
            CHECK(h->primitive == best->primitive);
            CHECK(h->t == best->t);
        }
        CHECK(rayproof::occluded(r, a) == best.has_value());
    }
    // Indices outside the container are never hit.
    const ListStructure<false> beyond{{static_cast<std::uint32_t>(spheres.size()), 7}};
    const auto h = rayproof::intersect(ray(v3<T>(-10, 0, 0), v3<T>(1, 0, 0)), rayproof::accelerated(beyond, spheres));
    if (h) CHECK(h->primitive == 7);
}

// Regression (found by the octree tests): a may_repeat structure offers the current best
// primitive again, closest_hit re-tests it with t_max = its own reported t, and the certified
// sphere method then reports a t one ulp lower (its result depends on t_max), so the answer is
// not the brute-force one bit for bit. Expected to fail until closest_hit skips re-offers of its
// current best (reported to the lead; query.hpp is lead-owned).
TEST_CASE("accel query: a repeated offer of the best primitive keeps its t", "[accel]")
{
    const Sphere<double> s = sphere(Vec3<double>(-0x1.444fe488e74c6p-1, -0x1.01107802fb094p-2, -0x1.ad755145fd6eep-1),
                                    0x1.a50d1328cfed5p-4);
    const Ray<double> r = ray(Vec3<double>(0x1.017aa8a37f873p+0, -0x1.6700c7db73138p+0, -0x1.c48f33df3a08ap-2),
                              Vec3<double>(-0x1.9c1c3b9fa2e11p-1, 0x1.181e55f282ebbp-1, -0x1.d69ee5a8011d8p-3));
    const auto once = rayproof::intersect(r, s);
    REQUIRE(once);
    CHECK(once->t == 0x1.f9e2f4758d39p+0);
    const std::vector<Sphere<double>> prims = {s};
    const ListStructure<true> twice{{0, 0}};
    const auto h = rayproof::intersect(r, rayproof::accelerated(twice, prims));
    REQUIRE(h);
    CHECK(h->t == once->t);
}
