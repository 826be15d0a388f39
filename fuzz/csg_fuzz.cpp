// fuzz/csg_fuzz.cpp — CSG trees of spheres and boxes from fuzzed bytes (csg/*.hpp).
//
// Every input must keep the CSG contract (csg/intersect.hpp, csg/span.hpp, csg/tree.hpp), for
// every sphere method with roots() (naive, geometric, press, geometric_press):
//   - never a crash, whatever the node kinds, indices (out of range, cyclic), operations and
//     primitive values (NaN, ±inf, ±0, subnormals);
//   - an invalid tree (is_valid false) or ray: csg_spans() is empty and intersect() misses; the
//     exact oracle's tree validity (solve_csg) equals is_valid;
//   - csg_spans() is always is_well_formed; intersect() == first_surface(csg_spans(), t_min, t_max);
//   - a hit has a finite t in (t_min, t_max], a finite unit normal, a primitive index in range;
//   - occluded() == intersect().has_value().
// Nothing exact is claimed for the library's CSG, so for valid trees with finite dyadic
// ("structured" and "aimed") inputs the classification (hit/miss), the primitive and the t
// (within 2^-20 relative) are compared with the exact oracle (solve_csg) and mismatches are only
// counted; the counts are printed at exit ($RAYPROOF_CSG_FUZZ_VERBOSE set: also the first 40
// mismatching cases). A broken contract prints the case and aborts, which
// libFuzzer reports as a crash.
//
// Input layout: byte 0 selects the value decoding (mode = byte 0 mod 4): 0 raw IEEE bit
// patterns, 1 structured m·2^e from (int16 m, int8 e) triples, 2 and 3 aimed (small dyadics
// m·2^(e+E), int8 m, e in [-4, 3], a common E; primitives related to the previous one by exact
// coincidences; the ray aimed exactly at a box corner / edge midpoint / face centre or a sphere
// pole). Then the float case and the double case, each:
//   u8 primitive count (mod 9), u8 node count (mod 17; 0 = every primitive a leaf, folded left
//   with operations from the following bytes), u8 flags (bit 7: an arbitrary root byte follows,
//   bit 6: a chain of up to 71 operations on node 0 is appended, testing the depth limit);
//   per primitive: u8 kind (bit 0 box; aimed: bits 1-3 a relation to the previous primitive),
//   then its values (sphere: centre, radius; box: lo, hi);
//   per node: u8 (bit 0 leaf, bits 1-3 the operation: 0-5 -> op mod 3, 6-7 -> a raw byte), u8 a,
//   u8 b (below 240: a valid index mod the bound; 240 and above: index i + (byte - 240), out
//   of range or cyclic);
//   the ray: origin, direction, t_min, t_max (structured t_max 0 means +inf); aimed: target
//   selector, direction, zero mask, t range selectors.
// Short inputs are zero-padded.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

#include <rayproof/csg/intersect.hpp>
#include <rayproof/sphere/geometric.hpp>
#include <rayproof/sphere/geometric_press.hpp>
#include <rayproof/sphere/naive.hpp>
#include <rayproof/sphere/press.hpp>

#include "fuzz_input.hpp"
#include "csg_oracle.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::nudge;
using fuzz::Reader;

enum class Mode { raw, structured, aimed };

template <class T>
struct Case {
    Ray<T> ray;
    CsgTree<T> tree;
    Mode mode = Mode::raw;
};

template <class T>
T value(Reader& r, Mode mode, int scale)
{
    if (mode == Mode::raw) return r.raw<T>();
    if (mode == Mode::structured) return static_cast<T>(r.structured());
    return static_cast<T>(r.small(scale));
}

template <class T>
Vec3<T> vec(Reader& r, Mode mode, int scale)
{
    const T x = value<T>(r, mode, scale);
    const T y = value<T>(r, mode, scale);
    const T z = value<T>(r, mode, scale);
    return {x, y, z};
}

