// lib/tests/test_octree.cpp — the octree (octree/*.hpp): the root cube rule, build and locate,
// the exact leaf sequence against two independent brute-force references (per leaf, and per
// finest cell mapped by locate), for random, axis-parallel (±0), lattice (through edges and
// corners), on-plane and denormal rays; closest hit via the octree equals brute force; invalid
// rays and NaN/Inf termination; the Revelles float traversal terminates and is measured.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/accel/query.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/octree/octree.hpp>
#include <rayproof/octree/traverse.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "test_support.hpp"

using namespace rayproof_test;
using rayproof::Box;
using rayproof::Octree;
using rayproof::detail::ExactFloat;

namespace {

// ---- an independent exact reference -------------------------------------------------------
// A parameter t = num / den (den != 0) or ±infinity.
struct Q {
    ExactFloat num;
    double den = 1;
    int inf = 0;
};

int cmpq(const Q& a, const Q& b)
{
    if (a.inf != 0 || b.inf != 0) return a.inf == b.inf ? 0 : (a.inf < b.inf ? -1 : 1);
    const int s = ((a.den < 0) != (b.den < 0)) ? -1 : 1;
    return (a.num * ExactFloat(b.den) - b.num * ExactFloat(a.den)).sign() * s;
}

template <class T>
Q plane_t(const Ray<T>& r, int a, T p)
{
    return Q{ExactFloat(double(p)) - ExactFloat(double(r.origin[a])), double(r.direction[a]), 0};
}

template <class T>
Q value_t(T v)
{
    return Q{ExactFloat(double(v)), 1.0, 0};
}

// The segment's [t0, t1] in the closed root cube; false if it misses.
template <class T>
bool root_interval(const Octree<T>& o, const Ray<T>& r, Q& t0, Q& t1)
{
    if (!rayproof::is_valid(r)) return false;
    const T big = std::numeric_limits<T>::max();
    t0 = value_t(std::max(r.t_min, -big));
    t1 = value_t(std::min(r.t_max, big));
    for (int a = 0; a < 3; ++a) {
        const T d = r.direction[a];
        if (d == T(0)) {
            if (r.origin[a] < o.root.lo[a] || r.origin[a] > o.root.hi[a]) return false;
            continue;
        }
        const Q n = plane_t(r, a, d > 0 ? o.root.lo[a] : o.root.hi[a]);
        const Q f = plane_t(r, a, d > 0 ? o.root.hi[a] : o.root.lo[a]);
        if (cmpq(n, t0) > 0) t0 = n;
        if (cmpq(f, t1) < 0) t1 = f;
    }
    return cmpq(t0, t1) <= 0;
}

// Whether the right-limit cell c(t) lies in the box [lo, hi] (a leaf or finest cell of the
// root) for some t in [t0, t1) — or at t0 when t0 == t1 — and the start of that interval.
template <class T>
bool cell_interval(const Octree<T>& o, const Ray<T>& r, const Vec3<T>& lo, const Vec3<T>& hi, const Q& t0,
                   const Q& t1, Q& start)
{
    Q s{ExactFloat(), 1, -1}, e{ExactFloat(), 1, 1};
    for (int a = 0; a < 3; ++a) {
        const T d = r.direction[a], x = r.origin[a];
        if (d == T(0)) {
            const bool in = lo[a] <= x && (x < hi[a] || (x == hi[a] && hi[a] == o.root.hi[a]));
            if (!in) return false;
            continue;
        }
        // d > 0: [t(lo), t(hi)); d < 0: [t(hi), t(lo)); the root's faces are unbounded.
        const bool pos = d > 0;
        const T first = pos ? lo[a] : hi[a], last = pos ? hi[a] : lo[a];
        const bool first_open = first == (pos ? o.root.lo[a] : o.root.hi[a]);
        const bool last_open = last == (pos ? o.root.hi[a] : o.root.lo[a]);
        if (!first_open) {
            const Q q = plane_t(r, a, first);
            if (cmpq(q, s) > 0) s = q;
        }
        if (!last_open) {
            const Q q = plane_t(r, a, last);
            if (cmpq(q, e) < 0) e = q;
        }
    }
    if (cmpq(t0, t1) == 0) { // single point
        start = t0;
        return cmpq(s, t0) <= 0 && cmpq(t0, e) < 0;
    }
    if (cmpq(s, t0) < 0) s = t0;
    if (cmpq(t1, e) < 0) e = t1;
    start = s;
    return cmpq(s, e) < 0;
}

template <class T>
Box<T> node_box(const Octree<T>& o, const Vec3<T>& lo, int depth)
{
    return Box<T>{lo, lo + std::ldexp(rayproof::side(o), -depth)};
}

template <class T>
void collect_leaves(const Octree<T>& o, std::uint32_t node, const Vec3<T>& lo, int depth,
                    std::vector<std::pair<std::uint32_t, Box<T>>>& out)
{
    if (o.nodes[node].leaf()) {
        out.push_back({node, node_box(o, lo, depth)});
        return;
    }
    const T half = std::ldexp(rayproof::side(o), -(depth + 1));
    for (unsigned c = 0; c < 8; ++c) {
        Vec3<T> l = lo;
        if (c & 4) l.x += half;
        if (c & 2) l.y += half;
        if (c & 1) l.z += half;
        collect_leaves(o, o.nodes[node].first + c, l, depth + 1, out);
    }
}

// Reference 1: every leaf whose right-limit interval is non-empty, ordered by its start.
template <class T>
std::vector<std::uint32_t> reference_by_leaf(const Octree<T>& o, const Ray<T>& r)
{
    Q t0, t1;
    if (!root_interval(o, r, t0, t1)) return {};
    std::vector<std::pair<std::uint32_t, Box<T>>> leaves;
    collect_leaves(o, 0, o.root.lo, 0, leaves);
    std::vector<std::pair<Q, std::uint32_t>> hit;
    for (const auto& l : leaves) {
        Q s;
        if (cell_interval(o, r, l.second.lo, l.second.hi, t0, t1, s)) hit.push_back({s, l.first});
    }
    std::sort(hit.begin(), hit.end(), [](const auto& a, const auto& b) { return cmpq(a.first, b.first) < 0; });
    std::vector<std::uint32_t> out;
    for (const auto& h : hit) out.push_back(h.second);
    return out;
}

// Reference 2 (small depths): the finest-cell sequence mapped by locate, duplicates merged.
template <class T>
std::vector<std::uint32_t> reference_by_cell(const Octree<T>& o, const Ray<T>& r)
{
    Q t0, t1;
    if (!root_interval(o, r, t0, t1)) return {};
    const std::uint32_t n = 1u << o.max_depth;
    const T cell = std::ldexp(rayproof::side(o), -int(o.max_depth));
    std::vector<std::pair<Q, std::array<std::uint32_t, 3>>> hit;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < n; ++j)
            for (std::uint32_t k = 0; k < n; ++k) {
                const Vec3<T> lo = o.root.lo + Vec3<T>(T(i), T(j), T(k)) * cell;
                Q s;
                if (cell_interval(o, r, lo, lo + cell, t0, t1, s)) hit.push_back({s, {i, j, k}});
            }
    std::sort(hit.begin(), hit.end(), [](const auto& a, const auto& b) { return cmpq(a.first, b.first) < 0; });
    std::vector<std::uint32_t> out;
    for (const auto& h : hit) {
        const std::uint32_t leaf = rayproof::locate(o, h.second);
        if (out.empty() || out.back() != leaf) out.push_back(leaf);
    }
    return out;
}

