// fuzz/slab_fuzz.cpp — differential ray–box fuzzing (slab tests and the box primitive) against
// the exact oracle.
//
// Every method must keep its declared contract on every input (box/*.hpp, hit.hpp):
//   all methods: slab_test(make_ray_slabs(ray), box) == slab_interval(...).nonempty(); an invalid
//                ray (the oracle's verdict invalid) or an empty box (is_empty: lo > hi, NaN) is a
//                miss of slab_test and of intersect; intersect never hits with a non-finite t
//                or normal, a reported t lies in [t_min, t_max]; occluded() == intersect().has_value();
//   robust, inside its domain (valid ray, non-empty box, every non-zero direction component with
//                1/d_i finite and normal, every finite bound - origin finite in T):
//                - conservative: slab_test is true whenever the exact closed segment
//                  {o + t d : t_min' <= t <= t_max'} meets the closed box (box_overlaps_exact with
//                  closed_segment = true; t_max = +inf meaning the largest finite T);
//                - slab_interval contains the exact [entry, exit] ∩ [t_min', t_max'] (solve_box);
//                - intersect reports a hit whenever the exact first boundary point in
//                  (t_min', t_max'] exists (solve_box: boundary), and a finite t_error (a
//                  "proven" hit) means that point exists and |t - t_exact| <= t_error.
// A broken contract prints the case and aborts, which libFuzzer reports as a crash.
//
// Input layout: byte 0 selects the decoding (mode = byte 0 mod 4), then the float case and the
// double case follow. Short inputs are zero-padded.
//   0 raw:        14 IEEE bit patterns (lo, hi, origin, direction, t_min, t_max).
//   1 structured: the same 14 values as m·2^e from (int16 m, int8 e) triples (t_max 0 -> +inf).
//   2, 3 aimed:   lo, hi small dyadics m·2^(e+E) (int8 m, e in [-4, 3]; E in [-64, 63] for
//                 float, [-512, 508] for double), sorted per axis unless a flag keeps them as
//                 drawn (empty boxes); the ray aimed exactly at a corner, an edge midpoint or a
//                 face centre at t = k = 2^j (origin = target - k·direction), with forced ±0
//                 direction components (rays in face planes: 0·inf), one-ULP origin nudges,
//                 interval ends at or next to k, and optionally bounds replaced by ±inf after
//                 aiming (slabs extending forever).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>

#include <rayproof/rayproof.hpp>

#include "fuzz_input.hpp"
#include "planar_oracle.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::nudge;
using fuzz::Reader;

template <class T>
struct Case {
    Ray<T> ray;
    Box<T> box;
};

/// Aimed mode: the ray passes exactly (up to the optional ULP nudges) through a corner, an edge
/// midpoint or a face centre of the box at t = k.
template <class T>
Case<T> decode_aimed(Reader& r)
{
    Case<T> c;
    const int scale = r.scale<T>();
    for (int i = 0; i < 3; ++i) c.box.lo[i] = static_cast<T>(r.small(scale));
    for (int i = 0; i < 3; ++i) c.box.hi[i] = static_cast<T>(r.small(scale));
    const unsigned flags = r.u8();
    if ((flags & 7) != 7) // mostly non-empty boxes; 1 in 8 keeps the bounds as drawn
        for (int i = 0; i < 3; ++i)
            if (c.box.hi[i] < c.box.lo[i]) std::swap(c.box.lo[i], c.box.hi[i]);
    const Vec3<T> mid = (c.box.lo + c.box.hi) * T(0.5);
    const unsigned sel = r.u8() % 26;
    Vec3<T> target;
    if (sel < 8) { // corner: bit i selects hi_i
        for (int i = 0; i < 3; ++i) target[i] = (sel >> i) & 1 ? c.box.hi[i] : c.box.lo[i];
    } else if (sel < 20) { // edge midpoint: along axis a, the other two at lo/hi
        const int a = int(sel - 8) / 4, s = int(sel - 8) % 4;
        const int b0 = (a + 1) % 3, b1 = (a + 2) % 3;
        target[a] = mid[a];
        target[b0] = (s & 1) ? c.box.hi[b0] : c.box.lo[b0];
        target[b1] = (s & 2) ? c.box.hi[b1] : c.box.lo[b1];
    } else { // face centre
        const int k = int(sel - 20) / 2;
        target = mid;
        target[k] = (sel - 20) % 2 ? c.box.hi[k] : c.box.lo[k];
    }
    const int dscale = scale + int(r.u8() % 9) - 4;
    Vec3<T> d;
    for (int i = 0; i < 3; ++i) d[i] = static_cast<T>(r.small(dscale));
    const unsigned zero = r.u8();
    if (zero >= 96) // force components to +0 / -0: axis-parallel rays, rays in face planes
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
    const unsigned ib = r.u8();
    if (ib >= 192) // bounds extending forever (after aiming: the target stays finite)
        for (int i = 0; i < 3; ++i) {
            if (ib & (1u << i)) c.box.lo[i] = -inf;
            if (ib & (8u << i)) c.box.hi[i] = inf;
        }
    return c;
}

