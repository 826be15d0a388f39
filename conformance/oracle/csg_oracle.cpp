// conformance/oracle/csg_oracle.cpp — exact CSG evaluation: exact leaf spans (sphere roots as
// ExactRoot x ± sqrt(r), box slab distances as rationals) combined by rayproof's sweep
// (S. D. Roth, "Ray Casting for Modeling Solids", CGIP 18, 1982) with exact comparisons.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "csg_oracle.hpp"
#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;

CsgPrimitiveInput csg_sphere(const Point3& center, double radius)
{
    CsgPrimitiveInput p;
    p.kind = CsgPrimitiveKind::sphere;
    for (int k = 0; k < 3; ++k) p.center[k] = center[static_cast<std::size_t>(k)];
    p.radius = radius;
    return p;
}

CsgPrimitiveInput csg_box(const Point3& lo, const Point3& hi)
{
    CsgPrimitiveInput p;
    p.kind = CsgPrimitiveKind::box;
    for (int k = 0; k < 3; ++k) {
        p.lo[k] = lo[static_cast<std::size_t>(k)];
        p.hi[k] = hi[static_cast<std::size_t>(k)];
    }
    return p;
}

CsgPrimitiveInput csg_quadric(const QuadricInput& q)
{
    CsgPrimitiveInput p;
    p.kind = CsgPrimitiveKind::quadric;
    p.quadric = q;
    return p;
}

CsgPrimitiveInput csg_cylinder(const CylinderInput& c)
{
    CsgPrimitiveInput p;
    p.kind = CsgPrimitiveKind::cylinder;
    p.cylinder = c;
    return p;
}

CsgPrimitiveInput csg_ellipsoid(const EllipsoidInput& e)
{
    CsgPrimitiveInput p;
    p.kind = CsgPrimitiveKind::ellipsoid;
    p.ellipsoid = e;
    return p;
}

int compare(const CsgSpanEnd& a, const CsgSpanEnd& b)
{
    if (a.infinity != 0 || b.infinity != 0) return a.infinity < b.infinity ? -1 : a.infinity > b.infinity ? 1 : 0;
    return compare(a.t, b.t);
}

std::uint32_t CsgInput::add_leaf(const CsgPrimitiveInput& p)
{
    primitives.push_back(p);
    nodes.push_back(CsgNodeInput{true, CsgOperation::union_, static_cast<std::uint32_t>(primitives.size() - 1), 0});
    return root = static_cast<std::uint32_t>(nodes.size() - 1);
}

std::uint32_t CsgInput::add_operation(CsgOperation op, std::uint32_t a, std::uint32_t b)
{
    nodes.push_back(CsgNodeInput{false, op, a, b});
    return root = static_cast<std::uint32_t>(nodes.size() - 1);
}

