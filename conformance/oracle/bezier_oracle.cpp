// conformance/oracle/bezier_oracle.cpp — the certified ray–patch reference: interval subdivision
// (de Casteljau halving, Farin §4), convex-hull exclusion in the ray's two planes (Kajiya 1982;
// Nishita, Sederberg, Kakimoto 1990) and the Krawczyk operator (Krawczyk 1969; Moore, Kearfott,
// Cloud, "Introduction to Interval Analysis", §8) as the existence proof.
//
// ---- How the reference itself is checked ---------------------------------------------------------
// Soundness rests on two facts: every interval contains the exact value it stands for (CGAL's
// Interval_nt under upward rounding, inputs exact doubles), and each verdict is a theorem applied
// to those enclosures (convex hull property for exclusion and t ranges; Krawczyk for existence and
// uniqueness). The tests (tests/test_bezier_oracle.cpp) compare it with closed forms:
//  1. flat patches with a linear parametrisation (P_ij = (i, j, 0) scaled): t and (u, v) known
//     exactly; the enclosures must contain them and be narrow; rays outside are certain misses;
//  2. the hyperbolic paraboloid z = xy as the degree-elevated bilinear patch P_ij = (i, j, i·j)
//     (S = (3u, 3v, 9uv)): vertical rays hit at t = z0 - xy exactly (rational, compared exactly);
//  3. a degree-elevated plane with a non-linear parametrisation (control points moved within the
//     plane): every certain hit's enclosure contains the plane's exact t;
//  4. a patch and its exact halves (integer nets: the halving is exact in double): the same
//     verdict and overlapping t enclosures for the patch and for the set of its halves;
//  5. invalid input, t intervals ending before/after the root, tangent rays (undecided or hit,
//     never a certain miss), bezier_ray_point_distance on known points.
// -------------------------------------------------------------------------------------------------
#include "bezier_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using detail::I;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// The patch in the ray frame: coordinate 0, 1 = n1·(P - e), n2·(P - e); 2 = d·(P - e).
struct Net {
    I c[3][4][4];
};

// de Casteljau as a natural interval extension, valid for every real t in the interval t (also
// outside [0, 1]: de Casteljau is an identity of polynomials). At a point t the lerp is
// (1 - t)a + tb, whose width is the convex combination of the operands' (no growth over the six
// levels); for an interval t (a Jacobian over a box) a + t(b - a), whose dependence on t's width
// is |b - a| instead of |a| + |b|.

template <int N>
I casteljau(const I (&a)[N], const I& t)
{
    I b[N];
    for (int k = 0; k < N; ++k) b[k] = a[k];
    if (t.sup() > t.inf()) {
        for (int level = N - 1; level > 0; --level)
            for (int k = 0; k < level; ++k) b[k] = b[k] + t * (b[k + 1] - b[k]);
    } else {
        const I s = I(1) - t;
        for (int level = N - 1; level > 0; --level)
            for (int k = 0; k < level; ++k) b[k] = s * b[k] + t * b[k + 1];
    }
    return b[0];
}

template <int R, int C>
I eval(const I (&a)[R][C], const I& u, const I& v)
{
    I col[R];
    for (int i = 0; i < R; ++i) col[i] = casteljau<C>(a[i], v);
    return casteljau<R>(col, u);
}

/// ∂/∂u and ∂/∂v of one coordinate over the box (hodograph nets, natural interval extension).
I deriv_u(const I (&a)[4][4], const I& u, const I& v)
{
    I d[3][4];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) d[i][j] = a[i + 1][j] - a[i][j];
    return I(3) * eval<3, 4>(d, u, v);
}

I deriv_v(const I (&a)[4][4], const I& u, const I& v)
{
    I d[4][3];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) d[i][j] = a[i][j + 1] - a[i][j];
    return I(3) * eval<4, 3>(d, u, v);
}

/// De Casteljau at 1/2 on four values (midpoints, rounded outward).
void halve(const I (&a)[4], I (&lo)[4], I (&hi)[4])
{
    const I h(0.5);
    const I m01 = (a[0] + a[1]) * h, m12 = (a[1] + a[2]) * h, m23 = (a[2] + a[3]) * h;
    const I m012 = (m01 + m12) * h, m123 = (m12 + m23) * h;
    const I m = (m012 + m123) * h;
    lo[0] = a[0];
    lo[1] = m01;
    lo[2] = m012;
    lo[3] = m;
    hi[0] = m;
    hi[1] = m123;
    hi[2] = m23;
    hi[3] = a[3];
}