template <class T>
Case<T> decode(Reader& r, int mode)
{
    if (mode >= 2) return decode_aimed<T>(r);
    const bool structured = mode == 1;
    T v[14];
    for (T& x : v) x = structured ? static_cast<T>(r.structured()) : r.raw<T>();
    Case<T> c;
    c.box.lo = {v[0], v[1], v[2]};
    c.box.hi = {v[3], v[4], v[5]};
    c.ray.origin = {v[6], v[7], v[8]};
    c.ray.direction = {v[9], v[10], v[11]};
    c.ray.t_min = v[12];
    c.ray.t_max = (structured && v[13] == T(0)) ? std::numeric_limits<T>::infinity() : v[13];
    return c;
}

template <class T>
void print_case(const Case<T>& c)
{
    std::fprintf(stderr, "  lo        %a %a %a\n  hi        %a %a %a\n", double(c.box.lo.x), double(c.box.lo.y),
                 double(c.box.lo.z), double(c.box.hi.x), double(c.box.hi.y), double(c.box.hi.z));
    std::fprintf(stderr, "  origin    %a %a %a\n  direction %a %a %a\n  t_min %a  t_max %a\n", double(c.ray.origin.x),
                 double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.direction.x),
                 double(c.ray.direction.y), double(c.ray.direction.z), double(c.ray.t_min), double(c.ray.t_max));
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s, %s): %s\n", method, std::is_same_v<T, float> ? "float" : "double", what);
    print_case(c);
    std::abort();
}

template <class T>
[[noreturn]] void fail_interval(const char* method, const char* what, const Case<T>& c, const SlabInterval<T>& s)
{
    std::fprintf(stderr, "  slab_interval: t_near %a  t_far %a\n", double(s.t_near), double(s.t_far));
    fail(method, what, c);
}

template <class T>
[[noreturn]] void fail_hit(const char* method, const char* what, const Case<T>& c, const Hit<T>& h)
{
    std::fprintf(stderr, "  hit: t %a  t_error %a  normal %a %a %a\n", double(h.t), double(h.t_error),
                 double(h.normal.x), double(h.normal.y), double(h.normal.z));
    fail(method, what, c);
}

/// The domain of box_method::Robust's conservative contract (box/robust.hpp).
template <class T>
bool robust_domain(const Case<T>& c)
{
    if (!is_valid(c.ray) || is_empty(c.box)) return false;
    for (int i = 0; i < 3; ++i) {
        const T d = c.ray.direction[i];
        if (d != T(0)) {
            // 1/max <= |d_i| <= 1/min_normal: 1/d_i finite and normal (in T, and in long double so
            // that a rounding of 1/d_i onto the range's ends does not widen the domain).
            const T inv = T(1) / d;
            const long double inv_wide = std::fabs(1.0L / static_cast<long double>(d));
            const long double max = std::numeric_limits<T>::max(), min_normal = std::numeric_limits<T>::min();
            if (!std::isnormal(inv) || !(inv_wide <= max) || !(inv_wide >= min_normal)) return false;
        }
        for (const T b : {c.box.lo[i], c.box.hi[i]})
            if (finite(b) && !finite(T(b - c.ray.origin[i]))) return false;
    }
    return true;
}

