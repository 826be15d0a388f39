// fuzz/octree_fuzz.cpp — octree and bounding-sphere hierarchy traversal with fuzzed scenes and
// rays (NaN, Inf, ±0, denormal components included).
//
// Contracts checked on every input (octree/*.hpp, accel/sphere_tree.hpp, accel/query.hpp):
//   - every traversal terminates (a hang is reported by libFuzzer's timeout);
//   - invalid rays (is_valid false) offer nothing and visit no leaf;
//   - the exact octree leaf sequence is a list of distinct leaves (each once), each the leaf
//     locate() gives for the finest cell at its own box corner, with non-decreasing t_enter;
//   - closest hit via the octree (exact traversal) and via both sphere trees (generic build and,
//     for spheres decoded as a flake-like nest, the same) equals brute force over all spheres:
//     the same presence, and the same primitive or a tie within the two hits' t_error (or 4 ulps
//     when a hit carries no proof); occluded equals presence. The primitive test always uses the
//     original ray, so the check is of the structures alone (see test "accel query: a repeated
//     offer of the best primitive keeps its t" for why the lowered t_max is not used here);
//   - the Revelles traversal terminates and visits only leaves (no contract on the sequence).
// A broken contract prints the case and aborts.
//
// Input layout: byte 0: bits 0-1 the decoding (0 raw IEEE patterns, 1 structured m·2^e, 2-3
// small dyadics at a common scale: exact plane, edge and corner hits), bits 2-5 the sphere count
// - 1; byte 1: max_depth (mod 9), byte 2: max_items_per_leaf (mod 5); then the float case
// (spheres: centre, radius; ray: origin, direction, t_min, t_max), then the double case.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <rayproof/accel/query.hpp>
#include <rayproof/accel/sphere_tree.hpp>
#include <rayproof/octree/octree.hpp>
#include <rayproof/octree/traverse.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "fuzz_input.hpp"

namespace {

using namespace rayproof;
using fuzz::Reader;

struct Params {
    int mode;
    int count;
    unsigned depth, items;
};

template <class T>
T value(Reader& r, int mode, int scale)
{
    if (mode == 0) return r.raw<T>();
    if (mode == 1) return static_cast<T>(r.structured());
    return static_cast<T>(r.small(scale));
}

template <class T>
struct Case {
    std::vector<Sphere<T>> spheres;
    Ray<T> ray;
};

template <class T>
Case<T> decode(Reader& r, const Params& p)
{
    Case<T> c;
    const int scale = p.mode >= 2 ? r.scale<T>() : 0;
    for (int k = 0; k < p.count; ++k) {
        Sphere<T> s;
        for (int a = 0; a < 3; ++a) s.center[a] = value<T>(r, p.mode, scale);
        s.radius = std::abs(value<T>(r, p.mode, scale));
        c.spheres.push_back(s);
    }
    for (int a = 0; a < 3; ++a) c.ray.origin[a] = value<T>(r, p.mode, scale);
    for (int a = 0; a < 3; ++a) c.ray.direction[a] = value<T>(r, p.mode, scale - (p.mode >= 2 ? 2 : 0));
    const unsigned zeros = r.u8();
    if (zeros >= 128) // force ±0 components: axis-parallel rays
        for (int a = 0; a < 3; ++a)
            if (zeros & (1u << a)) c.ray.direction[a] = (zeros & (8u << a)) ? T(-0.0) : T(0);
    const unsigned tb = r.u8();
    if (tb < 128) {
        c.ray.t_min = T(0);
        c.ray.t_max = std::numeric_limits<T>::infinity();
    } else {
        c.ray.t_min = value<T>(r, p.mode, scale);
        c.ray.t_max = value<T>(r, p.mode, scale);
    }
    return c;
}

template <class T>
[[noreturn]] void fail(const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s): %s\n", std::is_same_v<T, float> ? "float" : "double", what);
    for (const auto& s : c.spheres)
        std::fprintf(stderr, "  sphere %a %a %a r %a\n", double(s.center.x), double(s.center.y), double(s.center.z),
                     double(s.radius));
    std::fprintf(stderr, "  origin %a %a %a dir %a %a %a t %a %a\n", double(c.ray.origin.x), double(c.ray.origin.y),
                 double(c.ray.origin.z), double(c.ray.direction.x), double(c.ray.direction.y),
                 double(c.ray.direction.z), double(c.ray.t_min), double(c.ray.t_max));
    std::abort();
}