void split_u(const Net& n, Net& lo, Net& hi)
{
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j) {
            I a[4], l[4], h[4];
            for (int i = 0; i < 4; ++i) a[i] = n.c[k][i][j];
            halve(a, l, h);
            for (int i = 0; i < 4; ++i) {
                lo.c[k][i][j] = l[i];
                hi.c[k][i][j] = h[i];
            }
        }
}

void split_v(const Net& n, Net& lo, Net& hi)
{
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) halve(n.c[k][i], lo.c[k][i], hi.c[k][i]);
}

/// Hull of coordinate 2 (d·(p - e)) over the net: contains d·(S - e) over the sub-patch.
I w_hull(const Net& n)
{
    double lo = inf, hi = -inf;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            lo = std::min(lo, n.c[2][i][j].inf());
            hi = std::max(hi, n.c[2][i][j].sup());
        }
    if (!(lo <= hi)) return I(-inf, inf); // NaN bounds: no information
    return I(lo, hi);
}

/// True when every projected control point lies strictly on one side of some line through the
/// origin (directions x, y, x ± y and the centroid's): the sub-patch misses the ray.
bool excluded(const Net& n)
{
    double cx = 0, cy = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            cx += 0.5 * (n.c[0][i][j].inf() + n.c[0][i][j].sup());
            cy += 0.5 * (n.c[1][i][j].inf() + n.c[1][i][j].sup());
        }
    const double dirs[5][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}, {cx, cy}};
    for (const auto& dir : dirs) {
        if (!(std::isfinite(dir[0]) && std::isfinite(dir[1])) || (dir[0] == 0 && dir[1] == 0)) continue;
        bool pos = true, neg = true;
        for (int i = 0; i < 4 && (pos || neg); ++i)
            for (int j = 0; j < 4; ++j) {
                const I s = I(dir[0]) * n.c[0][i][j] + I(dir[1]) * n.c[1][i][j];
                pos = pos && s.inf() > 0;
                neg = neg && s.sup() < 0;
            }
        if (pos || neg) return true;
    }
    return false;
}

struct Box {
    double u0, u1, v0, v1;
};

enum class KOutcome { none, unique, unknown };

/// One Krawczyk step on X (root parameters, evaluated on the root net). unique: K ⊂ int X (exactly
/// one root of the polynomial map in X, and it lies in K); none: K ∩ X = ∅ (no root in X).
KOutcome krawczyk(const Net& root, const Box& x, Box& k)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    k = Box{nan, nan, nan, nan};
    const I U(x.u0, x.u1), V(x.v0, x.v1);
    const double um = 0.5 * (x.u0 + x.u1), vm = 0.5 * (x.v0 + x.v1);
    if (!(um >= x.u0 && um <= x.u1 && vm >= x.v0 && vm <= x.v1)) return KOutcome::unknown;
    const I F0 = eval<4, 4>(root.c[0], I(um), I(vm)), F1 = eval<4, 4>(root.c[1], I(um), I(vm));
    const I J00 = deriv_u(root.c[0], U, V), J01 = deriv_v(root.c[0], U, V);
    const I J10 = deriv_u(root.c[1], U, V), J11 = deriv_v(root.c[1], U, V);
    const auto mid = [](const I& a) { return 0.5 * (a.inf() + a.sup()); };
    const double m00 = mid(J00), m01 = mid(J01), m10 = mid(J10), m11 = mid(J11);
    const double det = m00 * m11 - m01 * m10;
    if (!(std::isfinite(det) && det != 0)) return KOutcome::unknown;
    const I y00(m11 / det), y01(-m01 / det), y10(-m10 / det), y11(m00 / det);
    const I du = U - I(um), dv = V - I(vm);
    const I ku = I(um) - (y00 * F0 + y01 * F1) + (I(1) - (y00 * J00 + y01 * J10)) * du - (y00 * J01 + y01 * J11) * dv;
    const I kv = I(vm) - (y10 * F0 + y11 * F1) - (y10 * J00 + y11 * J10) * du + (I(1) - (y10 * J01 + y11 * J11)) * dv;
    k = Box{ku.inf(), ku.sup(), kv.inf(), kv.sup()};
    if (!(k.u0 <= k.u1 && k.v0 <= k.v1)) return KOutcome::unknown; // NaN
    if (k.u1 < x.u0 || k.u0 > x.u1 || k.v1 < x.v0 || k.v0 > x.v1) return KOutcome::none;
    if (k.u0 > x.u0 && k.u1 < x.u1 && k.v0 > x.v0 && k.v1 < x.v1) return KOutcome::unique;
    return KOutcome::unknown;
}