namespace {

bool op_in_range(CsgOperation op)
{
    return op == CsgOperation::union_ || op == CsgOperation::intersection || op == CsgOperation::difference;
}

bool inside(CsgOperation op, bool a, bool b)
{
    return op == CsgOperation::union_ ? (a || b) : op == CsgOperation::intersection ? (a && b) : (a && !b);
}

// ---- leaves ----------------------------------------------------------------------------------

// The exact span of the line inside a valid sphere: roots b/a ∓ sqrt(D/a²) when D > 0.
void sphere_span(const RayInput& ray, const CsgPrimitiveInput& s, std::uint32_t primitive, std::vector<CsgSpan>& out)
{
    if (!detail::sphere_is_valid(s.center, s.radius)) return;
    {
        // Filter: an interval D (cross-product form a R² - |d × Δ|²) certainly negative is a miss.
        const detail::UpwardScope up;
        const detail::I a = detail::interval_dd(ray.direction);
        const detail::IntervalQuery q(ray.origin, ray.direction, a, s.center, s.radius);
        if (detail::certain_sign(q.disc) < 0) return;
    }
    Gmpq a(0), b(0), cc(0);
    for (int k = 0; k < 3; ++k) {
        const Gmpq dk(ray.direction[k]);
        const Gmpq pk = Gmpq(s.center[k]) - Gmpq(ray.origin[k]);
        a += dk * dk;
        b += dk * pk;
        cc += pk * pk;
    }
    const Gmpq r(s.radius);
    cc -= r * r;
    const Gmpq disc = b * b - a * cc;
    if (detail::sgn(disc) <= 0) return; // miss, or a tangent line (no volume)
    const Gmpq x = b / a, rad = disc / (a * a);
    CsgSpan sp;
    sp.in = {ExactRoot::quadratic(x, -1, rad), primitive};
    sp.out = {ExactRoot::quadratic(x, 1, rad), primitive};
    out.push_back(sp);
}

// The exact slab span of the line inside a non-empty finite box (Kay & Kajiya 1986, exactly).
void box_span(const RayInput& ray, const CsgPrimitiveInput& bx, std::uint32_t primitive, std::vector<CsgSpan>& out)
{
    for (int k = 0; k < 3; ++k)
        if (!(bx.lo[k] <= bx.hi[k])) return; // empty (or NaN)
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(bx.lo[k]) || !std::isfinite(bx.hi[k])) return;
    std::optional<Gmpq> entry, exit;
    for (int k = 0; k < 3; ++k) {
        const double d = ray.direction[k], o = ray.origin[k];
        if (d == 0.0) { // ±0: the line lies in the slab or misses it
            if (o < bx.lo[k] || o > bx.hi[k]) return;
            continue;
        }
        const Gmpq gd(d), go(o);
        Gmpq t0 = (Gmpq(bx.lo[k]) - go) / gd, t1 = (Gmpq(bx.hi[k]) - go) / gd;
        if (t1 < t0) std::swap(t0, t1);
        if (!entry || t0 > *entry) entry = t0;
        if (!exit || t1 < *exit) exit = t1;
    }
    if (!entry || !exit || !(*entry < *exit)) return; // touching in a point, or nothing
    CsgSpan sp;
    sp.in = {ExactRoot(*entry), primitive};
    sp.out = {ExactRoot(*exit), primitive};
    out.push_back(sp);
}

// The exact spans of f < 0 for one exact quadratic (rule "quadric, cylinder, ellipsoid").
void quadratic_spans(const RayQuadratic& k, std::uint32_t primitive, std::vector<CsgSpan>& out)
{
    const auto end = [&](int inf, const ExactRoot& t = ExactRoot()) { return CsgSpanEnd{t, primitive, inf}; };
    const auto whole = [&] { out.push_back(CsgSpan{end(-1), end(1)}); };
    const int sa = detail::sgn(k.a);
    if (sa == 0) {
        const int sb = detail::sgn(k.b);
        if (sb == 0) {
            if (detail::sgn(k.c) < 0) whole();
            return;
        }
        const ExactRoot root(-k.c / (Gmpq(2) * k.b));
        if (sb > 0) out.push_back(CsgSpan{end(-1), end(0, root)});
        else out.push_back(CsgSpan{end(0, root), end(1)});
        return;
    }
    const Gmpq disc = k.b * k.b - k.a * k.c;
    const int sd = detail::sgn(disc);
    if (sd <= 0) {
        if (sa < 0) whole(); // f <= 0 everywhere (one touching point at most: regularised away)
        return;
    }
    const Gmpq x = -k.b / k.a, rad = disc / (k.a * k.a);
    const ExactRoot lo = ExactRoot::quadratic(x, -1, rad), hi = ExactRoot::quadratic(x, 1, rad);
    if (sa > 0) {
        out.push_back(CsgSpan{end(0, lo), end(0, hi)});
    } else {
        out.push_back(CsgSpan{end(-1), end(0, lo)});
        out.push_back(CsgSpan{end(0, hi), end(1)});
    }
}