template <class T>
std::vector<Box<T>> boxes_of(const std::vector<Sphere<T>>& spheres)
{
    std::vector<Box<T>> out;
    for (const auto& s : spheres) {
        Box<T> b; // empty for invalid spheres (never hit)
        if (is_valid(s))
            for (int a = 0; a < 3; ++a) {
                b.lo[a] = detail::next_down(s.center[a] - s.radius);
                b.hi[a] = detail::next_up(s.center[a] + s.radius);
            }
        out.push_back(b);
    }
    return out;
}

template <class T>
bool same_answer(const std::optional<Hit<T>>& a, const std::optional<Hit<T>>& b)
{
    if (a.has_value() != b.has_value()) return false;
    if (!a || a->primitive == b->primitive) return true;
    const T ulps = 4 * std::numeric_limits<T>::epsilon() * std::max(std::abs(a->t), std::abs(b->t));
    const T band = (fuzz::finite(a->t_error) && fuzz::finite(b->t_error)) ? a->t_error + b->t_error + ulps : ulps;
    return std::abs(a->t - b->t) <= band;
}

template <class T, class S>
std::optional<Hit<T>> via(const S& s, const Case<T>& c)
{
    return closest_hit(s, c.ray, [&](std::uint32_t i, const Ray<T>&) -> std::optional<Hit<T>> {
        return intersect(c.ray, c.spheres[i]);
    });
}

template <class T>
void check(const Case<T>& c, const Params& p)
{
    // Brute force.
    std::optional<Hit<T>> best;
    for (std::uint32_t i = 0; i < c.spheres.size(); ++i) {
        auto h = intersect(c.ray, c.spheres[i]);
        if (h && (!best || h->t < best->t)) {
            best = h;
            best->primitive = i;
        }
    }
    const Octree<T> o = build_octree(boxes_of(c.spheres), OctreeBuildOptions{p.depth, p.items});
    // Leaf sequence invariants.
    std::vector<std::uint32_t> seen;
    T last = -std::numeric_limits<T>::infinity();
    for_each_leaf(o, c.ray, [&](const OctreeLeafVisit<T>& v) {
        if (!is_valid(c.ray)) fail("a leaf visited for an invalid ray", c);
        if (!o.nodes[v.node].leaf()) fail("a visit of a non-leaf", c);
        for (std::uint32_t s : seen)
            if (s == v.node) fail("a leaf visited twice", c);
        seen.push_back(v.node);
        if (v.t_enter < last) fail("t_enter decreasing", c);
        last = v.t_enter;
        const T cell = std::ldexp(side(o), -int(o.max_depth));
        std::array<std::uint32_t, 3> idx{};
        for (int a = 0; a < 3; ++a) idx[a] = static_cast<std::uint32_t>((v.box.lo[a] - o.root.lo[a]) / cell);
        if (locate(o, idx) != v.node) fail("locate disagrees with the visited leaf", c);
        return false;
    });
    for_each_leaf(o, c.ray, octree_traversal::revelles, [&](const OctreeLeafVisit<T>& v) {
        if (!o.nodes[v.node].leaf()) fail("revelles: a visit of a non-leaf", c);
        return false;
    });
    if (!same_answer(via(o, c), best)) fail("octree closest hit differs from brute force", c);
    if (occluded(c.ray, accelerated(o, c.spheres)) != best.has_value()) fail("octree occluded differs", c);
    const SphereTree<T> t = build_sphere_tree(c.spheres);
    if (!same_answer(via(t, c), best)) fail("sphere tree closest hit differs from brute force", c);
    if (occluded(c.ray, accelerated(t, c.spheres)) != best.has_value()) fail("sphere tree occluded differs", c);
    // Invalid rays offer nothing.
    if (!is_valid(c.ray)) {
        int offered = 0;
        Ray<T> q = c.ray;
        traverse(o, q, [&](std::uint32_t, Ray<T>&) { return ++offered, false; }, NoVisitor{});
        traverse(t, q, [&](std::uint32_t, Ray<T>&) { return ++offered, false; }, NoVisitor{});
        if (offered != 0) fail("an invalid ray was offered primitives", c);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Reader r(data, size);
    const unsigned b0 = r.u8();
    Params p;
    p.mode = int(b0 & 3u);
    p.count = 1 + int((b0 >> 2) & 15u);
    p.depth = r.u8() % 9;
    p.items = r.u8() % 5;
    check(decode<float>(r, p), p);
    check(decode<double>(r, p), p);
    return 0;
}