/// A proven root box is accepted once no narrower than this in u and v (measured: converged boxes
/// are 1e-15..1e-13 wide on the teapot; wider ones come from a stalled, linearly converging
/// iteration and are refined by subdivision instead).
constexpr double converged_width = 0x1p-36;

struct Node {
    Net net;
    Box box;
    int depth;
    double t_lo;
    int patch;
};

/// Heap order: the smallest t_lo on top.
struct FartherFirst {
    bool operator()(const Node& a, const Node& b) const noexcept { return a.t_lo > b.t_lo; }
};

/// What one patch contributes: its closest certified root and the lowest t of its undecided boxes.
struct PatchResult {
    bool valid = true;
    bool certified = false;
    double lo = inf, hi = inf; // closest certified root: t* in [min lo, min hi]
    Box root{0, 0, 0, 0};
    double undecided = inf;    // lower t bound of every unresolved box
    std::uint32_t boxes = 0;
    bool budget = false;
};

struct Frame {
    double t0, t1;
    I dd;
};

I t_of(const I& w, const Frame& f) { return w / f.dd; }

/// The patch in the ray frame (inside an UpwardScope): n1 ⊥ d exactly (components of d), n2 =
/// n1 × d enclosed, coordinates n1·(P - e), n2·(P - e), d·(P - e).
Net project(const RayInput& ray, const BezierPatchInput& p)
{
    const double* d = ray.direction;
    int k = 0;
    for (int a = 1; a < 3; ++a)
        if (std::fabs(d[a]) > std::fabs(d[k])) k = a;
    const double n1[3] = {k == 2 ? 0.0 : d[1], k == 2 ? d[2] : -d[0], k == 2 ? -d[1] : 0.0};
    const I n2[3] = {I(n1[1]) * I(d[2]) - I(n1[2]) * I(d[1]), I(n1[2]) * I(d[0]) - I(n1[0]) * I(d[2]),
                     I(n1[0]) * I(d[1]) - I(n1[1]) * I(d[0])};
    Net root;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            I q[3];
            for (int a = 0; a < 3; ++a) q[a] = I(p.P[i][j][a]) - I(ray.origin[a]);
            root.c[0][i][j] = I(n1[0]) * q[0] + I(n1[1]) * q[1] + I(n1[2]) * q[2];
            root.c[1][i][j] = n2[0] * q[0] + n2[1] * q[1] + n2[2] * q[2];
            root.c[2][i][j] = I(d[0]) * q[0] + I(d[1]) * q[1] + I(d[2]) * q[2];
        }
    return root;
}

