// tools/meshio/src/triangulate.cpp — polygon faces to triangles: fan for convex polygons, ear
// clipping (Meisters, "Polygons have ears", Amer. Math. Monthly 1975) otherwise, with exact
// orientation predicates.
#include "rayproof/meshio/triangulate.hpp"

#include <cmath>
#include <vector>

#include <rayproof/detail/exact_float.hpp>

#include "exact_predicates.hpp"

namespace rayproof::meshio {

namespace {

using detail::orient2d;
using detail::Point2;

void fan(const std::uint32_t* p, std::size_t n, std::vector<std::array<std::uint32_t, 3>>& out)
{
    for (std::size_t i = 1; i + 1 < n; ++i) out.push_back({p[0], p[i], p[i + 1]});
}

int sign_of(double d) { return (d > 0) - (d < 0); }

bool same_point(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }

// Strict convexity of a counter-clockwise polygon: every turn a left turn (no straight vertex,
// no zero-length edge), and the edge directions wind once (their x and y components each change
// sign at most twice around the polygon).
bool is_strictly_convex(const std::vector<Point2>& q)
{
    const std::size_t m = q.size();
    int changes_x = 0, changes_y = 0, last_x = 0, last_y = 0, first_x = 0, first_y = 0;
    for (std::size_t i = 0; i < m; ++i) {
        const Point2& a = q[(i + m - 1) % m];
        const Point2& b = q[i];
        const Point2& c = q[(i + 1) % m];
        if (same_point(b, c)) return false;
        if (orient2d(a, b, c) <= 0) return false;
        const int sx = sign_of(c.x - b.x), sy = sign_of(c.y - b.y);
        if (sx != 0) {
            if (last_x != 0 && sx != last_x) ++changes_x;
            if (first_x == 0) first_x = sx;
            last_x = sx;
        }
        if (sy != 0) {
            if (last_y != 0 && sy != last_y) ++changes_y;
            if (first_y == 0) first_y = sy;
            last_y = sy;
        }
    }
    // Close the cycle.
    if (first_x != 0 && last_x != first_x) ++changes_x;
    if (first_y != 0 && last_y != first_y) ++changes_y;
    return changes_x <= 2 && changes_y <= 2;
}

class EarClipper {
public:
    explicit EarClipper(const std::vector<Point2>& q) : q_(q), m_(q.size()), prev_(m_), next_(m_), reflex_(m_), ear_(m_), removed_(m_)
    {
        for (std::size_t i = 0; i < m_; ++i) {
            prev_[i] = (i + m_ - 1) % m_;
            next_[i] = (i + 1) % m_;
        }
        for (std::size_t i = 0; i < m_; ++i) reflex_[i] = orient2d(q_[prev_[i]], q_[i], q_[next_[i]]) <= 0;
        for (std::size_t i = 0; i < m_; ++i) ear_[i] = test_ear(i);
    }

    // Appends triangles as working-order index triples; returns false if it had to fall back.
    bool run(std::vector<std::array<std::size_t, 3>>& tri)
    {
        std::size_t remaining = m_;
        std::vector<std::size_t> stack;
        for (std::size_t i = m_; i-- > 0;)
            if (ear_[i]) stack.push_back(i);
        std::size_t any = 0;
        bool rescanned = false;
        while (remaining > 3) {
            if (stack.empty() && !rescanned) {
                // Ear flags are updated for the clipped vertex's neighbours only; before giving
                // up, recompute them all, once per polygon (a vertex that stopped being reflex
                // can unblock another; for simple polygons this never finds a new ear, and the
                // bound keeps self-intersecting ones at O(n·r)).
                rescanned = true;
                for (std::size_t i = 0; i < m_; ++i)
                    if (!removed_[i]) {
                        reflex_[i] = orient2d(q_[prev_[i]], q_[i], q_[next_[i]]) <= 0;
                    }
                for (std::size_t i = 0; i < m_; ++i)
                    if (!removed_[i] && (ear_[i] = test_ear(i))) stack.push_back(i);
                continue;
            }
            if (stack.empty()) {
                // No ear: fan what is left, from any remaining vertex.
                while (removed_[any]) ++any;
                std::size_t a = any, b = next_[a];
                while (next_[b] != a) {
                    tri.push_back({a, b, next_[b]});
                    b = next_[b];
                }
                return false;
            }
            const std::size_t v = stack.back();
            stack.pop_back();
            if (removed_[v] || !ear_[v]) continue;
            const std::size_t p = prev_[v], n = next_[v];
            tri.push_back({p, v, n});
            removed_[v] = 1;
            next_[p] = n;
            prev_[n] = p;
            --remaining;
            if (remaining == 3) break;
            for (std::size_t w : {p, n}) {
                reflex_[w] = orient2d(q_[prev_[w]], q_[w], q_[next_[w]]) <= 0;
                ear_[w] = test_ear(w);
                if (ear_[w]) stack.push_back(w);
            }
        }
        while (removed_[any]) ++any;
        tri.push_back({prev_[any], any, next_[any]});
        return true;
    }

private:
    // v is an ear: strictly convex, and no other reflex vertex (not at a corner's position) in
    // or on the triangle (prev, v, next).
    bool test_ear(std::size_t v) const
    {
        if (reflex_[v]) return false;
        const std::size_t p = prev_[v], n = next_[v];
        const Point2 &a = q_[p], &b = q_[v], &c = q_[n];
        for (std::size_t j = next_[n]; j != p; j = next_[j]) {
            if (!reflex_[j]) continue;
            const Point2& x = q_[j];
            if (same_point(x, a) || same_point(x, b) || same_point(x, c)) continue;
            if (orient2d(a, b, x) >= 0 && orient2d(b, c, x) >= 0 && orient2d(c, a, x) >= 0) return false;
        }
        return true;
    }

