// lib/tests/test_triangle_watertight.cpp — the watertight method's contract: its inside test is the
// exact predicate on the sheared coordinates it computes, its t_error encloses the exact t of the
// original triangle's plane, and its per-ray prepared form (also used by the mesh traversal)
// returns exactly what the unprepared calls return.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <rayproof/detail/prepared_ray.hpp>
#include <rayproof/detail/triangle_watertight.hpp>
#include <rayproof/scene/icosphere.hpp>

#include "test_triangle_support.hpp"

using namespace rayproof_tri_test;
namespace tmethod = rayproof::triangle_method;

TEMPLATE_TEST_CASE("watertight: inside test is the exact predicate on the original inputs; t_error encloses t",
                   "[triangle][watertight]", float, double)
{
    // The classification (edge signs certain beyond the bound, else decided exactly) is that of
    // the exact triple products on the given coordinates: hits only where the line meets the
    // closed triangle; a miss where it does is the interval test on the computed t. The case
    // families include rays within 10^-12 of an edge and exactly through edges and vertices.
    using T = TestType;
    Rng rng(rayproof_test::test_seed(), 51);
    int finite_bounds = 0, hits = 0;
    double worst_rel = 0;
    for (int n = 0; n < 20000; ++n) {
        const auto [r, tri] = random_triangle_case<T>(rng);
        if (!valid_inputs(r, tri)) continue;
        INFO(describe(r, tri));
        const auto h = rayproof::intersect(r, tri, tmethod::watertight);
        const ExactTriangle x(r, tri);
        if (h) {
            ++hits;
            CHECK(x.line_hits);
            CHECK(x.encloses(double(h->t), double(h->t_error)));
            if (std::isfinite(double(h->t_error))) {
                ++finite_bounds;
                if (h->t != T(0)) worst_rel = std::max(worst_rel, double(h->t_error) / std::abs(double(h->t)));
            }
        } else if (x.line_hits && x.hit(r)) {
            // Must come from the interval test on the computed t: the exact t is then near an
            // interval end (or the triangle nearly edge-on, where t is ill-conditioned).
            const double t = x.t_approx();
            const double margin = 1e-3 * std::abs(t) + 1e-30;
            const bool well_inside = t - margin > double(r.t_min) && t + margin <= double(r.t_max);
            const double mag = std::abs(x.m.approx());
            const double scale = glm::length(widen<double>(r.direction)) *
                                 glm::length(glm::cross(widen<double>(tri.v1 - tri.v0), widen<double>(tri.v2 - tri.v0)));
            if (well_inside && mag > 1e-3 * scale) CHECK(false);
        }
    }
    CAPTURE(hits, finite_bounds, worst_rel);
    CHECK(finite_bounds > hits / 2);
}

TEMPLATE_TEST_CASE("watertight: the edge bound encloses the edge functions of the original inputs",
                   "[triangle][watertight]", float, double)
{
    // |e~_i - E_i| <= b for the fast path's e~ (and the wide path's), E_i = -w_i/|d_kz| exactly.
    using T = TestType;
    namespace d = rayproof::detail;
    using W = d::triangle_wide_t<T>;
    Rng rng(rayproof_test::test_seed(), 52);
    int near = 0;
    for (int n = 0; n < 20000; ++n) {
        const auto [r, tri] = random_triangle_case<T>(rng);
        if (!valid_inputs(r, tri)) continue;
        INFO(describe(r, tri));
        const auto s = d::make_watertight_shear(r.direction);
        const auto w = d::watertight_sheared_vertices(r.origin, tri, s);
        T e[3];
        d::watertight_edges(w, e);
        W ew[3];
        int sg[3];
        if (!d::watertight_exact_edges(w, ew, sg)) continue;
        const T b = d::watertight_edge_bound<T>(w, s);
        const W bw = d::watertight_edge_bound<W>(w, s);
        const ExactTriangle x(r, tri);
        const X dk = X(std::abs(double(r.direction[s.kz])));
        for (int i = 0; i < 3; ++i) {
            // |e - E| <= bound  <=>  |e·|d_kz| + w_i| <= bound·|d_kz|  (all exact in ExactFloat)
            if (std::isfinite(double(e[i])) && std::isfinite(double(b)))
                CHECK((xabs(X(double(e[i])) * dk + x.w[i]) - X(double(b)) * dk).sign() <= 0);
            if (std::isfinite(double(bw))) {
                const double ewd = double(ew[i]), bwd = double(bw); // W = long double: checked in double range
                if (std::isfinite(ewd) && std::isfinite(bwd) && W(ewd) == ew[i])
                    CHECK((xabs(X(ewd) * dk + x.w[i]) - X(bwd) * dk).sign() <= 0);
            }
            if (!(std::abs(e[i]) > b)) ++near;
        }
    }
    CAPTURE(near);
    CHECK(near > 0); // the near-edge families reach the exact fallback
}