template <class T, class Method = rayproof::octree_traversal::Exact>
std::vector<std::uint32_t> traversed(const Octree<T>& o, const Ray<T>& r, Method m = {})
{
    std::vector<std::uint32_t> out;
    rayproof::for_each_leaf(o, r, m, [&](const rayproof::OctreeLeafVisit<T>& v) {
        out.push_back(v.node);
        return false;
    });
    return out;
}

template <class T>
std::vector<Box<T>> random_boxes(Rng& rng, int n, double extent)
{
    std::vector<Box<T>> boxes;
    for (int k = 0; k < n; ++k) {
        const Vec3<double> c = rng.in_cube() * extent;
        const Vec3<double> h = rayproof::abs(rng.in_cube()) * (extent * 0.15);
        boxes.push_back(Box<T>{Vec3<T>(c - h), Vec3<T>(c + h)});
    }
    return boxes;
}

// Rays of every kind the convention distinguishes, from the octree's lattice.
template <class T>
Ray<T> lattice_ray(const Octree<T>& o, Rng& rng)
{
    const T cell = std::ldexp(rayproof::side(o), -int(o.max_depth));
    const int n = 1 << o.max_depth;
    Vec3<T> origin, dir;
    for (int a = 0; a < 3; ++a) {
        // lattice coordinates, some outside the cube, some at half cells
        const int k = rng.integer(-2, n + 2);
        origin[a] = o.root.lo[a] + T(k) * cell + (rng.below(4) == 0 ? cell / 2 : T(0));
        const int d = rng.integer(-3, 3);
        dir[a] = d == 0 ? (rng.coin() ? T(0) : T(-0.0)) : T(d) * cell;
    }
    if (dir == Vec3<T>(0)) dir.x = cell;
    Ray<T> r = ray(origin, dir);
    const int sel = static_cast<int>(rng.below(6));
    if (sel == 1) r.t_min = T(rng.integer(0, 3)); // starting on a lattice point
    if (sel == 2) r.t_max = T(rng.integer(1, 4)); // ending on one
    if (sel == 3) r.t_min = -std::numeric_limits<T>::infinity();
    if (sel == 4) {
        r.t_min = T(rng.integer(-4, 4));
        r.t_max = r.t_min + T(rng.integer(1, 3)) / T(2);
    }
    return r;
}

