// areal_vector_bench: speed against error of the quad integral on vector textures (the
// evidence of "The runtime on vector trees": a horizon plane and a sphere over vector art,
// and the flat-cost check).
//
// Textures: samples/vector_fine_lines.svg (fine-line drawing) and samples/vector_map.svg
// (1,602-path map), packed with areal-pack's defaults (pack_to_memory, PackOptions{}).
// Footprints: the pixel quads of two cameras built with the viewer's camera library
// (areal_view_camera), as bench/quad_bench.cpp builds them: the plane (pinhole 1 unit above
// an infinite plane running towards the horizon, the art repeating every 16 units) and the
// unit sphere (spherical mapping, twice around). Per scene x texture, against the reference
// Texture::integrate_quad_exact:
//   - areal integrate_quad at delta in {0.5, 0.2, 0.1, 0.05, 0.02, 0.01} and exact mode;
//   - N x N supersampling of the art's exact point colour (the runtime's point lookup: a
//     zero-area quad is the point sample of the leaf's exact field), Jacobian-weighted over
//     the quad's bilinear parameterisation, N in {1, 2, 4, 8, 16};
//   - OpenImageIO TextureSystem (trilinear; anisotropic 16) on the art rasterised at the
//     tree's finest resolution (2^depth texels a side, each the exact box mean of its square,
//     from integrate_rect), MIP-mapped with a box filter.
// Timing as bench/quad_bench.cpp: every quad timed alone with steady_clock, best of --rounds
// rounds, the harness's own cost subtracted; median, p99, mean and max ns per quad beside
// RMSE and max abs error (premultiplied linear RGBA) and max abs / range (the bound to meet
// is delta: |error| <= delta x range).
// Flat-cost check: random quads (squares, rotated and perspective-jittered) of widths 1 to
// 1000 finest squares (2^-depth), log-uniform, placed anywhere on the art; integrate_quad at
// delta 0.05 and 0.01 per width bin.
//
// Usage: areal_vector_bench [--quick] [--width W --height H] [--rounds N] [--out-dir DIR]
//                           [--note TEXT]
#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>
#include <areal/view/camera.hpp>
#include <areal/view/footprint.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <OpenImageIO/ustring.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace view = areal::view;
using Clock = std::chrono::steady_clock;
using Quad = std::array<areal::Vec2, 4>;

constexpr double PI = 3.14159265358979323846;
const std::vector<double> DELTAS = {0.5, 0.2, 0.1, 0.05, 0.02, 0.01};
const std::vector<int> SUPERSAMPLE_N = {1, 2, 4, 8, 16};
const std::vector<int> OIIO_ANISO = {0, 16};  ///< 0: trilinear

struct Rgba4 {
    double c[4] = {0, 0, 0, 0};
};

std::string strf(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::size_t(q * double(v.size() - 1))];
}

// ------------------------------------------------------------------------------------------
// Footprints (the viewer's camera and footprint library).

struct Scene {
    std::string name, description;
    std::vector<Quad> quads;
};

Quad runtime_quad(const view::Quad2& q) {
    return {areal::Vec2{q[0].x, q[0].y}, areal::Vec2{q[1].x, q[1].y}, areal::Vec2{q[2].x, q[2].y},
            areal::Vec2{q[3].x, q[3].y}};
}

/// Plane y = 0, camera 1 unit above it at (0.3, 1, 0.7), yaw 30 deg, pitched down 20 deg,
/// vertical fov 60 (quad_bench's plane): the top rows are 10 deg below the horizon, where the
/// footprints are long and thin; the art repeats every 16 units.
Scene make_plane(int width, int height) {
    const double yaw = 30 * PI / 180, pitch = -20 * PI / 180;
    const view::Vec3 forward{std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                             std::cos(pitch) * std::cos(yaw)};
    const view::Camera cam =
        view::Camera::look_along({0.3, 1.0, 0.7}, forward, {0, 1, 0}, 60, width, height);
    const view::CornerIndex idx{width, height};
    std::vector<char> hit(idx.count(), 0);
    std::vector<view::Point2> uv(idx.count());
    for (int j = 0; j <= height; ++j)
        for (int i = 0; i <= width; ++i) {
            const view::Ray r = cam.corner_ray(i, j);
            if (!(r.direction.y < 0)) continue;
            const view::Vec3 p = r.origin + r.direction * (-r.origin.y / r.direction.y);
            hit[idx(i, j)] = 1;
            uv[idx(i, j)] = {p.x / 16, p.z / 16};
        }
    Scene s;
    s.name = "plane";
    s.description = std::to_string(width) + "x" + std::to_string(height) +
                    ", fov 60, 1 unit above the plane, pitch -20, yaw 30; art every 16 units";
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const std::size_t c[4] = {idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)};
            if (!(hit[c[0]] && hit[c[1]] && hit[c[2]] && hit[c[3]])) continue;
            s.quads.push_back(runtime_quad({uv[c[0]], uv[c[1]], uv[c[2]], uv[c[3]]}));
        }
    return s;
}