/// A primitive; in aimed mode possibly related to the previous one: an equal copy, a box sharing
/// a face (flush or from outside), a sphere tangent to a box face, a sphere tangent to a sphere.
template <class T>
CsgPrimitive<T> primitive(Reader& r, Mode mode, int scale, const std::vector<CsgPrimitive<T>>& prev)
{
    const unsigned kind = r.u8();
    const bool box = kind & 1;
    CsgPrimitive<T> p;
    if (box) {
        Box<T> b{vec<T>(r, mode, scale), vec<T>(r, mode, scale)};
        if (mode == Mode::aimed && (kind & 0x80) == 0)
            for (int i = 0; i < 3; ++i)
                if (b.hi[i] < b.lo[i]) std::swap(b.lo[i], b.hi[i]);
        p = b;
    } else {
        Sphere<T> s;
        s.center = vec<T>(r, mode, scale);
        s.radius = value<T>(r, mode, scale);
        if (mode == Mode::aimed && (kind & 0x80) == 0) s.radius = std::abs(s.radius);
        p = s;
    }
    if (mode != Mode::aimed || prev.empty()) return p;
    const unsigned rel = (kind >> 1) & 7;
    const int a = int(kind >> 4) % 3;
    const CsgPrimitive<T>& q = prev.back();
    if (rel == 1) return q;
    if (const Box<T>* qb = std::get_if<Box<T>>(&q)) {
        if (Box<T>* b = std::get_if<Box<T>>(&p)) {
            const T ext = b->hi[a] - b->lo[a];
            if (rel == 2) { b->lo[a] = qb->hi[a]; b->hi[a] = qb->hi[a] + ext; } // touching from outside
            if (rel == 3) { b->hi[a] = qb->hi[a]; b->lo[a] = qb->hi[a] - ext; } // flush, shared face
            if (rel == 4) { b->lo = qb->lo; b->hi[a] = qb->lo[a]; b->lo[a] = qb->lo[a] - ext; } // edge/face sharing
        } else if (Sphere<T>* s = std::get_if<Sphere<T>>(&p)) {
            if (rel >= 2 && rel <= 4) s->center[a] = (rel == 2 ? qb->hi[a] + s->radius : qb->lo[a] - s->radius);
        }
    } else if (const Sphere<T>* qs = std::get_if<Sphere<T>>(&q)) {
        if (Sphere<T>* s = std::get_if<Sphere<T>>(&p)) {
            if (rel == 2) { s->center = qs->center; s->center[a] = qs->center[a] + qs->radius + s->radius; }
            if (rel == 3) s->center = qs->center; // concentric
        } else if (Box<T>* b = std::get_if<Box<T>>(&p)) {
            if (rel == 2) {
                const T ext = b->hi[a] - b->lo[a];
                b->lo[a] = qs->center[a] + qs->radius;
                b->hi[a] = b->lo[a] + ext;
            }
        }
    }
    return p;
}

std::uint32_t index_byte(std::uint8_t x, std::uint32_t i, std::uint32_t bound)
{
    if (x >= 240) return i + (x - 240u);
    return bound == 0 ? 0 : x % bound;
}

CsgOp op_byte(Reader& r, unsigned bits)
{
    if (bits < 6) return static_cast<CsgOp>(bits % 3);
    return static_cast<CsgOp>(r.u8());
}

/// The aimed ray: exactly (up to optional ULP nudges) through a box corner, edge midpoint or face
/// centre, or a sphere pole, at t = k.
template <class T>
void aimed_ray(Reader& r, int scale, Case<T>& c)
{
    Vec3<T> target{};
    const unsigned sel = r.u8();
    if (!c.tree.primitives.empty()) {
        const CsgPrimitive<T>& p = c.tree.primitives[sel % c.tree.primitives.size()];
        const unsigned s = (sel >> 3) % 26;
        if (const Box<T>* b = std::get_if<Box<T>>(&p)) {
            const Vec3<T> mid = (b->lo + b->hi) * T(0.5);
            if (s < 8) {
                for (int i = 0; i < 3; ++i) target[i] = (s >> i) & 1 ? b->hi[i] : b->lo[i];
            } else if (s < 20) {
                const int a = int(s - 8) / 4, q = int(s - 8) % 4;
                target[a] = mid[a];
                target[(a + 1) % 3] = (q & 1) ? b->hi[(a + 1) % 3] : b->lo[(a + 1) % 3];
                target[(a + 2) % 3] = (q & 2) ? b->hi[(a + 2) % 3] : b->lo[(a + 2) % 3];
            } else {
                const int k = int(s - 20) / 2;
                target = mid;
                target[k] = (s - 20) % 2 ? b->hi[k] : b->lo[k];
            }
        } else if (const Sphere<T>* sp = std::get_if<Sphere<T>>(&p)) {
            target = sp->center;
            const int a = int(s % 3);
            target[a] = s % 2 ? sp->center[a] + sp->radius : sp->center[a] - sp->radius;
        }
    }
    const int dscale = scale + int(r.u8() % 9) - 4;
    Vec3<T> d;
    for (int i = 0; i < 3; ++i) d[i] = static_cast<T>(r.small(dscale));
    const unsigned zero = r.u8();
    if (zero >= 96)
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
}

