// lib/tests/test_method_consistency.cpp — properties every method must keep on random valid
// cases: occluded == intersect.has_value(), finite t inside the interval, and (certified) the
// exact classification with a t_error that encloses the exact root.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace rayproof_test;

TEMPLATE_TEST_CASE("all methods: occluded equals intersect has_value on random cases",
                   "[sphere][consistency]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 2);
    int hits = 0, misses = 0;
    for (int i = 0; i < 20000; ++i) {
        const auto [r, s] = random_case<T>(rng);
        for_each_method([&, &r = r, &s = s](auto m) {
            const auto h = rayproof::intersect(r, s, m);
            const bool occ = rayproof::occluded(r, s, m);
            if (occ != h.has_value()) {
                INFO("case " << i << " method " << decltype(m)::name << "  " << describe(r, s));
                CHECK(occ == h.has_value());
            }
            (h ? hits : misses)++;
        });
    }
    CAPTURE(hits, misses);
    CHECK(hits > 1000);
    CHECK(misses > 1000);
}

TEMPLATE_TEST_CASE("all methods: reported t is finite and inside the interval",
                   "[sphere][consistency]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 3);
    for (int i = 0; i < 20000; ++i) {
        const auto [r, s] = random_case<T>(rng);
        for_each_method([&, &r = r, &s = s](auto m) {
            const auto h = rayproof::intersect(r, s, m);
            if (!h) return;
            const bool is_certified =
                std::is_same_v<std::decay_t<decltype(m)>, rayproof::sphere_method::Certified>;
            // Plain forms select roots with in_interval, so t lies in (t_min, t_max] exactly;
            // certified may round onto t_min (hit.hpp) but stays within t_error of the interval.
            bool ok = finite(h->t);
            if (!is_certified) ok = ok && h->t > r.t_min && h->t <= r.t_max;
            else
                ok = ok && double(h->t) + double(h->t_error) >= double(r.t_min) &&
                     double(h->t) - double(h->t_error) <= double(r.t_max);
            if (!ok) {
                INFO("case " << i << " method " << decltype(m)::name << " t=" << h->t << " err="
                             << h->t_error << "  " << describe(r, s));
                CHECK(ok);
            }
        });
    }
}

TEMPLATE_TEST_CASE("certified: exact classification and enclosing t_error on random cases",
                   "[certified][consistency]", float, double)
{
    using T = TestType;
    const std::uint64_t seed = test_seed();
    CAPTURE(seed);
    Rng rng(seed, 4);
    int near = 0, far = 0, bounded = 0;
    for (int i = 0; i < 20000; ++i) {
        const auto [r, s] = random_case<T>(rng);
        const auto h = rayproof::intersect(r, s, rayproof::sphere_method::certified);
        const auto o = exact_outcome(r, s);
        if (!certified_hit_is_exact(r, s, h)) {
            INFO("case " << i << " exact " << outcome_name(o) << " certified "
                         << (h ? "hit t=" : "miss") << (h ? h->t : T(0)) << " err="
                         << (h ? h->t_error : T(0)) << "  " << describe(r, s));
            CHECK(false);
        }
        near += o == rayproof::detail::SphereOutcome::hit_near;
        far += o == rayproof::detail::SphereOutcome::hit_far;
        bounded += h && finite(h->t_error);
    }
    CAPTURE(near, far, bounded);
    CHECK(near > 1000);
    CHECK(far > 100);
    CHECK(bounded == near + far); // every certified hit carries a finite bound on these inputs
}