template <class T>
Ray<T> random_ray(Rng& rng, double extent)
{
    const Vec3<double> o = rng.in_cube() * (extent * 1.5);
    Vec3<T> d(rng.unit_vector());
    const unsigned z = static_cast<unsigned>(rng.below(16));
    if (z < 6) d[z % 3] = (z < 3) ? T(0) : T(-0.0); // axis-parallel to a plane
    if (z == 6) d = Vec3<T>(T(0), T(-0.0), T(1));   // axis-parallel to an axis
    return ray(Vec3<T>(o), d);
}

template <class T>
void check_sequence(const Octree<T>& o, const Ray<T>& r, bool with_cells)
{
    const auto got = traversed(o, r);
    const auto ref = reference_by_leaf(o, r);
    INFO("origin " << r.origin.x << " " << r.origin.y << " " << r.origin.z << " dir " << r.direction.x << " "
                   << r.direction.y << " " << r.direction.z << " t " << r.t_min << " " << r.t_max);
    REQUIRE(got == ref);
    if (with_cells) REQUIRE(reference_by_cell(o, r) == ref);
}

} // namespace

TEMPLATE_TEST_CASE("octree: the root cube has exact split planes", "[octree]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 1);
    for (double extent : {1.0, 1e-3, 1e5}) {
        const auto boxes = random_boxes<T>(rng, 50, extent);
        for (unsigned depth : {0u, 3u, 8u, 20u}) {
            const Octree<T> o = rayproof::build_octree(boxes, {depth, 4});
            const T s = rayproof::side(o);
            int e = 0;
            CHECK(std::frexp(s, &e) == T(0.5)); // a power of two
            for (int a = 0; a < 3; ++a) {
                CHECK(o.root.hi[a] - o.root.lo[a] == s);
                const int dd = depth > 0 ? int(depth) : 1;
                const T q = o.root.lo[a] / std::ldexp(s, -dd);
                CHECK(q == std::floor(q));
                CHECK(std::abs(q) + std::ldexp(T(1), dd) <= std::ldexp(T(1), std::numeric_limits<T>::digits));
                for (const auto& b : boxes) CHECK((o.root.lo[a] <= b.lo[a] && b.hi[a] <= o.root.hi[a]));
            }
        }
    }
    // Off-centre scene: the cube grows until the corner is exact.
    const std::vector<Box<T>> far = {Box<T>{v3<T>(1000, 1000, 1000), v3<T>(1000.5, 1000.25, 1001)}};
    const Octree<T> o = rayproof::build_octree(far, {20, 1});
    CHECK(o.root.lo.x <= T(1000));
    CHECK(o.root.hi.z >= T(1001));
    CHECK(o.unbounded.empty());
}

