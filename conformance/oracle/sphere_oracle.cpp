// conformance/oracle/sphere_oracle.cpp — exact classification of single ray–sphere cases.
#include <algorithm>
#include <optional>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

namespace {

void check_input_precision(const SphereInput& in, Precision precision)
{
    const double values[] = {in.origin[0], in.origin[1], in.origin[2], in.direction[0], in.direction[1],
                             in.direction[2], in.center[0], in.center[1], in.center[2], in.radius,
                             in.t_min, in.t_max};
    detail::check_precision(values, 12, precision);
}

// The verdict of a valid case on (t0, t1] (t0 < t1, both finite): interval signs first, then
// exact signs from `exact` (built on first need) for whatever the decision needs and the
// intervals left uncertain.
Verdict classify_valid(const SphereInput& in, double t0, double t1, std::optional<detail::ExactQuery>& exact)
{
    detail::FilterSigns s;
    {
        detail::UpwardScope up;
        const detail::I a = detail::interval_dd(in.direction);
        const detail::IntervalQuery q(in.origin, in.direction, a, in.center, in.radius);
        s = detail::filter_signs(q, in.direction, t0, t1);
    }
    if (s.disc < 0) return Verdict::miss;
    const int interval_sign[5] = {s.disc, s.f0, s.g0, s.f1, s.g1};
    auto sign = [&](int k) {
        if (interval_sign[k] != detail::uncertain) return interval_sign[k];
        if (!exact) exact.emplace(in.origin, in.direction, in.center, in.radius);
        switch (k) {
        case 0: return exact->sign_disc();
        case 1: return exact->sign_f(t0);
        case 2: return exact->sign_g(t0);
        case 3: return exact->sign_f(t1);
        default: return exact->sign_g(t1);
        }
    };
    return detail::decide(sign);
}

// Validity, precision check and clamp; returns false (with the verdict) when no root search is
// needed.
bool prepare(const SphereInput& in, Precision precision, Verdict& verdict, double& t0, double& t1)
{
    check_input_precision(in, precision);
    if (!is_valid(in)) {
        verdict = Verdict::invalid;
        return false;
    }
    const double big = detail::max_of(precision);
    t0 = std::max(in.t_min, -big);
    t1 = std::min(in.t_max, big);
    if (!(t0 < t1)) { // e.g. t_min = maxT, t_max = +inf: the clamped interval is empty
        verdict = Verdict::miss;
        return false;
    }
    return true;
}

} // namespace

bool is_valid(const SphereInput& in)
{
    return detail::ray_is_valid(in.origin, in.direction, in.t_min, in.t_max) &&
           detail::sphere_is_valid(in.center, in.radius);
}

Verdict classify(const SphereInput& in, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    Verdict v = Verdict::invalid;
    double t0 = 0, t1 = 0;
    if (!prepare(in, precision, v, t0, t1)) return v;
    std::optional<detail::ExactQuery> exact;
    return classify_valid(in, t0, t1, exact);
}

SphereAnswer solve(const SphereInput& in, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    SphereAnswer answer;
    double t0 = 0, t1 = 0;
    if (!prepare(in, precision, answer.verdict, t0, t1)) return answer;
    std::optional<detail::ExactQuery> exact;
    answer.verdict = classify_valid(in, t0, t1, exact);
    if (answer.verdict == Verdict::hit_near || answer.verdict == Verdict::hit_far) {
        if (!exact) exact.emplace(in.origin, in.direction, in.center, in.radius);
        answer.root = exact->root(answer.verdict);
    }
    return answer;
}

} // namespace rayproof::oracle
