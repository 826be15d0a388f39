// tools/embree/tests/test_embree_scene.cpp — the Embree adapter on literal scenes: known hits
// and misses, the interval and domain rules of embree_scene.hpp, the bulk interfaces, the
// floating-point guard, and occluded == intersect.has_value() on random rays.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#if defined(__SSE2__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

#include <rayproof_embree/embree_scene.hpp>

using rayproof::Hit;
using rayproof::Ray;
using rayproof::Sphere;
using rayproof::TriangleMesh;
using rayproof::Vec3;
namespace re = rayproof::embree;

namespace {

std::uint64_t seed()
{
    const char* s = std::getenv("RAYPROOF_SEED");
    return s ? std::strtoull(s, nullptr, 10) : 20261215u;
}

Ray<float> ray(Vec3<float> o, Vec3<float> d, float t_min = 0.0f,
               float t_max = std::numeric_limits<float>::infinity())
{
    return Ray<float>{o, d, t_min, t_max};
}

std::vector<Sphere<float>> two_spheres()
{
    return {Sphere<float>{{0, 0, 5}, 1}, Sphere<float>{{0, 0, 10}, 2}};
}

TriangleMesh<float> unit_square()
{
    TriangleMesh<float> m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

re::Mode mode_of(int i) { return i == 0 ? re::Mode::fast : re::Mode::robust; }

} // namespace

TEST_CASE("embree spheres: known hits and misses", "[embree]")
{
    const re::Mode mode = mode_of(GENERATE(0, 1));
    const re::Scene scene(two_spheres(), mode, 1);
    CHECK(scene.size() == 2);
    CHECK(scene.mode() == mode);

    // Along +z from the origin: the near sphere first, t = 4 (its near root), normal toward the ray.
    const auto h = scene.intersect(ray({0, 0, 0}, {0, 0, 1}));
    REQUIRE(h);
    CHECK(h->primitive == 0u);
    CHECK_THAT(h->t, Catch::Matchers::WithinULP(4.0f, 4));
    CHECK_THAT(h->normal.z, Catch::Matchers::WithinULP(-1.0f, 4));
    CHECK(std::isinf(h->t_error));
    CHECK(std::isnan(h->u));

    // t_max before the first sphere: a miss; between the spheres' ranges: the far sphere.
    CHECK_FALSE(scene.intersect(ray({0, 0, 0}, {0, 0, 1}, 0.0f, 3.5f)));
    const auto far = scene.intersect(ray({0, 0, 0}, {0, 0, 1}, 6.5f));
    REQUIRE(far);
    CHECK(far->primitive == 1u);
    CHECK_THAT(far->t, Catch::Matchers::WithinULP(8.0f, 4));

    // A direction of length 2: t in the ray's own parametrisation.
    const auto h2 = scene.intersect(ray({0, 0, 0}, {0, 0, 2}));
    REQUIRE(h2);
    CHECK_THAT(h2->t, Catch::Matchers::WithinULP(2.0f, 4));

    // Misses: sideways, backwards.
    CHECK_FALSE(scene.intersect(ray({0, 0, 0}, {1, 0, 0})));
    CHECK_FALSE(scene.intersect(ray({0, 0, 0}, {0, 0, -1})));
    CHECK_FALSE(scene.occluded(ray({0, 0, 0}, {1, 0, 0})));
    CHECK(scene.occluded(ray({0, 0, 0}, {0, 0, 1})));
}

TEST_CASE("embree triangles: known hits, barycentrics, rayproof normal orientation", "[embree]")
{
    const re::Mode mode = mode_of(GENERATE(0, 1));
    const re::Scene scene(unit_square(), mode, 1);
    CHECK(scene.size() == 2);

    // Triangle 0 = (0,0,0), (1,0,0), (1,1,0): the point (0.75, 0.25) has weights u = 0.5 (v1),
    // v = 0.25 (v2); rayproof's normal (v1-v0)×(v2-v0) is +z.
    const auto h = scene.intersect(ray({0.75f, 0.25f, 2}, {0, 0, -1}));
    REQUIRE(h);
    CHECK(h->primitive == 0u);
    CHECK_THAT(h->t, Catch::Matchers::WithinULP(2.0f, 2));
    CHECK_THAT(h->u, Catch::Matchers::WithinAbs(0.5, 1e-6));
    CHECK_THAT(h->v, Catch::Matchers::WithinAbs(0.25, 1e-6));
    CHECK_THAT(h->normal.z, Catch::Matchers::WithinULP(1.0f, 2));
    // From below: the same normal (not flipped toward the ray).
    const auto below = scene.intersect(ray({0.25f, 0.75f, -3}, {0, 0, 1}));
    REQUIRE(below);
    CHECK(below->primitive == 1u);
    CHECK_THAT(below->t, Catch::Matchers::WithinULP(3.0f, 2));
    CHECK_THAT(below->normal.z, Catch::Matchers::WithinULP(1.0f, 2));

    CHECK_FALSE(scene.intersect(ray({2, 2, 1}, {0, 0, -1})));
    CHECK_FALSE(scene.intersect(ray({0.5f, 0.25f, 1}, {1, 0, 0}))); // parallel to the plane
    CHECK_FALSE(scene.occluded(ray({2, 2, 1}, {0, 0, -1})));
    CHECK(scene.occluded(ray({0.5f, 0.25f, 1}, {0, 0, -1})));
}

TEST_CASE("embree interval: the closed segment tnear..tfar, t_min < 0 and invalid rays are misses", "[embree]")
{
    const re::Scene scene(unit_square(), re::Mode::robust, 1);
    // Embree's segment is closed at both ends: a hit at exactly t_max and at exactly t_min count
    // (rayproof excludes t == t_min).
    CHECK(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, -1}, 0.0f, 1.0f)));
    CHECK(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, -1}, 1.0f, 2.0f)));
    CHECK_FALSE(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, -1}, 0.0f, std::nextafter(1.0f, 0.0f))));
    // Outside Embree's domain (tnear >= 0) or invalid for rayproof: never passed to Embree.
    CHECK_FALSE(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, -1}, -1.0f)));
    CHECK_FALSE(scene.occluded(ray({0.5f, 0.25f, 1}, {0, 0, -1}, -1.0f)));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    CHECK_FALSE(scene.intersect(ray({nan, 0.25f, 1}, {0, 0, -1})));
    CHECK_FALSE(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, 0})));
    CHECK_FALSE(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, -1}, 2.0f, 1.0f)));
    // -0 as t_min is 0.
    CHECK(scene.intersect(ray({0.5f, 0.25f, 1}, {0, 0, -1}, -0.0f)));
}

