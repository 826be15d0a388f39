// lib/tests/test_bezier_teapot.cpp — the Utah teapot: the data (indices, symmetries, shared
// boundaries, bounding boxes, orientation), rays from many directions (every hit on its patch
// within the tolerance; both methods agree), and the crack test: rays aimed at points of the
// shared patch boundaries always hit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "test_bezier_support.hpp"

using namespace rayproof_bezier_test;
using rayproof::evaluate;

namespace {

// The boundary curves of a patch as control-point rows: 0: u = 0, 1: u = 1, 2: v = 0, 3: v = 1.
template <class T>
std::array<Vec3<T>, 4> edge_points(const BicubicPatch<T>& p, int e)
{
    std::array<Vec3<T>, 4> r;
    for (int k = 0; k < 4; ++k) r[k] = e == 0 ? p.P[0][k] : e == 1 ? p.P[3][k] : e == 2 ? p.P[k][0] : p.P[k][3];
    return r;
}

// (u, v) of the point at s along edge e.
template <class T>
std::pair<T, T> edge_param(int e, T s)
{
    switch (e) {
    case 0: return {T(0), s};
    case 1: return {T(1), s};
    case 2: return {s, T(0)};
    default: return {s, T(1)};
    }
}

struct SharedEdge {
    int patch, edge, other, other_edge;
    bool reversed;
};

struct EdgeCensus {
    std::vector<SharedEdge> shared; // each shared boundary once (patch < other)
    int free = 0, collapsed = 0;
};

// Matches edges by exactly equal control points (in order or reversed), independently of the
// library.
template <class T>
EdgeCensus census(const std::vector<BicubicPatch<T>>& pot)
{
    EdgeCensus c;
    for (int a = 0; a < int(pot.size()); ++a)
        for (int e = 0; e < 4; ++e) {
            const auto pa = edge_points(pot[a], e);
            if (pa[0] == pa[1] && pa[1] == pa[2] && pa[2] == pa[3]) {
                ++c.collapsed;
                continue;
            }
            int matches = 0;
            for (int b = 0; b < int(pot.size()); ++b)
                for (int f = 0; f < 4; ++f) {
                    if (a == b && e == f) continue;
                    const auto pb = edge_points(pot[b], f);
                    const bool same = pa == pb;
                    const bool rev = pa[0] == pb[3] && pa[1] == pb[2] && pa[2] == pb[1] && pa[3] == pb[0];
                    if (!same && !rev) continue;
                    ++matches;
                    if (a < b) c.shared.push_back({a, e, b, f, !same});
                }
            if (matches == 0) ++c.free;
        }
    return c;
}

} // namespace