template <class T>
Case<T> decode(Reader& r, Mode mode)
{
    Case<T> c;
    c.mode = mode;
    const int scale = mode == Mode::aimed ? r.scale<float>() : 0; // E in [-64, 63] for both precisions
    const unsigned np = r.u8() % 9, nn = r.u8() % 17, flags = r.u8();
    for (unsigned i = 0; i < np; ++i) c.tree.primitives.push_back(primitive<T>(r, mode, scale, c.tree.primitives));
    if (nn == 0) {
        // Every primitive a leaf, folded left: ((p0 op p1) op p2) ...
        std::uint32_t top = 0;
        for (std::uint32_t i = 0; i < np; ++i) {
            c.tree.nodes.push_back(CsgNode{true, CsgOp::union_, i, 0});
            const auto leaf = static_cast<std::uint32_t>(c.tree.nodes.size() - 1);
            if (i == 0) top = leaf;
            else {
                c.tree.nodes.push_back(CsgNode{false, op_byte(r, r.u8() % 8), top, leaf});
                top = static_cast<std::uint32_t>(c.tree.nodes.size() - 1);
            }
        }
        c.tree.root = top;
    } else {
        for (std::uint32_t i = 0; i < nn; ++i) {
            const unsigned b0 = r.u8();
            CsgNode nd;
            nd.leaf = b0 & 1;
            nd.op = op_byte(r, (b0 >> 1) & 7);
            const std::uint8_t xa = r.u8(), xb = r.u8();
            nd.a = index_byte(xa, i, nd.leaf ? np + (xa & 1) : i); // leaves: sometimes primitive np (out of range)
            nd.b = index_byte(xb, i, i);
            c.tree.nodes.push_back(nd);
        }
        c.tree.root = nn - 1;
    }
    if (flags & 0x80) c.tree.root = r.u8();
    if (flags & 0x40) { // a chain on node 0: depth up to 72 (the limit is 64)
        const unsigned len = r.u8() % 72;
        std::uint32_t top = c.tree.root;
        for (unsigned i = 0; i < len; ++i) top = c.tree.add_operation(static_cast<CsgOp>(i % 3), top, 0);
    }
    if (mode == Mode::aimed) {
        aimed_ray(r, scale, c);
    } else {
        c.ray.origin = vec<T>(r, mode, 0);
        c.ray.direction = vec<T>(r, mode, 0);
        c.ray.t_min = value<T>(r, mode, 0);
        c.ray.t_max = value<T>(r, mode, 0);
        if (mode == Mode::structured && c.ray.t_max == T(0)) c.ray.t_max = std::numeric_limits<T>::infinity();
    }
    return c;
}

// ---- reporting -------------------------------------------------------------------------------

template <class T>
void print_case(const Case<T>& c)
{
    std::fprintf(stderr, "  ray origin %a %a %a  direction %a %a %a  t_min %a  t_max %a\n", double(c.ray.origin.x),
                 double(c.ray.origin.y), double(c.ray.origin.z), double(c.ray.direction.x), double(c.ray.direction.y),
                 double(c.ray.direction.z), double(c.ray.t_min), double(c.ray.t_max));
    for (std::size_t i = 0; i < c.tree.primitives.size(); ++i) {
        const CsgPrimitive<T>& p = c.tree.primitives[i];
        if (const Sphere<T>* s = std::get_if<Sphere<T>>(&p))
            std::fprintf(stderr, "  prim %zu sphere %a %a %a r %a\n", i, double(s->center.x), double(s->center.y),
                         double(s->center.z), double(s->radius));
        else if (const Box<T>* b = std::get_if<Box<T>>(&p))
            std::fprintf(stderr, "  prim %zu box %a %a %a .. %a %a %a\n", i, double(b->lo.x), double(b->lo.y),
                         double(b->lo.z), double(b->hi.x), double(b->hi.y), double(b->hi.z));
    }
    for (std::size_t i = 0; i < c.tree.nodes.size(); ++i) {
        const CsgNode& n = c.tree.nodes[i];
        std::fprintf(stderr, "  node %zu %s op %u a %u b %u\n", i, n.leaf ? "leaf" : "op", unsigned(n.op), n.a, n.b);
    }
    std::fprintf(stderr, "  root %u\n", c.tree.root);
}

