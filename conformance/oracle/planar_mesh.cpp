// conformance/oracle/planar_mesh.cpp — exact closest hit of one ray over a triangle mesh, with a
// bounding-volume hierarchy (binned SAH build, Wald 2007) whose node boxes are exact and whose
// node test is a rigorously rounded slab test (Kay & Kajiya 1986, upward rounding).
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::I;
using detail::Ring;

namespace detail {

/// The hierarchy: node boxes are the exact min/max of their triangles' vertex coordinates.
struct MeshBvh {
    struct Node {
        double lo[3], hi[3];
        std::uint32_t index; ///< leaf: first slot in `tri`/`id`; inner: the right child (left = this + 1)
        std::uint32_t count; ///< leaf: number of triangles (> 0); inner: 0
    };
    std::vector<Node> nodes;
    std::vector<double> tri;       ///< 9 doubles (a, b, c) per hittable triangle, in leaf order
    std::vector<std::uint32_t> id; ///< the original index of each slot
};

struct MeshAccess {
    static const MeshBvh& bvh(const MeshIndex& m) { return *m.bvh_; }
};

} // namespace detail

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t leaf_size = 4;
constexpr int max_depth = 100;     // forced median splits keep the depth below this
constexpr int median_depth = 64;   // depth from which splits are median splits

// ---- build ----------------------------------------------------------------------------------

struct Item {
    double lo[3], hi[3], c[3];
    std::uint32_t tri;
};

double half_area(const double lo[3], const double hi[3])
{
    const double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
    return x * y + y * z + z * x;
}

class Builder {
public:
    Builder(std::vector<Item>& items, detail::MeshBvh& bvh) : items_(items), bvh_(bvh) {}

    std::uint32_t build(std::size_t begin, std::size_t end, int depth)
    {
        const std::uint32_t self = static_cast<std::uint32_t>(bvh_.nodes.size());
        bvh_.nodes.emplace_back();
        detail::MeshBvh::Node node{};
        for (int k = 0; k < 3; ++k) {
            node.lo[k] = inf;
            node.hi[k] = -inf;
        }
        double clo[3] = {inf, inf, inf}, chi[3] = {-inf, -inf, -inf};
        for (std::size_t i = begin; i < end; ++i)
            for (int k = 0; k < 3; ++k) {
                node.lo[k] = std::min(node.lo[k], items_[i].lo[k]);
                node.hi[k] = std::max(node.hi[k], items_[i].hi[k]);
                clo[k] = std::min(clo[k], items_[i].c[k]);
                chi[k] = std::max(chi[k], items_[i].c[k]);
            }
        const std::size_t n = end - begin;
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
        const double extent = chi[axis] - clo[axis];
        std::size_t mid = begin;
        if (n > leaf_size && extent > 0 && std::isfinite(extent)) mid = split(begin, end, axis, clo[axis], extent, depth);
        if (mid == begin) { // leaf
            node.index = static_cast<std::uint32_t>(begin);
            node.count = static_cast<std::uint32_t>(n);
            bvh_.nodes[self] = node;
            return self;
        }
        build(begin, mid, depth + 1);
        node.index = build(mid, end, depth + 1);
        node.count = 0;
        bvh_.nodes[self] = node;
        return self;
    }

private:
    std::vector<Item>& items_;
    detail::MeshBvh& bvh_;