TEST_CASE("teapot: the data set", "[bezier][teapot]")
{
    REQUIRE(rayproof::teapot_patch_count == 32);
    REQUIRE(rayproof::teapot_vertex_count == 306);
    std::set<int> used;
    for (std::size_t p = 0; p < 32; ++p)
        for (std::size_t k = 0; k < 16; ++k) {
            REQUIRE(rayproof::teapot_index(p, k) < 306);
            used.insert(rayproof::teapot_index(p, k));
        }
    std::vector<int> unused;
    for (int i = 0; i < 306; ++i)
        if (!used.count(i)) unused.push_back(i);
    CHECK(unused == std::vector<int>{204, 205, 215, 222}); // as published
    CHECK(rayproof::teapot_vertex(203) == Vec3<double>(0, 0, 3.15)); // lid apex
    CHECK(rayproof::teapot_vertex(269) == Vec3<double>(0, 0, 0));    // bottom centre

    const auto pot = rayproof::make_teapot<double>();
    REQUIRE(pot.size() == 32);
    Vec3<double> lo(1e9), hi(-1e9);
    for (const auto& p : pot) {
        const rayproof::Box<double> b = rayproof::bounding_box(p);
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    CHECK(lo == Vec3<double>(-3, -2, 0));
    CHECK(hi == Vec3<double>(3.525, 2, 3.15));

    // Rim, upper and lower body, knob, lid: four copies rotated by -90° about z, (x, y) -> (y, -x);
    // the bottom is rotated the other way. Handle and spout halves mirror in y with v reversed.
    const auto rot = [](const Vec3<double>& q) { return Vec3<double>(q.y, -q.x, q.z); };
    const auto rot_back = [](const Vec3<double>& q) { return Vec3<double>(-q.y, q.x, q.z); };
    for (const int g : {0, 4, 8, 20, 24, 28})
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    const Vec3<double> q = pot[g + k].P[i][j], next = pot[g + (k + 1) % 4].P[i][j];
                    CHECK(next == (g == 28 ? rot_back(q) : rot(q)));
                }
    for (const int g : {12, 14, 16, 18})
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const Vec3<double> q = pot[g].P[i][3 - j];
                CHECK(pot[g + 1].P[i][j] == Vec3<double>(q.x, -q.y, q.z));
            }

    // Boundaries: 52 shared by two patches with exactly equal control points (the 4 bottom-body
    // ones reversed), 16 free, 8 collapsed to a point (lid apex, bottom centre).
    const EdgeCensus c = census(pot);
    CHECK(c.shared.size() == 52);
    CHECK(std::count_if(c.shared.begin(), c.shared.end(), [](const SharedEdge& s) { return s.reversed; }) == 4);
    CHECK(c.free == 16);
    CHECK(c.collapsed == 8);
    CHECK(census(rayproof::make_teapot<float>()).shared.size() == 52); // rounding keeps the sharing

    // The surface's box (sampled): x up to 3.43408 at the spout tip, inside the control box.
    Vec3<double> slo(1e9), shi(-1e9);
    for (const auto& p : pot)
        for (int a = 0; a <= 100; ++a)
            for (int b = 0; b <= 100; ++b) {
                const Vec3<double> s = evaluate(p, a / 100.0, b / 100.0);
                slo = glm::min(slo, s);
                shi = glm::max(shi, s);
            }
    CHECK(slo.x == Approx(-3).margin(1e-12));
    CHECK(slo.y == Approx(-2).margin(1e-12));
    CHECK(slo.z == Approx(0).margin(1e-12));
    CHECK(shi.x >= 3.4340);
    CHECK(shi.x <= 3.43408);
    CHECK(shi.y == Approx(2).margin(1e-12));
    CHECK(shi.z == Approx(3.15).margin(1e-12));
}

TEMPLATE_TEST_CASE("teapot: orientation of the published data and of the outward variant", "[bezier][teapot]",
                   float, double)
{
    using T = TestType;
    const auto pot = rayproof::make_teapot<T>();
    const auto out = rayproof::make_teapot<T>(rayproof::TeapotOrientation::outward);
    const Vec3<T> fb(0, 0, 1);
    const auto n_at = [&](int k, double u, double v) { return widen<double>(rayproof::normal(pot[k], T(u), T(v), fb)); };
    for (int k = 0; k < 32; ++k) {
        CAPTURE(k);
        // As published, S_u × S_v points into the teapot.
        const Vec3<double> p = widen<double>(evaluate(pot[k], T(0.5), T(0.5)));
        if (k < 4) CHECK(n_at(k, 0.5, 0.5).z < 0);                 // rim: under the lip's arch
        else if (k < 12) CHECK(glm::dot(n_at(k, 0.5, 0.5), Vec3<double>(p.x, p.y, 0)) < 0); // body
        else if (k < 20) { // handle, spout: toward the tube's centre between the two seams
            const Vec3<double> c = (widen<double>(evaluate(pot[k], T(0.5), T(0))) + widen<double>(evaluate(pot[k], T(0.5), T(1)))) / 2.0;
            CHECK(glm::dot(n_at(k, 0.5, 0.5), p - c) < 0);
        } else if (k < 24) CHECK(n_at(k, 0.1, 0.5).z < 0); // knob top
        else if (k < 28) CHECK(n_at(k, 0.5, 0.5).z < 0);   // lid
        else CHECK(n_at(k, 0.5, 0.5).z > 0);               // bottom
        // The outward variant is the same surface with u and v swapped, normal reversed.
        for (const double u : {0.1, 0.5, 0.8}) {
            const double v = 1 - u / 2;
            const Vec3<double> a = widen<double>(evaluate(pot[k], T(u), T(v))), b = widen<double>(evaluate(out[k], T(v), T(u)));
            CHECK(glm::length(a - b) <= 1e-5);
            CHECK(glm::dot(widen<double>(rayproof::normal(out[k], T(v), T(u), fb)), n_at(k, u, v)) <= -0.99999);
        }
    }
}

