// conformance/oracle/tests/test_filter.cpp — soundness of the interval filters against exact
// Gmpq signs on inputs with extreme exponents (overflow, underflow, subnormals), and of the
// whole oracle against the slow reference on the same inputs.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "detail/oracle_internal.hpp"
#include "oracle_test_util.hpp"
#include "rng.hpp"
#include "sphere_cases.hpp"

using namespace oracle_test;
namespace detail = rayproof::oracle::detail;

namespace {

// A double with a random sign, significand and exponent drawn from [lo, hi] (subnormals when
// the exponent is below -1022), or one of a few specials.
double extreme(rayproof::cases::Rng& rng, int lo, int hi)
{
    switch (rng.below(16)) {
    case 0: return 0.0;
    case 1: return rng.coin() ? 1.0 : -1.0;
    case 2: return std::numeric_limits<double>::denorm_min();
    case 3: return std::numeric_limits<double>::max() * (rng.coin() ? 1 : -1);
    default: break;
    }
    const int e = lo + int(rng.below(std::uint64_t(hi - lo + 1)));
    const double m = 1.0 + rng.uniform();
    const double v = std::ldexp(m, e); // rounds into the subnormal range when e < -1022
    return rng.coin() ? v : -v;
}

// A case whose parts share a random scale 2^s with a random spread, so that hits are common
// for moderate spreads and the intervals overflow or underflow for extreme ones.
SphereInput random_extreme(rayproof::cases::Rng& rng)
{
    const int s = int(rng.below(2001)) - 1000;
    const int spread = int(rng.below(4)) == 0 ? 600 : 4;
    auto around = [&](int scale) { return extreme(rng, scale - spread, scale + spread); };
    SphereInput in{};
    for (int k = 0; k < 3; ++k) {
        in.origin[k] = rng.below(3) == 0 ? around(s) : std::ldexp(rng.uniform(-1, 1), s);
        in.center[k] = rng.below(3) == 0 ? around(s) : std::ldexp(rng.uniform(-1, 1), s);
        in.direction[k] = rng.below(3) == 0 ? around(0) : rng.uniform(-1, 1);
    }
    in.radius = std::abs(rng.below(2) == 0 ? around(s) : std::ldexp(rng.uniform(0.1, 1.0), s));
    in.t_min = rng.below(2) == 0 ? 0.0 : (rng.coin() ? -inf : around(s));
    in.t_max = rng.below(2) == 0 ? inf : std::abs(around(s));
    if (std::isnan(in.t_min) || !(in.t_min < in.t_max)) in.t_min = -inf;
    return in;
}

} // namespace

TEST_CASE("certain interval signs equal the exact signs, extreme exponents included", "[filter]")
{
    rayproof::cases::Rng rng(2024);
    int certain = 0, total = 0;
    for (int n = 0; n < 20000; ++n) {
        const SphereInput in = random_extreme(rng);
        if (!rayproof::oracle::is_valid(in)) continue;
        const double t0 = std::max(in.t_min, -std::numeric_limits<double>::max());
        const double t1 = std::min(in.t_max, std::numeric_limits<double>::max());
        detail::FilterSigns s;
        int sign_f0 = detail::uncertain, sign_g0 = detail::uncertain, disc = detail::uncertain;
        {
            detail::UpwardScope up;
            const detail::I a = detail::interval_dd(in.direction);
            const detail::IntervalQuery q(in.origin, in.direction, a, in.center, in.radius);
            s = detail::filter_signs(q, in.direction, t0, t1);
            disc = detail::certain_sign(q.disc);
            sign_f0 = detail::certain_sign(q.f(in.direction, t0));
            sign_g0 = detail::certain_sign(q.g(t0));
        }
        const detail::ExactQuery x(in.origin, in.direction, in.center, in.radius);
        const int exact[5] = {x.sign_disc(), x.sign_f(t0), x.sign_g(t0), x.sign_f(t1), x.sign_g(t1)};
        const int filtered[5] = {disc, sign_f0, sign_g0, s.f1, s.g1};
        for (int k = 0; k < 5; ++k) {
            ++total;
            if (filtered[k] == detail::uncertain) continue;
            ++certain;
            REQUIRE(filtered[k] == exact[k]);
        }
    }
    CHECK(certain > total / 2);
}