/// Unit sphere from distance 3 at elevation 35 deg (quad_bench's sphere): u = 2 longitude /
/// 2 pi (twice around), v = colatitude / pi; seams unwrapped, pixels round a pole skipped.
Scene make_sphere(int width, int height) {
    const double el = 35 * PI / 180, az = 20 * PI / 180;
    const view::Vec3 pos =
        view::Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * 3.0;
    const view::Camera cam =
        view::Camera::look_along(pos, view::Vec3{} - pos, {0, 1, 0}, 45, width, height);
    const view::CornerIndex idx{width, height};
    std::vector<char> hit(idx.count(), 0);
    std::vector<view::Point2> uv(idx.count());
    std::vector<double> phi(idx.count(), 0);
    for (int j = 0; j <= height; ++j)
        for (int i = 0; i <= width; ++i) {
            const view::Ray r = cam.corner_ray(i, j);
            const double b = view::dot(r.origin, r.direction);
            const double disc = b * b - (view::dot(r.origin, r.origin) - 1);
            if (!(disc > 0)) continue;
            const double t = -b - std::sqrt(disc);
            if (!(t > 0)) continue;
            const view::Vec3 p = r.origin + r.direction * t;
            const std::size_t k = idx(i, j);
            hit[k] = 1;
            phi[k] = std::atan2(p.z, p.x);
            uv[k] = {phi[k] / (2 * PI) * 2, std::acos(std::clamp(p.y, -1.0, 1.0)) / PI};
        }
    Scene s;
    s.name = "sphere";
    s.description = std::to_string(width) + "x" + std::to_string(height) +
                    ", fov 45, unit sphere at distance 3, elevation 35; art twice around";
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const std::size_t c[4] = {idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)};
            if (!(hit[c[0]] && hit[c[1]] && hit[c[2]] && hit[c[3]])) continue;
            if (view::axis_winding({phi[c[0]], phi[c[1]], phi[c[2]], phi[c[3]]}) != 0) continue;
            view::Quad2 q{uv[c[0]], uv[c[1]], uv[c[2]], uv[c[3]]};
            view::unwrap_u(q, 2.0);
            s.quads.push_back(runtime_quad(q));
        }
    return s;
}

// ------------------------------------------------------------------------------------------
// Textures.

struct Art {
    std::string name;
    std::vector<std::uint64_t> words;  ///< the packed file, 8-byte aligned
    std::size_t bytes = 0;
    std::shared_ptr<const areal::Texture> texture;
    int depth = 0;
    double range = 0;  ///< max over channels of (max - min) of the art's colour
    std::string tx_path;
    double pack_seconds = 0, raster_seconds = 0;
};

/// The art's exact colour at a point: the runtime's point lookup (a zero-area quad).
inline Rgba4 point_colour(const areal::Texture& t, double u, double v) {
    const areal::Vec2 c[4] = {{u, v}, {u, v}, {u, v}, {u, v}};
    areal::QuadOptions o;
    areal::QuadResult r;
    t.integrate_quad(c, o, &r);
    return {{r.color.r, r.color.g, r.color.b, r.color.a}};
}