void quadric_span(const RayInput& ray, const CsgPrimitiveInput& p, std::uint32_t primitive, std::vector<CsgSpan>& out)
{
    if (p.kind == CsgPrimitiveKind::quadric) {
        if (is_valid(p.quadric)) quadratic_spans(ray_quadratic(ray, p.quadric), primitive, out);
    } else if (p.kind == CsgPrimitiveKind::cylinder) {
        if (!p.cylinder.finite && is_valid(p.cylinder)) quadratic_spans(ray_quadratic(ray, p.cylinder), primitive, out);
    } else if (is_valid(p.ellipsoid)) {
        quadratic_spans(ray_quadratic(ray, p.ellipsoid), primitive, out);
    }
}

// ---- tree ------------------------------------------------------------------------------------

class Evaluator {
public:
    Evaluator(const RayInput& ray, const CsgInput& tree) : ray_(ray), tree_(tree), memo_(tree.nodes.size()) {}

    // The spans of node i (memoised: a node shared by several parents is evaluated once).
    const std::vector<CsgSpan>& spans(std::uint32_t i)
    {
        std::optional<std::vector<CsgSpan>>& m = memo_[i];
        if (m) return *m;
        const CsgNodeInput& nd = tree_.nodes[i];
        std::vector<CsgSpan> out;
        if (nd.leaf) {
            out = primitive_spans(ray_, tree_.primitives[nd.a], nd.a);
        } else {
            const std::vector<CsgSpan>& a = spans(nd.a);
            // Roth's pruning (as the library): an empty left operand decides ∩ and −.
            // (memo_ never reallocates: `a` stays valid while the right child is evaluated.)
            if (!a.empty() || nd.op == CsgOperation::union_) out = combine_spans(a, spans(nd.b), nd.op);
        }
        m = std::move(out);
        return *m;
    }

private:
    const RayInput& ray_;
    const CsgInput& tree_;
    std::vector<std::optional<std::vector<CsgSpan>>> memo_;
};

void check_tree_precision(const CsgInput& tree, Precision precision)
{
    for (const CsgPrimitiveInput& p : tree.primitives) {
        if (p.kind == CsgPrimitiveKind::sphere) {
            const double v[4] = {p.center[0], p.center[1], p.center[2], p.radius};
            detail::check_precision(v, 4, precision);
        } else if (p.kind == CsgPrimitiveKind::quadric) {
            const QuadricInput& q = p.quadric;
            const double v[10] = {q.qxx, q.qyy, q.qzz, q.qxy, q.qxz, q.qyz, q.b[0], q.b[1], q.b[2], q.c};
            detail::check_precision(v, 10, precision);
        } else if (p.kind == CsgPrimitiveKind::cylinder) {
            const CylinderInput& c = p.cylinder;
            const double v[7] = {c.base[0], c.base[1], c.base[2], c.axis[0], c.axis[1], c.axis[2], c.radius};
            detail::check_precision(v, 7, precision);
        } else if (p.kind == CsgPrimitiveKind::ellipsoid) {
            const EllipsoidInput& e = p.ellipsoid;
            const double v[6] = {e.center[0], e.center[1], e.center[2], e.radii[0], e.radii[1], e.radii[2]};
            detail::check_precision(v, 6, precision);
        } else {
            const double v[6] = {p.lo[0], p.lo[1], p.lo[2], p.hi[0], p.hi[1], p.hi[2]};
            detail::check_precision(v, 6, precision);
        }
    }
}

} // namespace

bool is_valid(const CsgInput& tree)
{
    const std::size_t n = tree.nodes.size();
    if (n == 0 || tree.root >= n) return false;
    std::vector<int> depth(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const CsgNodeInput& nd = tree.nodes[i];
        if (nd.leaf) {
            if (nd.a >= tree.primitives.size()) return false;
            depth[i] = 1;
            continue;
        }
        if (!op_in_range(nd.op)) return false;
        if (nd.a >= i || nd.b >= i) return false;
        const int d = 1 + std::max(depth[nd.a], depth[nd.b]);
        if (d > csg_max_depth) return false;
        depth[i] = d;
    }
    return true;
}

