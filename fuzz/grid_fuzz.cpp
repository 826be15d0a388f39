// fuzz/grid_fuzz.cpp — grid traversals (amanatides_woo, exit_face, trial_plane, exact) on fuzzed
// rectilinear geometries and rays, against the exact cell-sequence oracle (cell_oracle.hpp).
//
// Contracts checked on every input (grid/*.hpp, for_each_cell in grid/traverse.hpp):
//   every traversal: an invalid geometry (is_valid false) or an invalid ray visits nothing; at
//                    most n_x + n_y + n_z + 1 cells (the walk terminates); every index in range;
//                    t_enter, t_exit finite with t_enter <= t_exit and t_enter non-decreasing;
//   exact:           for a valid geometry, exactly the oracle's sequence (NaN/Inf/±0/subnormal
//                    ray values included: the oracle defines those as empty or exact);
//   the oracle:      every listed cell's closed box is met by the exact closed segment
//                    [t_min, t_max] (a self-check, exact_segment_meets_box), none for a ray the
//                    library calls invalid; lib and oracle agree on geometry validity.
// A broken contract prints the case and aborts, which libFuzzer reports as a crash.
//
// Input layout: byte 0 selects the decoding (mode = byte 0 mod 3); the float case, then the double
// case. Short inputs are zero-padded. Per case: three bytes n_a = 1 + b % 6 cells per axis, then
//   0 raw:        per axis n_a + 1 IEEE bit patterns (often unsorted or NaN: invalid geometries),
//                 then 8 patterns origin, direction, t_min, t_max;
//   1 structured: per axis a start value and n_a gaps as m·2^e triples (|gap|, 0 -> one ulp; sums
//                 rounded in T and forced increasing), then 8 values (t_max 0 -> +inf);
//   2 lattice:    planes (m_a + k·s_a)·2^E (exact; a flag nudges one plane by an ulp), the origin
//                 on a (possibly outside) lattice vertex, optionally nudged by an ulp, direction
//                 small integers × s_a·2^(E + e), forced +0/-0 components, t bounds from a table
//                 of lattice crossings (rays through edges and corners, ending on planes).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <vector>

#include <rayproof/grid/traverse.hpp>

#include "cell_oracle.hpp"
#include "fuzz_input.hpp"

