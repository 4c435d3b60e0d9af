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
#include "vec.hpp"

namespace polardot::render {

namespace {

constexpr Widths kWidths{12, 12};
using Vec = Vec3;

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

}  // namespace polardot::render