    // The split position in (begin, end), or begin for "make a leaf".
    std::size_t split(std::size_t begin, std::size_t end, int axis, double cmin, double extent, int depth)
    {
        const std::size_t n = end - begin;
        auto median = [&]() {
            const std::size_t mid = begin + n / 2;
            std::nth_element(items_.begin() + static_cast<std::ptrdiff_t>(begin),
                             items_.begin() + static_cast<std::ptrdiff_t>(mid),
                             items_.begin() + static_cast<std::ptrdiff_t>(end),
                             [axis](const Item& a, const Item& b) { return a.c[axis] < b.c[axis]; });
            return mid;
        };
        if (depth >= median_depth) return median();
        constexpr int bins = 16;
        struct Bin {
            double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
            std::size_t count = 0;
        } bin[bins];
        auto bin_of = [&](const Item& it) {
            const int b = static_cast<int>((it.c[axis] - cmin) / extent * bins);
            return std::min(std::max(b, 0), bins - 1);
        };
        for (std::size_t i = begin; i < end; ++i) {
            Bin& b = bin[bin_of(items_[i])];
            ++b.count;
            for (int k = 0; k < 3; ++k) {
                b.lo[k] = std::min(b.lo[k], items_[i].lo[k]);
                b.hi[k] = std::max(b.hi[k], items_[i].hi[k]);
            }
        }
        // Sweep: cost of splitting after bin s = A(left)·N(left) + A(right)·N(right).
        double right_cost[bins] = {};
        {
            Bin acc;
            for (int s = bins - 1; s > 0; --s) {
                acc.count += bin[s].count;
                for (int k = 0; k < 3; ++k) {
                    acc.lo[k] = std::min(acc.lo[k], bin[s].lo[k]);
                    acc.hi[k] = std::max(acc.hi[k], bin[s].hi[k]);
                }
                right_cost[s - 1] = acc.count ? half_area(acc.lo, acc.hi) * double(acc.count) : 0;
            }
        }
        Bin acc;
        double best = inf;
        int best_s = -1;
        for (int s = 0; s < bins - 1; ++s) {
            acc.count += bin[s].count;
            for (int k = 0; k < 3; ++k) {
                acc.lo[k] = std::min(acc.lo[k], bin[s].lo[k]);
                acc.hi[k] = std::max(acc.hi[k], bin[s].hi[k]);
            }
            if (acc.count == 0 || acc.count == n) continue;
            const double cost = half_area(acc.lo, acc.hi) * double(acc.count) + right_cost[s];
            if (cost < best) {
                best = cost;
                best_s = s;
            }
        }
        if (best_s < 0 || !std::isfinite(best)) return median();
        const auto it = std::partition(items_.begin() + static_cast<std::ptrdiff_t>(begin),
                                       items_.begin() + static_cast<std::ptrdiff_t>(end),
                                       [&](const Item& x) { return bin_of(x) <= best_s; });
        const std::size_t mid = static_cast<std::size_t>(it - items_.begin());
        return (mid == begin || mid == end) ? median() : mid;
    }
};

} // namespace

MeshIndex::MeshIndex(MeshInput mesh) : mesh_(std::move(mesh))
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    if (mesh_.xyz.size() % 3 != 0) throw std::invalid_argument("rayproof::oracle: mesh xyz size not a multiple of 3");
    if (mesh_.tri.size() % 3 != 0) throw std::invalid_argument("rayproof::oracle: mesh tri size not a multiple of 3");
    const std::size_t nv = mesh_.xyz.size() / 3, nt = mesh_.tri.size() / 3;
    if (nt > static_cast<std::size_t>(INT_MAX)) throw std::invalid_argument("rayproof::oracle: mesh too large");
    for (std::uint32_t i : mesh_.tri)
        if (i >= nv) throw std::invalid_argument("rayproof::oracle: mesh triangle index out of range");
    hittable_.assign(nt, 0);
    std::vector<Item> items;
    items.reserve(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const double* v[3];
        bool finite = true;
        for (int j = 0; j < 3; ++j) {
            v[j] = &mesh_.xyz[3 * std::size_t(mesh_.tri[3 * t + j])];
            for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(v[j][k]);
        }
        if (!finite || detail::triangle_degenerate(v[0], v[1], v[2])) continue;
        hittable_[t] = 1;
        Item it;
        for (int k = 0; k < 3; ++k) {
            it.lo[k] = std::min({v[0][k], v[1][k], v[2][k]});
            it.hi[k] = std::max({v[0][k], v[1][k], v[2][k]});
            it.c[k] = 0.5 * it.lo[k] + 0.5 * it.hi[k]; // any value in the box: only steers the split
        }
        it.tri = static_cast<std::uint32_t>(t);
        items.push_back(it);
    }
    auto bvh = std::make_shared<detail::MeshBvh>();
    if (!items.empty()) {
        bvh->nodes.reserve(2 * items.size() / leaf_size + 1);
        Builder(items, *bvh).build(0, items.size(), 0);
    }
    bvh->tri.reserve(9 * items.size());
    bvh->id.reserve(items.size());
    for (const Item& it : items) {
        for (int j = 0; j < 3; ++j) {
            const double* v = &mesh_.xyz[3 * std::size_t(mesh_.tri[3 * std::size_t(it.tri) + j])];
            bvh->tri.insert(bvh->tri.end(), v, v + 3);
        }
        bvh->id.push_back(it.tri);
    }
    bvh_ = std::move(bvh);
}