    const std::vector<Point2>& q_;
    std::size_t m_;
    std::vector<std::size_t> prev_, next_;
    std::vector<char> reflex_, ear_, removed_;
};

} // namespace

Triangulation triangulate_polygon(const std::vector<Vec3<double>>& vertices, const std::uint32_t* indices,
                                  std::size_t count, std::vector<std::array<std::uint32_t, 3>>& out)
{
    if (count < 3) return Triangulation::fallback_fan;
    if (count == 3) {
        out.push_back({indices[0], indices[1], indices[2]});
        return Triangulation::as_is;
    }
    // Merge cyclically consecutive repeats.
    std::vector<std::uint32_t> p;
    p.reserve(count);
    for (std::size_t i = 0; i < count; ++i)
        if (p.empty() || p.back() != indices[i]) p.push_back(indices[i]);
    while (p.size() > 1 && p.back() == p.front()) p.pop_back();
    if (p.size() < 3) {
        fan(indices, count, out);
        return Triangulation::fallback_fan;
    }
    const std::size_t m = p.size();
    if (m == 3) {
        out.push_back({p[0], p[1], p[2]});
        return Triangulation::fan;
    }

    // Newell's normal (about the first vertex, for accuracy) picks the projection plane.
    const Vec3<double> o = vertices[p[0]];
    Vec3<double> nrm(0, 0, 0);
    for (std::size_t i = 0; i < m; ++i) {
        const Vec3<double> a = vertices[p[i]] - o, b = vertices[p[(i + 1) % m]] - o;
        nrm.x += (a.y - b.y) * (a.z + b.z);
        nrm.y += (a.z - b.z) * (a.x + b.x);
        nrm.z += (a.x - b.x) * (a.y + b.y);
    }
    const Vec3<double> an(std::fabs(nrm.x), std::fabs(nrm.y), std::fabs(nrm.z));
    const int k = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    auto project = [k](const Vec3<double>& v) {
        return k == 0 ? Point2{v.y, v.z} : (k == 1 ? Point2{v.x, v.z} : Point2{v.x, v.y});
    };

    // Orientation in that plane, exactly: the sign of twice the signed area.
    using rayproof::detail::ExactFloat;
    std::vector<Point2> q(m);
    for (std::size_t i = 0; i < m; ++i) q[i] = project(vertices[p[i]]);
    ExactFloat area2;
    for (std::size_t i = 0; i < m; ++i) {
        const Point2& a = q[i];
        const Point2& b = q[(i + 1) % m];
        area2 = area2 + ExactFloat(a.x) * ExactFloat(b.y) - ExactFloat(b.x) * ExactFloat(a.y);
    }
    const int orientation = area2.sign();
    if (orientation == 0) {
        fan(p.data(), m, out);
        return Triangulation::fallback_fan;
    }
    // Work counter-clockwise; map back to the file's orientation when emitting.
    const bool reversed = orientation < 0;
    std::vector<Point2> w(m);
    for (std::size_t i = 0; i < m; ++i) w[i] = q[reversed ? m - 1 - i : i];
    auto original = [&](std::size_t wi) { return p[reversed ? m - 1 - wi : wi]; };

    if (is_strictly_convex(w)) {
        fan(p.data(), m, out);
        return Triangulation::fan;
    }
    std::vector<std::array<std::size_t, 3>> tri;
    tri.reserve(m - 2);
    const bool clean = EarClipper(w).run(tri);
    for (const auto& t : tri) {
        if (reversed) out.push_back({original(t[2]), original(t[1]), original(t[0])});
        else out.push_back({original(t[0]), original(t[1]), original(t[2])});
    }
    return clean ? Triangulation::ear_clipping : Triangulation::fallback_fan;
}

} // namespace rayproof::meshio
