// fuzz/torus_fuzz.cpp — differential ray–torus fuzzing against the certified torus oracle.
//
// Always checked (a violation prints the case and aborts, which libFuzzer reports as a crash),
// for every method (torus_method::naive, yuksel, polished) in float and double:
//   - occluded() == intersect().has_value();
//   - a hit has a finite t in (t_min, t_max] and a finite normal of unit length within
//     kNormalUnitBound (unit_vector's six roundings in T, γ_8(T); polished narrows a W-unit
//     vector to T: one more rounding per component, inside the same bound), and t equals the
//     first root of torus_roots() (docs/numerics_torus.md: intersect takes the first root);
//   - invalid input (the oracle's exact validity rule) is a miss and has no roots;
//   - torus_roots(): at most 4 roots, sorted, finite, inside (t_min, t_max];
//   - the CSG leaf (csg/primitive_spans.hpp, append_spans(Torus)) gives a well-formed span list
//     of at most two spans, none for invalid input.
// No torus method claims anything exact ("measured only", docs/numerics_torus.md), so the
// classification against the oracle's exact verdict, and t against the certified first root
// (2^-20 relative; more than 1 ULP by the certified lower bound), are statistics only,
// printed at exit. The oracle runs on the structured and aimed modes only (its Sturm sequences
// on raw bit patterns with exponents near ±1000 cost seconds).
//
// Input layout: byte 0 = mode (mod 4): 0 raw IEEE bit patterns, 1 structured m·2^e, 2-3 aimed
// (small dyadics at a common scale, the direction aimed exactly at a feature point of the torus:
// the centre, a point of the equators or of the tube's top circle along a coordinate axis — exact
// for axis-aligned tori —, with an optional ULP nudge). Then the float and the double case:
// [aimed: u8 E, u8 target], centre, axis, R, r, origin, direction (aimed: none), t_min, t_max
// (non-raw: t_max 0 means +inf).
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include <rayproof/csg/primitive_spans.hpp>
#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/torus/intersect.hpp>

#include "fuzz_input.hpp"
#include "torus_oracle.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::Reader;

enum class Mode { raw, structured, aimed };

template <class T>
struct Case {
    Mode mode = Mode::raw;
    Torus<T> torus;
    Ray<T> ray;
};

template <class T>
T value(Reader& r, Mode mode, int scale)
{
    if (mode == Mode::raw) return r.raw<T>();
    if (mode == Mode::structured) return static_cast<T>(r.structured());
    return static_cast<T>(r.small(scale));
}

// A feature point for aimed rays: the centre, or centre + s·e_k (s = ±R, ±(R ± r)) or
// centre + R e_k ± r e_j.
template <class T>
Vec3<T> target(const Torus<T>& t, unsigned sel)
{
    Vec3<T> p = t.center;
    const int k = int(sel % 3), j = int((sel / 3) % 3);
    const T sign = (sel / 9) % 2 ? T(-1) : T(1);
    switch ((sel / 18) % 5) {
    case 0: break;
    case 1: p[k] += sign * (t.major + t.minor); break;
    case 2: p[k] += sign * (t.major - t.minor); break;
    case 3: p[k] += sign * t.major; break;
    default:
        p[k] += t.major;
        p[j] += sign * t.minor;
        break;
    }
    return p;
}

template <class T>
Case<T> decode(Reader& r, Mode mode)
{
    Case<T> c;
    c.mode = mode;
    const int scale = mode == Mode::aimed ? r.scale<T>() : 0;
    const unsigned sel = mode == Mode::aimed ? r.u8() : 0;
    const unsigned nudge = mode == Mode::aimed ? r.u8() : 0;
    for (int i = 0; i < 3; ++i) c.torus.center[i] = value<T>(r, mode, scale);
    for (int i = 0; i < 3; ++i) c.torus.axis[i] = value<T>(r, mode, scale);
    c.torus.major = value<T>(r, mode, scale);
    c.torus.minor = value<T>(r, mode, scale);
    for (int i = 0; i < 3; ++i) c.ray.origin[i] = value<T>(r, mode, scale);
    if (mode == Mode::aimed) {
        c.ray.direction = target(c.torus, sel) - c.ray.origin;
        const int k = int(nudge >> 2) % 3;
        c.ray.direction[k] = fuzz::nudge(c.ray.direction[k], nudge & 3);
    } else {
        for (int i = 0; i < 3; ++i) c.ray.direction[i] = value<T>(r, mode, scale);
    }
    c.ray.t_min = mode == Mode::raw ? r.raw<T>() : static_cast<T>(r.structured());
    const T tmax = mode == Mode::raw ? r.raw<T>() : static_cast<T>(r.structured());
    c.ray.t_max = (mode != Mode::raw && tmax == T(0)) ? std::numeric_limits<T>::infinity() : tmax;
    return c;
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s, %s): %s\n", method, std::is_same_v<T, float> ? "float" : "double", what);
    std::fprintf(stderr,
                 "  center    %a %a %a\n  axis      %a %a %a\n  major %a  minor %a\n  origin    %a %a %a\n"
                 "  direction %a %a %a\n  t_min %a  t_max %a\n",
                 double(c.torus.center.x), double(c.torus.center.y), double(c.torus.center.z), double(c.torus.axis.x),
                 double(c.torus.axis.y), double(c.torus.axis.z), double(c.torus.major), double(c.torus.minor),
                 double(c.ray.origin.x), double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.direction.x),
                 double(c.ray.direction.y), double(c.ray.direction.z), double(c.ray.t_min), double(c.ray.t_max));
    std::abort();
}