std::size_t MeshIndex::node_count() const noexcept { return bvh_->nodes.size(); }

// ---- search ---------------------------------------------------------------------------------

namespace {

class MeshSearch {
public:
    MeshSearch(const RayInput& r, double t0, double t1, const detail::MeshBvh& bvh)
        : e_(r.origin), d_(r.direction), t0_(t0), t1_(t1), limit_(t1), bvh_(bvh)
    {
        for (int k = 0; k < 3; ++k) {
            zero_[k] = d_[k] == 0.0;
            pos_[k] = d_[k] > 0.0;
            abs_d_[k] = std::abs(d_[k]);
        }
    }

    // Inside an upward scope: the traversal, nearer child first.
    void run()
    {
        if (bvh_.nodes.empty()) return;
        struct Entry {
            std::uint32_t node;
            double enter;
        } stack[max_depth + 2];
        int top = 0;
        double enter = 0;
        if (!slab(bvh_.nodes[0], enter)) return;
        stack[top++] = {0, enter};
        while (top > 0) {
            const Entry en = stack[--top];
            if (en.enter > limit_) continue; // the best hit improved since the push
            const detail::MeshBvh::Node& node = bvh_.nodes[en.node];
            if (node.count > 0) {
                for (std::uint32_t s = node.index; s < node.index + node.count; ++s) test(s);
                continue;
            }
            const std::uint32_t l = en.node + 1, r = node.index;
            double el = 0, er = 0;
            const bool hl = slab(bvh_.nodes[l], el), hr = slab(bvh_.nodes[r], er);
            if (hl && hr) {
                if (el <= er) {
                    stack[top++] = {r, er};
                    stack[top++] = {l, el};
                } else {
                    stack[top++] = {l, el};
                    stack[top++] = {r, er};
                }
            } else if (hl) {
                stack[top++] = {l, el};
            } else if (hr) {
                stack[top++] = {r, er};
            }
        }
    }

    // In a nearest scope, after run(): the answer.
    MeshAnswer answer(const MeshIndex& index)
    {
        MeshAnswer out;
        out.verdict = PlanarVerdict::miss;
        if (best_ < 0) {
            for (std::uint32_t s : coplanar_) {
                const double* a = &bvh_.tri[9 * std::size_t(s)];
                if (detail::coplanar_segment_meets(e_, d_, a, a + 3, a + 6, t0_, t1_)) {
                    out.crosses = true;
                    break;
                }
            }
            return out;
        }
        out.crosses = true;
        out.verdict = PlanarVerdict::hit;
        out.hits_at_t = ties_;
        out.hits_at_t.push_back(bvh_.id[std::size_t(best_)]);
        std::sort(out.hits_at_t.begin(), out.hits_at_t.end());
        out.index = static_cast<int>(out.hits_at_t.front());
        const MeshInput& m = index.mesh();
        const double* v[3];
        for (int j = 0; j < 3; ++j) v[j] = &m.xyz[3 * std::size_t(m.tri[3 * std::size_t(out.index) + j])];
        const detail::TriangleExact x(e_, d_, v[0], v[1], v[2]);
        const Gmpq s = detail::to_gmpq(x.s);
        out.t = ExactRoot(detail::to_gmpq(x.t_num) / s);
        out.u = ExactRoot(detail::to_gmpq(x.w[1]) / s);
        out.v = ExactRoot(detail::to_gmpq(x.w[2]) / s);
        out.front_face = detail::ring_sign(x.s) < 0;
        // The local crossing degree over every triangle met at t (the contact point's star).
        for (std::uint32_t id : out.hits_at_t) {
            const double* w[3];
            for (int j = 0; j < 3; ++j) w[j] = &m.xyz[3 * std::size_t(m.tri[3 * std::size_t(id) + j])];
            out.degree += detail::perturbed_crossing(e_, d_, w[0], w[1], w[2]);
        }
        return out;
    }

private:
    const double* e_;
    const double* d_;
    double t0_, t1_, limit_;
    const detail::MeshBvh& bvh_;
    bool zero_[3], pos_[3];
    double abs_d_[3];
    long best_ = -1;              // slot of the best hit
    double best_lo_ = 0, best_hi_ = 0;
    std::optional<detail::TriangleExact> best_exact_;
    std::vector<std::uint32_t> ties_;     // original indices hit at exactly the best t
    std::vector<std::uint32_t> coplanar_; // slots of triangles whose plane holds the line