bool load_art(const std::string& svg, const fs::path& out_dir, Art* art) {
    art->name = fs::path(svg).stem().string();
    const auto t0 = Clock::now();
    std::vector<std::uint8_t> bytes;
    try {
        bytes = areal::packer::pack_to_memory(svg, areal::packer::PackOptions{});
    } catch (const std::exception& e) {
        std::cerr << "areal_vector_bench: " << e.what() << "\n";
        return false;
    }
    art->pack_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    art->bytes = bytes.size();
    art->words.assign((bytes.size() + 7) / 8, 0);
    std::memcpy(art->words.data(), bytes.data(), bytes.size());
    areal::Error err;
    art->texture = areal::Texture::open_memory(art->words.data(), art->bytes, &err);
    if (!art->texture) {
        std::cerr << "areal_vector_bench: " << svg << ": " << err.message << "\n";
        return false;
    }
    art->depth = art->texture->info().tree_depth;

    // The raster at the finest node level: each texel the exact box mean of its square.
    const auto t1 = Clock::now();
    const int n = 1 << art->depth;
    std::vector<float> px(std::size_t(n) * std::size_t(n) * 4);
    double lo[4] = {INFINITY, INFINITY, INFINITY, INFINITY},
           hi[4] = {-INFINITY, -INFINITY, -INFINITY, -INFINITY};
    const double s = 1.0 / n;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            areal::AreaIntegral a;
            art->texture->integrate_rect(i * s, j * s, (i + 1) * s, (j + 1) * s, {}, &a);
            const double m[4] = {a.integral.r / a.area, a.integral.g / a.area,
                                 a.integral.b / a.area, a.integral.a / a.area};
            for (int c = 0; c < 4; ++c) {
                px[(std::size_t(j) * std::size_t(n) + std::size_t(i)) * 4 + std::size_t(c)] =
                    float(m[c]);
                lo[c] = std::min(lo[c], m[c]);
                hi[c] = std::max(hi[c], m[c]);
            }
        }
    // Box means never leave [min, max] of the colour; point samples on a 1024^2 grid add
    // extremes the means average away (a line thinner than a texel).
    for (int j = 0; j < 1024; ++j)
        for (int i = 0; i < 1024; ++i) {
            const Rgba4 p = point_colour(*art->texture, (i + 0.5) / 1024, (j + 0.5) / 1024);
            for (int c = 0; c < 4; ++c) {
                lo[c] = std::min(lo[c], p.c[c]);
                hi[c] = std::max(hi[c], p.c[c]);
            }
        }
    art->range = 0;
    for (int c = 0; c < 4; ++c) art->range = std::max(art->range, hi[c] - lo[c]);

    namespace OIIO = OIIO_NAMESPACE;
    OIIO::ImageSpec spec(n, n, 4, OIIO::TypeDesc::FLOAT);
    spec.alpha_channel = -1;  // premultiplied values, filtered as they are
    OIIO::ImageBuf buf(spec, px.data());
    const std::string exr = (out_dir / (art->name + ".exr")).string();
    art->tx_path = (out_dir / (art->name + ".tx")).string();
    if (!buf.write(exr)) {
        std::cerr << "areal_vector_bench: cannot write " << exr << ": " << buf.geterror() << "\n";
        return false;
    }
    OIIO::ImageSpec config;
    config.attribute("maketx:filtername", "box");
    config.attribute("wrapmodes", "periodic,periodic");
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, exr, art->tx_path,
                                          config)) {
        std::cerr << "areal_vector_bench: make_texture: " << OIIO::geterror() << "\n";
        return false;
    }
    art->raster_seconds = std::chrono::duration<double>(Clock::now() - t1).count();
    return true;
}

// ------------------------------------------------------------------------------------------
// Timing (bench/quad_bench.cpp's protocol).

using Eval = std::function<bool(std::size_t, Rgba4&)>;

inline double time_one(const Eval& eval, std::size_t i, Rgba4& out) {
    const auto t0 = Clock::now();
    std::atomic_signal_fence(std::memory_order_seq_cst);
    eval(i, out);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    return double(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count());
}

double timer_overhead_ns() {
    const Eval empty = [](std::size_t, Rgba4&) { return true; };
    std::vector<double> d(200000);
    Rgba4 sink;
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = time_one(empty, i, sink);
    return quantile(d, 0.5);
}