TEMPLATE_TEST_CASE("octree: build stores each box in every overlapping leaf, locate finds leaves", "[octree]",
                   float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 2);
    const auto boxes = random_boxes<T>(rng, 80, 1.0);
    const Octree<T> o = rayproof::build_octree(boxes, {4, 3});
    std::vector<std::pair<std::uint32_t, Box<T>>> leaves;
    collect_leaves(o, 0, o.root.lo, 0, leaves);
    CHECK(leaves.size() > 8);
    for (const auto& l : leaves) {
        const auto& n = o.nodes[l.first];
        std::vector<std::uint32_t> in(o.items.begin() + n.first, o.items.begin() + n.first + n.count);
        for (std::uint32_t i = 0; i < boxes.size(); ++i) {
            const Box<T>& b = boxes[i];
            const bool overlap = b.lo.x <= l.second.hi.x && b.hi.x >= l.second.lo.x && b.lo.y <= l.second.hi.y &&
                                 b.hi.y >= l.second.lo.y && b.lo.z <= l.second.hi.z && b.hi.z >= l.second.lo.z;
            CHECK(overlap == (std::find(in.begin(), in.end(), i) != in.end()));
        }
        // locate: the leaf's corner cell maps to the leaf
        const T cell = std::ldexp(rayproof::side(o), -int(o.max_depth));
        std::array<std::uint32_t, 3> idx{};
        for (int a = 0; a < 3; ++a) idx[a] = static_cast<std::uint32_t>((l.second.lo[a] - o.root.lo[a]) / cell);
        CHECK(rayproof::locate(o, idx) == l.first);
    }
    CHECK(rayproof::memory_bytes(o) >= o.nodes.size() * sizeof(rayproof::OctreeNode));
}

TEMPLATE_TEST_CASE("octree: exact leaf sequence equals the brute-force references", "[octree]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 3);
    const auto boxes = random_boxes<T>(rng, 60, 1.0);
    const Octree<T> shallow = rayproof::build_octree(boxes, {3, 2});
    const Octree<T> deep = rayproof::build_octree(boxes, {6, 3});
    for (int k = 0; k < 300; ++k) {
        check_sequence(shallow, random_ray<T>(rng, 1.0), true);
        check_sequence(shallow, lattice_ray(shallow, rng), true);
        check_sequence(deep, random_ray<T>(rng, 1.0), false);
        check_sequence(deep, lattice_ray(deep, rng), false);
    }
}

