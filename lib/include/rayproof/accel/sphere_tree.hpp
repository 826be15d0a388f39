// rayproof/accel/sphere_tree.hpp — the bounding-sphere hierarchy: the lecture's first tool ("use
// bounding sphere to eliminate easy cases", applied recursively), after Rubin & Whitted, "A
// 3-Dimensional Representation for Fast Rendering of Complex Scenes" (SIGGRAPH 1980) and Kay &
// Kajiya, "Ray Tracing Complex Scenes" (SIGGRAPH 1986). The natural hierarchy of a sphereflake:
// every sub-flake is bounded by one ball.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rayproof/bounding_sphere.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/scene/sphereflake.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

/// One node: a ball containing every primitive sphere of its subtree (exactly: the radius is
/// rounded up), a range of child nodes and a range of primitives (into SphereTree::primitives).
/// A node may have both (a sphereflake node holds its own sphere and its nine sub-flakes).
/// bound.radius == +inf marks a subtree whose ball is not representable (always entered);
/// bound.radius == 0 a subtree without valid spheres (never entered).
template <class T>
struct SphereTreeNode {
    Sphere<T> bound;
    std::uint32_t first_child = 0;
    std::uint32_t child_count = 0;
    std::uint32_t first_primitive = 0;
    std::uint32_t primitive_count = 0;
};

/// The visitor's event: every node the traversal considers, with whether it was entered
/// (may_intersect was true).
template <class T>
struct SphereTreeVisit {
    std::uint32_t node;
    int depth;
    Sphere<T> bound;
    bool entered;
};

/// Fixed capacity of the traversal stack (entries). Every builder proves its tree fits (the
/// largest number of pending siblings along a root-to-leaf path, plus one) or throws.
inline constexpr std::size_t sphere_tree_stack_capacity = 128;

/// Primitives per leaf of the generic builder (a named choice, not tuned).
inline constexpr std::uint32_t sphere_tree_leaf_size = 4;

/// A bounding-sphere hierarchy over spheres; nodes[0] is the root (empty tree: no nodes).
template <class T>
struct SphereTree {
    std::vector<SphereTreeNode<T>> nodes;
    std::vector<std::uint32_t> primitives; // primitive indices, ranges per node
    std::size_t stack_bound = 0;           // proven traversal stack need (<= capacity)
    static constexpr bool may_repeat = false;
    using Visit = SphereTreeVisit<T>;
};

namespace detail {

// The smallest ball about `c` containing every valid sphere of the range: per sphere the double
// distance |c - s| carries at most 5 roundings (difference, square, two sums, sqrt), inflated by
// γ_8; an underflowing square loses at most η each, so sqrt(3η) is added; the sum with the radius
// is rounded up by next_up, the result rounded up to T. +inf when not finite.
template <class T, class Get>
double sphere_tree_radius_about(const Vec3<double>& c, std::size_t n, Get get)
{
    const double tiny = std::sqrt(3 * underflow_eta<double>());
    double r = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Sphere<T>& s = get(k);
        if (!is_valid(s)) continue;
        const double dist = glm::length(widen<double>(s.center) - c);
        const double need = next_up(dist * (1 + gamma<double>(8)) + tiny + double(s.radius));
        if (!(need <= std::numeric_limits<double>::max())) return std::numeric_limits<double>::infinity();
        r = std::max(r, need);
    }
    return r;
}

// A ball containing every valid sphere get(0..n-1): the better of the bounding-box centre and,
// when given, a preferred centre (a flake node's own centre). Radius 0: no valid sphere;
// +inf: not representable in T.
template <class T, class Get>
Sphere<T> sphere_tree_ball(std::size_t n, Get get, const Vec3<T>* preferred)
{
    constexpr T inf = std::numeric_limits<T>::infinity();
    Vec3<double> lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
        const Sphere<T>& s = get(k);
        if (!is_valid(s)) continue;
        any = true;
        lo = glm::min(lo, widen<double>(s.center) - double(s.radius));
        hi = glm::max(hi, widen<double>(s.center) + double(s.radius));
    }
    if (!any) return Sphere<T>{};
    Sphere<T> best{Vec3<T>(0), inf};
    auto consider = [&](const Vec3<T>& c) {
        if (!(is_finite(c.x) && is_finite(c.y) && is_finite(c.z))) return;
        const double r = sphere_tree_radius_about<T>(widen<double>(c), n, get);
        const T rt = round_bound_up<T>(r);
        if (rt < best.radius) best = Sphere<T>{c, rt};
    };
    const Vec3<double> mid = lo * 0.5 + hi * 0.5; // no overflow of lo + hi
    const double big = static_cast<double>(std::numeric_limits<T>::max());
    if (std::abs(mid.x) <= big && std::abs(mid.y) <= big && std::abs(mid.z) <= big) { // else UB to convert
        T cx = static_cast<T>(mid.x), cy = static_cast<T>(mid.y), cz = static_cast<T>(mid.z);
        RAYPROOF_FP_BARRIER(cx); // the centre is widened again below (see config.hpp)
        RAYPROOF_FP_BARRIER(cy);
        RAYPROOF_FP_BARRIER(cz);
        consider(Vec3<T>(cx, cy, cz));
    }
    if (preferred) consider(*preferred);
    return best; // radius +inf when no candidate was representable
}

