// conformance/oracle/closest.cpp — exact closest hit of one ray over a set of spheres, with
// rigorous bounding-ball pruning over a depth-first preorder hierarchy.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

namespace {

using detail::I;

constexpr double inf = std::numeric_limits<double>::infinity();

struct SphereRef {
    double c[3];
    double r;
};

SphereRef sphere_at(const SphereSet& s, std::size_t i) { return {{s.cx[i], s.cy[i], s.cz[i]}, s.r[i]}; }

} // namespace

// ---- SphereIndex ----------------------------------------------------------------------------

SphereIndex::SphereIndex(SphereSet set) : set_(std::move(set))
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    const std::size_t n = set_.r.size();
    if (set_.cx.size() != n || set_.cy.size() != n || set_.cz.size() != n)
        throw std::invalid_argument("rayproof::oracle: SphereSet vectors differ in length");
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::invalid_argument("rayproof::oracle: SphereSet too large");
    bound_.assign(n, inf);
    if (set_.subtree_end.empty()) return;
    const std::vector<std::uint32_t>& end = set_.subtree_end;
    if (end.size() != n) throw std::invalid_argument("rayproof::oracle: subtree_end has the wrong length");
    // Nesting: every range is non-empty, within [i, n), and the children of i (reached by
    // j = i + 1, end[j], ...) tile [i + 1, end[i]) with ranges inside it.
    for (std::size_t i = 0; i < n; ++i) {
        if (end[i] <= i || end[i] > n) throw std::invalid_argument("rayproof::oracle: bad subtree_end");
        for (std::size_t j = i + 1; j < end[i]; j = end[j])
            if (end[j] <= j || end[j] > end[i])
                throw std::invalid_argument("rayproof::oracle: subtree_end ranges do not nest");
    }
    // Containing balls: radius >= |c_j - c_i| + r_j over valid j of the subtree, upward rounded.
    detail::UpwardScope up;
    for (std::size_t i = 0; i < n; ++i) {
        if (end[i] == i + 1) continue; // a leaf is its own ball
        const SphereRef si = sphere_at(set_, i);
        if (!detail::sphere_is_valid(si.c, si.r)) continue; // no centre to bound about: +inf
        double bound = 0;
        for (std::size_t j = i; j < end[i]; ++j) {
            const SphereRef sj = sphere_at(set_, j);
            if (!detail::sphere_is_valid(sj.c, sj.r)) continue;
            const I dist = CGAL::sqrt(CGAL::square(I(sj.c[0]) - I(si.c[0])) + CGAL::square(I(sj.c[1]) - I(si.c[1])) +
                                      CGAL::square(I(sj.c[2]) - I(si.c[2])));
            const double reach = (dist + I(sj.r)).sup();
            bound = std::isnan(reach) ? inf : std::max(bound, reach);
        }
        bound_[i] = bound;
    }
}

// ---- closest --------------------------------------------------------------------------------

namespace {

// Inside an upward scope: true only if the closed segment [t0, t1] of the ray is proven
// disjoint from the closed ball (c, radius): the line misses it (D < 0), or t0 is past the far
// root (f(t0) > 0, g(t0) >= 0), or t1 is before the near root (f(t1) > 0, g(t1) <= 0).
bool ball_disjoint(const double e[3], const double d[3], const I& a, const double c[3], double radius,
                   double t0, double t1)
{
    const detail::IntervalQuery q(e, d, a, c, radius);
    if (detail::certain_sign(q.disc) == -1) return true;
    const int g0 = detail::certain_sign(q.g(t0));
    if ((g0 == 0 || g0 == 1) && detail::certain_sign(q.f(d, t0)) == 1) return true;
    const int g1 = detail::certain_sign(q.g(t1));
    return (g1 == 0 || g1 == -1) && detail::certain_sign(q.f(d, t1)) == 1;
}

class Search {
public:
    Search(const double e[3], const double d[3], double t0, double t1, const SphereSet& set)
        : e_(e), d_(d), t0_(t0), t1_(t1), set_(set)
    {
    }

    // Inside an upward scope: the sphere traversal.
    void run(const SphereIndex& index)
    {
        a_ = detail::interval_dd(d_);
        const std::size_t n = index.size();
        const bool tree = index.has_hierarchy();
        for (std::size_t i = 0; i < n;) {
            const double limit = best_ >= 0 ? std::min(t1_, hi_) : t1_;
            if (tree && set_.subtree_end[i] > i + 1 && std::isfinite(index.bound_radius(i))) {
                const SphereRef s = sphere_at(set_, i);
                if (ball_disjoint(e_, d_, a_, s.c, index.bound_radius(i), t0_, limit)) {
                    i = set_.subtree_end[i];
                    continue;
                }
            }
            test(i, limit);
            ++i;
        }
    }

