// conformance/oracle/planar_box.cpp — exact ray–box classification (the slab method of Kay &
// Kajiya 1986, decided exactly: pairwise comparisons of slab parameters instead of rounded
// max/min), exact entry/exit parameters and the first boundary point.
#include <cmath>
#include <optional>
#include <vector>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::I;
using detail::Ring;

namespace {

// The slab parameter (b - e_k)/d_k of axis k with d_k != 0, or ±inf (inf != 0) for an infinite
// bound b; `enc` encloses a finite value.
struct SlabParam {
    int inf = 0;
    int axis = 0;
    double b = 0;
    I enc;
};

class BoxQuery {
public:
    BoxQuery(const RayInput& r, const double lo[3], const double hi[3]) : r_(r)
    {
        empty_ = false;
        for (int k = 0; k < 3; ++k) {
            if (lo[k] > hi[k]) empty_ = true; // an empty box
            const double d = r.direction[k], e = r.origin[k];
            if (d == 0.0) {                       // +0 or -0: the slab condition lo <= e <= hi, exactly
                if (!(lo[k] <= e && e <= hi[k])) empty_ = true;
                continue;
            }
            near_.push_back(param(k, d > 0 ? lo[k] : hi[k]));
            far_.push_back(param(k, d > 0 ? hi[k] : lo[k]));
        }
        const detail::UpwardScope up;
        for (std::vector<SlabParam>* v : {&near_, &far_})
            for (SlabParam& p : *v)
                if (p.inf == 0) p.enc = (I(p.b) - I(r.origin[p.axis])) / I(r.direction[p.axis]);
    }

    // No axis empties the line's intersection (and lo <= hi everywhere).
    bool slabs_nonempty() const { return !empty_; }
    const std::vector<SlabParam>& nears() const { return near_; }
    const std::vector<SlabParam>& fars() const { return far_; }

    // Exact sign of p - q.
    int compare(const SlabParam& p, const SlabParam& q) const
    {
        if (p.inf != 0 || q.inf != 0) return p.inf == q.inf ? 0 : (p.inf > q.inf ? 1 : -1);
        if (p.enc.sup() < q.enc.inf()) return -1;
        if (p.enc.inf() > q.enc.sup()) return 1;
        // (bp - ep)/dp - (bq - eq)/dq = ((bp - ep)·dq - (bq - eq)·dp) / (dp·dq)
        const double dp = r_.direction[p.axis], dq = r_.direction[q.axis];
        const Ring x = (Ring(p.b) - Ring(r_.origin[p.axis])) * Ring(dq) - (Ring(q.b) - Ring(r_.origin[q.axis])) * Ring(dp);
        return detail::ring_sign(x) * (dp > 0 ? 1 : -1) * (dq > 0 ? 1 : -1);
    }
    // Exact sign of p - x for a finite x.
    int compare(const SlabParam& p, double x) const
    {
        if (p.inf != 0) return p.inf;
        const int a = detail::above(p.enc, x);
        if (a > 0) return 1;
        if (a < 0 && p.enc.sup() < x) return -1;
        const double d = r_.direction[p.axis];
        const Ring v = Ring(p.b) - Ring(r_.origin[p.axis]) - Ring(x) * Ring(d);
        return detail::ring_sign(v) * (d > 0 ? 1 : -1);
    }

    // The segment (t0, t1] ([t0, t1] when closed) meets the box: every near <= every far,
    // every far > t0 (>= t0), every near <= t1.
    bool meets(double t0, double t1, bool closed) const
    {
        if (empty_) return false;
        for (const SlabParam& f : far_) {
            const int c = compare(f, t0);
            if (closed ? c < 0 : c <= 0) return false;
        }
        for (const SlabParam& n : near_)
            if (compare(n, t1) > 0) return false;
        for (const SlabParam& n : near_)
            for (const SlabParam& f : far_)
                if (n.axis != f.axis && compare(n, f) > 0) return false;
        return true;
    }

private:
    const RayInput& r_;
    bool empty_ = false;
    std::vector<SlabParam> near_, far_;