/// Best-first search over the boxes of all patches, smallest t lower bound first (inside an
/// UpwardScope); stops when the next box starts beyond the closest certified root's upper bound.
std::vector<PatchResult> search(const RayInput& ray, const std::vector<BezierPatchInput>& ps, const Frame& f,
                                const BezierOracleOptions& o)
{
    std::vector<PatchResult> rs(ps.size());
    std::vector<Net> roots(ps.size());
    std::vector<Node> heap;
    for (std::size_t k = 0; k < ps.size(); ++k) {
        if (!is_valid(ps[k])) {
            rs[k].valid = false;
            continue;
        }
        roots[k] = project(ray, ps[k]);
        heap.push_back(Node{roots[k], Box{0, 1, 0, 1}, 0, t_of(w_hull(roots[k]), f).inf(), int(k)});
    }
    std::make_heap(heap.begin(), heap.end(), FartherFirst{});
    double best_hi = inf;
    std::uint32_t total = 0;
    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), FartherFirst{});
        const Node n = heap.back();
        heap.pop_back();
        if (n.t_lo > best_hi) break; // every remaining box starts beyond the closest root
        if (total >= o.max_boxes) { // budget: every pending box is unresolved
            rs[std::size_t(n.patch)].undecided = std::min(rs[std::size_t(n.patch)].undecided, n.t_lo);
            rs[std::size_t(n.patch)].budget = true;
            for (const Node& m : heap) {
                rs[std::size_t(m.patch)].undecided = std::min(rs[std::size_t(m.patch)].undecided, m.t_lo);
                rs[std::size_t(m.patch)].budget = true;
            }
            break;
        }
        ++total;
        PatchResult& r = rs[std::size_t(n.patch)];
        const Net& root = roots[std::size_t(n.patch)];
        ++r.boxes;
        const I T = t_of(w_hull(n.net), f);
        if (!(T.sup() > f.t0) || !(T.inf() <= f.t1)) continue;
        if (excluded(n.net)) continue;
        // Existence proof on the box grown by a quarter of its width on every side.
        const double gu = 0.25 * (n.box.u1 - n.box.u0), gv = 0.25 * (n.box.v1 - n.box.v0);
        Box x{n.box.u0 - gu, n.box.u1 + gu, n.box.v0 - gv, n.box.v1 + gv}, kb;
        const KOutcome ko = krawczyk(root, x, kb);
        if (ko == KOutcome::none) continue;
        bool refine = ko == KOutcome::unique;
        if (ko == KOutcome::unique) {
            x = kb;
            for (int it = 0; it < 12; ++it) { // shrink: the root stays in X ∩ K(X)
                Box k2;
                if (krawczyk(root, x, k2) == KOutcome::none || !(k2.u0 <= k2.u1 && k2.v0 <= k2.v1)) break;
                const Box y{std::max(x.u0, k2.u0), std::min(x.u1, k2.u1), std::max(x.v0, k2.v0), std::min(x.v1, k2.v1)};
                if (!(y.u0 <= y.u1 && y.v0 <= y.v1)) break;
                const bool progress = (y.u1 - y.u0) < 0.75 * (x.u1 - x.u0) || (y.v1 - y.v0) < 0.75 * (x.v1 - x.v0);
                x = y;
                if (!progress) break;
            }
            // A stalled iteration on a box still wider than converged_width (J too loose over it):
            // quarter the node instead; its children's smaller boxes converge.
            if (x.u1 < 0 || x.u0 > 1 || x.v1 < 0 || x.v0 > 1) continue; // the grown box's only root is off the patch
            refine = !(x.u1 - x.u0 <= converged_width && x.v1 - x.v0 <= converged_width) && n.depth < o.max_depth;
        }
        if (ko == KOutcome::unique && !refine) {
            const bool inside = x.u0 >= 0 && x.u1 <= 1 && x.v0 >= 0 && x.v1 <= 1;
            // t over the root box by the mean-value form: w(x̃) + w_u(X)(U - ũ) + w_v(X)(V - ṽ).
            const double um = 0.5 * (x.u0 + x.u1), vm = 0.5 * (x.v0 + x.v1);
            const I U(x.u0, x.u1), V(x.v0, x.v1);
            const I Tr = t_of(eval<4, 4>(root.c[2], I(um), I(vm)) + deriv_u(root.c[2], U, V) * (U - I(um)) +
                                  deriv_v(root.c[2], U, V) * (V - I(vm)),
                              f);
            if (!(Tr.sup() > f.t0) || !(Tr.inf() <= f.t1)) continue; // not in the ray interval
            if (inside && Tr.inf() > f.t0 && Tr.sup() <= f.t1) {
                r.certified = true;
                r.lo = std::min(r.lo, Tr.inf());
                if (Tr.sup() < r.hi) {
                    r.hi = Tr.sup();
                    r.root = x;
                }
                best_hi = std::min(best_hi, Tr.sup());
            } else {
                r.undecided = std::min(r.undecided, Tr.inf()); // on ∂[0,1]² or at t_min'/t_max'
            }
            continue;
        }
        if (n.depth >= o.max_depth) {
            r.undecided = std::min(r.undecided, T.inf());
            continue;
        }
        Net a, b, c[4];
        split_u(n.net, a, b);
        split_v(a, c[0], c[1]);
        split_v(b, c[2], c[3]);
        const double um = 0.5 * (n.box.u0 + n.box.u1), vm = 0.5 * (n.box.v0 + n.box.v1);
        const Box boxes[4] = {{n.box.u0, um, n.box.v0, vm}, {n.box.u0, um, vm, n.box.v1},
                              {um, n.box.u1, n.box.v0, vm}, {um, n.box.u1, vm, n.box.v1}};
        for (int q = 0; q < 4; ++q) {
            heap.push_back(Node{c[q], boxes[q], n.depth + 1, t_of(w_hull(c[q]), f).inf(), n.patch});
            std::push_heap(heap.begin(), heap.end(), FartherFirst{});
        }
    }
    return rs;
}

