// lib/tests/test_camera.cpp — the NFF viewing model: centre pixel along at - from, the vertical
// field of view between the centres of the top and bottom rows, orientation of rows/columns.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <rayproof/camera.hpp>

#include "test_support.hpp"

using namespace rayproof_test;
using rayproof::Camera;
using rayproof::View;

namespace {

using L = long double;

L angle_deg(const Vec3<double>& a, const Vec3<double>& b)
{
    const Vec3<L> x(a), y(b);
    const L cross = glm::length(glm::cross(x, y));
    return std::atan2(cross, glm::dot(x, y)) * 180.0L / 3.141592653589793238462643383279502884L;
}

View make_view(Vec3<double> from, Vec3<double> at, Vec3<double> up, double angle, int w, int h)
{
    View v;
    v.from = from;
    v.at = at;
    v.up = up;
    v.angle_deg = angle;
    v.width = w;
    v.height = h;
    v.hither = 0.125;
    return v;
}

std::vector<View> views()
{
    std::vector<View> out;
    out.push_back(View{}); // defaults: 45 degrees, 512 x 512
    const Vec3<double> spd_from(2.1, 1.3, 1.7), origin(0, 0, 0), z(0, 0, 1), y(0, 1, 0);
    for (int size : {3, 101, 511, 512})
        for (double angle : {10.0, 45.0, 60.0, 90.0, 120.0}) {
            out.push_back(make_view(spd_from, origin, z, angle, size, size));
            out.push_back(make_view({0, 0, 0}, {0, 0, -1}, y, angle, size, size));
            out.push_back(make_view({-3, 7, 2.5}, {10, -1, 0.25}, {0.1, 0.2, 1}, angle, size, size));
        }
    out.push_back(make_view(spd_from, origin, z, 45, 301, 201)); // non-square
    out.push_back(make_view(spd_from, origin, z, 45, 201, 301));
    return out;
}

Vec3<double> right_of(const View& v) { return glm::normalize(glm::cross(v.at - v.from, v.up)); }

} // namespace

TEST_CASE("camera: centre pixel of an odd-sized image looks along at - from", "[camera]")
{
    for (const View& v : views()) {
        if (v.width % 2 == 0 || v.height % 2 == 0) continue;
        const Camera<double> cam(v);
        const int ic = (v.width - 1) / 2, jc = (v.height - 1) / 2;
        const Vec3<double> d = cam.direction(ic, jc);
        const Vec3<double> f = glm::normalize(v.at - v.from);
        INFO("from " << str(v.from) << " at " << str(v.at) << " size " << v.width << "x" << v.height);
        const double eps = std::numeric_limits<double>::epsilon();
        CHECK(std::abs(d.x - f.x) <= 2 * eps);
        CHECK(std::abs(d.y - f.y) <= 2 * eps);
        CHECK(std::abs(d.z - f.z) <= 2 * eps);
        CHECK(glm::dot(d, f) > 0);
        const auto r = cam.primary_ray(ic, jc);
        CHECK(r.direction == d);
    }
    // Axis-aligned: bit-exact.
    const Camera<double> cam(make_view({0, 0, 0}, {0, 0, -7}, {0, 1, 0}, 45, 11, 11));
    CHECK(cam.direction(5, 5) == Vec3<double>(0, 0, -1));
    const Camera<float> camf(make_view({0, 0, 0}, {0, 0, -7}, {0, 1, 0}, 45, 11, 11));
    CHECK(camf.primary_ray(5, 5).direction == Vec3<float>(0, 0, -1));
}

TEMPLATE_TEST_CASE("camera: angle between the top and bottom row centres is angle_deg", "[camera]",
                   float, double)
{
    using T = TestType;
    // NFF: angle_deg is the full angle from the centre of the top pixel row to the centre of the
    // bottom row, measured through the middle column.
    const double tol_T = std::is_same_v<T, float> ? 1e-4 : 1e-12;
    for (const View& v : views()) {
        const Camera<T> cam(v);
        const double xc = 0.5 * (v.width - 1);
        INFO("angle " << v.angle_deg << " size " << v.width << "x" << v.height << " from " << str(v.from));
        CHECK(std::abs(double(angle_deg(cam.direction(xc, 0), cam.direction(xc, v.height - 1))) - v.angle_deg) <= 1e-12);
        if (v.width % 2 == 1) {
            const int ic = (v.width - 1) / 2;
            const auto top = cam.primary_ray(ic, 0), bottom = cam.primary_ray(ic, v.height - 1);
            const L a = angle_deg(rayproof::widen<double>(top.direction), rayproof::widen<double>(bottom.direction));
            CHECK(std::abs(double(a) - v.angle_deg) <= tol_T);
        }
        if (v.width == v.height) // square pixels: the same angle from left to right column
            CHECK(std::abs(double(angle_deg(cam.direction(0, 0.5 * (v.height - 1)),
                                            cam.direction(v.width - 1, 0.5 * (v.height - 1)))) -
                           v.angle_deg) <= 1e-12);
    }
}

