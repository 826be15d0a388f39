// fuzz/triangle_fuzz.cpp — differential ray–triangle fuzzing against the exact oracle.
//
// Every method must keep its declared contract on every input (triangle/*.hpp, hit.hpp):
//   all methods: never a hit with a non-finite t or normal; a reported t lies in [t_min, t_max];
//                occluded() == intersect().has_value(); invalid inputs (the oracle's verdict
//                invalid: NaN, inf, zero direction, !(t_min < t_max)) are misses;
//   certified:   classification equal to the oracle's (solve_triangle); |t - t_exact| <= t_error;
//                t_error <= 2^-45·|t| + 1 ULP of t;
//   watertight:  where t_error is finite, |t - t_exact| <= t_error with t_exact the exact
//                parameter of the ORIGINAL triangle's plane, whether or not the oracle calls the
//                case a hit (its classification is not exact by contract and is not compared);
//                a finite t_error with no exact plane parameter (d·N == 0) breaks the contract.
// A broken contract prints the case and aborts, which libFuzzer reports as a crash.
//
// Input layout: byte 0 selects the decoding (mode = byte 0 mod 4), then the float case and the
// double case follow, each decoded the same way. Short inputs are zero-padded.
//   0 raw:        17 IEEE bit patterns (v0, v1, v2, origin, direction, t_min, t_max) — NaNs,
//                 infinities, subnormals, overflow.
//   1 structured: the same 17 values as m·2^e from (int16 m, int8 e) triples (t_max 0 -> +inf).
//   2, 3 aimed:   vertices are small dyadics m·2^(e+E) (int8 m, e in [-4, 3], a common scale
//                 E in [-64, 63] for float, [-512, 508] for double: the wide and exact paths of
//                 over- and underflowing products); the ray is aimed at a vertex, an edge
//                 midpoint, a point k/8 along an edge or an interior point: origin = target -
//                 k·direction exactly (k = 2^j, j in [-3, 3]), so the exact hit is at t = k;
//                 direction components may
//                 be forced to +0 or -0 (axis-parallel rays), origin components nudged one ULP,
//                 and t_min / t_max taken from {0, ±k, k's neighbours, 2k, ±inf}: rays exactly
//                 through edges and vertices, and interval ends exactly at the hit.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

#include <rayproof/rayproof.hpp>

#include "fuzz_input.hpp"
#include "planar_oracle.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::nudge;
using fuzz::Reader;
using fuzz::ulp_at;

template <class T>
struct Case {
    Ray<T> ray;
    Triangle<T> tri;
};

/// Aimed mode: the ray passes exactly (up to the optional ULP nudges) through a vertex, an edge
/// point or an interior point of the triangle at t = k.
template <class T>
Case<T> decode_aimed(Reader& r)
{
    Case<T> c;
    const int scale = r.scale<T>();
    Vec3<T> v[3];
    for (auto& p : v)
        for (int i = 0; i < 3; ++i) p[i] = static_cast<T>(r.small(scale));
    c.tri = Triangle<T>{v[0], v[1], v[2]};
    const unsigned sel = r.u8();
    const unsigned a = sel % 3, b = (sel % 3 + 1) % 3;
    Vec3<T> target;
    switch ((sel / 3) % 4) {
    case 0: target = v[a]; break;
    case 1: target = (v[a] + v[b]) * T(0.5); break;
    case 2: target = v[a] + (v[b] - v[a]) * (T(1 + (sel / 12) % 7) / T(8)); break;
    default: target = (v[a] + v[b] + T(2) * v[3 - a - b]) * T(0.25); break;
    }
    const int dscale = scale + int(r.u8() % 9) - 4;
    Vec3<T> d;
    for (int i = 0; i < 3; ++i) d[i] = static_cast<T>(r.small(dscale));
    const unsigned zero = r.u8();
    if (zero >= 128) // force components to +0 / -0: axis-parallel rays, ±0 components
        for (int i = 0; i < 3; ++i)
            if (zero & (1u << i)) d[i] = (zero & (8u << i)) ? T(-0.0) : T(0);
    const T k = std::ldexp(T(1), int(r.u8() % 7) - 3);
    c.ray.direction = d;
    c.ray.origin = target - k * d;
    const unsigned nb = r.u8();
    if (nb >= 192)
        for (int i = 0; i < 3; ++i) c.ray.origin[i] = nudge(c.ray.origin[i], (nb >> (2 * i)) & 3u);
    const unsigned tb = r.u8();
    constexpr T inf = std::numeric_limits<T>::infinity();
    const T t_mins[6] = {T(0), -inf, k, detail::next_down(k), -k, T(0)};
    const T t_maxs[6] = {inf, k, detail::next_up(k), T(2) * k, detail::next_down(k), inf};
    c.ray.t_min = t_mins[tb % 6];
    c.ray.t_max = t_maxs[(tb / 6) % 6];
    return c;
}