/// a <= b for an exact extended rational a and a double b (false for a NaN b).
bool le(const ro::ExtendedRational& a, double b)
{
    if (std::isnan(b)) return false;
    if (a.infinity != 0) return a.infinity < 0 || b == std::numeric_limits<double>::infinity();
    return ro::compare(a.value, b) <= 0;
}

/// a >= b for an exact extended rational a and a double b (false for a NaN b).
bool ge(const ro::ExtendedRational& a, double b)
{
    if (std::isnan(b)) return false;
    if (a.infinity != 0) return a.infinity > 0 || b == -std::numeric_limits<double>::infinity();
    return ro::compare(a.value, b) >= 0;
}

ro::ExtendedRational ext(double x)
{
    ro::ExtendedRational e;
    e.value = ro::ExactRoot(x);
    return e;
}

/// Exact comparison of extended rationals: -1, 0, +1.
int cmp(const ro::ExtendedRational& a, const ro::ExtendedRational& b)
{
    if (a.infinity != 0 || b.infinity != 0) return (a.infinity > b.infinity) - (a.infinity < b.infinity);
    return ro::compare(a.value, b.value);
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
    const double lo[3] = {double(c.box.lo.x), double(c.box.lo.y), double(c.box.lo.z)};
    const double hi[3] = {double(c.box.hi.x), double(c.box.hi.y), double(c.box.hi.z)};
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    const ro::BoxAnswer ans = ro::solve_box(in, lo, hi, prec);
    const bool overlap_closed = ro::box_overlaps_exact(in, lo, hi, prec, true);
    const bool no_hit = ans.verdict == ro::PlanarVerdict::invalid || is_empty(c.box);
    const RaySlabs<T> slabs = make_ray_slabs(c.ray);

    auto common = [&](auto method) {
        using M = decltype(method);
        const SlabInterval<T> s = slab_interval(slabs, c.box, method);
        const bool st = slab_test(slabs, c.box, method);
        if (st != s.nonempty()) fail_interval(M::name, "slab_test != slab_interval().nonempty()", c, s);
        if (st && no_hit) fail_interval(M::name, "slab_test true on an invalid ray or empty box", c, s);
        const auto h = intersect(c.ray, c.box, method);
        if (occluded(c.ray, c.box, method) != h.has_value()) fail(M::name, "occluded != intersect", c);
        if (h) {
            if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
                fail_hit(M::name, "hit with a non-finite t or normal", c, *h);
            if (no_hit) fail_hit(M::name, "hit on an invalid ray or empty box", c, *h);
            if (!(h->t >= c.ray.t_min && h->t <= c.ray.t_max)) fail_hit(M::name, "t outside [t_min, t_max]", c, *h);
        }
        return std::make_pair(s, h);
    };
    common(box_method::naive);
    const auto [s, h] = common(box_method::robust);
    if (!robust_domain(c)) return;
    if (overlap_closed && !s.nonempty()) fail_interval("robust", "slab_test false miss of the closed segment", c, s);
    if (ans.line_meets) {
        // The exact [entry, exit] ∩ [t_min', t_max'] (clamped as make_ray_slabs does).
        const double big = double(std::numeric_limits<T>::max());
        const ro::ExtendedRational t0 = ext(std::max(in.t_min, -big)), t1 = ext(std::min(in.t_max, big));
        const ro::ExtendedRational& lower = cmp(ans.enter, t0) > 0 ? ans.enter : t0;
        const ro::ExtendedRational& upper = cmp(ans.exit, t1) < 0 ? ans.exit : t1;
        if (cmp(lower, upper) <= 0 && !(ge(lower, double(s.t_near)) && le(upper, double(s.t_far))))
            fail_interval("robust", "slab_interval does not contain the exact interval", c, s);
    }
    if (ans.boundary && !h) fail("robust", "false miss of the first boundary point", c);
    if (h && finite(h->t_error)) {
        if (!ans.boundary) fail_hit("robust", "proven hit (finite t_error) but no exact boundary point", c, *h);
        if (!ro::within(ans.t, double(h->t), double(h->t_error))) fail_hit("robust", "t outside t_error", c, *h);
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