TEMPLATE_TEST_CASE("camera: row 0 is at the top and column 0 at the left", "[camera]", float, double)
{
    using T = TestType;
    for (const View& v : views()) {
        const Camera<T> cam(v);
        const Vec3<double> right = right_of(v);
        const double xc = 0.5 * (v.width - 1), yc = 0.5 * (v.height - 1);
        INFO("size " << v.width << "x" << v.height << " from " << str(v.from) << " up " << str(v.up));
        // "Up" of the image is the camera's true up, right x forward (View::up projected).
        const Vec3<double> forward = glm::normalize(v.at - v.from);
        const Vec3<double> true_up = glm::normalize(glm::cross(right, forward));
        CHECK(glm::dot(true_up, v.up) > 0);
        CHECK(glm::dot(cam.direction(xc, 0), true_up) > 0);
        CHECK(glm::dot(cam.direction(xc, v.height - 1), true_up) < 0);
        CHECK(glm::dot(rayproof::widen<double>(cam.primary_ray(0, 0).direction), true_up) > 0);
        CHECK(glm::dot(cam.direction(0, yc), right) < 0);
        CHECK(glm::dot(cam.direction(v.width - 1, yc), right) > 0);
        // right = normalize((at - from) x up): the left-right difference along the centre row.
        const Vec3<double> lr = glm::normalize(cam.direction(v.width - 1, yc) - cam.direction(0, yc));
        CHECK(glm::length(lr - right) <= 1e-12);
        // The true up (right x forward) is perpendicular to right and leans toward View::up.
        const Vec3<double> tb = glm::normalize(cam.direction(xc, 0) - cam.direction(xc, v.height - 1));
        CHECK(std::abs(glm::dot(tb, right)) <= 1e-12);
        CHECK(glm::dot(tb, v.up) > 0);
        CHECK(glm::dot(tb, glm::normalize(v.at - v.from)) == Approx(0).margin(1e-12));
        // Top-left pixel: above and to the left.
        const auto r = cam.primary_ray(0, 0);
        CHECK(glm::dot(rayproof::widen<double>(r.direction), right) < 0);
        CHECK(glm::dot(rayproof::widen<double>(r.direction), tb) > 0);
    }
}

TEMPLATE_TEST_CASE("camera: primary rays start at the eye with unit directions", "[camera]", float,
                   double)
{
    using T = TestType;
    const View v = make_view({2.1, 1.3, 1.7}, {0, 0, 0}, {0, 0, 1}, 45, 64, 48);
    const Camera<T> cam(v);
    CHECK(cam.view().width == 64);
    const double eps = std::numeric_limits<T>::epsilon();
    for (int j = 0; j < v.height; j += 7)
        for (int i = 0; i < v.width; i += 5) {
            const auto r = cam.primary_ray(i, j);
            CHECK(r.origin == Vec3<T>(v.from));
            CHECK(r.t_min == T(v.hither));
            CHECK(r.t_max == std::numeric_limits<T>::infinity());
            CHECK(std::abs(double(glm::length(rayproof::widen<double>(r.direction))) - 1) <= 2 * eps);
            CHECK(rayproof::is_valid(r));
        }
}

TEST_CASE("camera: degenerate views give rays that miss", "[camera]")
{
    const auto s = sphere(v3<double>(0, 0, 0), 1.0);
    // from == at, and up parallel to the view direction.
    for (const View& v : {make_view({1, 1, 1}, {1, 1, 1}, {0, 0, 1}, 45, 9, 9),
                          make_view({0, 0, 5}, {0, 0, 0}, {0, 0, 1}, 45, 9, 9)}) {
        const Camera<double> cam(v);
        for (int j = 0; j < 9; j += 4)
            for (int i = 0; i < 9; i += 4) {
                const auto r = cam.primary_ray(i, j);
                CHECK_FALSE(rayproof::is_valid(r));
                for_each_method([&](auto m) { CHECK_FALSE(rayproof::occluded(r, s, m)); });
            }
    }
}
