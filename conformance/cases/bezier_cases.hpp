// conformance/cases/bezier_cases.hpp — the Bézier-patch case families (issue 4): rays at the Utah
// teapot (random, silhouette-grazing, aimed at shared patch boundaries — the crack test —, the
// primary rays of a camera) and rays at random bicubic patches.
//
// Deterministic for a seed (one random draw per statement). Geometry is built in double and
// rounded once to T; the scene of a case is the teapot (scene 0) or random patch `scene - 1`.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <rayproof/bezier/patch.hpp>
#include <rayproof/ray.hpp>
#include <rayproof/scene/teapot.hpp>

#include "rng.hpp"

namespace rayproof::cases {

enum class BezierFamily : std::uint8_t { teapot_random, teapot_silhouette, teapot_crack, teapot_camera, random_patch };

inline constexpr int bezier_family_count = 5;

inline const char* bezier_family_name(BezierFamily f)
{
    static const char* const names[] = {"bezier_teapot_random", "bezier_teapot_silhouette", "bezier_teapot_crack",
                                        "bezier_teapot_camera", "bezier_random_patch"};
    return names[static_cast<int>(f)];
}

template <class T>
struct BezierCase {
    Ray<T> ray;
    std::uint32_t scene = 0; // 0: the teapot; k + 1: random patch k
};

/// A patch edge: 0 u = 0 (row 0), 1 u = 1 (row 3), 2 v = 0 (column 0), 3 v = 1 (column 3).
template <class T>
std::array<Vec3<T>, 4> bezier_edge(const BicubicPatch<T>& p, int edge)
{
    std::array<Vec3<T>, 4> e;
    for (int k = 0; k < 4; ++k) e[k] = edge < 2 ? p.P[edge == 0 ? 0 : 3][k] : p.P[k][edge == 2 ? 0 : 3];
    return e;
}

/// shared[p][edge]: the edge's control points equal another patch's edge (same or reversed
/// order) exactly — the boundary curve is common; collapsed edges (one point) are not shared.
template <class T>
std::vector<std::array<bool, 4>> bezier_shared_edges(const std::vector<BicubicPatch<T>>& patches)
{
    std::vector<std::array<bool, 4>> shared(patches.size(), {false, false, false, false});
    for (std::size_t a = 0; a < patches.size(); ++a)
        for (int ea = 0; ea < 4; ++ea) {
            const auto x = bezier_edge(patches[a], ea);
            if (x[0] == x[1] && x[1] == x[2] && x[2] == x[3]) continue;
            for (std::size_t b = 0; b < patches.size() && !shared[a][ea]; ++b)
                for (int eb = 0; eb < 4; ++eb) {
                    if (a == b && ea == eb) continue;
                    const auto y = bezier_edge(patches[b], eb);
                    const bool same = x[0] == y[0] && x[1] == y[1] && x[2] == y[2] && x[3] == y[3];
                    const bool rev = x[0] == y[3] && x[1] == y[2] && x[2] == y[1] && x[3] == y[0];
                    if (same || rev) shared[a][ea] = true;
                }
        }
    return shared;
}

/// The fixed camera of the camera family and the error image: eye, look-at point, vertical field
/// of view; z up. Pixel (x, y) of a w×h image (y down) at sub-pixel offset (ox, oy) in [0, 1).
struct TeapotCamera {
    Vec3<double> eye{6.5, -8.0, 5.0};
    Vec3<double> target{0.2, 0.0, 1.45};
    double fov_deg = 34;