    SlabParam param(int k, double b) const
    {
        SlabParam p;
        p.axis = k;
        p.b = b;
        if (std::isinf(b)) p.inf = (b > 0) == (r_.direction[k] > 0) ? 1 : -1;
        return p;
    }
};

bool box_valid(const double lo[3], const double hi[3])
{
    for (int k = 0; k < 3; ++k)
        if (std::isnan(lo[k]) || std::isnan(hi[k])) return false;
    return true;
}

void check_box_precision(const RayInput& r, const double lo[3], const double hi[3], Precision precision)
{
    detail::check_ray_precision(r, precision);
    detail::check_precision(lo, 3, precision);
    detail::check_precision(hi, 3, precision);
}

// Exact extended value of a slab parameter.
ExtendedRational extended(const RayInput& r, const SlabParam& p)
{
    ExtendedRational x;
    x.infinity = p.inf;
    if (p.inf == 0)
        x.value = ExactRoot((Gmpq(p.b) - Gmpq(r.origin[p.axis])) / Gmpq(r.direction[p.axis]));
    return x;
}

} // namespace

PlanarVerdict classify_box(const RayInput& ray, const double lo[3], const double hi[3], Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    check_box_precision(ray, lo, hi, precision);
    double t0 = 0, t1 = 0;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    if (rs == detail::RayState::invalid || !box_valid(lo, hi)) return PlanarVerdict::invalid;
    if (rs == detail::RayState::empty) return PlanarVerdict::miss;
    const BoxQuery q(ray, lo, hi);
    return q.meets(t0, t1, false) ? PlanarVerdict::hit : PlanarVerdict::miss;
}

bool box_overlaps_exact(const RayInput& ray, const double lo[3], const double hi[3], Precision precision,
                        bool closed_segment)
{
    const detail::NearestScope clean;
    check_box_precision(ray, lo, hi, precision);
    double t0 = 0, t1 = 0;
    if (!box_valid(lo, hi)) return false;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    if (rs != detail::RayState::ok) return false;
    return BoxQuery(ray, lo, hi).meets(t0, t1, closed_segment);
}

BoxAnswer solve_box(const RayInput& ray, const double lo[3], const double hi[3], Precision precision)
{
    const detail::NearestScope clean;
    check_box_precision(ray, lo, hi, precision);
    BoxAnswer out;
    double t0 = 0, t1 = 0;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    if (rs == detail::RayState::invalid || !box_valid(lo, hi)) return out;
    out.verdict = PlanarVerdict::miss;
    const BoxQuery q(ray, lo, hi);
    if (!q.slabs_nonempty()) return out;
    // Exact enter = max of the nears, exit = min of the fars (direction != 0: both non-empty),
    // selected by the filtered exact comparisons; only the two extremes are built as rationals.
    const SlabParam* enter = &q.nears().front();
    for (const SlabParam& p : q.nears())
        if (q.compare(p, *enter) > 0) enter = &p;
    const SlabParam* exit = &q.fars().front();
    for (const SlabParam& p : q.fars())
        if (q.compare(p, *exit) < 0) exit = &p;
    out.enter = extended(ray, *enter);
    out.exit = extended(ray, *exit);
    out.line_meets = q.compare(*enter, *exit) <= 0;
    if (!out.line_meets || rs == detail::RayState::empty) return out;
    if (!(q.compare(*exit, t0) > 0 && q.compare(*enter, t1) <= 0)) return out;
    out.verdict = PlanarVerdict::hit;
    out.from_inside = q.compare(*enter, t0) <= 0;
    const ExtendedRational& b = out.from_inside ? out.exit : out.enter;
    if (q.compare(out.from_inside ? *exit : *enter, t1) > 0) return out; // inside up to t_max': no boundary
    out.boundary = true; // b is finite: t0 < b <= t1
    out.t = b.value;
    const Gmpq& t = b.value.rational_part();
    for (int k = 0; k < 3; ++k) {
        const Gmpq p = Gmpq(ray.origin[k]) + t * Gmpq(ray.direction[k]);
        if (std::isfinite(lo[k]) && p == Gmpq(lo[k])) out.faces |= 1u << (2 * k);
        if (std::isfinite(hi[k]) && p == Gmpq(hi[k])) out.faces |= 1u << (2 * k + 1);
    }
    return out;
}

} // namespace rayproof::oracle