TEMPLATE_TEST_CASE("octree: sequences through corners, edges, faces and single points", "[octree]", float, double)
{
    using T = TestType;
    // A full octree of depth 2 over [0, 4]^3 (one box per finest cell forces every split).
    std::vector<Box<T>> boxes;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) boxes.push_back(Box<T>{v3<T>(i + 0.25, j + 0.25, k + 0.25), v3<T>(i + 0.75, j + 0.75, k + 0.75)});
    const Octree<T> o = rayproof::build_octree(boxes, {2, 0});
    REQUIRE(o.root.lo == v3<T>(0, 0, 0));
    REQUIRE(o.root.hi == v3<T>(4, 4, 4));
    auto cells = [&](const Ray<T>& r) {
        std::vector<std::array<std::uint32_t, 3>> out;
        rayproof::for_each_leaf(o, r, [&](const rayproof::OctreeLeafVisit<T>& v) {
            std::array<std::uint32_t, 3> c{};
            for (int a = 0; a < 3; ++a) c[a] = static_cast<std::uint32_t>(v.box.lo[a]);
            CHECK(rayproof::locate(o, c) == v.node);
            CHECK(v.depth == 2);
            out.push_back(c);
            return false;
        });
        return out;
    };
    using C = std::vector<std::array<std::uint32_t, 3>>;
    // The main diagonal moves diagonally: corner cells only.
    CHECK(cells(ray(v3<T>(-1, -1, -1), v3<T>(1, 1, 1))) == C{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}});
    // The reverse diagonal: right limits from the other side.
    CHECK(cells(ray(v3<T>(5, 5, 5), v3<T>(-1, -1, -1))) == C{{3, 3, 3}, {2, 2, 2}, {1, 1, 1}, {0, 0, 0}});
    // In the plane y = 2 with d_y = +0 or -0: the upper cell (k), either sign of zero.
    for (T zero : {T(0), T(-0.0)}) {
        CHECK(cells(ray(v3<T>(-1, 2, 0.5), Vec3<T>(T(1), zero, T(0)))) == C{{0, 2, 0}, {1, 2, 0}, {2, 2, 0}, {3, 2, 0}});
        // On the root's hi face y = 4: the last (closed) cell.
        CHECK(cells(ray(v3<T>(0.5, 4, -1), Vec3<T>(zero, zero, T(1)))) == C{{0, 3, 0}, {0, 3, 1}, {0, 3, 2}, {0, 3, 3}});
    }
    // Touching the cube at one corner only: the single right-limit cell, clamped into range.
    CHECK(cells(ray(v3<T>(5, 5, 3), v3<T>(-1, -1, 1))) == C{{3, 3, 3}});
    CHECK(cells(ray(v3<T>(-1, 1, 1), v3<T>(1, -1, -1))) == C{{0, 0, 0}});
    // Missing by a hair, and a segment ending before the cube: nothing.
    CHECK(cells(ray(v3<T>(-1, 4, 0.5), Vec3<T>(T(1), rayproof::detail::next_up(T(0)), T(0)))).empty());
    CHECK(cells(ray(v3<T>(-2, 1, 1), v3<T>(1, 0, 0), T(0), T(1))).empty());
    // Ending exactly on the face: the touch point is the single cell.
    CHECK(cells(ray(v3<T>(-2, 1.5, 1.5), v3<T>(1, 0, 0), T(0), T(2))) == C{{0, 1, 1}});
    // Starting on an inner corner, t_min excluded: the right limit at t_min.
    CHECK(cells(ray(v3<T>(1, 1, 1), v3<T>(1, -1, 0.5), T(0), T(1))) == C{{1, 0, 1}});
    // Through an edge: the edge's own cells are skipped (diagonal in x, y).
    CHECK(cells(ray(v3<T>(0, 0, 0.5), v3<T>(1, 1, 0), T(0), T(2))) == C{{0, 0, 0}, {1, 1, 0}});
}

