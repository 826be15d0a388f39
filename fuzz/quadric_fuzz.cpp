// fuzz/quadric_fuzz.cpp — differential ray–quadric fuzzing (general quadric, infinite and finite
// cylinder, NFF cone, ellipsoid) against the exact quadric oracle.
//
// Always checked (a violation prints the case and aborts, which libFuzzer reports as a crash),
// for every method (quadric_method::naive, press, geometric) in float and double:
//   - occluded() == intersect().has_value();
//   - a hit has a finite t in (t_min, t_max] and a finite normal of unit length within
//     kNormalUnitBound (unit_vector: scaling division, three squares summed, sqrt, division:
//     six roundings in T, bounded by γ_8(T); the length is measured in double);
//   - invalid input (the oracle's exact validity rules) is a miss, and quadric_roots() reports
//     count 0 with NaN roots;
//   - quadric_roots(): count in {0, 1, 2}; count 2 has t0 <= t1 (no NaN); count 1 has t0 == t1;
//     count 0 has NaN roots;
//   - the CSG leaves (csg/primitive_spans.hpp; Quadric, infinite Cylinder, Ellipsoid) give
//     well-formed span lists with no NaN end and no span for invalid input (a finite cylinder:
//     never a span).
//   - the one proven claim of docs/numerics_quadric.md, the error bound of
//     detail::difference_of_products (float: |r − x| <= (u + 2^-53(1 + u))|x| (+2^-150 for a
//     subnormal x); double: 1.5 ulp(x) on the FMA path, 2^-53|x| + γ_2²(|ab| + |cd|) on Dot2),
//     checked exactly (CGAL::Gmpq) on four of the case's values whenever they are within the
//     stated range.
// No quadric method claims an exact answer ("measured only"), so the classification (hit/miss)
// and t (2^-20 relative) against the exact oracle are statistics only, printed at exit.
//
// Input layout: byte 0 = mode (mod 4): 0 raw IEEE bit patterns, 1 structured m·2^e (int16 m,
// int8 e), 2-3 aimed: small dyadics m·2^(e+E) at a common scale E, the direction aimed exactly at
// a feature point of the shape (a pole, a rim centre, the apex, the quadric's origin). Then the
// float case and the double case, each: u8 kind (mod 5: quadric, infinite cylinder, finite
// cylinder, cone, ellipsoid), [aimed: u8 E, u8 target], 10 shape values, then origin, direction
// (aimed: none; d = target − origin), t_min, t_max (non-raw: t_max 0 means +inf).
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include <CGAL/Gmpq.h>

#include <rayproof/csg/primitive_spans.hpp>
#include <rayproof/detail/difference_of_products.hpp>
#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/quadric/intersect.hpp>

#include "fuzz_input.hpp"
#include "quadric_oracle.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::Reader;

enum class Mode { raw, structured, aimed };
enum class Kind { quadric, cylinder, finite_cylinder, cone, ellipsoid };

template <class T>
struct Case {
    Mode mode = Mode::raw;
    Kind kind = Kind::quadric;
    T v[10] = {};
    Ray<T> ray;
};

template <class T>
T value(Reader& r, Mode mode, int scale)
{
    if (mode == Mode::raw) return r.raw<T>();
    if (mode == Mode::structured) return static_cast<T>(r.structured());
    return static_cast<T>(r.small(scale));
}

template <class T>
Quadric<T> as_quadric(const Case<T>& c)
{
    return Quadric<T>{c.v[0], c.v[1], c.v[2], c.v[3], c.v[4], c.v[5], Vec3<T>(c.v[6], c.v[7], c.v[8]), c.v[9]};
}
template <class T>
Cylinder<T> as_cylinder(const Case<T>& c)
{
    return Cylinder<T>{Vec3<T>(c.v[0], c.v[1], c.v[2]), Vec3<T>(c.v[3], c.v[4], c.v[5]), c.v[6],
                       c.kind == Kind::finite_cylinder};
}
template <class T>
Cone<T> as_cone(const Case<T>& c)
{
    return Cone<T>{Vec3<T>(c.v[0], c.v[1], c.v[2]), c.v[3], Vec3<T>(c.v[4], c.v[5], c.v[6]), c.v[7]};
}
template <class T>
Ellipsoid<T> as_ellipsoid(const Case<T>& c)
{
    return Ellipsoid<T>{Vec3<T>(c.v[0], c.v[1], c.v[2]), Vec3<T>(c.v[3], c.v[4], c.v[5])};
}

