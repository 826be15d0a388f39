// fuzz/polygon_fuzz.cpp — differential ray–polygon fuzzing against the exact oracle.
//
// Every method must keep its declared contract on every input (polygon/*.hpp, hit.hpp), for both
// Faces options and both edge rules:
//   all methods: never a hit with a non-finite t or normal; a reported t lies in [t_min, t_max];
//                occluded() == intersect().has_value(); invalid inputs (the oracle's verdict
//                invalid: invalid ray or plane, a non-finite vertex) are misses;
//   certified, Edges::half_open: classification equal to the oracle's (solve_polygon implements
//                exactly the normative half-open rule); |t - t_exact| <= t_error;
//                t_error <= 2^-45·|t| + 1 ULP of t;
//   certified, Edges::closed (the oracle has no closed rule): a half-open hit is a closed hit
//                (closed ⊇ half-open); a closed hit is an exact plane hit (solve_plane, same
//                Faces) with |t - t_exact| <= t_error <= 2^-45·|t| + 1 ULP.
// A broken contract prints the case and aborts, which libFuzzer reports as a crash.
//
// Input layout: byte 0 selects the decoding (mode = byte 0 mod 4), then the float case and the
// double case follow. Each case: a flags byte (bit 0: Faces::front), a byte giving the vertex
// count n = 3 + (byte mod 14) (3..16), then
//   0 raw / 1 structured (m·2^e from (int16 m, int8 e) triples): if flags bit 1, the plane
//                (normal, d: 4 values; vertices need not lie on it), else the plane comes from
//                make_polygon; 3n vertex values; the ray (origin, direction, t_min, t_max;
//                structured t_max 0 -> +inf).
//   2, 3 aimed:  small dyadic vertices m·2^(e+E) (int8 m, e in [-4, 3]; E in [-64, 63] for
//                float, [-512, 508] for double) on (flags / 2 mod 3) 0: an axis plane
//                (make_polygon is then exact), 1: a tilted plane given explicitly (dominant
//                normal component ±4 or ±8, the others in [-2, 2]; each vertex's dominant
//                coordinate solved onto it), 2: no plane (make_polygon fits one); the ray
//                aimed exactly at a vertex, an edge midpoint or a point k/8 along an edge at
//                t = k = 2^j, with forced ±0 direction components, one-ULP origin nudges and
//                interval ends at or next to k (as triangle_fuzz.cpp).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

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

constexpr unsigned max_vertices = 16;

template <class T>
struct Case {
    Ray<T> ray;
    Polygon<T> poly;
    Faces faces = Faces::both;
};

/// Aimed mode: the ray passes exactly (up to the optional ULP nudges) through a vertex or an edge
/// point of the projected polygon at t = k.
template <class T>
void decode_aimed(Reader& r, unsigned flags, unsigned n, Case<T>& c)
{
    const int scale = r.scale<T>();
    std::vector<Vec3<T>> v(n);
    for (auto& p : v)
        for (int i = 0; i < 3; ++i) p[i] = static_cast<T>(r.small(scale));
    const unsigned kind = (flags / 2) % 3;
    const int k = int(r.u8() % 3), a = k == 0 ? 1 : 0, b = k == 2 ? 1 : 2;
    if (kind == 0) { // an axis plane: every vertex's k-coordinate equal
        const T level = static_cast<T>(r.small(scale));
        for (auto& p : v) p[k] = level;
        c.poly = make_polygon(v);
    } else if (kind == 1) { // an explicit tilted plane through the vertices
        const unsigned nb = r.u8();
        Vec3<T> normal;
        normal[k] = T((nb & 1) ? -1 : 1) * T((nb & 2) ? 8 : 4);
        normal[a] = T(int(r.u8() % 5) - 2);
        normal[b] = T(int(r.u8() % 5) - 2);
        const T d = static_cast<T>(r.small(scale));
        for (auto& p : v) p[k] = -(d + normal[a] * p[a] + normal[b] * p[b]) / normal[k];
        c.poly.plane = Plane<T>{normal, d};
        c.poly.vertices = v;
    } else {
        c.poly = make_polygon(v);
    }
    const unsigned i = r.u8() % n, j = (i + 1) % n, where = r.u8();
    Vec3<T> target;
    switch (where % 3) {
    case 0: target = v[i]; break;
    case 1: target = (v[i] + v[j]) * T(0.5); break;
    default: target = v[i] + (v[j] - v[i]) * (T(1 + (where / 3) % 7) / T(8)); break;
    }
    const int dscale = scale + int(r.u8() % 9) - 4;
    Vec3<T> d;
    for (int q = 0; q < 3; ++q) d[q] = static_cast<T>(r.small(dscale));
    const unsigned zero = r.u8();
    if (zero >= 128) // force components to +0 / -0: axis-parallel rays, ±0 components
        for (int q = 0; q < 3; ++q)
            if (zero & (1u << q)) d[q] = (zero & (8u << q)) ? T(-0.0) : T(0);
    const T kt = std::ldexp(T(1), int(r.u8() % 7) - 3);
    c.ray.direction = d;
    c.ray.origin = target - kt * d;
    const unsigned nb = r.u8();
    if (nb >= 192)
        for (int q = 0; q < 3; ++q) c.ray.origin[q] = nudge(c.ray.origin[q], (nb >> (2 * q)) & 3u);
    const unsigned tb = r.u8();
    constexpr T inf = std::numeric_limits<T>::infinity();
    const T t_mins[6] = {T(0), -inf, kt, detail::next_down(kt), -kt, T(0)};
    const T t_maxs[6] = {inf, kt, detail::next_up(kt), T(2) * kt, detail::next_down(kt), inf};
    c.ray.t_min = t_mins[tb % 6];
    c.ray.t_max = t_maxs[(tb / 6) % 6];
}