BezierAnswer combine(const std::vector<PatchResult>& rs)
{
    BezierAnswer a;
    double lo = inf, hi = inf, und = inf;
    int best = -1, und_patch = -1;
    for (std::size_t i = 0; i < rs.size(); ++i) {
        const PatchResult& r = rs[i];
        a.boxes += r.boxes;
        if (r.certified) {
            lo = std::min(lo, r.lo);
            if (r.hi < hi) {
                hi = r.hi;
                best = int(i);
            }
        }
        if (r.undecided < und) {
            und = r.undecided;
            und_patch = int(i);
        }
        a.budget = a.budget || r.budget;
    }
    if (und <= hi && und_patch >= 0) {
        a.outcome = BezierOutcome::undecided;
        a.t_lo = std::min(und, lo);
        a.t_hi = hi;
        a.patch = und < lo ? und_patch : best;
        a.budget = rs[std::size_t(und_patch)].budget;
        return a;
    }
    if (best < 0) {
        a.outcome = BezierOutcome::miss;
        return a;
    }
    a.outcome = BezierOutcome::hit;
    a.t_lo = lo;
    a.t_hi = hi;
    a.patch = best;
    const Box& b = rs[std::size_t(best)].root;
    a.u_lo = b.u0;
    a.u_hi = b.u1;
    a.v_lo = b.v0;
    a.v_hi = b.v1;
    a.budget = false;
    return a;
}

void check_patch_precision(const BezierPatchInput& p, Precision precision)
{
    detail::check_precision(&p.P[0][0][0], 48, precision);
}

} // namespace

bool is_valid(const BezierPatchInput& patch)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(patch.P[i][j][k])) return false;
    return true;
}

BezierAnswer solve_bezier_set(const RayInput& ray, const std::vector<BezierPatchInput>& patches, Precision precision,
                              const BezierOracleOptions& options)
{
    detail::NearestScope nearest;
    detail::check_ray_precision(ray, precision);
    for (const auto& p : patches) check_patch_precision(p, precision);
    BezierAnswer a;
    double t0 = 0, t1 = 0;
    const detail::RayState state = detail::clamp_ray(ray, precision, t0, t1);
    if (state == detail::RayState::invalid) return a;
    a.outcome = BezierOutcome::miss;
    if (state == detail::RayState::empty) return a;
    std::vector<PatchResult> rs;
    {
        detail::UpwardScope up;
        const I dd = I(ray.direction[0]) * I(ray.direction[0]) + I(ray.direction[1]) * I(ray.direction[1]) +
                     I(ray.direction[2]) * I(ray.direction[2]);
        const Frame f{t0, t1, dd};
        rs = search(ray, patches, f, options);
    }
    return combine(rs);
}

BezierAnswer solve_bezier(const RayInput& ray, const BezierPatchInput& patch, Precision precision,
                          const BezierOracleOptions& options)
{
    detail::NearestScope nearest;
    if (!is_valid(patch)) {
        detail::check_ray_precision(ray, precision);
        return BezierAnswer{};
    }
    return solve_bezier_set(ray, std::vector<BezierPatchInput>{patch}, precision, options);
}

std::pair<double, double> bezier_ray_point_distance(const RayInput& ray, const BezierPatchInput& p, double t, double u,
                                                    double v)
{
    detail::NearestScope nearest;
    detail::UpwardScope up;
    double lo = 0, hi = 0;
    for (int k = 0; k < 3; ++k) {
        I c[4][4];
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) c[i][j] = I(p.P[i][j][k]);
        const I diff = I(ray.origin[k]) + I(t) * I(ray.direction[k]) - eval<4, 4>(c, I(u), I(v));
        const double a = diff.inf(), b = diff.sup();
        if (std::isnan(a) || std::isnan(b)) return {inf, inf};
        const double alo = (a > 0) ? a : (b < 0 ? -b : 0.0);
        const double ahi = std::max(std::fabs(a), std::fabs(b));
        lo = std::max(lo, alo);
        hi = std::max(hi, ahi);
    }
    return {lo, hi};
}

} // namespace rayproof::oracle
