// SPDX-License-Identifier: Apache-2.0
#include "polardot/render/render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "harness/block_dut.hpp"
#include "harness/block_models.hpp"
#include "harness/stream.hpp"
#include "polardot/angles.hpp"
#include "polardot/reference.hpp"

namespace polardot::render {

namespace {

constexpr Widths kWidths{12, 12};
constexpr double kPi = 3.14159265358979323846;

using Vec = Vec3;  // golden/include/polardot/reference.hpp
Vec operator+(Vec a, Vec b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec operator-(Vec a, Vec b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec operator*(double s, Vec a) {
    return {s * a.x, s * a.y, s * a.z};
}
double length(Vec a) {
    return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
}
Vec normalize(Vec a) {
    return (1.0 / length(a)) * a;
}

// Polar angles of a unit vector by eq. (4): y = sin a, x = cos a sin b, z = cos a cos b.
struct Polar {
    double alpha, beta;
};
Polar to_polar(Vec n) {
    return {std::asin(std::clamp(n.y, -1.0, 1.0)), std::atan2(n.x, n.z)};
}
Vec from_polar(double alpha, double beta) {
    return polar_to_cartesian(alpha, beta);
}
double radians(double degrees) {
    return degrees * kPi / 180.0;
}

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

// Height and its gradient in (u, v).
struct Bump {
    double du, dv;
};
Bump bump_at(const RenderOptions& o, double u, double v) {
    if (o.bump_map) {
        const double eu = 1.0 / o.bump_map->width, ev = 1.0 / o.bump_map->height;
        return {(o.bump_map->sample(u + eu, v) - o.bump_map->sample(u - eu, v)) / (2 * eu),
                (o.bump_map->sample(u, v + ev) - o.bump_map->sample(u, v - ev)) / (2 * ev)};
    }
    // Procedural dimples: h = 1/2 + 1/2 sin(16 pi u) sin(16 pi v).
    const double k = 16 * kPi;
    return {0.5 * k * std::cos(k * u) * std::sin(k * v),
            0.5 * k * std::sin(k * u) * std::cos(k * v)};
}

// The dot products of one engine for a batch of angle-code pairs, in order.
std::vector<double> dots(Engine engine, const std::vector<AngleVector>& pairs, RenderResult& r,
                         const Progress& progress) {
    std::vector<double> out;
    out.reserve(pairs.size());
    const double lsb = std::ldexp(1.0, -kWidths.cos_w);
    if (engine == Engine::exact) {
        const ExactTable exact(kWidths);
        for (const AngleVector& v : pairs) out.push_back(exact.dot(v));
        r.dot_products += pairs.size();
        return out;
    }
    const GoldenModel golden(kWidths);  // the golden engine, and the RTL's scoreboard
    if (engine == Engine::golden) {
        for (const AngleVector& v : pairs) out.push_back(golden.dot(v) * lsb);
        r.dot_products += pairs.size();
        return out;
    }
    // The Verilated pipelined block, streamed; the scoreboard checks every
    // result against the golden model.
    sim::BlockDut<sim::PipeModel_a12_c12, sim::NoProbe> dut(kWidths, false);  // no register probe
    std::size_t next = 0;
    sim::StreamOptions so;
    so.measure_error = false;
    so.context = "polardot-render";
    const std::uint64_t step = std::max<std::uint64_t>(1, pairs.size() / 20);
    so.on_result = [&](const AngleVector&, std::int32_t dot) {
        out.push_back(dot * lsb);
        if (progress && out.size() % step == 0) progress(out.size(), pairs.size());
    };
    const auto report = sim::run_stream(
        dut, golden,
        [&](AngleVector& v) {
            if (next == pairs.size()) return false;
            v = pairs[next++];
            return true;
        },
        so);
    r.dot_products += report.results;
    r.rtl_mismatches += report.mismatches + report.lost + report.spurious + report.protocol_errors;
    r.rtl_clocks += report.clocks;
    if (out.size() != pairs.size()) throw std::runtime_error("the RTL lost results");
    return out;
}

std::uint8_t to_byte(double linear) {
    const double g = std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / 2.2);
    return static_cast<std::uint8_t>(std::lround(g * 255.0));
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

std::uint32_t angle_code(double rad) {
    // The contract's conversion (docs/formats.md, "Angles"), the CLI's too.
    const std::optional<std::uint32_t> code = angle_to_code(kWidths, rad, AngleUnit::radians);
    if (!code) throw std::invalid_argument("an angle of the scene is not finite");
    return *code;
}

RenderResult render(const RenderOptions& o, Engine engine, const Progress& progress) {
    if (o.size < 8 || o.size > 8192) throw std::invalid_argument("size must be 8..8192");
    RenderResult r;
    r.image = RgbImage(o.size, o.size);
    r.intensity.assign(static_cast<std::size_t>(o.size) * o.size, -1.0F);

    // Light, viewer and half vector as codes (the same for every pixel).
    const std::uint32_t la = angle_code(radians(o.light_alpha)),
                        lb = angle_code(radians(o.light_beta));
    const std::uint32_t va = angle_code(radians(o.view_alpha)),
                        vb = angle_code(radians(o.view_beta));
    auto code_rad = [](std::uint32_t c) { return code_to_radians(kWidths, c); };
    const Vec lv = from_polar(code_rad(la), code_rad(lb)),
              vv = from_polar(code_rad(va), code_rad(vb));
    const Polar hp = to_polar(normalize(lv + vv));
    const std::uint32_t ha = angle_code(hp.alpha), hb = angle_code(hp.beta);

    // Every pixel's normal codes, perturbed by adding to the angles.
    std::vector<std::size_t> lit;  // pixel index of each surface pixel
    std::vector<AngleVector> pairs;
    const bool ct = o.shading == Shading::cook_torrance;
    const int per_pixel = ct ? 5 : 2;
    const std::vector<GeometrySample> geometry = scene_geometry(o.scene, o.size);
    for (int py = 0; py < o.size; ++py) {
        for (int px = 0; px < o.size; ++px) {
            const GeometrySample& g = geometry[static_cast<std::size_t>(py) * o.size + px];
            if (!g.hit) continue;
            const Polar n{g.alpha, g.beta};
            const Bump b = bump_at(o, g.u, g.v);
            const std::uint32_t na = angle_code(n.alpha + o.bump * b.dv / 64.0);
            const std::uint32_t nb = angle_code(n.beta + o.bump * b.du / 64.0);
            lit.push_back(static_cast<std::size_t>(py) * o.size + px);
            pairs.push_back({na, nb, la, lb});  // N.L
            pairs.push_back({na, nb, ha, hb});  // N.H
            if (ct) {
                pairs.push_back({na, nb, va, vb});  // N.V
                pairs.push_back({ha, hb, la, lb});  // H.L
                pairs.push_back({ha, hb, va, vb});  // H.V
            }
        }
    }
    const std::vector<double> d = dots(engine, pairs, r, progress);

    const double ambient = 0.06, kd = 0.75, ks = ct ? 0.9 : 0.5;
    const double albedo[3] = {0.95, 0.62, 0.38};
    for (std::size_t i = 0; i < lit.size(); ++i) {
        const double nl = d[per_pixel * i], nh = d[per_pixel * i + 1];
        double spec = 0.0;
        if (nl > 0 && nh > 0) {
            if (!ct) {
                spec = std::pow(nh, o.shininess);
            } else {
                const double nv = d[per_pixel * i + 2], hl = d[per_pixel * i + 3],
                             hv = d[per_pixel * i + 4];
                if (nv > 0 && hv > 0) {
                    const double m2 = o.roughness * o.roughness, nh2 = nh * nh;
                    const double dist = std::exp((nh2 - 1) / (m2 * nh2)) / (kPi * m2 * nh2 * nh2);
                    const double fres =
                        o.fresnel + (1 - o.fresnel) * std::pow(1 - std::clamp(hl, 0.0, 1.0), 5);
                    const double geom = std::min({1.0, 2 * nh * nv / hv, 2 * nh * nl / hv});
                    spec = dist * fres * geom / (4 * nv);  // D F G / (4 N.L N.V), times N.L
                }
            }
        }
        const double diffuse = std::max(nl, 0.0);
        r.intensity[lit[i]] = static_cast<float>(kd * diffuse + ks * spec);
        std::uint8_t* p =
            r.image.at(static_cast<int>(lit[i] % o.size), static_cast<int>(lit[i] / o.size));
        for (int c = 0; c < 3; ++c)
            p[c] = to_byte(albedo[c] * (ambient + kd * diffuse) + ks * spec);
    }
    for (int py = 0; py < o.size; ++py) {
        for (int px = 0; px < o.size; ++px) {
            if (r.intensity[static_cast<std::size_t>(py) * o.size + px] < 0) {
                std::uint8_t* p = r.image.at(px, py);
                p[0] = p[1] = p[2] = 24;
            }
        }
    }
    return r;
}

double psnr(const RgbImage& a, const RgbImage& b) {
    if (a.rgb.size() != b.rgb.size()) throw std::invalid_argument("psnr: sizes differ");
    double sum = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const double e = static_cast<double>(a.rgb[i]) - b.rgb[i];
        sum += e * e;
    }
    if (sum == 0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (sum / static_cast<double>(a.rgb.size())));
}

int worst_difference(const RgbImage& a, const RgbImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        worst = std::max(worst, std::abs(a.rgb[i] - b.rgb[i]));
    return worst;
}

RgbImage error_map(const RgbImage& a, const RgbImage& b, int gain) {
    RgbImage e(a.width, a.height);
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a.rgb[i + c] - b.rgb[i + c]));
        const auto v = static_cast<std::uint8_t>(std::min(255, m * gain));
        e.rgb[i] = e.rgb[i + 1] = e.rgb[i + 2] = v;
    }
    return e;
}

}  // namespace polardot::render