TEMPLATE_TEST_CASE("teapot: rays from many directions hit on their patch within the tolerance", "[bezier][teapot]",
                   float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 501);
    const TeapotScene<T> scene;
    const Vec3<double> centre(0.2, 0, 1.5);
    int hits[2] = {0, 0}, unresolved[2] = {0, 0}, disagree = 0, disagree_steep = 0;
    const int n_rays = 1500;
    for (int n = 0; n < n_rays; ++n) {
        // One draw per statement: argument evaluation order differs between compilers.
        const double dist = rng.uniform(6, 15);
        const Vec3<double> o = centre + dist * random_unit(rng);
        Vec3<double> target;
        target.x = rng.uniform(-3, 3.5);
        target.y = rng.uniform(-2, 2);
        target.z = rng.uniform(0, 3.15);
        const Ray<T> r{Vec3<T>(o), Vec3<T>(target) - Vec3<T>(o), T(0), std::numeric_limits<T>::infinity()};
        std::optional<Hit<T>> h[2];
        int mi = 0;
        for_each_bezier_method([&](auto m) {
            INFO(m.name << " " << describe(r));
            h[mi] = closest_hit(r, scene, m, &unresolved[mi]);
            if (h[mi]) {
                ++hits[mi];
                const Hit<T>& x = *h[mi];
                const auto& acc = scene.accels[x.primitive];
                CHECK(hit_residual(r, acc.patch, x) <= 4 * LD(rayproof::bezier_tolerance(r, acc)));
                CHECK((x.u >= 0 && x.u <= 1 && x.v >= 0 && x.v <= 1));
                CHECK(x.t > 0);
                CHECK(double(glm::dot(x.normal, x.normal)) == Approx(1).epsilon(1e-5));
                CHECK(rayproof::occluded(r, acc, m));
            }
            ++mi;
        });
        // The two methods agree, except where the closest root is nearly tangent (two roots close
        // together in one leaf: Newton keeps one) or a query was unresolved.
        const bool differ = h[0].has_value() != h[1].has_value() ||
                            (h[0] && std::fabs(double(h[0]->t - h[1]->t)) > 1e-3 * double(h[1]->t));
        if (differ) {
            ++disagree;
            const Hit<T>& ref = h[1] ? *h[1] : *h[0];
            const double c = std::fabs(glm::dot(glm::normalize(widen<double>(r.direction)), widen<double>(ref.normal)));
            if (c >= 0.2) ++disagree_steep;
        }
    }
    INFO("hits newton " << hits[0] << " clipping " << hits[1] << ", disagreements " << disagree << " (steep "
                        << disagree_steep << "), unresolved patch queries newton " << unresolved[0] << " clipping "
                        << unresolved[1]);
    CHECK(hits[0] > n_rays / 2);
    CHECK(disagree <= n_rays / 200);
    CHECK(disagree_steep <= n_rays / 1000);
}