template <class T>
Case<T> decode(Reader& r, int mode)
{
    Case<T> c;
    const unsigned flags = r.u8();
    c.faces = (flags & 1) ? Faces::front : Faces::both;
    const unsigned n = 3 + r.u8() % (max_vertices - 2);
    if (mode >= 2) {
        decode_aimed(r, flags, n, c);
        return c;
    }
    const bool structured = mode == 1;
    auto value = [&]() { return structured ? static_cast<T>(r.structured()) : r.raw<T>(); };
    const bool explicit_plane = (flags & 2) != 0;
    Plane<T> plane;
    if (explicit_plane) {
        for (int i = 0; i < 3; ++i) plane.normal[i] = value();
        plane.d = value();
    }
    std::vector<Vec3<T>> v(n);
    for (auto& p : v)
        for (int i = 0; i < 3; ++i) p[i] = value();
    if (explicit_plane) {
        c.poly.plane = plane;
        c.poly.vertices = v;
    } else {
        c.poly = make_polygon(v);
    }
    T w[8];
    for (T& x : w) x = value();
    c.ray.origin = {w[0], w[1], w[2]};
    c.ray.direction = {w[3], w[4], w[5]};
    c.ray.t_min = w[6];
    c.ray.t_max = (structured && w[7] == T(0)) ? std::numeric_limits<T>::infinity() : w[7];
    return c;
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (%s, %s): %s\n", method, std::is_same_v<T, float> ? "float" : "double", what);
    std::fprintf(stderr, "  faces %s\n  plane normal %a %a %a  d %a\n", c.faces == Faces::front ? "front" : "both",
                 double(c.poly.plane.normal.x), double(c.poly.plane.normal.y), double(c.poly.plane.normal.z),
                 double(c.poly.plane.d));
    for (std::size_t i = 0; i < c.poly.vertices.size(); ++i) {
        const Vec3<T>& p = c.poly.vertices[i];
        std::fprintf(stderr, "  v%-2zu       %a %a %a\n", i, double(p.x), double(p.y), double(p.z));
    }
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
    ro::PlaneInput pl{};
    for (int i = 0; i < 3; ++i) pl.normal[i] = double(c.poly.plane.normal[i]);
    pl.d = double(c.poly.plane.d);
    std::vector<ro::Point3> verts;
    for (const Vec3<T>& p : c.poly.vertices) verts.push_back({double(p.x), double(p.y), double(p.z)});
    const ro::Faces faces = c.faces == Faces::front ? ro::Faces::front : ro::Faces::both;
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    const ro::PolygonAnswer ans = ro::solve_polygon(in, pl, verts, faces, prec);
    const bool exact_hit = ans.verdict == ro::PlanarVerdict::hit;

    auto common = [&](auto method, const char* name) {
        const auto h = intersect(c.ray, c.poly, method);
        if (occluded(c.ray, c.poly, method) != h.has_value()) fail(name, "occluded != intersect", c);
        if (h) {
            if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
                fail_hit(name, "hit with a non-finite t or normal", c, *h);
            if (ans.verdict == ro::PlanarVerdict::invalid) fail_hit(name, "hit on an invalid input", c, *h);
            if (!(h->t >= c.ray.t_min && h->t <= c.ray.t_max)) fail_hit(name, "t outside [t_min, t_max]", c, *h);
        }
        return h;
    };
    auto bounded = [&](const char* name, const Hit<T>& h, const ro::ExactRoot& t_exact) {
        if (!ro::within(t_exact, double(h.t), double(h.t_error))) fail_hit(name, "t outside t_error", c, h);
        if (!(double(h.t_error) <= 0x1p-45 * std::abs(double(h.t)) + ulp_at(h.t)))
            fail_hit(name, "t_error > 2^-45 |t| + 1 ULP", c, h);
    };
    common(polygon_method::Projected{c.faces, Edges::half_open}, "projected/half_open");
    common(polygon_method::Projected{c.faces, Edges::closed}, "projected/closed");

    // certified, half-open: exactly the oracle's normative rule.
    const auto h = common(polygon_method::Certified{c.faces, Edges::half_open}, "certified/half_open");
    if (h.has_value() != exact_hit) {
        if (h) fail_hit("certified/half_open", "false hit", c, *h);
        fail("certified/half_open", "false miss", c);
    }
    if (h) bounded("certified/half_open", *h, ans.t);

    // certified, closed: a superset of half-open, and always an exact plane hit.
    const auto hc = common(polygon_method::Certified{c.faces, Edges::closed}, "certified/closed");
    if (exact_hit && !hc) fail("certified/closed", "half-open hit but closed miss", c);
    if (hc) {
        const ro::PlaneAnswer pa = ro::solve_plane(in, pl, faces, prec);
        if (pa.verdict != ro::PlanarVerdict::hit)
            fail_hit("certified/closed", "hit but the exact plane misses", c, *hc);
        bounded("certified/closed", *hc, pa.t);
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