template <class T>
[[noreturn]] void fail(const char* method, const char* what, const Case<T>& c)
{
    std::fprintf(stderr, "CONTRACT BROKEN (csg, %s, %s): %s\n", method, std::is_same_v<T, float> ? "float" : "double", what);
    print_case(c);
    std::abort();
}

/// $RAYPROOF_CSG_FUZZ_VERBOSE set: the first mismatches with the oracle are printed (diagnosis).
bool verbose()
{
    static const bool v = std::getenv("RAYPROOF_CSG_FUZZ_VERBOSE") != nullptr;
    return v;
}

template <class T>
void report(const char* method, const char* what, const Case<T>& c, const ro::CsgAnswer& a, const std::optional<Hit<T>>& h)
{
    static std::atomic<int> printed{0};
    if (!verbose() || printed.fetch_add(1) >= 40) return;
    std::fprintf(stderr, "mismatch (csg, %s, %s): %s; oracle %s", method, std::is_same_v<T, float> ? "float" : "double",
                 what, a.verdict == ro::CsgVerdict::hit ? "hit" : "miss");
    if (a.verdict == ro::CsgVerdict::hit)
        std::fprintf(stderr, " t %s primitive %u", ro::describe(a.t).c_str(), a.primitive);
    if (h) std::fprintf(stderr, "; library t %a primitive %u", double(h->t), h->primitive);
    else std::fprintf(stderr, "; library miss");
    std::fprintf(stderr, "; %zu exact spans\n", a.spans.size());
    print_case(c);
}

/// Differential statistics (no contract): printed at exit.
struct Stats {
    std::atomic<unsigned long long> compared{0}, class_mismatch{0}, primitive_mismatch{0}, t_mismatch{0};
    ~Stats()
    {
        if (compared.load() == 0) return;
        std::fprintf(stderr,
                     "csg_fuzz: %llu method results compared with the exact oracle: %llu classification "
                     "mismatches, %llu wrong primitives, %llu t off by more than 2^-20 relative (statistics; no "
                     "exactness is claimed)\n",
                     compared.load(), class_mismatch.load(), primitive_mismatch.load(), t_mismatch.load());
    }
};
Stats stats;

template <class T>
bool finite_values(const Case<T>& c)
{
    auto ok = [](const Vec3<T>& v) { return finite(v.x) && finite(v.y) && finite(v.z); };
    if (!ok(c.ray.origin) || !ok(c.ray.direction) || std::isnan(c.ray.t_min) || std::isnan(c.ray.t_max)) return false;
    for (const CsgPrimitive<T>& p : c.tree.primitives) {
        if (const Sphere<T>* s = std::get_if<Sphere<T>>(&p)) {
            if (!ok(s->center) || !finite(s->radius)) return false;
        } else if (const Box<T>* b = std::get_if<Box<T>>(&p)) {
            if (!ok(b->lo) || !ok(b->hi)) return false;
        }
    }
    return true;
}

template <class T>
ro::CsgInput tree_input(const CsgTree<T>& tree)
{
    ro::CsgInput in;
    for (const CsgPrimitive<T>& p : tree.primitives) {
        if (const Sphere<T>* s = std::get_if<Sphere<T>>(&p))
            in.primitives.push_back(ro::csg_sphere({double(s->center.x), double(s->center.y), double(s->center.z)},
                                                   double(s->radius)));
        else if (const Box<T>* b = std::get_if<Box<T>>(&p))
            in.primitives.push_back(ro::csg_box({double(b->lo.x), double(b->lo.y), double(b->lo.z)},
                                                {double(b->hi.x), double(b->hi.y), double(b->hi.z)}));
    }
    for (const CsgNode& n : tree.nodes)
        in.nodes.push_back(ro::CsgNodeInput{n.leaf, static_cast<ro::CsgOperation>(n.op), n.a, n.b});
    in.root = tree.root;
    return in;
}