TEMPLATE_TEST_CASE("octree: closest hit via the octree equals brute force", "[octree]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 4);
    std::vector<Sphere<T>> spheres;
    std::vector<Box<T>> boxes;
    for (int k = 0; k < 150; ++k) {
        const Sphere<T> s = sphere(Vec3<T>(rng.in_cube()), T(rng.uniform(0.02, 0.2)));
        spheres.push_back(s);
        Box<T> b;
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = rayproof::detail::next_down(s.center[a] - s.radius);
            b.hi[a] = rayproof::detail::next_up(s.center[a] + s.radius);
        }
        boxes.push_back(b);
    }
    const Octree<T> o = rayproof::build_octree(boxes, {6, 4});
    const auto rev = rayproof::with_traversal(o, rayproof::octree_traversal::revelles);
    int revelles_differs = 0;
    for (int k = 0; k < 400; ++k) {
        Ray<T> r = random_ray<T>(rng, 1.0);
        if (k % 2) r.direction = Vec3<T>(widen<double>(spheres[rng.below(spheres.size())].center) - widen<double>(r.origin));
        std::optional<Hit<T>> best;
        for (std::uint32_t i = 0; i < spheres.size(); ++i) {
            const auto h = rayproof::intersect(r, spheres[i]);
            if (h && (!best || h->t < best->t)) {
                best = h;
                best->primitive = i;
            }
        }
        const auto got = rayproof::intersect(r, rayproof::accelerated(o, spheres));
        REQUIRE(got.has_value() == best.has_value());
        if (got) {
            CHECK(got->primitive == best->primitive);
            // Not bit-equal yet: closest_hit re-tests a repeated primitive with t_max = its own t,
            // and the certified sphere method's t depends on t_max (regression test "accel query:
            // a repeated offer of the best primitive keeps its t"); a few ulps apart.
            CHECK(std::abs(got->t - best->t) <= 4 * std::numeric_limits<T>::epsilon() * std::abs(best->t));
        }
        CHECK(rayproof::occluded(r, rayproof::accelerated(o, spheres)) == best.has_value());
        const auto g2 = rayproof::intersect(r, rayproof::accelerated(rev, spheres));
        revelles_differs += g2.has_value() != best.has_value() || (g2 && g2->primitive != best->primitive);
    }
    CHECK(revelles_differs <= 4); // measured, not a contract: random rays rarely meet planes
}

TEMPLATE_TEST_CASE("octree: invalid rays offer nothing, NaN/Inf/denormal rays terminate", "[octree]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 5);
    const auto boxes = random_boxes<T>(rng, 40, 1.0);
    std::vector<Box<T>> with_unbounded = boxes;
    with_unbounded.push_back(Box<T>{v3<T>(0, 0, 0), Vec3<T>(std::numeric_limits<T>::infinity(), T(1), T(1))});
    const Octree<T> o = rayproof::build_octree(with_unbounded, {5, 2});
    REQUIRE(o.unbounded.size() == 1);
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const T den = std::numeric_limits<T>::denorm_min();
    const Ray<T> invalid[] = {ray(v3<T>(nan, 0, 0), v3<T>(1, 0, 0)), ray(v3<T>(0, 0, 0), v3<T>(inf, 1, 0)),
                              ray(v3<T>(0, 0, 0), v3<T>(0, 0, 0)), ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0), T(1), T(1)),
                              ray(v3<T>(0, 0, 0), v3<T>(1, 0, 0), nan, T(1)), ray(v3<T>(0, inf, 0), v3<T>(1, 0, 0))};
    for (Ray<T> r : invalid) {
        int offered = 0;
        rayproof::traverse(o, r, [&](std::uint32_t, Ray<T>&) { return ++offered, false; }, rayproof::NoVisitor{});
        CHECK(offered == 0);
        CHECK(traversed(o, r).empty());
        CHECK(traversed(o, r, rayproof::octree_traversal::revelles).empty());
    }
    // Denormal and extreme components: exact sequence equals the reference; Revelles terminates.
    const Ray<T> extreme[] = {ray(v3<T>(-2, 0.1, 0.2), Vec3<T>(T(1), den, -den)),
                              ray(v3<T>(0.1, 0.2, 0.3), Vec3<T>(den, den, den)),
                              ray(v3<T>(0.1, 0.2, 0.3), Vec3<T>(std::numeric_limits<T>::max(), T(1), den)),
                              ray(v3<T>(-3, -3, -3), v3<T>(1, 1, 1), -inf, inf),
                              ray(v3<T>(0.5, 0.5, 0.5), Vec3<T>(T(-0.0), den, T(0)))};
    for (const Ray<T>& r : extreme) {
        check_sequence(o, r, false);
        (void)traversed(o, r, rayproof::octree_traversal::revelles);
        int offered_unbounded = 0;
        Ray<T> q = r;
        rayproof::traverse(o, q, [&](std::uint32_t i, Ray<T>&) { return offered_unbounded += i == boxes.size(), false; },
                           rayproof::NoVisitor{});
        CHECK(offered_unbounded == 1);
    }
    // An empty octree (no boxes) visits its single empty leaf or nothing, and offers nothing.
    const Octree<T> empty = rayproof::build_octree(std::vector<Box<T>>{});
    int offered = 0;
    Ray<T> r = ray(v3<T>(-1, -1, -1), v3<T>(1, 1, 1));
    rayproof::traverse(empty, r, [&](std::uint32_t, Ray<T>&) { return ++offered, false; }, rayproof::NoVisitor{});
    CHECK(offered == 0);
}