TEMPLATE_TEST_CASE("teapot: no cracks: rays aimed at shared patch boundaries always hit", "[bezier][teapot]", float,
                   double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 502);
    const TeapotScene<T> scene;
    const EdgeCensus c = census(scene.patches);
    REQUIRE(c.shared.size() == 52);
    const Vec3<T> fb(0, 0, 1);
    const T u_T = rayproof::detail::unit_roundoff<T>();
    // Targets: points of every shared boundary (ends included: corners shared by 3-4 patches),
    // and the two collapsed points (lid apex, bottom centre), with the two patches' normals.
    struct Target {
        Vec3<T> point;
        Vec3<double> n0, n1;
    };
    std::vector<Target> targets;
    for (const SharedEdge& e : c.shared)
        for (int k = 0; k < 10; ++k) {
            const T s = k == 0 ? T(0) : k == 1 ? T(1) : T(rng.uniform());
            const auto [u, v] = edge_param<T>(e.edge, s);
            Target t;
            t.point = evaluate(scene.patches[e.patch], u, v);
            t.n0 = widen<double>(rayproof::normal(scene.patches[e.patch], u, v, fb));
            const auto [u2, v2] = edge_param<T>(e.other_edge, e.reversed ? T(1) - s : s);
            t.n1 = widen<double>(rayproof::normal(scene.patches[e.other], u2, v2, fb));
            targets.push_back(t);
        }
    targets.push_back({evaluate(scene.patches[20], T(0), T(0)), Vec3<double>(0, 0, -1), Vec3<double>(0, 0, -1)});
    targets.push_back({evaluate(scene.patches[28], T(0), T(0)), Vec3<double>(0, 0, 1), Vec3<double>(0, 0, 1)});
    // Per method: rays by incidence band (|cos| to the normals >= 0.1, [0.02, 0.1), below), and
    // how many of them passed the target (a crack lets the ray through to the far side or out).
    int rays[2][3] = {}, through[2][3] = {};
    for (const Target& tg : targets) {
        for (int k = 0; k < 10; ++k) {
            Vec3<double> w = random_unit(rng);
            if (k >= 6) { // oblique on purpose: a tangent direction tilted by a small angle
                const Vec3<double> tangent = glm::normalize(w - glm::dot(w, tg.n0) * tg.n0);
                const double side = rng.coin() ? 1.0 : -1.0;
                const double tilt = rng.uniform(0.01, 0.2);
                w = glm::normalize(tangent + side * tilt * tg.n0);
            }
            const double cosang = std::min(std::fabs(glm::dot(w, tg.n0)), std::fabs(glm::dot(w, tg.n1)));
            const int band = cosang >= 0.1 ? 0 : cosang >= 0.02 ? 1 : 2;
            const Vec3<T> o(widen<double>(tg.point) + rng.uniform(2, 10) * w);
            const Ray<T> r{o, tg.point - o, T(0), std::numeric_limits<T>::infinity()};
            // The target is at t = 1: the closest hit must be at or before it, up to 4·tol along
            // the ray over the incidence (tol of the largest patch scale, 3.525).
            const double om = std::max(std::max(std::fabs(double(o.x)), std::fabs(double(o.y))), std::fabs(double(o.z)));
            const double tol = rayproof::detail::bezier_tolerance_factor * double(u_T) * (3.525 + om);
            const double slack = 4 * tol / (glm::length(widen<double>(r.direction)) * std::max(cosang, 1e-3));
            int mi = 0;
            for_each_bezier_method([&](auto m) {
                INFO(m.name << " " << describe(r) << " cos " << cosang);
                const auto h = closest_hit(r, scene, m);
                const bool ok = h.has_value() && double(h->t) <= 1 + slack;
                ++rays[mi][band];
                if (!ok) ++through[mi][band];
                if (band == 0) CHECK(ok);            // crossing at an angle: never a crack
                if (band == 1 && mi == 1) CHECK(ok); // clipping: also oblique rays
                ++mi;
            });
        }
    }
    INFO("newton: steep " << rays[0][0] << " (through " << through[0][0] << "), oblique " << rays[0][1] << " ("
                          << through[0][1] << "), grazing " << rays[0][2] << " (" << through[0][2] << ")");
    INFO("clipping: steep " << rays[1][0] << " (through " << through[1][0] << "), oblique " << rays[1][1] << " ("
                            << through[1][1] << "), grazing " << rays[1][2] << " (" << through[1][2] << ")");
    CHECK(rays[0][0] > 3000);
    CHECK(rays[0][1] > 500);
    CHECK(through[0][1] * 50 <= rays[0][1]); // newton, oblique: at most 2%
}

TEMPLATE_TEST_CASE("teapot: the outward variant is hit at the same points", "[bezier][teapot]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 503);
    const TeapotScene<T> pub, out(rayproof::TeapotOrientation::outward);
    for (int n = 0; n < 200; ++n) {
        const Vec3<double> o = Vec3<double>(0, 0, 1.5) + 10.0 * random_unit(rng);
        Vec3<double> target;
        target.x = rng.uniform(-2, 2);
        target.y = rng.uniform(-1.5, 1.5);
        target.z = rng.uniform(0.3, 2.8);
        const Ray<T> r{Vec3<T>(o), Vec3<T>(target) - Vec3<T>(o), T(0), std::numeric_limits<T>::infinity()};
        const auto a = closest_hit(r, pub, rayproof::bezier_method::newton);
        const auto b = closest_hit(r, out, rayproof::bezier_method::newton);
        INFO(describe(r));
        REQUIRE(a.has_value() == b.has_value());
        if (!a) continue;
        CHECK(a->primitive == b->primitive);
        CHECK(std::fabs(double(a->t - b->t)) <= 1e-3 * double(a->t));
        if (a->primitive == b->primitive && std::fabs(double(a->t - b->t)) <= 1e-5 * double(a->t)) {
            CHECK(std::fabs(double(a->u - b->v)) <= 1e-3);
            CHECK(double(glm::dot(a->normal, b->normal)) <= -0.999);
        }
    }
}
