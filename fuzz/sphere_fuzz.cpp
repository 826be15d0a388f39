// fuzz/sphere_fuzz.cpp — differential ray–sphere fuzzing against the exact oracle.
//
// Every method must keep its declared contract on every input:
//   all methods: never a hit with a non-finite t or normal; occluded() == intersect().has_value();
//                invalid inputs (see rayproof/ray.hpp, sphere/sphere.hpp) are misses;
//   certified:   classification equal to the oracle's; |t - t_exact| <= t_error;
//   may_intersect (bounding-sphere guard): true whenever the exact ray hits the sphere.
// A broken contract prints the case and aborts, which libFuzzer reports as a crash.
//
// Input layout: byte 0 selects the decoding. Even: raw IEEE bit patterns (12 floats, then 12
// doubles: origin, direction, centre, radius, t_min, t_max) — NaNs, infinities, subnormals.
// Odd: "structured" values m·2^e from (int16 m, int8 e) triples, which reach exact tangencies,
// surface origins and exact ties that random bits never do. Short inputs are zero-padded.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

#include <rayproof/rayproof.hpp>

#include "fuzz_input.hpp"
#include "sphere_oracle.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::Reader;

template <class T>
struct Case {
    Ray<T> ray;
    Sphere<T> sphere;
};

template <class T>
Case<T> decode(Reader& r, bool structured)
{
    T v[12];
    for (T& x : v) x = structured ? static_cast<T>(r.structured()) : r.raw<T>();
    Case<T> c;
    c.ray.origin = {v[0], v[1], v[2]};
    c.ray.direction = {v[3], v[4], v[5]};
    c.sphere.center = {v[6], v[7], v[8]};
    c.sphere.radius = v[9];
    c.ray.t_min = v[10];
    // Structured inputs keep the common intervals reachable: t_max byte pattern 0 -> +inf.
    c.ray.t_max = (structured && v[11] == T(0)) ? std::numeric_limits<T>::infinity() : v[11];
    return c;
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s, %s): %s\n", method, std::is_same_v<T, float> ? "float" : "double", what);
    std::fprintf(stderr, "  origin    %a %a %a\n  direction %a %a %a\n  center    %a %a %a\n  radius %a  t_min %a  t_max %a\n",
                 double(c.ray.origin.x), double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.direction.x),
                 double(c.ray.direction.y), double(c.ray.direction.z), double(c.sphere.center.x),
                 double(c.sphere.center.y), double(c.sphere.center.z), double(c.sphere.radius), double(c.ray.t_min),
                 double(c.ray.t_max));
    std::abort();
}

template <class T>
void check(const Case<T>& c)
{
    ro::SphereInput in{};
    for (int i = 0; i < 3; ++i) {
        in.origin[i] = double(c.ray.origin[i]);
        in.direction[i] = double(c.ray.direction[i]);
        in.center[i] = double(c.sphere.center[i]);
    }
    in.radius = double(c.sphere.radius);
    in.t_min = double(c.ray.t_min);
    in.t_max = double(c.ray.t_max);
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    const ro::SphereAnswer ans = ro::solve(in, prec);
    const bool exact_hit = ans.verdict == ro::Verdict::hit_near || ans.verdict == ro::Verdict::hit_far;

    auto common = [&](auto method) {
        using M = decltype(method);
        const auto h = intersect(c.ray, c.sphere, method);
        if (occluded(c.ray, c.sphere, method) != h.has_value()) fail(M::name, "occluded != intersect", c);
        if (h) {
            if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
                fail(M::name, "hit with a non-finite t or normal", c);
            if (ans.verdict == ro::Verdict::invalid) fail(M::name, "hit on an invalid input", c);
        }
        return h;
    };
    common(sphere_method::naive);
    common(sphere_method::geometric);
    common(sphere_method::press);
    common(sphere_method::geometric_press);
    const auto h = common(sphere_method::certified);
    if (h.has_value() != exact_hit) fail("certified", exact_hit ? "false miss" : "false hit", c);
    if (h && !ro::within(ans.root, double(h->t), double(h->t_error))) fail("certified", "t outside t_error", c);
    if (exact_hit && !may_intersect(c.ray, c.sphere)) fail("may_intersect", "false miss of the bounding ball", c);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Reader r(data, size);
    const bool structured = (r.u8() & 1) != 0;
    check(decode<float>(r, structured));
    check(decode<double>(r, structured));
    return 0;
}