struct Row {
    std::string label;
    double delta = -1;  ///< areal rows: the delta (0: exact); others -1
    std::size_t failures = 0;
    double median_ns = 0, p99_ns = 0, mean_ns = 0, max_ns = 0;
    double rmse = 0, max_abs = 0;
    std::vector<double> ns;  ///< per quad, best round, overhead subtracted
};

struct Method {
    Row row;
    Eval eval;
    std::vector<Rgba4> out;
};

/// Every method in turn, `rounds` times: one untimed warm-up pass, then each quad timed
/// alone; a quad keeps its fastest round.
void run_methods(std::vector<Method>& methods, std::size_t n, double overhead, int rounds) {
    for (Method& m : methods) {
        m.out.assign(n, Rgba4{});
        m.row.ns.assign(n, INFINITY);
    }
    for (int round = 0; round < rounds; ++round)
        for (Method& m : methods) {
            std::size_t failures = 0;
            for (std::size_t i = 0; i < n; ++i) failures += !m.eval(i, m.out[i]);
            if (round == 0) m.row.failures = failures;
            for (std::size_t i = 0; i < n; ++i)
                m.row.ns[i] = std::min(m.row.ns[i], time_one(m.eval, i, m.out[i]) - overhead);
        }
    for (Method& m : methods) {
        Row& r = m.row;
        double total = 0;
        for (double& x : r.ns) total += (x = std::max(0.0, x));
        r.median_ns = quantile(r.ns, 0.5);
        r.p99_ns = quantile(r.ns, 0.99);
        r.max_ns = quantile(r.ns, 1);
        r.mean_ns = n ? total / double(n) : 0;
    }
}

void fill_errors(const std::vector<Rgba4>& out, const std::vector<Rgba4>& ref, Row& r) {
    double sq = 0, mx = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < 4; ++c) {
            const double e = out[i].c[c] - ref[i].c[c];
            sq += e * e;
            mx = std::max(mx, std::fabs(e));
        }
    r.rmse = out.empty() ? 0 : std::sqrt(sq / (4.0 * double(out.size())));
    r.max_abs = mx;
}

Eval areal_eval(const areal::Texture& t, const std::vector<Quad>& quads, double delta) {
    areal::QuadOptions o;
    o.delta = delta;
    return [&t, &quads, o](std::size_t i, Rgba4& out) {
        areal::QuadResult r;
        const areal::Status st = o.delta == 0 ? t.integrate_quad_exact(quads[i].data(), o, &r)
                                              : t.integrate_quad(quads[i].data(), o, &r);
        out = {{r.color.r, r.color.g, r.color.b, r.color.a}};
        return st == areal::Status::ok;
    };
}

/// N x N point samples at the cell centres of the quad's bilinear map, each weighted by the
/// map's Jacobian (converges to the area mean the reference computes).
Eval supersample_eval(const areal::Texture& t, const std::vector<Quad>& quads, int n) {
    return [&t, &quads, n](std::size_t i, Rgba4& out) {
        const Quad& q = quads[i];
        const double e1x = q[1].x - q[0].x, e1y = q[1].y - q[0].y;
        const double e2x = q[3].x - q[0].x, e2y = q[3].y - q[0].y;
        const double e3x = q[0].x - q[1].x + q[2].x - q[3].x;
        const double e3y = q[0].y - q[1].y + q[2].y - q[3].y;
        double acc[4] = {0, 0, 0, 0}, wsum = 0;
        for (int jt = 0; jt < n; ++jt) {
            const double tt = (jt + 0.5) / n;
            const double dsx = e1x + tt * e3x, dsy = e1y + tt * e3y;
            for (int is = 0; is < n; ++is) {
                const double s = (is + 0.5) / n;
                const double w = std::fabs(dsx * (e2y + s * e3y) - dsy * (e2x + s * e3x));
                const Rgba4 p = point_colour(t, q[0].x + s * e1x + tt * e2x + s * tt * e3x,
                                             q[0].y + s * e1y + tt * e2y + s * tt * e3y);
                for (int c = 0; c < 4; ++c) acc[c] += w * p.c[c];
                wsum += w;
            }
        }
        if (!(wsum > 0)) wsum = 1;
        out = {{acc[0] / wsum, acc[1] / wsum, acc[2] / wsum, acc[3] / wsum}};
        return true;
    };
}