template <class T>
void check(const Case<T>& c)
{
    const bool valid_tree = is_valid(c.tree), valid_ray = is_valid(c.ray);
    ro::RayInput in{};
    for (int i = 0; i < 3; ++i) {
        in.origin[i] = double(c.ray.origin[i]);
        in.direction[i] = double(c.ray.direction[i]);
    }
    in.t_min = double(c.ray.t_min);
    in.t_max = double(c.ray.t_max);
    // The exact answer for valid trees of finite dyadic values (structured and aimed modes);
    // otherwise only the oracle's validity rule (cheap: no spans are built for invalid input).
    const ro::Precision prec = std::is_same_v<T, float> ? ro::Precision::float32 : ro::Precision::float64;
    const ro::CsgInput tin = tree_input(c.tree);
    if (ro::is_valid(tin) != valid_tree) fail("oracle", "is_valid(tree) differs from the exact oracle's rule", c);
    std::optional<ro::CsgAnswer> exact;
    if (c.mode != Mode::raw && valid_tree && valid_ray && finite_values(c)) exact = ro::solve_csg(in, tin, prec);

    auto one = [&](auto method) {
        using M = decltype(method);
        const SpanList<T> spans = csg_spans(c.ray, c.tree, method);
        if (!is_well_formed(spans)) fail(M::name, "csg_spans() not well formed", c);
        if ((!valid_tree || !valid_ray) && !spans.empty()) fail(M::name, "spans for an invalid tree or ray", c);
        const std::optional<Hit<T>> h = intersect(c.ray, c.tree, method);
        if (occluded(c.ray, c.tree, method) != h.has_value()) fail(M::name, "occluded != intersect", c);
        const std::optional<Hit<T>> f = first_surface(spans, c.ray.t_min, c.ray.t_max);
        if (f.has_value() != h.has_value() || (h && (f->t != h->t || f->primitive != h->primitive)))
            fail(M::name, "intersect != first_surface(csg_spans)", c);
        if (!h) {
            if (!exact) return;
            ++stats.compared;
            if (exact->verdict == ro::CsgVerdict::hit) {
                ++stats.class_mismatch;
                report(M::name, "false miss", c, *exact, h);
            }
            return;
        }
        if (!valid_tree || !valid_ray) fail(M::name, "hit on an invalid tree or ray", c);
        if (!finite(h->t) || !finite(h->normal.x) || !finite(h->normal.y) || !finite(h->normal.z))
            fail(M::name, "hit with a non-finite t or normal", c);
        if (!(h->t > c.ray.t_min && h->t <= c.ray.t_max)) fail(M::name, "t outside (t_min, t_max]", c);
        if (h->primitive >= c.tree.primitives.size()) fail(M::name, "primitive index out of range", c);
        const double len = std::sqrt(double(h->normal.x) * double(h->normal.x) + double(h->normal.y) * double(h->normal.y) +
                                     double(h->normal.z) * double(h->normal.z));
        if (!(std::abs(len - 1) <= 1e-3)) fail(M::name, "normal not unit", c);
        if (!exact) return;
        ++stats.compared;
        if (exact->verdict != ro::CsgVerdict::hit) {
            ++stats.class_mismatch;
            report(M::name, "false hit", c, *exact, h);
            return;
        }
        if (exact->primitive != h->primitive) {
            ++stats.primitive_mismatch;
            report(M::name, "wrong primitive", c, *exact, h);
            return;
        }
        if (!ro::within(exact->t, double(h->t), 0x1p-20 * std::abs(double(h->t)))) {
            ++stats.t_mismatch;
            report(M::name, "t off", c, *exact, h);
        }
    };
    one(sphere_method::naive);
    one(sphere_method::geometric);
    one(sphere_method::press);
    one(sphere_method::geometric_press);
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