// A feature point of the shape for aimed rays (exact: sums of small dyadics at one scale).
template <class T>
Vec3<T> target(const Case<T>& c, unsigned sel)
{
    const Vec3<T> a(c.v[0], c.v[1], c.v[2]), b(c.v[3], c.v[4], c.v[5]);
    switch (c.kind) {
    case Kind::quadric: return sel % 2 ? Vec3<T>(0) : Vec3<T>(c.v[6], c.v[7], c.v[8]);
    case Kind::cylinder:
    case Kind::finite_cylinder: {
        // base, base + axis (rim centres), or a rim point base + radius·e_k (exact only for
        // axis-aligned axes, which the aimed bytes produce often).
        if (sel % 3 == 0) return a;
        if (sel % 3 == 1) return a + b;
        Vec3<T> p = a;
        p[int(sel / 3 % 3)] += c.v[6];
        return p;
    }
    case Kind::cone: return sel % 2 ? Vec3<T>(c.v[4], c.v[5], c.v[6]) : a;
    case Kind::ellipsoid: {
        Vec3<T> p = a;
        const int k = int(sel % 3);
        p[k] += (sel / 3 % 2 ? T(-1) : T(1)) * b[k];
        return p;
    }
    }
    return a;
}

template <class T>
Case<T> decode(Reader& r, Mode mode)
{
    Case<T> c;
    c.mode = mode;
    c.kind = static_cast<Kind>(r.u8() % 5);
    const int scale = mode == Mode::aimed ? r.scale<T>() : 0;
    const unsigned sel = mode == Mode::aimed ? r.u8() : 0;
    for (T& x : c.v) x = value<T>(r, mode, scale);
    for (int i = 0; i < 3; ++i) c.ray.origin[i] = value<T>(r, mode, scale);
    if (mode == Mode::aimed) {
        c.ray.direction = target(c, sel) - c.ray.origin;
        // An ULP nudge of one component reaches the near-tangent and near-rim neighbourhood.
        const int k = int(sel >> 6) % 3;
        c.ray.direction[k] = fuzz::nudge(c.ray.direction[k], (sel >> 4) & 3);
    } else {
        for (int i = 0; i < 3; ++i) c.ray.direction[i] = value<T>(r, mode, scale);
    }
    c.ray.t_min = mode == Mode::raw ? r.raw<T>() : static_cast<T>(r.structured());
    const T tmax = mode == Mode::raw ? r.raw<T>() : static_cast<T>(r.structured());
    c.ray.t_max = (mode != Mode::raw && tmax == T(0)) ? std::numeric_limits<T>::infinity() : tmax;
    return c;
}

const char* kind_name(Kind k)
{
    switch (k) {
    case Kind::quadric: return "quadric";
    case Kind::cylinder: return "cylinder";
    case Kind::finite_cylinder: return "finite cylinder";
    case Kind::cone: return "cone";
    case Kind::ellipsoid: return "ellipsoid";
    }
    return "?";
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s, %s, %s): %s\n", method, kind_name(c.kind),
                 std::is_same_v<T, float> ? "float" : "double", what);
    std::fprintf(stderr, "  values   ");
    for (T x : c.v) std::fprintf(stderr, " %a", double(x));
    std::fprintf(stderr, "\n  origin    %a %a %a\n  direction %a %a %a\n  t_min %a  t_max %a\n", double(c.ray.origin.x),
                 double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.direction.x), double(c.ray.direction.y),
                 double(c.ray.direction.z), double(c.ray.t_min), double(c.ray.t_max));
    std::abort();
}

/// Differential statistics (no contract), per method (naive, press, geometric): printed at exit.
struct Stats {
    std::atomic<unsigned long long> compared[3] = {}, class_mismatch[3] = {}, t_off[3] = {}, dop_checked{0};
    ~Stats()
    {
        if (compared[0] == 0 && dop_checked == 0) return;
        static const char* const names[3] = {"naive", "press", "geometric"};
        std::fprintf(stderr, "fuzz_quadric (statistics; no method claims exactness):");
        for (int m = 0; m < 3; ++m)
            std::fprintf(stderr, " %s %llu compared / %llu misclassified / %llu t off > 2^-20 rel;", names[m],
                         compared[m].load(), class_mismatch[m].load(), t_off[m].load());
        std::fprintf(stderr, " difference_of_products: %llu proven bounds checked exactly\n", dop_checked.load());
    }
};
template <class M>
constexpr int method_index = std::is_same_v<M, quadric_method::Naive> ? 0 : std::is_same_v<M, quadric_method::Press> ? 1 : 2;
Stats stats;