// Stack need of a subtree (children pushed together, popped one at a time): the pending
// siblings along the worst root-to-leaf path, plus one.
template <class T>
std::size_t sphere_tree_stack_need(const SphereTree<T>& t)
{
    if (t.nodes.empty()) return 0;
    // Nodes are stored parents before children (both builders): one reverse sweep.
    std::vector<std::size_t> need(t.nodes.size(), 1);
    for (std::size_t i = t.nodes.size(); i-- > 0;) {
        const SphereTreeNode<T>& n = t.nodes[i];
        std::size_t m = 1;
        for (std::uint32_t k = 0; k < n.child_count; ++k)
            m = std::max(m, std::size_t(n.child_count - 1) + need[n.first_child + k]);
        need[i] = m;
    }
    return need[0];
}

template <class T>
void sphere_tree_finish(SphereTree<T>& t)
{
    t.stack_bound = sphere_tree_stack_need(t);
    if (t.stack_bound > sphere_tree_stack_capacity)
        throw std::length_error("sphere tree: traversal stack bound exceeds sphere_tree_stack_capacity");
}

} // namespace detail

/// Generic top-down build: the valid spheres are split recursively at the median along the
/// widest axis of their centres (ties by index, so the build is deterministic) until at most
/// sphere_tree_leaf_size remain; each node's ball contains its subtree's spheres exactly
/// (sphere_tree_ball: bounding-box centre, radius from the γ_8-inflated distances, rounded up).
/// Invalid spheres (see is_valid: NaN, inf, radius <= 0) are hit by no method and are left out.
/// Depth <= ceil(log2 N) + 1, so the stack bound holds for every N < 2^32.
template <class T>
SphereTree<T> build_sphere_tree(const std::vector<Sphere<T>>& spheres)
{
    SphereTree<T> t;
    if (spheres.size() >= std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("sphere tree: too many spheres");
    for (std::uint32_t i = 0; i < spheres.size(); ++i)
        if (is_valid(spheres[i])) t.primitives.push_back(i);
    if (t.primitives.empty()) return t;
    struct Work {
        std::uint32_t node, begin, end;
    };
    std::vector<Work> work{{0, 0, static_cast<std::uint32_t>(t.primitives.size())}};
    t.nodes.emplace_back();
    // Breadth-first, so that parents precede children and siblings are adjacent.
    for (std::size_t w = 0; w < work.size(); ++w) {
        const Work job = work[w];
        std::uint32_t* first = t.primitives.data() + job.begin;
        const std::size_t n = job.end - job.begin;
        auto get = [&](std::size_t k) -> const Sphere<T>& { return spheres[first[k]]; };
        t.nodes[job.node].bound = detail::sphere_tree_ball<T>(n, get, nullptr);
        if (n <= sphere_tree_leaf_size) {
            t.nodes[job.node].first_primitive = job.begin;
            t.nodes[job.node].primitive_count = static_cast<std::uint32_t>(n);
            continue;
        }
        // Median split along the widest axis of the centres.
        Vec3<T> lo = spheres[first[0]].center, hi = lo;
        for (std::size_t k = 1; k < n; ++k) {
            lo = glm::min(lo, spheres[first[k]].center);
            hi = glm::max(hi, spheres[first[k]].center);
        }
        const Vec3<double> ext = widen<double>(hi) - widen<double>(lo);
        const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        const std::size_t half = n / 2;
        std::nth_element(first, first + half, first + n, [&](std::uint32_t a, std::uint32_t b) {
            const T ca = spheres[a].center[axis], cb = spheres[b].center[axis];
            return ca < cb || (ca == cb && a < b);
        });
        const auto child = static_cast<std::uint32_t>(t.nodes.size());
        t.nodes[job.node].first_child = child;
        t.nodes[job.node].child_count = 2;
        t.nodes.emplace_back();
        t.nodes.emplace_back();
        const auto mid = static_cast<std::uint32_t>(job.begin + half);
        work.push_back({child, job.begin, mid});
        work.push_back({child + 1, mid, job.end});
    }
    detail::sphere_tree_finish(t);
    return t;
}

/// The sphereflake's own hierarchy: one node per flake sphere (primitive = that sphere's index),
/// its children the sphere's nine sub-flakes; the node's ball contains the whole sub-flake
/// (the better of the sphere's own centre and the sub-flake's bounding-box centre, radius
/// rounded up as in sphere_tree_ball). Nodes are stored breadth-first. Throws std::length_error
/// when the flake is too deep for the fixed traversal stack (never for make_sphereflake's 0..6).
template <class T>
SphereTree<T> build_sphere_tree(const SphereFlake<T>& flake)
{
    SphereTree<T> t;
    const std::size_t n = flake.spheres.size();
    if (n == 0) return t;
    if (n >= std::numeric_limits<std::uint32_t>::max() || flake.subtree_end.size() != n)
        throw std::invalid_argument("sphere tree: malformed sphereflake");
    std::vector<std::uint32_t> sphere_of{0}; // node -> flake sphere, breadth-first
    t.nodes.emplace_back();
    for (std::size_t w = 0; w < sphere_of.size(); ++w) {
        const std::uint32_t s = sphere_of[w];
        const std::uint32_t end = flake.subtree_end[s];
        if (end <= s || end > n) throw std::invalid_argument("sphere tree: malformed sphereflake");
        const Sphere<T>* first = flake.spheres.data() + s;
        auto get = [&](std::size_t k) -> const Sphere<T>& { return first[k]; };
        t.nodes[w].bound = detail::sphere_tree_ball<T>(end - s, get, &flake.spheres[s].center);
        t.nodes[w].first_primitive = static_cast<std::uint32_t>(t.primitives.size());
        t.nodes[w].primitive_count = 1;
        t.primitives.push_back(s);
        t.nodes[w].first_child = static_cast<std::uint32_t>(t.nodes.size());
        for (std::uint32_t c = s + 1; c < end; c = flake.subtree_end[c]) {
            if (flake.subtree_end[c] <= c || flake.subtree_end[c] > end)
                throw std::invalid_argument("sphere tree: malformed sphereflake");
            sphere_of.push_back(c);
            t.nodes.emplace_back();
            ++t.nodes[w].child_count;
        }
    }
    detail::sphere_tree_finish(t);
    return t;
}

/// The traversal protocol (accel/query.hpp): depth-first with an explicit stack of proven
/// bound (SphereTree::stack_bound <= sphere_tree_stack_capacity; no allocation per ray). A node
/// is entered when may_intersect(ray, bound) (bounding_sphere.hpp) — conservative, no false
/// misses, so every primitive sphere the exact segment (t_min, t_max] meets is offered (each
/// once: may_repeat = false) — or when its ball is not representable (radius +inf). The node's
/// own primitives are offered before its children; children are visited nearest centre first
/// (by the projection of the centre on the ray, a heuristic for closest-hit pruning only).
/// ray.t_max is re-read before each node. Invalid rays (NaN, inf, zero direction, empty
/// interval) offer nothing; ±0 direction components and denormals are handled by may_intersect.
template <class T, class Leaf, class Visitor>
void traverse(const SphereTree<T>& tree, Ray<T>& ray, Leaf&& leaf, Visitor&& visitor)
{
    if (!is_valid(ray) || tree.nodes.empty()) return;
    struct Entry {
        std::uint32_t node;
        int depth;
    };
    std::array<Entry, sphere_tree_stack_capacity> stack;
    std::size_t top = 0;
    stack[top++] = {0, 0};
    const Vec3<double> o = widen<double>(ray.origin), d = widen<double>(ray.direction);
    while (top > 0) {
        const Entry e = stack[--top];
        const SphereTreeNode<T>& n = tree.nodes[e.node];
        const bool entered = n.bound.radius == std::numeric_limits<T>::infinity() || may_intersect(ray, n.bound);
        visitor(SphereTreeVisit<T>{e.node, e.depth, n.bound, entered});
        if (!entered) continue;
        for (std::uint32_t k = 0; k < n.primitive_count; ++k)
            if (leaf(tree.primitives[n.first_primitive + k], ray)) return;
        if (n.child_count == 0) continue;
        if (top + n.child_count > sphere_tree_stack_capacity) {
            // Only a hand-made tree breaking the builders' proven bound gets here: stay
            // conservative (and memory-safe) by offering every primitive of the tree.
            for (std::uint32_t i : tree.primitives)
                if (leaf(i, ray)) return;
            return;
        }
        // Children nearest first: push in decreasing key order (insertion sort of <= 16 keys;
        // more children are pushed unordered).
        std::array<std::pair<double, std::uint32_t>, 16> order;
        const std::uint32_t m = std::min<std::uint32_t>(n.child_count, 16);
        for (std::uint32_t k = 0; k < m; ++k) {
            const std::uint32_t c = n.first_child + k;
            double key = glm::dot(widen<double>(tree.nodes[c].bound.center) - o, d);
            if (!(key == key)) key = 0;
            std::size_t j = k;
            for (; j > 0 && order[j - 1].first < key; --j) order[j] = order[j - 1];
            order[j] = {key, c};
        }
        for (std::uint32_t k = m; k < n.child_count; ++k) stack[top++] = {n.first_child + k, e.depth + 1};
        for (std::uint32_t k = 0; k < m; ++k) stack[top++] = {order[k].second, e.depth + 1};
    }
}

/// Bytes held by the tree (nodes, primitive indices and the object itself).
template <class T>
std::size_t memory_bytes(const SphereTree<T>& t) noexcept
{
    return sizeof(t) + t.nodes.capacity() * sizeof(SphereTreeNode<T>) + t.primitives.capacity() * sizeof(std::uint32_t);
}

} // namespace rayproof