bool is_well_formed(const std::vector<CsgSpan>& spans)
{
    for (std::size_t i = 0; i < spans.size(); ++i) {
        if (compare(spans[i].in, spans[i].out) >= 0) return false;
        if (i > 0 && compare(spans[i - 1].out, spans[i].in) >= 0) return false;
    }
    return true;
}

std::vector<CsgSpan> primitive_spans(const RayInput& ray, const CsgPrimitiveInput& p, std::uint32_t primitive)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    std::vector<CsgSpan> out;
    if (!is_valid(ray)) return out;
    if (p.kind == CsgPrimitiveKind::sphere) sphere_span(ray, p, primitive, out);
    else if (p.kind == CsgPrimitiveKind::box) box_span(ray, p, primitive, out);
    else quadric_span(ray, p, primitive, out);
    return out;
}

std::vector<CsgSpan> combine_spans(const std::vector<CsgSpan>& a, const std::vector<CsgSpan>& b, CsgOperation op)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    if (!op_in_range(op)) throw std::invalid_argument("rayproof::oracle: combine_spans with an invalid operation");
    if (!is_well_formed(a) || !is_well_formed(b))
        throw std::invalid_argument("rayproof::oracle: combine_spans needs well-formed span lists");
    // The ends of one list in order: in, out, in, out, ...
    auto end_of = [](const std::vector<CsgSpan>& s, std::size_t i) -> const CsgSpanEnd& {
        return i % 2 == 0 ? s[i / 2].in : s[i / 2].out;
    };
    std::vector<CsgSpan> out;
    std::size_t ia = 0, ib = 0;
    const std::size_t na = 2 * a.size(), nb = 2 * b.size();
    bool in_a = false, in_b = false, in_r = false;
    CsgSpan open;
    while (ia < na || ib < nb) {
        // The next event: the smaller pending end; every end at exactly that t is applied.
        int c = 0; // sign of (a's end - b's end) when both are pending
        if (ia >= na) c = 1;
        else if (ib >= nb) c = -1;
        else c = compare(end_of(a, ia), end_of(b, ib));
        const CsgSpanEnd* ea = nullptr;
        const CsgSpanEnd* eb = nullptr;
        if (c <= 0) {
            ea = &end_of(a, ia++);
            in_a = !in_a;
        }
        if (c >= 0) {
            eb = &end_of(b, ib++);
            in_b = !in_b;
        }
        const bool now = inside(op, in_a, in_b);
        if (now == in_r) continue;
        // The result changes state: its surface from a if a changed here, else from b.
        const CsgSpanEnd& e = ea ? *ea : *eb;
        if (now) {
            open.in = e;
        } else {
            open.out = e;
            out.push_back(open);
        }
        in_r = now;
    }
    return out;
}

CsgAnswer solve_csg(const RayInput& ray, const CsgInput& tree, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    detail::check_ray_precision(ray, precision);
    check_tree_precision(tree, precision);
    CsgAnswer answer;
    answer.ray_valid = is_valid(ray);
    answer.tree_valid = is_valid(tree);
    if (!answer.ray_valid || !answer.tree_valid) return answer; // verdict invalid
    Evaluator ev(ray, tree);
    answer.spans = ev.spans(tree.root);
    answer.verdict = CsgVerdict::miss;
    double t0 = 0, t1 = 0;
    if (detail::clamp_ray(ray, precision, t0, t1) != detail::RayState::ok) return answer; // empty (t_min', t_max']
    for (const CsgSpan& s : answer.spans)
        for (const CsgSpanEnd* e : {&s.in, &s.out}) {
            if (e->infinity > 0 || (e->infinity == 0 && compare(e->t, t1) > 0)) return answer; // sorted
            if (e->infinity == 0 && compare(e->t, t0) > 0) {
                answer.verdict = CsgVerdict::hit;
                answer.t = e->t;
                answer.primitive = e->primitive;
                answer.entering = e == &s.in;
                return answer;
            }
        }
    return answer;
}

} // namespace rayproof::oracle