/// Differential statistics (no contract), per method (naive, yuksel, polished): printed at exit.
struct Stats {
    std::atomic<unsigned long long> compared[3] = {}, class_mismatch[3] = {}, t_off[3] = {}, agreed[3] = {},
                                                   over_1ulp[3] = {};
    ~Stats()
    {
        if (compared[0] == 0) return;
        static const char* const names[3] = {"naive", "yuksel", "polished"};
        std::fprintf(stderr, "fuzz_torus (statistics; no method claims exactness):");
        for (int m = 0; m < 3; ++m)
            std::fprintf(stderr,
                         " %s %llu compared / %llu misclassified / %llu t off > 2^-20 rel / %llu of %llu agreeing hits "
                         "> 1 ULP (certified lower bound);",
                         names[m], compared[m].load(), class_mismatch[m].load(), t_off[m].load(), over_1ulp[m].load(),
                         agreed[m].load());
        std::fputc('\n', stderr);
    }
};
template <class M>
constexpr int method_index = std::is_same_v<M, torus_method::Naive> ? 0 : std::is_same_v<M, torus_method::Yuksel> ? 1 : 2;
Stats stats;

template <class T>
constexpr double kNormalUnitBound = double(detail::gamma<T>(8)) + double(detail::gamma<double>(4));

template <class T>
bool all_finite(const Case<T>& c)
{
    for (int i = 0; i < 3; ++i)
        if (!finite(c.torus.center[i]) || !finite(c.torus.axis[i]) || !finite(c.ray.origin[i]) ||
            !finite(c.ray.direction[i]))
            return false;
    return finite(c.torus.major) && finite(c.torus.minor) && c.ray.t_min == c.ray.t_min && c.ray.t_max == c.ray.t_max;
}

template <class T, class Method>
void check_method(const Case<T>& c, Method method, bool valid, const ro::TorusAnswer* exact)
{
    using M = Method;
    const auto h = intersect(c.ray, c.torus, method);
    if (occluded(c.ray, c.torus, method) != h.has_value()) fail(M::name, "occluded != intersect", c);
    const TorusRoots<T> tr = torus_roots(c.ray, c.torus, method);
    if (tr.count < 0 || tr.count > 4) fail(M::name, "torus_roots count out of range", c);
    for (int i = 0; i < tr.count; ++i) {
        const T t = tr.t[static_cast<std::size_t>(i)];
        if (!finite(t) || !(t > c.ray.t_min && t <= c.ray.t_max)) fail(M::name, "torus_roots root outside the window", c);
        if (i > 0 && !(tr.t[static_cast<std::size_t>(i - 1)] <= t)) fail(M::name, "torus_roots not sorted", c);
    }
    if (!valid && tr.count != 0) fail(M::name, "torus_roots for invalid input", c);
    if (h.has_value() != (tr.count > 0)) fail(M::name, "intersect disagrees with torus_roots", c);
    if (h) {
        if (!valid) fail(M::name, "hit on an invalid input", c);
        if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
            fail(M::name, "hit with a non-finite t or normal", c);
        if (!(h->t > c.ray.t_min && h->t <= c.ray.t_max)) fail(M::name, "t outside (t_min, t_max]", c);
        if (h->t != tr.t[0]) fail(M::name, "intersect t is not the first root of torus_roots", c);
        const double len = std::sqrt(double(h->normal.x) * double(h->normal.x) + double(h->normal.y) * double(h->normal.y) +
                                     double(h->normal.z) * double(h->normal.z));
        if (!(std::abs(len - 1) <= kNormalUnitBound<T>)) fail(M::name, "normal not unit", c);
    }
    // The CSG leaf.
    SpanList<T> s;
    append_spans(c.ray, c.torus, 0, s, method);
    if (!is_well_formed(s)) fail(M::name, "CSG torus spans not well formed", c);
    if (s.size() > 2) fail(M::name, "CSG torus: more than two spans", c);
    if (!valid && !s.empty()) fail(M::name, "CSG torus spans for invalid input", c);

    if (!exact) return;
    constexpr int mi = method_index<M>;
    ++stats.compared[mi];
    const bool exact_hit = exact->verdict == ro::CurvedVerdict::hit;
    if (exact_hit != h.has_value()) {
        ++stats.class_mismatch[mi];
        return;
    }
    if (!h) return;
    if (!ro::within(exact->t, double(h->t), 0x1p-20 * std::abs(double(h->t)))) ++stats.t_off[mi];
    ++stats.agreed[mi];
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    if (ro::ulp_error_bounds(exact->t, double(h->t), prec).lower > 1) ++stats.over_1ulp[mi];
}

template <class T>
void check(const Case<T>& c)
{
    ro::RayInput in{};
    ro::TorusInput ti{};
    for (int i = 0; i < 3; ++i) {
        in.origin[i] = double(c.ray.origin[i]);
        in.direction[i] = double(c.ray.direction[i]);
        ti.center[i] = double(c.torus.center[i]);
        ti.axis[i] = double(c.torus.axis[i]);
    }
    in.t_min = double(c.ray.t_min);
    in.t_max = double(c.ray.t_max);
    ti.major = double(c.torus.major);
    ti.minor = double(c.torus.minor);
    const bool valid = ro::is_valid(in) && ro::is_valid(ti);
    ro::TorusAnswer ans;
    const ro::TorusAnswer* exact = nullptr;
    if (valid && c.mode != Mode::raw && all_finite(c)) {
        ans = ro::solve_torus(in, ti, std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64);
        exact = &ans;
    }
    check_method(c, torus_method::naive, valid, exact);
    check_method(c, torus_method::yuksel, valid, exact);
    check_method(c, torus_method::polished, valid, exact);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Reader r(data, size);
    const unsigned m = r.u8() % 4;
    const Mode mode = m == 0 ? Mode::raw : m == 1 ? Mode::structured : Mode::aimed;
    check(decode<float>(r, mode));
    check(decode<double>(r, mode));
    return 0;
}