/// |length − 1| bound of a unit_vector result (see the file comment), plus the double
/// evaluation of the length (four roundings in double).
template <class T>
constexpr double kNormalUnitBound = double(detail::gamma<T>(8)) + double(detail::gamma<double>(4));

template <class T>
bool all_finite(const Case<T>& c)
{
    for (T x : c.v)
        if (!finite(x)) return false;
    for (int i = 0; i < 3; ++i)
        if (!finite(c.ray.origin[i]) || !finite(c.ray.direction[i])) return false;
    return c.ray.t_min == c.ray.t_min && c.ray.t_max == c.ray.t_max;
}

// ---- the proven bound of difference_of_products ------------------------------------------------

template <class T>
void check_difference_of_products(const Case<T>& c)
{
    using CGAL::Gmpq;
    const T a = c.v[0], b = c.v[1], cc = c.v[2], d = c.v[3];
    for (T x : {a, b, cc, d})
        if (!finite(x)) return;
    const auto absq = [](const Gmpq& q) { return q < 0 ? -q : q; };
    const Gmpq ab = Gmpq(double(a)) * Gmpq(double(b)), cd = Gmpq(double(cc)) * Gmpq(double(d));
    const Gmpq x = ab - cd;
    Gmpq bound;
    if constexpr (std::is_same_v<T, float>) {
        // Any finite floats: the products are exact in double; x must lie in float's range
        // (with a factor 2 of room: near FLT_MAX the library returns inf by design).
        if (absq(x) >= Gmpq(double(std::numeric_limits<float>::max()) / 2)) return;
        const Gmpq u(std::ldexp(1.0, -24)), ud(std::ldexp(1.0, -53));
        bound = (u + ud * (Gmpq(1) + u)) * absq(x);
        if (absq(x) < Gmpq(double(std::numeric_limits<float>::min()))) bound += Gmpq(std::ldexp(1.0, -150));
    } else {
        // The stated range: |inputs| < 2^996, products zero or >= 2^-969, and no overflow of
        // the products or of their sum.
        for (T v : {a, b, cc, d})
            if (!(std::abs(v) < std::ldexp(1.0, 996))) return;
        const Gmpq tiny(std::ldexp(1.0, -969));
        if ((ab != 0 && absq(ab) < tiny) || (cd != 0 && absq(cd) < tiny)) return;
        if (absq(ab) + absq(cd) >= Gmpq(std::ldexp(1.0, 1022))) return;
        const Gmpq u(std::ldexp(1.0, -53));
#if defined(FP_FAST_FMA) || defined(__FMA__)
        bound = Gmpq(2) * u * absq(x); // Kahan: 2u|x| (Jeannerod, Louvet & Muller 2013)
#else
        const Gmpq g2 = Gmpq(2) * u / (Gmpq(1) - Gmpq(2) * u); // γ_2 exactly
        bound = u * absq(x) + g2 * g2 * (absq(ab) + absq(cd));
#endif
    }
    const T r = detail::difference_of_products(a, b, cc, d);
    if (!finite(r)) fail("difference_of_products", "non-finite result within the stated range", c);
    ++stats.dop_checked;
    if (absq(Gmpq(double(r)) - x) > bound) fail("difference_of_products", "error above the proven bound", c);
}

// ---- the quadric methods -----------------------------------------------------------------------

template <class T, class Shape, class Method>
void check_method(const Case<T>& c, const Shape& shape, Method method, bool valid, const ro::QuadricAnswer* exact)
{
    using M = Method;
    const auto h = intersect(c.ray, shape, method);
    if (occluded(c.ray, shape, method) != h.has_value()) fail(M::name, "occluded != intersect", c);
    const QuadricRoots<T> qr = quadric_roots(c.ray, shape, method);
    if (qr.count < 0 || qr.count > 2) fail(M::name, "quadric_roots count out of range", c);
    if (qr.count == 2 && !(qr.t0 <= qr.t1)) fail(M::name, "quadric_roots not sorted (or NaN)", c);
    if (qr.count == 1 && !(qr.t0 == qr.t1)) fail(M::name, "quadric_roots single root not doubled", c);
    if (qr.count == 0 && (qr.t0 == qr.t0 || qr.t1 == qr.t1)) fail(M::name, "quadric_roots count 0 without NaN", c);
    if (!valid && qr.count != 0) fail(M::name, "quadric_roots for invalid input", c);
    if (h) {
        if (!valid) fail(M::name, "hit on an invalid input", c);
        if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
            fail(M::name, "hit with a non-finite t or normal", c);
        if (!(h->t > c.ray.t_min && h->t <= c.ray.t_max)) fail(M::name, "t outside (t_min, t_max]", c);
        const double len = std::sqrt(double(h->normal.x) * double(h->normal.x) + double(h->normal.y) * double(h->normal.y) +
                                     double(h->normal.z) * double(h->normal.z));
        if (!(std::abs(len - 1) <= kNormalUnitBound<T>)) fail(M::name, "normal not unit", c);
    }
    if (!exact) return;
    constexpr int mi = method_index<M>;
    ++stats.compared[mi];
    const bool exact_hit = exact->verdict == ro::CurvedVerdict::hit;
    if (exact_hit != h.has_value()) {
        ++stats.class_mismatch[mi];
        return;
    }
    if (h && !ro::within(exact->t, double(h->t), 0x1p-20 * std::abs(double(h->t)))) ++stats.t_off[mi];
}