    ClosestAnswer answer()
    {
        ClosestAnswer out;
        if (best_ < 0) return out;
        out.index = best_;
        out.root = exact_root_of_best();
        out.tie = tie_;
        return out;
    }

private:
    const double* e_;
    const double* d_;
    double t0_, t1_;
    const SphereSet& set_;
    I a_;
    int best_ = -1;
    Verdict best_verdict_ = Verdict::miss;
    double lo_ = 0, hi_ = 0; // enclosure of the best root
    std::optional<ExactRoot> best_root_;
    bool tie_ = false;

    ExactRoot exact_root(std::size_t i, Verdict v) const
    {
        const SphereRef s = sphere_at(set_, i);
        return detail::ExactQuery(e_, d_, s.c, s.r).root(v);
    }
    const ExactRoot& exact_root_of_best()
    {
        if (!best_root_) best_root_ = exact_root(static_cast<std::size_t>(best_), best_verdict_);
        return *best_root_;
    }

    // Classify sphere i on (t0, limit] (its first root in (t0, t1] counts only if <= the best
    // root's upper bound, and a first root in (t0, limit] is its first root in (t0, t1]); then
    // merge it into the best through enclosures, exactly when they overlap.
    void test(std::size_t i, double limit)
    {
        const SphereRef s = sphere_at(set_, i);
        if (!detail::sphere_is_valid(s.c, s.r)) return;
        const detail::IntervalQuery q(e_, d_, a_, s.c, s.r);
        const detail::FilterSigns f = detail::filter_signs(q, d_, t0_, limit);
        if (f.disc < 0) return;
        const int interval_sign[5] = {f.disc, f.f0, f.g0, f.f1, f.g1};
        std::optional<detail::ExactQuery> exact;
        auto sign = [&](int k) {
            if (interval_sign[k] != detail::uncertain) return interval_sign[k];
            detail::NearestScope nearest;
            if (!exact) exact.emplace(e_, d_, s.c, s.r);
            switch (k) {
            case 0: return exact->sign_disc();
            case 1: return exact->sign_f(t0_);
            case 2: return exact->sign_g(t0_);
            case 3: return exact->sign_f(limit);
            default: return exact->sign_g(limit);
            }
        };
        const Verdict v = detail::decide(sign);
        if (v == Verdict::miss) return;
        const I root = q.root(v == Verdict::hit_near ? -1 : 1);
        if (best_ < 0 || root.sup() < lo_) {
            take(i, v, root.inf(), root.sup(), std::nullopt);
            return;
        }
        if (root.inf() > hi_) return;
        detail::NearestScope nearest;
        ExactRoot mine = exact_root(i, v);
        const int c = compare(mine, exact_root_of_best());
        if (c < 0) {
            const double l = mine.lower(), h = mine.upper();
            take(i, v, l, h, std::move(mine));
        } else if (c == 0) {
            tie_ = true; // i > best_ (increasing index order): the lower index stays
        }
    }

    void take(std::size_t i, Verdict v, double lo, double hi, std::optional<ExactRoot> root)
    {
        best_ = static_cast<int>(i);
        best_verdict_ = v;
        lo_ = lo;
        hi_ = hi;
        best_root_ = std::move(root);
        tie_ = false;
    }
};

} // namespace

ClosestAnswer closest(const double origin[3], const double direction[3], double t_min, double t_max,
                      const SphereIndex& spheres, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    const double values[] = {origin[0], origin[1], origin[2], direction[0], direction[1], direction[2],
                             t_min, t_max};
    detail::check_precision(values, 8, precision);
    if (!detail::ray_is_valid(origin, direction, t_min, t_max)) return {};
    const double big = detail::max_of(precision);
    const double t0 = std::max(t_min, -big), t1 = std::min(t_max, big);
    if (!(t0 < t1)) return {};
    Search search(origin, direction, t0, t1, spheres.set());
    {
        detail::UpwardScope up;
        search.run(spheres);
    }
    return search.answer();
}

ClosestAnswer closest(const double origin[3], const double direction[3], double t_min, double t_max,
                      const SphereSet& spheres, Precision precision)
{
    return closest(origin, direction, t_min, t_max, SphereIndex(spheres), precision);
}

} // namespace rayproof::oracle