struct OiioQuery {
    float s, t, dsdx, dtdx, dsdy, dtdy;
};

OiioQuery oiio_query(const Quad& q) {
    const double cx = (q[0].x + q[1].x + q[2].x + q[3].x) / 4;
    const double cy = (q[0].y + q[1].y + q[2].y + q[3].y) / 4;
    return {float(cx - std::floor(cx)),
            float(cy - std::floor(cy)),
            float(((q[1].x - q[0].x) + (q[2].x - q[3].x)) / 2),
            float(((q[1].y - q[0].y) + (q[2].y - q[3].y)) / 2),
            float(((q[3].x - q[0].x) + (q[2].x - q[1].x)) / 2),
            float(((q[3].y - q[0].y) + (q[2].y - q[1].y)) / 2)};
}

std::string table_header() {
    return "| method | median ns | p99 ns | mean ns | max ns | RMSE | max abs | max abs / range "
           "|\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
}

std::string e2(double v) { return v == 0 ? "0" : strf("%.2e", v); }

std::string table_row(const Row& r, double range) {
    std::ostringstream o;
    o << "| " << r.label << " | " << strf("%.0f", r.median_ns) << " | " << strf("%.0f", r.p99_ns)
      << " | " << strf("%.0f", r.mean_ns) << " | " << strf("%.0f", r.max_ns) << " | " << e2(r.rmse)
      << " | " << e2(r.max_abs) << " | " << strf("%.4f", r.max_abs / range);
    if (r.delta > 0) o << (r.max_abs <= r.delta * range ? " (<= delta)" : " (**> delta**)");
    o << " |";
    if (r.failures) o << " " << r.failures << " failed";
    return o.str();
}

// ------------------------------------------------------------------------------------------
// Flat-cost check.

/// Squares of side w (in finest squares), rotated by a random angle, each corner moved by up
/// to 10 % of w (a perspective-like, convex quad), centred anywhere in the unit square.
std::vector<Quad> flat_cost_quads(int depth, double w_lo, double w_hi, int count,
                                  std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0, 1);
    const double finest = std::ldexp(1.0, -depth);
    std::vector<Quad> quads;
    for (int k = 0; k < count; ++k) {
        const double w = finest * w_lo * std::pow(w_hi / w_lo, uni(rng));
        const double a = 2 * PI * uni(rng), cx = uni(rng), cy = uni(rng);
        Quad q;
        for (int c = 0; c < 4; ++c) {
            const double ang = a + c * PI / 2;
            const double r = w * std::sqrt(0.5);
            q[std::size_t(c)] = {cx + r * std::cos(ang) + 0.1 * w * (uni(rng) - 0.5),
                                 cy + r * std::sin(ang) + 0.1 * w * (uni(rng) - 0.5)};
        }
        quads.push_back(q);
    }
    return quads;
}

struct Options {
    int width = 256, height = 192, rounds = 3;
    int flat_per_bin = 400;
    fs::path out_dir = "vector_bench_out";
    std::string note;
};