template <class T, class Shape>
void check_spans(const Case<T>& c, const Shape& shape, bool valid)
{
    auto one = [&](auto method) {
        SpanList<T> s;
        append_spans(c.ray, shape, 0, s, method);
        if (!is_well_formed(s)) fail(decltype(method)::name, "CSG leaf spans not well formed", c);
        if (!valid && !s.empty()) fail(decltype(method)::name, "CSG leaf spans for invalid input", c);
        for (const Span<T>& sp : s)
            if (sp.in.primitive != 0 || sp.out.primitive != 0) fail(decltype(method)::name, "CSG leaf spans untagged", c);
    };
    one(quadric_method::naive);
    one(quadric_method::press);
    one(quadric_method::geometric);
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
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    const bool fin = all_finite(c);
    const bool ray_ok = ro::is_valid(in);
    check_difference_of_products(c);

    auto run = [&](const auto& shape, const auto& shape_in, auto solve) {
        const bool valid = ray_ok && ro::is_valid(shape_in);
        ro::QuadricAnswer ans;
        const ro::QuadricAnswer* exact = nullptr;
        // The exact answer needs finite values (the oracle's rational quadratic).
        if (valid && fin) {
            ans = solve(in, shape_in, prec);
            exact = &ans;
        }
        check_method(c, shape, quadric_method::naive, valid, exact);
        check_method(c, shape, quadric_method::press, valid, exact);
        check_method(c, shape, quadric_method::geometric, valid, exact);
        return valid;
    };
    switch (c.kind) {
    case Kind::quadric: {
        const Quadric<T> q = as_quadric(c);
        const ro::QuadricInput qi{double(q.qxx), double(q.qyy), double(q.qzz), double(q.qxy), double(q.qxz),
                                  double(q.qyz), {double(q.b.x), double(q.b.y), double(q.b.z)}, double(q.c)};
        const bool valid = run(q, qi, [](const auto& a, const auto& b, auto p) { return ro::solve_quadric(a, b, p); });
        check_spans(c, q, valid);
        break;
    }
    case Kind::cylinder:
    case Kind::finite_cylinder: {
        const Cylinder<T> y = as_cylinder(c);
        const ro::CylinderInput yi{{double(y.base.x), double(y.base.y), double(y.base.z)},
                                   {double(y.axis.x), double(y.axis.y), double(y.axis.z)},
                                   double(y.radius),
                                   y.finite};
        // The library rejects an axis whose squared length leaves T's normal range
        // (detail::usable_axis): degenerate in T, a documented extra rule beyond the oracle's.
        const bool lib_valid = is_valid(y);
        const bool valid = run(y, yi, [](const auto& a, const auto& b, auto p) { return ro::solve_cylinder(a, b, p); });
        check_spans(c, y, valid && lib_valid && !y.finite);
        break;
    }
    case Kind::cone: {
        const Cone<T> k = as_cone(c);
        const ro::ConeInput ki{{double(k.base.x), double(k.base.y), double(k.base.z)},
                               double(k.base_radius),
                               {double(k.apex.x), double(k.apex.y), double(k.apex.z)},
                               double(k.apex_radius)};
        run(k, ki, [](const auto& a, const auto& b, auto p) { return ro::solve_cone(a, b, p); });
        break;
    }
    case Kind::ellipsoid: {
        const Ellipsoid<T> e = as_ellipsoid(c);
        const ro::EllipsoidInput ei{{double(e.center.x), double(e.center.y), double(e.center.z)},
                                    {double(e.radii.x), double(e.radii.y), double(e.radii.z)}};
        const bool valid = run(e, ei, [](const auto& a, const auto& b, auto p) { return ro::solve_ellipsoid(a, b, p); });
        check_spans(c, e, valid);
        break;
    }
    }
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