template <class T>
Case<T> decode(Reader& r, int mode)
{
    if (mode >= 2) return decode_aimed<T>(r);
    const bool structured = mode == 1;
    T v[17];
    for (T& x : v) x = structured ? static_cast<T>(r.structured()) : r.raw<T>();
    Case<T> c;
    c.tri.v0 = {v[0], v[1], v[2]};
    c.tri.v1 = {v[3], v[4], v[5]};
    c.tri.v2 = {v[6], v[7], v[8]};
    c.ray.origin = {v[9], v[10], v[11]};
    c.ray.direction = {v[12], v[13], v[14]};
    c.ray.t_min = v[15];
    // Structured inputs keep the common intervals reachable: t_max byte pattern 0 -> +inf.
    c.ray.t_max = (structured && v[16] == T(0)) ? std::numeric_limits<T>::infinity() : v[16];
    return c;
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s, %s): %s\n", method, std::is_same_v<T, float> ? "float" : "double", what);
    const Vec3<T>* v[3] = {&c.tri.v0, &c.tri.v1, &c.tri.v2};
    for (int i = 0; i < 3; ++i)
        std::fprintf(stderr, "  v%d        %a %a %a\n", i, double(v[i]->x), double(v[i]->y), double(v[i]->z));
    std::fprintf(stderr, "  origin    %a %a %a\n  direction %a %a %a\n  t_min %a  t_max %a\n", double(c.ray.origin.x),
                 double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.direction.x),
                 double(c.ray.direction.y), double(c.ray.direction.z), double(c.ray.t_min), double(c.ray.t_max));
    std::abort();
}

template <class T>
[[noreturn]] void fail_hit(const char* method, const char* what, const Case<T>& c, const Hit<T>& h)
{
    std::fprintf(stderr, "  hit: t %a  t_error %a  normal %a %a %a\n", double(h.t), double(h.t_error),
                 double(h.normal.x), double(h.normal.y), double(h.normal.z));
    fail(method, what, c);
}

ro::Point3 point(const Vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }
ro::Point3 point(const Vec3<double>& v) { return {v.x, v.y, v.z}; }

/// The exact parameter N·(v0 - e)/(d·N) of the line with the triangle's plane, N = (v1-v0)×(v2-v0)
/// in rationals; nullopt when d·N == 0 (edge-on ray or degenerate triangle). Finite inputs only.
std::optional<ro::ExactRoot> plane_parameter(const ro::RayInput& ray, const ro::Point3& a, const ro::Point3& b,
                                             const ro::Point3& c)
{
    using Q = CGAL::Gmpq;
    Q e1[3], e2[3], n[3];
    for (int i = 0; i < 3; ++i) {
        e1[i] = Q(b[i]) - Q(a[i]);
        e2[i] = Q(c[i]) - Q(a[i]);
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    Q s(0), t(0);
    for (int i = 0; i < 3; ++i) {
        s += Q(ray.direction[i]) * n[i];
        t += n[i] * (Q(a[i]) - Q(ray.origin[i]));
    }
    if (s == Q(0)) return std::nullopt;
    return ro::ExactRoot(t / s);
}

template <class T>
void check(const Case<T>& c)
{
    ro::RayInput in{};
    for (int i = 0; i < 3; ++i) {
        in.origin[i] = double(c.ray.origin[i]);
        in.direction[i] = double(c.ray.direction[i]);
    }
    in.t_min = double(c.ray.t_min);
    in.t_max = double(c.ray.t_max);
    const ro::Point3 p0 = point(c.tri.v0), p1 = point(c.tri.v1), p2 = point(c.tri.v2);
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    const ro::TriangleAnswer ans = ro::solve_triangle(in, p0, p1, p2, prec);
    const bool exact_hit = ans.verdict == ro::PlanarVerdict::hit;

    auto common = [&](auto method) {
        using M = decltype(method);
        const auto h = intersect(c.ray, c.tri, method);
        if (occluded(c.ray, c.tri, method) != h.has_value()) fail(M::name, "occluded != intersect", c);
        if (h) {
            if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
                fail_hit(M::name, "hit with a non-finite t or normal", c, *h);
            if (ans.verdict == ro::PlanarVerdict::invalid) fail_hit(M::name, "hit on an invalid input", c, *h);
            if (!(h->t >= c.ray.t_min && h->t <= c.ray.t_max)) fail_hit(M::name, "t outside [t_min, t_max]", c, *h);
        }
        return h;
    };
    common(triangle_method::moller_trumbore);

    // watertight: the bound against the exact plane parameter of the original triangle.
    if (const auto h = common(triangle_method::watertight); h && finite(h->t_error)) {
        const std::optional<ro::ExactRoot> t_exact = exact_hit ? std::optional<ro::ExactRoot>(ans.t)
                                                               : plane_parameter(in, p0, p1, p2);
        if (!t_exact) fail_hit("watertight", "finite t_error but d·N == 0 exactly (no plane parameter)", c, *h);
        if (!ro::within(*t_exact, double(h->t), double(h->t_error)))
            fail_hit("watertight", "t outside t_error of the exact plane parameter", c, *h);
    }

    // certified: exact classification, proven and tight bound.
    const auto h = common(triangle_method::certified);
    if (h.has_value() != exact_hit) {
        if (h) fail_hit("certified", "false hit", c, *h);
        fail("certified", "false miss", c);
    }
    if (h) {
        if (!ro::within(ans.t, double(h->t), double(h->t_error))) fail_hit("certified", "t outside t_error", c, *h);
        if (!(double(h->t_error) <= 0x1p-45 * std::abs(double(h->t)) + ulp_at(h->t)))
            fail_hit("certified", "t_error > 2^-45 |t| + 1 ULP", c, *h);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Reader r(data, size);
    const int mode = r.u8() % 4;
    check(decode<float>(r, mode));
    check(decode<double>(r, mode));
    return 0;
}