std::string run_uptime() {
    std::ifstream f("/proc/loadavg");
    std::string a, b, c;
    f >> a >> b >> c;
    return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "areal_vector_bench: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--quick") {
            opt.width = 128;
            opt.height = 96;
            opt.rounds = 2;
            opt.flat_per_bin = 150;
        } else if (a == "--width") {
            opt.width = std::stoi(next());
        } else if (a == "--height") {
            opt.height = std::stoi(next());
        } else if (a == "--rounds") {
            opt.rounds = std::max(1, std::stoi(next()));
        } else if (a == "--out-dir") {
            opt.out_dir = next();
        } else if (a == "--note") {
            opt.note = next();
        } else {
            std::cerr << "usage: areal_vector_bench [--quick] [--width W --height H] [--rounds N]"
                         " [--out-dir DIR] [--note TEXT]\n";
            return 2;
        }
    }
    fs::create_directories(opt.out_dir);
    const std::string load_start = run_uptime();
    const auto run_start = Clock::now();
    std::ostringstream md;
    {
        const std::time_t now = std::time(nullptr);
        char date[64];
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
        md << "Run " << date << ", load average at start " << load_start << ", " << opt.width << "x"
           << opt.height << ", best of " << opt.rounds << " rounds"
           << (opt.note.empty() ? "" : ", " + opt.note) << ".\n\n";
    }

    std::vector<Art> arts(2);
    const std::string samples = std::string(AREAL_SOURCE_DIR) + "/samples/";
    if (!load_art(samples + "vector_fine_lines.svg", opt.out_dir, &arts[0]) ||
        !load_art(samples + "vector_map.svg", opt.out_dir, &arts[1]))
        return 1;
    for (const Art& a : arts) {
        md << "- " << a.name << ": " << a.bytes << " bytes, depth " << a.depth << " (raster "
           << (1 << a.depth) << "^2 for OIIO), range " << strf("%.3f", a.range) << "; packed in "
           << strf("%.2f", a.pack_seconds) << " s\n";
        std::cout << a.name << ": " << a.bytes << " bytes, depth " << a.depth << ", range "
                  << a.range << ", pack " << a.pack_seconds << " s, raster " << a.raster_seconds
                  << " s" << std::endl;
    }
    const std::vector<Scene> scenes = {make_plane(opt.width, opt.height),
                                       make_sphere(opt.width, opt.height)};
    for (const Scene& s : scenes)
        md << "- " << s.name << ": " << s.description << ", " << s.quads.size() << " quads\n";
    md << "\n";
    const double overhead = timer_overhead_ns();

    namespace OIIO = OIIO_NAMESPACE;
    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
    ts->attribute("max_memory_MB", 1024.0f);
    OIIO::TextureSystem::Perthread* perthread = ts->get_perthread_info();

    for (const Scene& scene : scenes)
        for (const Art& art : arts) {
            const std::vector<Quad>& quads = scene.quads;
            const std::size_t n = quads.size();
            const areal::Texture& t = *art.texture;
            std::vector<Rgba4> ref(n);
            const Eval exact = areal_eval(t, quads, 0);
            std::size_t ref_fail = 0;
            for (std::size_t i = 0; i < n; ++i) ref_fail += !exact(i, ref[i]);
            std::vector<Method> methods;
            for (double d : DELTAS) {
                Method m;
                m.row.label = "areal delta=" + strf("%g", d);
                m.row.delta = d;
                m.eval = areal_eval(t, quads, d);
                methods.push_back(std::move(m));
            }
            {
                Method m;
                m.row.label = "areal exact";
                m.row.delta = 0;
                m.eval = exact;
                methods.push_back(std::move(m));
            }
            for (int N : SUPERSAMPLE_N) {
                Method m;
                m.row.label = "SS " + std::to_string(N) + "x" + std::to_string(N) + " (point)";
                m.eval = supersample_eval(t, quads, N);
                methods.push_back(std::move(m));
            }
            std::vector<OiioQuery> queries(n);
            for (std::size_t i = 0; i < n; ++i) queries[i] = oiio_query(quads[i]);
            OIIO::TextureSystem::TextureHandle* handle =
                ts->get_texture_handle(OIIO::ustring(art.tx_path), perthread);
            if (!handle) {
                std::cerr << "areal_vector_bench: OpenImageIO cannot open " << art.tx_path << "\n";
                return 1;
            }
            for (int aniso : OIIO_ANISO) {
                Method m;
                m.row.label = aniso == 0 ? "OIIO trilinear" : "OIIO aniso " + std::to_string(aniso);
                OIIO::TextureOpt to;
                to.swrap = to.twrap = OIIO::TextureOpt::WrapPeriodic;
                to.interpmode = OIIO::TextureOpt::InterpBilinear;
                to.mipmode = aniso == 0 ? OIIO::TextureOpt::MipModeTrilinear
                                        : OIIO::TextureOpt::MipModeAniso;
                to.anisotropic = aniso == 0 ? 1 : aniso;
                m.eval = [ts, handle, perthread, &queries, to](std::size_t i, Rgba4& o) mutable {
                    const OiioQuery& q = queries[i];
                    float v[4] = {0, 0, 0, 0};
                    const bool ok = ts->texture(handle, perthread, to, q.s, q.t, q.dsdx, q.dtdx,
                                                q.dsdy, q.dtdy, 4, v);
                    o = {{v[0], v[1], v[2], v[3]}};
                    return ok;
                };
                methods.push_back(std::move(m));
            }
            const auto t0 = Clock::now();
            run_methods(methods, n, overhead, opt.rounds);
            md << "### " << scene.name << " x " << art.name << "\n\n"
               << n << " quads"
               << (ref_fail ? ", " + std::to_string(ref_fail) + " reference failures" : "")
               << "; range " << strf("%.3f", art.range) << "\n\n"
               << table_header();
            for (Method& m : methods) {
                fill_errors(m.out, ref, m.row);
                md << table_row(m.row, art.range) << "\n";
            }
            md << "\n";
            std::cout << scene.name << " x " << art.name << ": "
                      << std::chrono::duration<double>(Clock::now() - t0).count() << " s"
                      << std::endl;
        }
    OIIO::TextureSystem::destroy(ts);

    // Flat cost: bins of footprint width in finest squares, half-decades from 1 to 1000.
    const std::vector<double> edges = {1, 3.16, 10, 31.6, 100, 316, 1000};
    md << "### Flat cost: integrate_quad per footprint width (finest squares, 2^-depth)\n\n"
       << opt.flat_per_bin
       << " random quads per bin (squares of log-uniform width, random rotation, corners "
          "jittered by 10 % of the width, anywhere on the art), best of "
       << opt.rounds << " rounds; max abs error against integrate_quad_exact.\n\n"
       << "| art | delta | width bin | median ns | p99 ns | mean ns | max ns | max abs / range "
          "|\n|---|---:|---|---:|---:|---:|---:|---:|\n";
    std::ostringstream flat_summary;
    for (const Art& art : arts)
        for (double delta : {0.05, 0.01}) {
            double med_lo = INFINITY, med_hi = 0, mean_lo = INFINITY, mean_hi = 0;
            for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
                const std::vector<Quad> quads =
                    flat_cost_quads(art.depth, edges[b], edges[b + 1], opt.flat_per_bin, 17 + b);
                std::vector<Rgba4> ref(quads.size());
                const Eval exact = areal_eval(*art.texture, quads, 0);
                for (std::size_t i = 0; i < quads.size(); ++i) exact(i, ref[i]);
                std::vector<Method> ms(1);
                ms[0].eval = areal_eval(*art.texture, quads, delta);
                run_methods(ms, quads.size(), overhead, opt.rounds);
                fill_errors(ms[0].out, ref, ms[0].row);
                const Row& r = ms[0].row;
                med_lo = std::min(med_lo, r.median_ns);
                med_hi = std::max(med_hi, r.median_ns);
                mean_lo = std::min(mean_lo, r.mean_ns);
                mean_hi = std::max(mean_hi, r.mean_ns);
                md << "| " << art.name << " | " << delta << " | " << edges[b] << " - "
                   << edges[b + 1] << " | " << strf("%.0f", r.median_ns) << " | "
                   << strf("%.0f", r.p99_ns) << " | " << strf("%.0f", r.mean_ns) << " | "
                   << strf("%.0f", r.max_ns) << " | " << strf("%.4f", r.max_abs / art.range)
                   << " |\n";
            }
            flat_summary << "- " << art.name << ", delta " << delta << ": median max/min over bins "
                         << strf("%.2f", med_hi / med_lo) << ", mean max/min "
                         << strf("%.2f", mean_hi / mean_lo)
                         << (med_hi / med_lo <= 2 && mean_hi / mean_lo <= 2
                                 ? " (within 2x)"
                                 : " (**not within 2x**)")
                         << "\n";
        }
    md << "\n" << flat_summary.str() << "\n";
    md << "Total " << strf("%.0f", std::chrono::duration<double>(Clock::now() - run_start).count())
       << " s; load average at end " << run_uptime() << "; timer overhead "
       << strf("%.0f", overhead) << " ns subtracted.\n";

    std::cout << "\n" << md.str();
    std::ofstream(opt.out_dir / "vector_table.md") << md.str();
    return 0;
}