TEMPLATE_TEST_CASE("watertight: the edge bound of small far triangles scales with extent times distance",
                   "[triangle][watertight]", float, double)
{
    // Triangles of extent h at distance r from the eye (h/r down to 2^-12, as a flake's small
    // icosphere triangles): the bound is about 48u·h·r (not 40u·r², which exceeds the edge
    // functions ~h² there), it still encloses the exact edge functions of the original inputs,
    // and the fast path decides the rays aimed inside (the centroid) without the fallback.
    using T = TestType;
    namespace d = rayproof::detail;
    Rng rng(rayproof_test::test_seed(), 53);
    int centroid_rays = 0, centroid_decided = 0;
    for (int n = 0; n < 4000; ++n) {
        const double r = std::ldexp(rng.uniform(1, 2), rng.integer(0, 10));
        const double h = r * std::ldexp(1.0, -rng.integer(4, 12));
        const Vec3<double> c = glm::normalize(rng.in_cube() + Vec3<double>(0, 0, 1e-3)) * r;
        const Triangle<T> tri{Vec3<T>(c + h * rng.in_cube()), Vec3<T>(c + h * rng.in_cube()), Vec3<T>(c + h * rng.in_cube())};
        const Vec3<double> v0(tri.v0), v1(tri.v1), v2(tri.v2);
        const bool to_centroid = rng.coin();
        Vec3<double> target = (v0 + v1 + v2) / 3.0;
        if (!to_centroid) target = v0 + rng.uniform() * (v1 - v0) + std::ldexp(h, -rng.integer(0, 40)) * rng.in_cube();
        const Ray<T> ray{Vec3<T>(0, 0, 0), Vec3<T>(target), T(0), std::numeric_limits<T>::infinity()};
        if (!valid_inputs(ray, tri)) continue;
        INFO(describe(ray, tri));
        const auto s = d::make_watertight_shear(ray.direction);
        const auto w = d::watertight_sheared_vertices(ray.origin, tri, s);
        T e[3];
        d::watertight_edges(w, e);
        const T b = d::watertight_edge_bound<T>(w, s);
        REQUIRE(std::isfinite(double(b)));
        CHECK(double(b) <= 64 * double(rayproof::detail::unit_roundoff<T>()) * (2 * h) * (2 * r)); // L <= ~2h, Z <= ~2r
        const ExactTriangle x(ray, tri);
        const X dk = X(std::abs(double(ray.direction[s.kz])));
        bool all = true;
        for (int i = 0; i < 3; ++i) {
            CHECK((xabs(X(double(e[i])) * dk + x.w[i]) - X(double(b)) * dk).sign() <= 0);
            all = all && std::abs(e[i]) > b;
        }
        // (a nearly edge-on triangle can leave the centroid within the bound: not counted)
        const Vec3<double> nrm = glm::cross(v1 - v0, v2 - v0);
        if (to_centroid && std::abs(glm::dot(glm::normalize(nrm), glm::normalize(target))) > 0.1) {
            ++centroid_rays;
            centroid_decided += all;
        }
    }
    CAPTURE(centroid_rays, centroid_decided);
    CHECK(centroid_decided >= centroid_rays - centroid_rays / 100);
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

// ---- the prepared form ------------------------------------------------------------------------

namespace {

static_assert(rayproof::detail::has_prepare_v<tmethod::Watertight, float> &&
                  rayproof::detail::has_prepare_v<tmethod::Watertight, double>,
              "watertight offers a per-ray form");
static_assert(!rayproof::detail::has_prepare_v<tmethod::MollerTrumbore, float> &&
                  !rayproof::detail::has_prepare_v<tmethod::Certified, double>,
              "methods without a per-ray form are called with the ray");

template <class T>
bool same_bits(T a, T b)
{
    return std::memcmp(&a, &b, sizeof(T)) == 0; // NaN payloads and the sign of zero included
}

template <class T>
bool same_hit(const std::optional<Hit<T>>& a, const std::optional<Hit<T>>& b)
{
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    return same_bits(a->t, b->t) && same_bits(a->t_error, b->t_error) && same_bits(a->u, b->u) &&
           same_bits(a->v, b->v) && same_bits(a->normal.x, b->normal.x) && same_bits(a->normal.y, b->normal.y) &&
           same_bits(a->normal.z, b->normal.z) && a->primitive == b->primitive;
}

template <class T>
std::string describe_hit(const std::optional<Hit<T>>& h)
{
    if (!h) return "miss";
    char buf[240];
    std::snprintf(buf, sizeof buf, "t=%a t_error=%a u=%a v=%a n=(%a, %a, %a) primitive=%u", double(h->t),
                  double(h->t_error), double(h->u), double(h->v), double(h->normal.x), double(h->normal.y),
                  double(h->normal.z), unsigned(h->primitive));
    return buf;
}

// The scalars of a ray–triangle case, for injecting NaN/Inf into one of them.
template <class T>
T* scalar_of(Ray<T>& r, Triangle<T>& tri, int k)
{
    Vec3<T>* const v[5] = {&r.origin, &r.direction, &tri.v0, &tri.v1, &tri.v2};
    if (k < 15) return &(*v[k / 3])[k % 3];
    return k == 15 ? &r.t_min : &r.t_max;
}

// Turns a random case into an adversarial one: ±0 and tied direction components (every
// permutation of the shear, the kz tie rule), degenerate triangles, edge-on rays, NaN/Inf in one
// scalar, zero direction, empty interval, power-of-two scalings toward over/underflow (the wide
// paths: float and double see the same exponents relative to their range).
template <class T>
void make_adversarial(Rng& rng, Ray<T>& r, Triangle<T>& tri)
{
    const T inf = std::numeric_limits<T>::infinity();
    const int max_exp = std::numeric_limits<T>::max_exponent;
    switch (rng.integer(0, 9)) {
    case 0: break; // unchanged
    case 1:        // one or two direction components ±0
        for (int i = 0; i < 3; ++i)
            if (rng.below(3) == 0) r.direction[i] = rng.coin() ? T(0) : -T(0);
        break;
    case 2: { // ties between |d| components, random signs
        const int a = rng.integer(0, 2), b = (a + rng.integer(1, 2)) % 3;
        r.direction[b] = rng.coin() ? r.direction[a] : -r.direction[a];
        if (rng.coin()) r.direction[3 - a - b] = rng.coin() ? r.direction[a] : -r.direction[a];
        break;
    }
    case 3: // degenerate: coincident or collinear vertices (collinear exactly only for small dyadics)
        if (rng.coin())
            tri.v2 = rng.coin() ? tri.v0 : tri.v1;
        else
            tri.v2 = tri.v0 + T(2) * (tri.v1 - tri.v0);
        break;
    case 4: // edge-on: the direction along an edge
        r.direction = rng.coin() ? tri.v1 - tri.v0 : tri.v2 - tri.v1;
        break;
    case 5: { // NaN or ±inf in one scalar
        const T bad[3] = {std::numeric_limits<T>::quiet_NaN(), inf, -inf};
        *scalar_of(r, tri, rng.integer(0, 16)) = bad[rng.integer(0, 2)];
        break;
    }
    case 6: r.direction = Vec3<T>(rng.coin() ? T(0) : -T(0), T(0), rng.coin() ? T(0) : -T(0)); break;
    case 7: // empty interval
        if (rng.coin())
            r.t_max = r.t_min;
        else
            std::swap(r.t_min, r.t_max);
        break;
    case 8: { // the scene scaled by 2^k (exact unless it over/underflows)
        const int k = rng.integer(-max_exp + 8, max_exp - 8);
        const auto scale = [k](Vec3<T>& v) {
            for (int i = 0; i < 3; ++i) v[i] = std::ldexp(v[i], k);
        };
        scale(r.origin);
        scale(tri.v0);
        scale(tri.v1);
        scale(tri.v2);
        break;
    }
    default: { // the direction scaled by 2^k (t scales by 2^-k)
        const int k = rng.integer(-max_exp / 2, max_exp / 2);
        for (int i = 0; i < 3; ++i) r.direction[i] = std::ldexp(r.direction[i], k);
        break;
    }
    }
}

// Checks one prepared ray against one triangle: intersect/occluded identical to the unprepared
// calls (and to the free entry points), occluded == intersect.has_value().
template <class T>
void check_prepared(const tmethod::Watertight::Prepared<T>& p, const Ray<T>& r, const Triangle<T>& tri)
{
    const std::optional<Hit<T>> plain = tmethod::Watertight::intersect(r, tri);
    const std::optional<Hit<T>> prepared = tmethod::Watertight::intersect(p, tri);
    INFO(describe(r, tri) << "\nplain:    " << describe_hit(plain) << "\nprepared: " << describe_hit(prepared));
    CHECK(same_hit(plain, prepared));
    CHECK(same_hit(plain, rayproof::intersect(r, tri, tmethod::watertight)));
    const bool occ = tmethod::Watertight::occluded(p, tri);
    CHECK(occ == tmethod::Watertight::occluded(r, tri));
    CHECK(occ == prepared.has_value());
}

} // namespace

TEMPLATE_TEST_CASE("watertight: the prepared form is bit-identical to the unprepared calls", "[triangle][watertight]",
                   float, double)
{
    using T = TestType;
    namespace d = rayproof::detail;
    Rng rng(rayproof_test::test_seed(), 52);
    CAPTURE(rayproof_test::test_seed());
    int hits = 0, perms[6] = {0, 0, 0, 0, 0, 0};
    for (int n = 0; n < 20000; ++n) {
        auto [r, tri] = random_triangle_case<T>(rng);
        make_adversarial(rng, r, tri);
        const tmethod::Watertight::Prepared<T> p = tmethod::Watertight::prepare(r);
        CHECK(p.valid == rayproof::is_valid(r));
        ++perms[p.shear.perm];
        // The compile-time permutation reads the same vertex values as the runtime-index form.
        {
            const Vec3<T> v[3] = {tri.v0, tri.v1, tri.v2};
            const d::WatertightVertices<T> a = d::make_watertight_vertices(p.ray.origin, v, p.shear);
            const d::WatertightVertices<T> b = d::watertight_sheared_vertices(p.ray.origin, tri, p.shear);
            bool same = true;
            for (int i = 0; i < 3; ++i)
                same = same && same_bits(a.ax[i], b.ax[i]) && same_bits(a.ay[i], b.ay[i]) &&
                       same_bits(a.az[i], b.az[i]) && same_bits(a.x[i], b.x[i]) && same_bits(a.y[i], b.y[i]);
            INFO(describe(r, tri));
            CHECK(same);
        }
        check_prepared(p, r, tri);
        const std::optional<Hit<T>> h = tmethod::Watertight::intersect(p, tri);
        if (h) ++hits;
        // One preparation serves many triangles: the same ray against other cases' triangles.
        for (int k = 0; k < 3; ++k) {
            auto other = random_triangle_case<T>(rng).second;
            if (k == 0) { // a neighbour sharing the edge v0 v1 (other side)
                other = Triangle<T>{tri.v1, tri.v0, tri.v0 + tri.v1 - tri.v2};
            }
            check_prepared(p, r, other);
        }
        // A traversal may lower ray.t_max (to a hit's t): still the unprepared answer for that ray.
        if (h && h->t > r.t_min) {
            tmethod::Watertight::Prepared<T> q = p;
            Ray<T> narrowed = r;
            q.ray.t_max = narrowed.t_max = rng.coin() ? h->t : std::nextafter(h->t, -std::numeric_limits<T>::infinity());
            if (narrowed.t_min < narrowed.t_max) check_prepared(q, narrowed, tri);
        }
    }
    CAPTURE(hits);
    CHECK(hits > 1000);
    for (int i = 0; i < 6; ++i) CHECK(perms[i] > 100); // every permutation exercised
}

TEMPLATE_TEST_CASE("watertight: mesh traversal through the prepared form equals a plain loop", "[mesh][watertight]",
                   float, double)
{
    using T = TestType;
    Rng rng(rayproof_test::test_seed(), 53);
    CAPTURE(rayproof_test::test_seed());
    TriangleMesh<T> mesh = rayproof::make_icosphere<T>(2, Vec3<T>(T(0.25), T(-0.5), T(0.125)), T(1.5));
    mesh.triangles.push_back({{0, 1, 1u << 30}}); // an out-of-range index: never hit
    const std::size_t nt = mesh.triangles.size();
    int rays_hit = 0, multi = 0;
    for (int n = 0; n < 600; ++n) {
        // From outside toward a random point, a vertex or an edge midpoint (rays through shared
        // edges and vertices), or from inside; random intervals, occasionally ±0 components.
        const Vec3<double> c(0.25, -0.5, 0.125);
        const int kind = rng.integer(0, 3);
        Vec3<double> target = c + rng.in_ball(1.5);
        if (kind == 1 || kind == 2) {
            const auto& f = mesh.triangles[rng.below(nt - 1)];
            const Vec3<double> a = widen<double>(mesh.vertices[f[0]]), b = widen<double>(mesh.vertices[f[1]]);
            target = kind == 1 ? a : (a + b) / 2.0;
        }
        const Vec3<double> o = kind == 3 ? c + rng.in_ball(0.5) : c + rng.uniform(2, 6) * rng.unit_vector();
        Ray<T> r{to_t<T>(o), to_t<T>(target - o), T(0), std::numeric_limits<T>::infinity()};
        if (rng.below(4) == 0) r.t_min = -std::numeric_limits<T>::infinity();
        if (rng.below(4) == 0) r.t_max = T(rng.uniform(0.5, 1.5));
        if (rng.below(8) == 0) r.direction[rng.integer(0, 2)] = rng.coin() ? T(0) : -T(0);
        INFO("origin=" << str(r.origin) << " dir=" << str(r.direction) << " t_min=" << double(r.t_min)
                       << " t_max=" << double(r.t_max));
        // The plain loop over intersect(ray, triangle) on the full interval.
        std::optional<Hit<T>> best;
        std::vector<std::pair<std::uint32_t, Hit<T>>> all;
        for (std::size_t i = 0; i < nt; ++i) {
            const auto tri = rayproof::mesh_triangle(mesh, i);
            if (!tri) continue;
            std::optional<Hit<T>> h = rayproof::intersect(r, *tri, tmethod::watertight);
            if (!h) continue;
            h->primitive = static_cast<std::uint32_t>(i);
            all.emplace_back(static_cast<std::uint32_t>(i), *h);
            if (!best || h->t < best->t) best = h;
        }
        const std::optional<Hit<T>> traversal = rayproof::intersect(r, mesh, tmethod::watertight);
        INFO("plain: " << describe_hit(best) << "\ntraversal: " << describe_hit(traversal));
        CHECK(same_hit(best, traversal));
        CHECK(rayproof::occluded(r, mesh, tmethod::watertight) == best.has_value());
        std::vector<std::pair<std::uint32_t, Hit<T>>> each;
        const std::size_t count = rayproof::for_each_hit(r, mesh, tmethod::watertight,
                                                         [&](std::uint32_t i, const Hit<T>& h) { each.emplace_back(i, h); });
        CHECK(count == all.size());
        REQUIRE(each.size() == all.size());
        for (std::size_t k = 0; k < all.size(); ++k) {
            CHECK(each[k].first == all[k].first);
            CHECK(same_hit(std::optional<Hit<T>>(each[k].second), std::optional<Hit<T>>(all[k].second)));
        }
        if (best) ++rays_hit;
        if (all.size() > 1) ++multi;
    }
    CAPTURE(rays_hit, multi);
    CHECK(rays_hit > 200);
    CHECK(multi > 50);
}