TEST_CASE("embree scene: build statistics, empty scenes, bad indices", "[embree]")
{
    const re::Scene s(two_spheres(), re::Mode::fast, 1);
    CHECK(s.build_seconds() >= 0.0);
    CHECK(s.memory_bytes() > 0u);
    const re::Scene empty(std::vector<Sphere<float>>{}, re::Mode::robust, 1);
    CHECK(empty.size() == 0u);
    CHECK_FALSE(empty.intersect(ray({0, 0, 0}, {0, 0, 1})));
    CHECK_FALSE(empty.occluded(ray({0, 0, 0}, {0, 0, 1})));
    TriangleMesh<float> bad = unit_square();
    bad.triangles.push_back({0, 1, 7});
    CHECK_THROWS_AS(re::Scene(bad, re::Mode::fast, 1), std::invalid_argument);
    CHECK(std::string(re::mode_name(re::Mode::fast)) == "embree_fast");
    CHECK(std::string(re::mode_name(re::Mode::robust)) == "embree_robust");
    // A moved scene answers as before.
    re::Scene moved(two_spheres(), re::Mode::robust, 1);
    re::Scene target = std::move(moved);
    CHECK(target.intersect(ray({0, 0, 0}, {0, 0, 1})));
}

#if defined(__SSE2__) || defined(_M_X64)
TEST_CASE("embree scene: the FTZ/DAZ guard restores the caller's MXCSR", "[embree]")
{
    const re::Scene s(two_spheres(), re::Mode::fast, 1);
    const unsigned before = _mm_getcsr();
    (void)s.intersect(ray({0, 0, 0}, {0, 0, 1}));
    (void)s.occluded(ray({0, 0, 0}, {0, 0, 1}));
    CHECK(_mm_getcsr() == before);
}
#endif

TEST_CASE("embree: occluded == intersect.has_value and bulk == single on random rays", "[embree]")
{
    const re::Mode mode = mode_of(GENERATE(0, 1));
    std::mt19937_64 rng(seed());
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Sphere<float>> spheres;
    for (int i = 0; i < 200; ++i) spheres.push_back({{u(rng) * 4, u(rng) * 4, u(rng) * 4}, 0.05f + 0.3f * std::abs(u(rng))});
    TriangleMesh<float> mesh;
    for (int i = 0; i < 200; ++i) {
        const Vec3<float> c(u(rng) * 4, u(rng) * 4, u(rng) * 4);
        const auto base = std::uint32_t(mesh.vertices.size());
        for (int k = 0; k < 3; ++k) mesh.vertices.push_back(c + 0.5f * Vec3<float>(u(rng), u(rng), u(rng)));
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    const re::Scene sphere_scene(spheres, mode, 1), mesh_scene(mesh, mode, 1);
    std::vector<Ray<float>> rays;
    for (int i = 0; i < 2000; ++i) {
        const float t_max = i % 3 == 0 ? 2.0f + 6.0f * std::abs(u(rng)) : std::numeric_limits<float>::infinity();
        const Vec3<float> o(u(rng) * 6, u(rng) * 6, u(rng) * 6), target(u(rng) * 3, u(rng) * 3, u(rng) * 3);
        rays.push_back(ray(o, target - o, 0.0f, t_max / 8.0f));
    }
    for (const re::Scene* s : {&sphere_scene, &mesh_scene}) {
        std::size_t hits = 0, mismatch = 0;
        std::vector<std::optional<Hit<float>>> bulk(rays.size()), loop(rays.size());
        std::unique_ptr<bool[]> occ(new bool[rays.size()]);
        s->intersect_many(rays.data(), rays.size(), bulk.data(), true);
        s->intersect_many(rays.data(), rays.size(), loop.data(), false);
        s->occluded_many(rays.data(), rays.size(), occ.get(), true);
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const auto h = s->intersect(rays[i]);
            hits += h.has_value();
            mismatch += s->occluded(rays[i]) != h.has_value();
            mismatch += occ[i] != h.has_value();
            REQUIRE(bulk[i].has_value() == h.has_value());
            REQUIRE(loop[i].has_value() == h.has_value());
            if (h) {
                CHECK(bulk[i]->primitive == h->primitive);
                // Embree's stream kernels (rtcIntersect1M) evaluate in packets: t may differ from
                // rtcIntersect1's in the last bits (measured: a few ULP).
                CHECK_THAT(bulk[i]->t, Catch::Matchers::WithinULP(h->t, 16));
                CHECK(loop[i]->t == h->t);
                CHECK(std::isfinite(h->t));
                CHECK(h->t >= rays[i].t_min);
                CHECK(h->t <= rays[i].t_max);
            }
        }
        CHECK(hits > 100u); // the scene is dense enough to test something
        CHECK(mismatch == 0u);
    }
}