    Vec3<double> direction(int x, int y, int w, int h, double ox, double oy) const
    {
        const Vec3<double> f = glm::normalize(target - eye);
        const Vec3<double> r = glm::normalize(glm::cross(f, Vec3<double>(0, 0, 1)));
        const Vec3<double> u = glm::cross(r, f);
        const double s = std::tan(fov_deg * 3.14159265358979323846 / 360.0);
        const double px = ((x + ox) / w * 2 - 1) * s * double(w) / double(h);
        const double py = (1 - (y + oy) / h * 2) * s;
        return f + px * r + py * u;
    }
};

template <class T>
Vec3<T> to_t(const Vec3<double>& v)
{
    return Vec3<T>(T(v.x), T(v.y), T(v.z));
}

/// Primary rays through the pixel centres of a size×size image (row-major, y down).
template <class T>
std::vector<BezierCase<T>> teapot_image_rays(int size, const TeapotCamera& cam = {})
{
    std::vector<BezierCase<T>> out;
    out.reserve(std::size_t(size) * std::size_t(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            out.push_back(BezierCase<T>{make_ray(to_t<T>(cam.eye), to_t<T>(cam.direction(x, y, size, size, 0.5, 0.5))), 0});
    return out;
}

/// `count` random patches: a 4×4 grid of spacing 1 jittered by up to ±0.6 per coordinate (curved,
/// sometimes folded), in double then rounded to T.
template <class T>
std::vector<BicubicPatch<T>> random_bezier_patches(std::size_t count, std::uint64_t seed)
{
    Rng rng(seed ^ 0x9e3779b97f4a7c15ull);
    std::vector<BicubicPatch<T>> out(count);
    for (auto& p : out)
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const Vec3<double> q = Vec3<double>(i, j, 0) + rng.in_box(-0.6, 0.6);
                p.P[i][j] = to_t<T>(q);
            }
    return out;
}

/// Number of random patches of the random_patch family (rays per patch: n / this).
inline constexpr std::size_t bezier_random_patch_count = 500;

/// n cases of one family. `teapot` is make_teapot<T>(), `patches` random_bezier_patches<T>().
template <class T>
std::vector<BezierCase<T>> bezier_cases(BezierFamily family, std::size_t n, std::uint64_t seed,
                                        const std::vector<BicubicPatch<T>>& teapot,
                                        const std::vector<BicubicPatch<T>>& patches)
{
    Rng rng(seed + 7919u * (static_cast<std::uint64_t>(family) + 1));
    std::vector<BezierCase<T>> out;
    out.reserve(n);
    const Vec3<double> centre(0.2, 0.0, 1.5);
    // double copies of the T data (exact) for the geometry below
    auto patch_d = [](const BicubicPatch<T>& p) {
        BicubicPatch<double> q;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) q.P[i][j] = Vec3<double>(double(p.P[i][j].x), double(p.P[i][j].y), double(p.P[i][j].z));
        return q;
    };
    std::vector<std::array<bool, 4>> shared;
    std::vector<std::pair<int, int>> shared_edges;
    if (family == BezierFamily::teapot_crack) {
        shared = bezier_shared_edges(teapot);
        for (std::size_t p = 0; p < teapot.size(); ++p)
            for (int e = 0; e < 4; ++e)
                if (shared[p][e]) shared_edges.emplace_back(int(p), e);
    }
    const TeapotCamera cam;
    const int side = std::max(1, int(std::ceil(std::sqrt(double(n)))));
    for (std::size_t c = 0; c < n; ++c) {
        BezierCase<T> bc;
        switch (family) {
        case BezierFamily::teapot_random: { // origin on a sphere of radius 9, aimed into the box
            const Vec3<double> o = centre + 9.0 * rng.unit_vector();
            const double x = rng.uniform(-3.2, 3.6);
            const double y = rng.uniform(-2.2, 2.2);
            const double z = rng.uniform(-0.2, 3.4);
            bc.ray = make_ray(to_t<T>(o), to_t<T>(Vec3<double>(x, y, z) - o));
            break;
        }
        case BezierFamily::teapot_silhouette: { // tangent at a surface point, tilted by 10^-6..10^-1
            const BicubicPatch<double> p = patch_d(teapot[rng.below(teapot.size())]);
            const double u = rng.uniform(0.02, 0.98);
            const double v = rng.uniform(0.02, 0.98);
            const Vec3<double> s = evaluate(p, u, v);
            const Vec3<double> nn = normal(p, u, v, Vec3<double>(0, 0, 1));
            Vec3<double> t = glm::cross(nn, rng.unit_vector());
            if (!(glm::dot(t, t) > 1e-12)) t = glm::cross(nn, Vec3<double>(1, 0, 0));
            t = glm::normalize(t);
            const double tilt = (rng.coin() ? 1 : -1) * rng.log_uniform(-6, -1);
            const Vec3<double> dir = t + tilt * nn;
            bc.ray = make_ray(to_t<T>(s - 8.0 * dir), to_t<T>(dir));
            break;
        }
        case BezierFamily::teapot_crack: { // a point of a shared boundary curve, from either side
            const auto pe = shared_edges[rng.below(shared_edges.size())];
            const BicubicPatch<double> p = patch_d(teapot[std::size_t(pe.first)]);
            const double s = rng.uniform(0.01, 0.99);
            const double u = pe.second == 0 ? 0.0 : pe.second == 1 ? 1.0 : s;
            const double v = pe.second == 2 ? 0.0 : pe.second == 3 ? 1.0 : s;
            const Vec3<double> target = evaluate(p, u, v);
            const Vec3<double> dir = 4.0 * rng.unit_vector();
            bc.ray = make_ray(to_t<T>(target - dir), to_t<T>(dir)); // the target at t ≈ 1
            break;
        }
        case BezierFamily::teapot_camera: { // jittered primary rays over a side×side grid
            const int px = int(c % std::size_t(side)), py = int(c / std::size_t(side));
            const double ox = rng.uniform();
            const double oy = rng.uniform();
            bc.ray = make_ray(to_t<T>(cam.eye), to_t<T>(cam.direction(px, py, side, side, ox, oy)));
            break;
        }
        case BezierFamily::random_patch: { // through a point of [-0.1, 1.1]² of the patch
            const std::size_t k = c % patches.size();
            const BicubicPatch<double> p = patch_d(patches[k]);
            const double u = rng.uniform(-0.1, 1.1);
            const double v = rng.uniform(-0.1, 1.1);
            const Vec3<double> target = evaluate(p, u, v);
            const Vec3<double> dir = rng.unit_vector();
            bc.ray = make_ray(to_t<T>(target - 6.0 * dir), to_t<T>(dir));
            bc.scene = std::uint32_t(k + 1);
            break;
        }
        }
        out.push_back(bc);
    }
    return out;
}

} // namespace rayproof::cases