namespace {

namespace ro = rayproof::oracle;
using namespace rayproof;
using fuzz::finite;
using fuzz::nudge;
using fuzz::Reader;

template <class T>
struct Case {
    GridGeometry<T> g;
    Ray<T> ray;
};

template <class T>
void set_bounds(GridGeometry<T>& g)
{
    for (int a = 0; a < 3; ++a) {
        const auto& p = g.planes[std::size_t(a)];
        g.bounds.lo[a] = p.front();
        g.bounds.hi[a] = p.back();
    }
}

template <class T>
Case<T> decode(Reader& r, int mode)
{
    Case<T> c;
    std::uint32_t n[3];
    for (auto& k : n) k = 1 + r.u8() % 6;
    constexpr T inf = std::numeric_limits<T>::infinity();
    if (mode == 0 || mode == 1) {
        for (int a = 0; a < 3; ++a) {
            auto& p = c.g.planes[std::size_t(a)];
            if (mode == 0) {
                for (std::uint32_t k = 0; k <= n[a]; ++k) p.push_back(r.raw<T>());
            } else {
                T x = static_cast<T>(r.structured());
                p.push_back(x);
                for (std::uint32_t k = 0; k < n[a]; ++k) {
                    const T gap = static_cast<T>(std::fabs(r.structured()));
                    T next = static_cast<T>(x + gap);
                    if (!(next > x)) next = detail::next_up(x);
                    p.push_back(next);
                    x = next;
                }
            }
        }
        set_bounds(c.g);
        T v[8];
        for (T& x : v) x = mode == 0 ? r.raw<T>() : static_cast<T>(r.structured());
        c.ray.origin = {v[0], v[1], v[2]};
        c.ray.direction = {v[3], v[4], v[5]};
        c.ray.t_min = v[6];
        c.ray.t_max = (mode == 1 && v[7] == T(0)) ? inf : v[7];
        return c;
    }
    // Lattice mode.
    const int scale = r.scale<T>();
    int m[3], s[3];
    for (int a = 0; a < 3; ++a) {
        m[a] = static_cast<std::int8_t>(r.u8());
        s[a] = 1 + r.u8() % 4;
        auto& p = c.g.planes[std::size_t(a)];
        for (std::uint32_t k = 0; k <= n[a]; ++k) p.push_back(std::ldexp(T(m[a] + int(k) * s[a]), scale));
    }
    const unsigned pf = r.u8();
    if (pf >= 224) { // one plane one ulp off the lattice (still increasing: the gaps are >= 1 unit)
        auto& p = c.g.planes[pf % 3];
        const std::size_t k = (pf / 3) % p.size();
        p[k] = (pf & 1) ? detail::next_up(p[k]) : detail::next_down(p[k]);
    }
    set_bounds(c.g);
    Vec3<T> o, d;
    const int de = int(r.u8() % 7) - 3;
    for (int a = 0; a < 3; ++a) {
        const int k = int(r.u8() % (n[a] + 5)) - 2;
        o[a] = std::ldexp(T(m[a] + k * s[a]), scale);
        const int q = int(r.u8() % 9) - 4;
        d[a] = std::ldexp(T(q * s[a]), scale + de);
    }
    const unsigned zero = r.u8();
    if (zero >= 160)
        for (int a = 0; a < 3; ++a)
            if (zero & (1u << a)) d[a] = (zero & (8u << a)) ? T(-0.0) : T(0);
    const unsigned nb = r.u8();
    if (nb >= 192)
        for (int a = 0; a < 3; ++a) o[a] = nudge(o[a], (nb >> (2 * a)) & 3u);
    c.ray.origin = o;
    c.ray.direction = d;
    const T k = std::ldexp(T(1), -de); // one lattice step of the largest component per unit k
    const unsigned tb = r.u8();
    const T t_mins[6] = {T(0), -inf, k, detail::next_down(k), T(2) * k, T(0)};
    const T t_maxs[6] = {inf, k, detail::next_up(k), T(3) * k, detail::next_down(T(2) * k), inf};
    c.ray.t_min = t_mins[tb % 6];
    c.ray.t_max = t_maxs[(tb / 6) % 6];
    return c;
}

template <class T>
void print_case(const Case<T>& c)
{
    for (int a = 0; a < 3; ++a) {
        std::fprintf(stderr, "  planes[%d]", a);
        for (T b : c.g.planes[std::size_t(a)]) std::fprintf(stderr, " %a", double(b));
        std::fprintf(stderr, "\n");
    }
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

void print_cells(const char* label, const std::vector<ro::CellIndex>& cells)
{
    std::fprintf(stderr, "  %s:", label);
    for (const auto& x : cells) std::fprintf(stderr, " (%u %u %u)", x[0], x[1], x[2]);
    std::fprintf(stderr, "\n");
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
    ro::GridPlanes planes;
    for (int a = 0; a < 3; ++a)
        for (T b : c.g.planes[std::size_t(a)]) planes[std::size_t(a)].push_back(double(b));
    const bool geometry_ok = is_valid(c.g);
    if (geometry_ok != ro::valid_grid_planes(planes)) fail("geometry", "lib and oracle disagree on validity", c);
    const bool ray_ok = is_valid(c.ray); // the oracle's rule is the same (checked: no cells otherwise)
    std::vector<ro::CellIndex> exact;
    if (geometry_ok) {
        exact = ro::CellOracle(planes).sequence(in);
        if (!ray_ok && !exact.empty()) fail("oracle", "cells for an invalid ray", c);
        for (const auto& x : exact) {
            double lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = planes[std::size_t(a)][x[std::size_t(a)]];
                hi[a] = planes[std::size_t(a)][x[std::size_t(a)] + 1];
            }
            if (!ro::exact_segment_meets_box(in, lo, hi, true)) {
                print_cells("oracle", exact);
                fail("oracle", "a listed cell is not met by the segment", c);
            }
        }
    }
    const std::uint64_t cap =
        geometry_ok ? std::uint64_t(cells_on_axis(c.g, 0)) + cells_on_axis(c.g, 1) + cells_on_axis(c.g, 2) + 1 : 0;

    auto run = [&](auto method) {
        using M = decltype(method);
        std::vector<ro::CellIndex> got;
        T last = -std::numeric_limits<T>::infinity();
        for_each_cell(c.g, c.ray, method, [&](const GridCell<T>& cell) {
            if (got.size() >= cap) fail(M::name, "more cells than the cap (or a cell of an invalid geometry)", c);
            if (!ray_ok) fail(M::name, "a cell for an invalid ray", c);
            for (int a = 0; a < 3; ++a)
                if (cell.index[std::size_t(a)] >= cells_on_axis(c.g, a)) fail(M::name, "index out of range", c);
            if (!finite(cell.t_enter) || !finite(cell.t_exit)) fail(M::name, "non-finite t_enter / t_exit", c);
            if (cell.t_exit < cell.t_enter || cell.t_enter < last) fail(M::name, "intervals not ordered", c);
            last = cell.t_enter;
            got.push_back(cell.index);
            return false;
        });
        return got;
    };
    run(grid_traversal::amanatides_woo);
    run(grid_traversal::exit_face);
    run(grid_traversal::trial_plane);
    const std::vector<ro::CellIndex> got = run(grid_traversal::exact);
    if (geometry_ok && got != exact) {
        print_cells("exact traversal", got);
        print_cells("oracle", exact);
        fail("exact", "sequence differs from the oracle", c);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Reader r(data, size);
    const int mode = r.u8() % 3;
    check(decode<float>(r, mode));
    check(decode<double>(r, mode));
    return 0;
}