    // Upward scope: false only if the box is proven disjoint from the closed segment
    // [t0, limit]; `enter` is a lower bound of where the segment enters it.
    bool slab(const detail::MeshBvh::Node& n, double& enter) const
    {
        using detail::div_up;
        using detail::sub_up;
        double tin = t0_, tout = limit_;
        for (int k = 0; k < 3; ++k) {
            const double e = e_[k];
            if (zero_[k]) {
                if (e < n.lo[k] || e > n.hi[k]) return false;
                continue;
            }
            const double a = abs_d_[k];
            // Lower bound of the near parameter, upper bound of the far one (see header comment).
            const double near_lo = pos_[k] ? -div_up(sub_up(e, n.lo[k]), a) : -div_up(sub_up(n.hi[k], e), a);
            const double far_hi = pos_[k] ? div_up(sub_up(n.hi[k], e), a) : div_up(sub_up(e, n.lo[k]), a);
            tin = std::max(tin, near_lo);
            tout = std::min(tout, far_hi);
        }
        enter = tin;
        return tin <= tout;
    }

    // Upward scope: triangle in slot s against (t0, limit], merged into the best.
    void test(std::uint32_t s)
    {
        const double* a = &bvh_.tri[9 * std::size_t(s)];
        std::optional<detail::TriangleExact> exact;
        const detail::TriangleTest r = detail::test_triangle(e_, d_, a, a + 3, a + 6, t0_, limit_, exact);
        if (r.kind == detail::TriangleTest::parallel) {
            if (r.coplanar && best_ < 0) coplanar_.push_back(s);
            return;
        }
        if (r.kind != detail::TriangleTest::hit) return;
        if (best_ >= 0 && r.t_lo > best_hi_) return;
        if (best_ < 0 || r.t_hi < best_lo_) {
            take(s, r, std::move(exact));
            return;
        }
        // Overlapping enclosures: compare T/S with the best's T'/S' exactly,
        // sign(T S' - T' S)·sign(S)·sign(S').
        const detail::NearestScope nearest;
        if (!exact) exact.emplace(e_, d_, a, a + 3, a + 6);
        if (!best_exact_) {
            const double* b = &bvh_.tri[9 * std::size_t(best_)];
            best_exact_.emplace(e_, d_, b, b + 3, b + 6);
        }
        const detail::TriangleExact& x = *exact;
        const detail::TriangleExact& y = *best_exact_;
        const int c = detail::ring_sign(x.t_num * y.s - y.t_num * x.s) * detail::ring_sign(x.s) * detail::ring_sign(y.s);
        if (c < 0) take(s, r, std::move(exact));
        else if (c == 0) ties_.push_back(bvh_.id[s]);
    }

    void take(std::uint32_t s, const detail::TriangleTest& r, std::optional<detail::TriangleExact> exact)
    {
        best_ = static_cast<long>(s);
        best_lo_ = r.t_lo;
        best_hi_ = r.t_hi;
        best_exact_ = std::move(exact);
        ties_.clear();
        limit_ = std::min(t1_, best_hi_);
    }
};

} // namespace

MeshAnswer solve_mesh(const RayInput& ray, const MeshIndex& mesh, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    detail::check_ray_precision(ray, precision);
    double t0 = 0, t1 = 0;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    MeshAnswer out;
    if (rs == detail::RayState::invalid) return out;
    out.verdict = PlanarVerdict::miss;
    if (rs == detail::RayState::empty) return out;
    MeshSearch search(ray, t0, t1, detail::MeshAccess::bvh(mesh));
    {
        const detail::UpwardScope up;
        search.run();
    }
    return search.answer(mesh);
}

} // namespace rayproof::oracle