TEMPLATE_TEST_CASE("octree: Revelles float traversal on lattice rays (measured)", "[octree]", float, double)
{
    using T = TestType;
    Rng rng(test_seed(), 6);
    const auto boxes = random_boxes<T>(rng, 60, 1.0);
    const Octree<T> o = rayproof::build_octree(boxes, {4, 2});
    int differ = 0, total = 0;
    for (int k = 0; k < 500; ++k) {
        const Ray<T> r = k % 2 ? lattice_ray(o, rng) : random_ray<T>(rng, 1.0);
        const auto exact = traversed(o, r);
        const auto rev = traversed(o, r, rayproof::octree_traversal::revelles);
        differ += rev != exact;
        ++total;
    }
    WARN("Revelles (" << (std::is_same_v<T, float> ? "float" : "double") << ") differs from the exact sequence on "
                      << differ << " of " << total << " rays");
    CHECK(differ < total);
}

// Regression (fuzz_octree): a scene spanning ±2^(emax) made the root side 2^(emax+1) = inf, so
// leaf boxes became NaN. The root cube must have a finite side; otherwise every box goes to
// Octree::unbounded and the closest hit stays the brute-force one.
TEMPLATE_TEST_CASE("octree: a scene spanning the whole range keeps a finite root side", "[octree]", float, double)
{
    using T = TestType;
    const T huge = std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 1); // 2^127 / 2^1023
    const std::vector<Box<T>> boxes = {Box<T>{Vec3<T>(-huge), Vec3<T>(-huge / 2)},
                                       Box<T>{Vec3<T>(huge / 2), Vec3<T>(huge)}, Box<T>{v3<T>(0, 0, 0), v3<T>(1, 1, 1)}};
    const Octree<T> o = rayproof::build_octree(boxes, {4, 1});
    const T s = rayproof::side(o);
    CHECK(std::abs(s) <= std::numeric_limits<T>::max());
    CHECK(o.unbounded.size() == 3);
    const Ray<T> r = ray(v3<T>(-2, 0.5, 0.5), v3<T>(1, 0, 0));
    rayproof::for_each_leaf(o, r, [&](const rayproof::OctreeLeafVisit<T>& v) {
        CHECK(v.box.lo.x == v.box.lo.x);
        CHECK(v.box.hi.x == v.box.hi.x);
        return false;
    });
    std::vector<std::uint32_t> offered;
    Ray<T> q = r;
    rayproof::traverse(o, q, [&](std::uint32_t i, Ray<T>&) { return offered.push_back(i), false; }, rayproof::NoVisitor{});
    std::sort(offered.begin(), offered.end());
    CHECK(offered == std::vector<std::uint32_t>{0, 1, 2});
}
