// rayproof/camera.hpp — the NFF viewing model (Haines, "Neutral File Format", SPD 3.x):
// primary ray = eye + t·(pixel - eye).
#pragma once

#include <cmath>

#include "rayproof/ray.hpp"

namespace rayproof {

/// An NFF "v" entity. `angle_deg` is the full angle "from the centre of the top pixel row to the
/// bottom pixel row and left column to right column" (NFF spec); pixels are square.
struct View {
    Vec3<double> from{0, 0, 0};
    Vec3<double> at{0, 0, -1};
    Vec3<double> up{0, 1, 0};
    double angle_deg = 45;
    double hither = 0;
    int width = 512;
    int height = 512;
};

/// Primary rays of a View. Pixel (i, j): column i left to right, row j top (0) to bottom.
/// The camera basis is computed in double: forward = normalize(at - from),
/// right = normalize(forward × up), true up = right × forward. Ray directions are unit in
/// double and then rounded to T (so |d| = 1 within 1 ULP of T); t is distance from the eye.
/// A degenerate view (from == at, or up parallel to the view direction) yields NaN directions,
/// which every rayproof routine treats as a miss.
template <class T>
class Camera {
public:
    explicit Camera(const View& v) : view_(v)
    {
        forward_ = glm::normalize(v.at - v.from);
        right_ = glm::normalize(glm::cross(forward_, v.up));
        up_ = glm::cross(right_, forward_);
        const int rows = v.height > 1 ? v.height - 1 : 1;
        // Spacing between pixel centres at unit distance: tan(angle/2) spans half the rows.
        step_ = 2.0 * std::tan(0.5 * v.angle_deg * 3.14159265358979323846 / 180.0) / rows;
    }

    const View& view() const noexcept { return view_; }

    /// Direction through (x, y) in continuous pixel coordinates (pixel centres at integers).
    Vec3<double> direction(double x, double y) const noexcept
    {
        const double sx = (x - 0.5 * (view_.width - 1)) * step_;
        const double sy = (0.5 * (view_.height - 1) - y) * step_;
        return glm::normalize(forward_ + sx * right_ + sy * up_);
    }

    /// The primary ray through the centre of pixel (i, j), t in (hither, +inf].
    Ray<T> primary_ray(int i, int j) const noexcept
    {
        const Vec3<double> d = direction(i, j);
        Ray<T> r;
        r.origin = Vec3<T>(view_.from);
        r.direction = Vec3<T>(d);
        r.t_min = static_cast<T>(view_.hither);
        return r;
    }

private:
    View view_;
    Vec3<double> forward_{}, right_{}, up_{};
    double step_ = 0;
};

} // namespace rayproof
