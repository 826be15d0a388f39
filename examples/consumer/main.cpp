// A ray from z = -5 toward a unit sphere at the origin: certified hit at t = 4 with a proven bound.
#include <cstdio>

#include <rayproof/rayproof.hpp>

int main()
{
    const rayproof::Ray<double> ray{{0, 0, -5}, {0, 0, 1}};
    const rayproof::Sphere<double> sphere{{0, 0, 0}, 1};
    const auto hit = rayproof::intersect(ray, sphere, rayproof::sphere_method::certified);
    if (!hit || hit->t != 4.0) return 1;
    std::printf("hit at t = %g (|t - exact| <= %g)\n", hit->t, hit->t_error);
    return rayproof::occluded(ray, sphere) ? 0 : 1;
}
