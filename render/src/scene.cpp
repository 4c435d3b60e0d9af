// SPDX-License-Identifier: Apache-2.0
#include "polardot/render/scene.hpp"

#include <cmath>
#include <optional>

#include "vec.hpp"

namespace polardot::render {

namespace {

using Vec = Vec3;

// A surface point seen through pixel (px, py): its normal and texture coordinates.
struct Hit {
    Vec normal;
    double u, v;
};

std::optional<Hit> intersect(Scene scene, double x, double y) {
    switch (scene) {
        case Scene::sphere: {
            const double r = 0.9, rr = x * x + y * y;
            if (rr >= r * r) return std::nullopt;
            const Vec n = normalize({x, y, std::sqrt(r * r - rr)});
            return Hit{n, 0.5 + std::atan2(n.x, n.z) / (2 * kPi), 0.5 - std::asin(n.y) / kPi};
        }
        case Scene::plane: {
            // A plane tilted back by 40 degrees, filling the view.
            const Vec n = from_polar(radians(40.0), 0.0);
            return Hit{n, 0.25 * (x + 1.0), 0.25 * (y + 1.0) / std::cos(radians(40.0))};
        }
        case Scene::torus: {
            // Torus R = 0.55, r = 0.28 in a plane tilted by 60 degrees about x;
            // sphere tracing along the ray (x, y, 2) -> -z.
            const double big = 0.55, small = 0.28, c = std::cos(radians(60.0)),
                         s = std::sin(radians(60.0));
            auto local = [&](Vec p) { return Vec{p.x, c * p.y - s * p.z, s * p.y + c * p.z}; };
            auto sdf = [&](Vec q) {
                const double ring = std::sqrt(q.x * q.x + q.z * q.z) - big;
                return std::sqrt(ring * ring + q.y * q.y) - small;
            };
            double t = 0.0;
            for (int i = 0; i < 200 && t < 4.0; ++i) {
                const Vec q = local({x, y, 2.0 - t});
                const double d = sdf(q);
                if (d < 1e-7) {
                    const double len = std::sqrt(q.x * q.x + q.z * q.z);
                    const Vec centre{big * q.x / len, 0.0, big * q.z / len};
                    const Vec nl = normalize(q - centre);
                    const Vec n{nl.x, c * nl.y + s * nl.z,
                                -s * nl.y + c * nl.z};  // back to view space
                    return Hit{n, 0.5 + std::atan2(q.z, q.x) / (2 * kPi),
                               0.5 + std::atan2(q.y, len - big) / (2 * kPi)};
                }
                t += d;
            }
            return std::nullopt;
        }
    }
    return std::nullopt;
}

}  // namespace

std::vector<GeometrySample> scene_geometry(Scene scene, int size) {
    std::vector<GeometrySample> out(static_cast<std::size_t>(size) * size);
    for (int py = 0; py < size; ++py) {
        for (int px = 0; px < size; ++px) {
            const double x = 2.0 * (px + 0.5) / size - 1.0, y = 1.0 - 2.0 * (py + 0.5) / size;
            const auto hit = intersect(scene, x, y);
            if (!hit) continue;
            const Polar n = to_polar(hit->normal);
            out[static_cast<std::size_t>(py) * size + px] = {true, n.alpha, n.beta, hit->u, hit->v};
        }
    }
    return out;
}

}  // namespace polardot::render