TEST_CASE("oracle agrees with the slow reference on extreme-exponent cases", "[filter]")
{
    rayproof::cases::Rng rng(77);
    int hits = 0;
    for (int n = 0; n < 6000; ++n) {
        const SphereInput in = random_extreme(rng);
        const auto a = rayproof::oracle::solve(in, Precision::float64);
        if (!rayproof::oracle::is_valid(in)) {
            REQUIRE(a.verdict == Verdict::invalid);
            continue;
        }
        const Reference r = reference(in, Precision::float64);
        REQUIRE(a.verdict == r.verdict);
        if (r.verdict != Verdict::miss) {
            ++hits;
            REQUIRE(rayproof::oracle::compare(a.root, r.root) == 0);
        }
    }
    CHECK(hits > 100);
}

#if defined(__SSE2__) || defined(__x86_64__)
TEST_CASE("the caller's FTZ/DAZ and rounding mode are neither used nor changed", "[filter]")
{
    const double s = 0x1p-1072; // subnormal inputs and a subnormal root
    const SphereInput in = make_input({0.25 * s, -0.5 * s, -5 * s}, {0, 0, 1}, {0, 0, 0}, s);
    const auto want = rayproof::oracle::solve(in, Precision::float64);
    REQUIRE(want.verdict == Verdict::hit_near);
    const double want_t = rayproof::oracle::to_double(want.root);
    const double want_err = rayproof::oracle::ulp_error(want.root, 4 * s, Precision::float64);

    const unsigned saved = _mm_getcsr();
    const unsigned hostile = (saved & ~0x6000u) | 0x8040u | _MM_ROUND_DOWN; // FTZ, DAZ, round down
    _mm_setcsr(hostile);
    const auto got = rayproof::oracle::solve(in, Precision::float64);
    const double got_t = rayproof::oracle::to_double(got.root);
    const double got_err = rayproof::oracle::ulp_error(got.root, 4 * s, Precision::float64);
    const unsigned after = _mm_getcsr();
    _mm_setcsr(saved);

    CHECK((after & ~0x3Fu) == (hostile & ~0x3Fu)); // control bits restored (status flags aside)
    REQUIRE(got.verdict == Verdict::hit_near);
    CHECK(rayproof::oracle::compare(got.root, want.root) == 0);
    CHECK(got_t == want_t);
    CHECK(got_err == want_err);
}
#endif

TEST_CASE("concurrent calls from two threads give the sequential answers", "[filter]")
{
    std::vector<SphereInput> in;
    for (const auto& k : rayproof::cases::grazing<double>(3000, 5)) in.push_back(from_case(k.ray, k.sphere));
    rayproof::cases::Rng rng(5);
    for (int n = 0; n < 3000; ++n) in.push_back(random_extreme(rng));
    std::vector<rayproof::oracle::SphereAnswer> want;
    for (const SphereInput& k : in) want.push_back(rayproof::oracle::solve(k, Precision::float64));
    bool same[2] = {true, true};
    auto work = [&](int id) {
        for (std::size_t i = 0; i < in.size(); ++i) {
            const auto a = rayproof::oracle::solve(in[i], Precision::float64);
            if (a.verdict != want[i].verdict || rayproof::oracle::compare(a.root, want[i].root) != 0 ||
                rayproof::oracle::to_double(a.root) != rayproof::oracle::to_double(want[i].root))
                same[id] = false;
        }
    };
    std::thread other(work, 1);
    work(0);
    other.join();
    CHECK(same[0]);
    CHECK(same[1]);
}
