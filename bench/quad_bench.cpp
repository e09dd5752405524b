// areal_quad_bench: speed against error of the quad integral (issue 3, "Evidence: speed
// against error, measured side by side").
//
// A fixed, deterministic set of realistic pixel footprints (every parameter below is a
// constant in this file, so the committed code is the committed footprint set):
//   - plane:  a pinhole camera over an infinite textured plane running to the horizon
//             (magnification near the camera, extreme minification and anisotropy near the
//             horizon);
//   - sphere: a unit sphere with the spherical (longitude/latitude) mapping.
// Rays go through the (m+1)(n+1) pixel corners (the article's Fig. 1); a pixel whose four
// corner rays hit the surface gives the quad a-b-c-d of its corner hits in texture-plane
// coordinates. Textures are 1024^2: a checkerboard, a zone plate and value noise, made in
// memory, packed exactly by the test fixture (no packer, no image I/O) and also written as a
// linear float EXR and turned into a tiled MIP-mapped texture by OpenImageIO's make_texture.
//
// For every scene x texture, against the reference Texture::integrate_quad_exact:
//   - areal integrate_quad at delta in {0.5, 0.2, 0.1, 0.05, 0.02, 0.01}, and exact mode;
//   - N x N supersampling, N in {1, 2, 4, 8, 16}: point samples of the in-memory image at
//     the centres of an N x N grid in the quad's bilinear parameterisation (Jacobian-weighted);
//   - OpenImageIO TextureSystem: trilinear, anisotropic 4, 16, 32, fed the quad's centre and
//     derivatives.
// Each quad is timed on its own with steady_clock (one thread, scanline order): `--rounds`
// rounds (3) of every method, each a pass over all quads timed as a whole (the frame's mean
// per lookup, and the warm-up) then a pass timing each quad; a quad keeps its fastest round;
// the harness's own cost, measured at start-up, is subtracted (see run_methods). Per method:
// median, p99, mean and max ns per quad and the pass mean, beside RMSE and max abs error.
// Output: a table on stdout, and quad_table.md (with the cost breakdown by footprint width
// and anisotropy of issue 10), quad_results.csv and quad_bins.csv in --out-dir; then
// bench/plot_quad.py draws the error-against-time plot from the CSV. `--issue10` runs issue
// 10's harness instead (512 x 512, the plane's horizon in view, the methods of its table).
//
// Usage: areal_quad_bench [--out-dir DIR] [--data-dir DIR] [--width W --height H] [--quick]
//                         [--issue10] [--rounds N] [--note TEXT] [--footprints]

#include <algorithm>

#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>
#include <areal/view/camera.hpp>
#include <areal/view/footprint.hpp>

#include "packed_texture_fixture.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>
#include <OpenImageIO/ustring.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace view = areal::view;
using Clock = std::chrono::steady_clock;
using Quad = std::array<areal::Vec2, 4>;

constexpr int TEXTURE_SIDE = 1024;
constexpr double PI = 3.14159265358979323846;
const std::vector<double> DELTAS = {0.5, 0.2, 0.1, 0.05, 0.02, 0.01};
const std::vector<int> SUPERSAMPLE_N = {1, 2, 4, 8, 16};
const std::vector<int> OIIO_ANISO = {0, 4, 16, 32};  ///< 0: trilinear

struct Rgb {
    double r = 0, g = 0, b = 0;
};

std::string strf(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// ------------------------------------------------------------------------------------------
// Scenes: the footprint sets. The camera, the corner-ray grid and the quads' seam, pole and
// shape measures are the viewer's (areal_view_camera, viewer/include/areal/view/), so the
// bench measures footprints built exactly as areal-view builds them.

struct FootprintSummary {
    double width_min = 0, width_median = 0, width_max = 0;  ///< sqrt(area), texels
    double aniso_median = 0, aniso_p99 = 0, aniso_max = 0;  ///< singular-value ratio
    double magnified_fraction = 0;                          ///< width < 1 texel
    double extent_max_tiles = 0;                            ///< largest bounding-box side
};

struct Scene {
    std::string name;
    std::string description;
    std::vector<Quad> quads;
    std::size_t pixels = 0;
    std::size_t skipped_miss = 0;  ///< some corner ray missed the surface
    std::size_t skipped_pole = 0;  ///< the pixel's corners wind around a pole (sphere)
    FootprintSummary summary;
    std::vector<double> width;       ///< per quad: sqrt(area), texels
    std::vector<double> anisotropy;  ///< per quad: singular-value ratio of the Jacobian
};

/// Corner hits of one camera over one surface.
///
/// The bench's images are the viewer's screen mirrored left to right: its pixel (i, j) has
/// the corners of screen columns W - i and W - i - 1. Its first camera had right = up x
/// forward, the viewer's has forward x up; reading the viewer's grid from the right keeps the
/// footprint sets of every earlier run bit for bit (when W is a power of two, as in every
/// preset, screen x at column W - i is exactly minus that at column i; `--footprints` prints
/// the checksum that shows it).
struct CornerGrid {
    view::CornerIndex index;
    std::vector<char> hit;
    std::vector<view::Point2> uv;
    std::vector<double> phi;  ///< longitude of the hit (sphere only), for the pole test

    CornerGrid(int width, int height) : index{width, height} {
        hit.assign(index.count(), 0);
        uv.resize(index.count());
    }
    /// Grid indices of the bench pixel (i, j)'s corners a, b, c, d (b right of a, d below a).
    std::array<std::size_t, 4> pixel_corners(int i, int j) const {
        const int left = index.width - i, right = left - 1;
        return {index(left, j), index(right, j), index(right, j + 1), index(left, j + 1)};
    }
    bool all_hit(const std::array<std::size_t, 4>& c) const {
        return hit[c[0]] && hit[c[1]] && hit[c[2]] && hit[c[3]];
    }
    view::Quad2 quad(const std::array<std::size_t, 4>& c) const {
        return {uv[c[0]], uv[c[1]], uv[c[2]], uv[c[3]]};
    }
};

Quad runtime_quad(const view::Quad2& q) {
    return {areal::Vec2{q[0].x, q[0].y}, areal::Vec2{q[1].x, q[1].y}, areal::Vec2{q[2].x, q[2].y},
            areal::Vec2{q[3].x, q[3].y}};
}

/// The plane scene's camera: 1 unit above the plane at (0.3, 1, 0.7), turned by `yaw_deg`
/// (so texture and screen axes differ) and pitched down by `pitch_deg`.
struct PlaneView {
    double yaw_deg = 30, pitch_deg = 20, vfov_deg = 60;
};

/// Plane y = 0 under a pinhole camera; the texture repeats every 16 world units, which makes
/// the nearest footprints about half a texel wide at 256 x 192 (magnification) while those
/// in the rows just below the horizon span many tiles.
Scene make_plane_scene(int width, int height, const PlaneView& pv = {}) {
    const double yaw = pv.yaw_deg * PI / 180.0, pitch = -pv.pitch_deg * PI / 180.0;
    const view::Vec3 forward{std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                             std::cos(pitch) * std::cos(yaw)};
    const view::Camera cam =
        view::Camera::look_along({0.3, 1.0, 0.7}, forward, {0, 1, 0}, pv.vfov_deg, width, height);
    const double tiles_per_unit = 1.0 / 16.0;

    CornerGrid g(width, height);
    for (int j = 0; j <= height; ++j)
        for (int i = 0; i <= width; ++i) {
            const view::Ray ray = cam.corner_ray(i, j);
            const view::Vec3 d = ray.direction;
            if (!(d.y < 0)) continue;  // parallel to or away from the plane: a miss
            const double t = -ray.origin.y / d.y;
            const view::Vec3 p = ray.origin + d * t;
            g.hit[g.index(i, j)] = 1;
            g.uv[g.index(i, j)] = {p.x * tiles_per_unit, p.z * tiles_per_unit};
        }

    Scene s;
    s.name = "plane";
    s.description = "pinhole camera " + std::to_string(width) + "x" + std::to_string(height) +
                    ", vertical fov " + strf("%g", pv.vfov_deg) +
                    " deg, 1 unit above an infinite plane, pitch -" + strf("%g", pv.pitch_deg) +
                    " deg, yaw " + strf("%g", pv.yaw_deg) + " deg; texture repeats every 16 units";
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            ++s.pixels;
            const std::array<std::size_t, 4> c = g.pixel_corners(i, j);
            if (!g.all_hit(c)) {
                ++s.skipped_miss;
                continue;
            }
            s.quads.push_back(runtime_quad(g.quad(c)));
        }
    return s;
}

/// Unit sphere seen from distance 3 at 35 degrees elevation (so the north pole is on the
/// visible disc), spherical mapping u = 2 * longitude / 2pi, v = latitude-from-north / pi: the
/// texture wraps twice around and once from pole to pole. Seam: view::unwrap_u (each
/// corner's u the representative nearest the first corner's). Poles: a pixel whose corners
/// wind around a pole (view::axis_winding) has no quad (its true footprint is not a
/// quadrilateral in (u, v)); it is skipped and counted. Pixels next to the pole are kept:
/// they are the most anisotropic footprints of the set.
Scene make_sphere_scene(int width, int height, double vfov_deg = 45) {
    const double el = 35.0 * PI / 180.0, az = 20.0 * PI / 180.0;
    const view::Vec3 pos =
        view::Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * 3.0;
    const view::Camera cam =
        view::Camera::look_along(pos, view::Vec3{} - pos, {0, 1, 0}, vfov_deg, width, height);
    const double u_repeats = 2.0, v_repeats = 1.0;

    CornerGrid g(width, height);
    g.phi.resize(g.index.count());
    for (int j = 0; j <= height; ++j)
        for (int i = 0; i <= width; ++i) {
            const view::Ray ray = cam.corner_ray(i, j);
            const view::Vec3 o = ray.origin, d = ray.direction;
            // |o + t d|^2 = 1 with |d| = 1: t^2 + 2 (o.d) t + |o|^2 - 1 = 0.
            const double b = view::dot(o, d);
            const double disc = b * b - (view::dot(o, o) - 1.0);
            if (!(disc > 0)) continue;
            const double t = -b - std::sqrt(disc);
            if (!(t > 0)) continue;
            const view::Vec3 p = o + d * t;
            const double phi = std::atan2(p.z, p.x);
            const double theta = std::acos(std::clamp(p.y, -1.0, 1.0));
            g.hit[g.index(i, j)] = 1;
            g.phi[g.index(i, j)] = phi;
            g.uv[g.index(i, j)] = {phi / (2 * PI) * u_repeats, theta / PI * v_repeats};
        }

    Scene s;
    s.name = "sphere";
    s.description = "pinhole camera " + std::to_string(width) + "x" + std::to_string(height) +
                    ", vertical fov " + strf("%g", vfov_deg) +
                    " deg, unit sphere at distance 3, elevation 35 deg; spherical mapping, "
                    "texture twice around, once pole to pole";
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const std::array<std::size_t, 4> c = g.pixel_corners(i, j);
            const bool any = g.hit[c[0]] || g.hit[c[1]] || g.hit[c[2]] || g.hit[c[3]];
            if (!any) continue;  // background: not a pixel of the sphere
            ++s.pixels;
            if (!g.all_hit(c)) {
                ++s.skipped_miss;
                continue;
            }
            if (view::axis_winding({g.phi[c[0]], g.phi[c[1]], g.phi[c[2]], g.phi[c[3]]}) != 0) {
                ++s.skipped_pole;
                continue;
            }
            view::Quad2 q = g.quad(c);
            view::unwrap_u(q, u_repeats);
            s.quads.push_back(runtime_quad(q));
        }
    return s;
}

/// FNV-1a over the bit patterns of every corner, in quad order: two runs built the same
/// footprint set exactly when their checksums (and quad counts) agree.
std::uint64_t footprint_checksum(const std::vector<Quad>& quads) {
    std::uint64_t h = 14695981039346656037ull;
    for (const Quad& q : quads)
        for (const areal::Vec2& p : q)
            for (double v : {p.x, p.y}) {
                std::uint64_t bits = 0;
                std::memcpy(&bits, &v, sizeof bits);
                for (int b = 0; b < 8; ++b) {
                    h ^= (bits >> (8 * b)) & 0xffu;
                    h *= 1099511628211ull;
                }
            }
    return h;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t at = std::size_t(q * double(v.size() - 1));
    return v[at];
}

/// Measures every quad of the scene (view::measure: size, and anisotropy as the ratio of the
/// pixel Jacobian's singular values) and summarises them.
void measure_footprints(Scene& scene) {
    const std::vector<Quad>& quads = scene.quads;
    std::vector<double>& widths = scene.width;
    std::vector<double>& anisos = scene.anisotropy;
    widths.reserve(quads.size());
    anisos.reserve(quads.size());
    FootprintSummary s;
    std::size_t magnified = 0;
    const double T = TEXTURE_SIDE;
    for (const Quad& q : quads) {
        view::Quad2 q2;
        double x0 = q[0].x, x1 = q[0].x, y0 = q[0].y, y1 = q[0].y;
        for (std::size_t k = 0; k < 4; ++k) {
            q2[k] = {q[k].x, q[k].y};
            x0 = std::min(x0, q[k].x), x1 = std::max(x1, q[k].x);
            y0 = std::min(y0, q[k].y), y1 = std::max(y1, q[k].y);
        }
        const view::QuadMeasure m = view::measure(q2);
        const double w = m.width * T;
        widths.push_back(w);
        if (w < 1) ++magnified;
        s.extent_max_tiles = std::max({s.extent_max_tiles, x1 - x0, y1 - y0});
        anisos.push_back(m.anisotropy);
    }
    s.width_min = quantile(widths, 0);
    s.width_median = quantile(widths, 0.5);
    s.width_max = quantile(widths, 1);
    s.aniso_median = quantile(anisos, 0.5);
    s.aniso_p99 = quantile(anisos, 0.99);
    s.aniso_max = quantile(anisos, 1);
    s.magnified_fraction = quads.empty() ? 0 : double(magnified) / double(quads.size());
    scene.summary = s;
}

// ------------------------------------------------------------------------------------------
// Textures.

struct BenchTexture {
    std::string name;
    std::string description;
    areal::test::Image image;  ///< linear, alpha 1: the exact content of the packed texture
    double value_range = 0;    ///< max over R, G, B of (max - min)
    areal::test::PackedTexture packed;
    std::string tx_path;  ///< the MIP-mapped texture for OpenImageIO
};

areal::test::Image make_checker() {
    areal::test::Image img(TEXTURE_SIDE, TEXTURE_SIDE);
    for (int j = 0; j < TEXTURE_SIDE; ++j)
        for (int i = 0; i < TEXTURE_SIDE; ++i) {
            const double v = ((i / 64 + j / 64) % 2) ? 1.0 : 0.0;
            for (int c = 0; c < 3; ++c) img.at(i, j, c) = v;
            img.at(i, j, 3) = 1;
        }
    return img;
}

/// 0.5 + 0.5 cos(pi r^2 / 1024), r in texels from the centre: the local frequency
/// r / 1024 cycles per texel reaches Nyquist (0.5) at the edge's midpoints, r = 512.
areal::test::Image make_zone_plate() {
    areal::test::Image img(TEXTURE_SIDE, TEXTURE_SIDE);
    const double half = TEXTURE_SIDE / 2.0;
    for (int j = 0; j < TEXTURE_SIDE; ++j)
        for (int i = 0; i < TEXTURE_SIDE; ++i) {
            const double x = i + 0.5 - half, y = j + 0.5 - half;
            const double v = 0.5 + 0.5 * std::cos(PI * (x * x + y * y) / TEXTURE_SIDE);
            for (int c = 0; c < 3; ++c) img.at(i, j, c) = v;
            img.at(i, j, 3) = 1;
        }
    return img;
}

/// Fractal value noise, periodic over the texture: octaves with lattice spacing 256 down to
/// 2 texels, amplitude halving per octave, smoothstep interpolation, each channel its own
/// mt19937 seed (1001, 1002, 1003); each channel normalised to [0, 1].
areal::test::Image make_value_noise() {
    areal::test::Image img(TEXTURE_SIDE, TEXTURE_SIDE);
    for (int c = 0; c < 3; ++c) {
        std::mt19937 rng(1001u + unsigned(c));
        std::uniform_real_distribution<double> uni(0.0, 1.0);
        std::vector<double> sum(std::size_t(TEXTURE_SIDE) * TEXTURE_SIDE, 0.0);
        double amplitude = 1;
        for (int spacing = 256; spacing >= 2; spacing /= 2, amplitude *= 0.5) {
            const int cells = TEXTURE_SIDE / spacing;
            std::vector<double> lattice(std::size_t(cells) * std::size_t(cells));
            for (double& v : lattice) v = uni(rng);
            auto at = [&](int x, int y) {
                return lattice[std::size_t((y % cells + cells) % cells) * std::size_t(cells) +
                               std::size_t((x % cells + cells) % cells)];
            };
            for (int j = 0; j < TEXTURE_SIDE; ++j)
                for (int i = 0; i < TEXTURE_SIDE; ++i) {
                    const double fx = (i + 0.5) / spacing, fy = (j + 0.5) / spacing;
                    const int x = int(std::floor(fx)), y = int(std::floor(fy));
                    double tx = fx - x, ty = fy - y;
                    tx = tx * tx * (3 - 2 * tx);
                    ty = ty * ty * (3 - 2 * ty);
                    const double top = at(x, y) + (at(x + 1, y) - at(x, y)) * tx;
                    const double bot = at(x, y + 1) + (at(x + 1, y + 1) - at(x, y + 1)) * tx;
                    sum[std::size_t(j) * TEXTURE_SIDE + std::size_t(i)] +=
                        amplitude * (top + (bot - top) * ty);
                }
        }
        const auto [lo, hi] = std::minmax_element(sum.begin(), sum.end());
        const double lo_v = *lo, span = *hi - *lo;
        for (int j = 0; j < TEXTURE_SIDE; ++j)
            for (int i = 0; i < TEXTURE_SIDE; ++i)
                img.at(i, j, c) =
                    (sum[std::size_t(j) * TEXTURE_SIDE + std::size_t(i)] - lo_v) / span;
    }
    for (int j = 0; j < TEXTURE_SIDE; ++j)
        for (int i = 0; i < TEXTURE_SIDE; ++i) img.at(i, j, 3) = 1;
    return img;
}

double value_range(const areal::test::Image& img) {
    double range = 0;
    for (int c = 0; c < 3; ++c) {
        double lo = INFINITY, hi = -INFINITY;
        for (int j = 0; j < img.height; ++j)
            for (int i = 0; i < img.width; ++i) {
                lo = std::min(lo, img.at(i, j, c));
                hi = std::max(hi, img.at(i, j, c));
            }
        range = std::max(range, hi - lo);
    }
    return range;
}

/// Writes the image as a linear float RGB EXR and makes a tiled MIP-mapped texture of it
/// (box-filtered levels, periodic wrap recorded in the file) with ImageBufAlgo::make_texture.
bool make_oiio_texture(const areal::test::Image& img, const fs::path& dir, const std::string& name,
                       std::string* tx_path) {
    namespace OIIO = OIIO_NAMESPACE;
    OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT);
    std::vector<float> pixels(std::size_t(img.width) * std::size_t(img.height) * 3);
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c = 0; c < 3; ++c)
                pixels[(std::size_t(j) * std::size_t(img.width) + std::size_t(i)) * 3 +
                       std::size_t(c)] = float(img.at(i, j, c));
    OIIO::ImageBuf buf(spec, pixels.data());
    const std::string exr = (dir / (name + ".exr")).string();
    const std::string tx = (dir / (name + ".tx")).string();
    if (!buf.write(exr)) {
        std::cerr << "areal_quad_bench: cannot write " << exr << ": " << buf.geterror() << "\n";
        return false;
    }
    OIIO::ImageSpec config;
    config.attribute("maketx:filtername", "box");
    config.attribute("wrapmodes", "periodic,periodic");
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, exr, tx, config)) {
        std::cerr << "areal_quad_bench: make_texture " << exr << " -> " << tx << ": "
                  << OIIO::geterror() << "\n";
        return false;
    }
    *tx_path = tx;
    return true;
}

/// Replaces the texture with the EXR make_oiio_texture wrote packed by the packer library
/// with the blocked payload (RBLK: texels on the 2^-16 grid; the reference is that texture's
/// own exact mode, so the errors are the method's, not the quantisation's).
bool pack_blocked(const fs::path& dir, const std::string& name, areal::test::PackedTexture* out) {
    areal::packer::PackOptions o;
    o.payload = areal::packer::RasterPayloadChoice::blocked;
    const std::string exr = (dir / (name + ".exr")).string();
    std::vector<std::uint8_t> bytes;
    try {
        bytes = areal::packer::pack_to_memory(exr, o);
    } catch (const std::exception& e) {
        std::cerr << "areal_quad_bench: packing " << exr << ": " << e.what() << "\n";
        return false;
    }
    areal::test::PackedTexture p;
    p.size = bytes.size();
    p.storage.resize((bytes.size() + 7) / 8);
    std::memcpy(p.storage.data(), bytes.data(), bytes.size());
    areal::Error err;
    p.texture = areal::Texture::open_memory(p.storage.data(), p.size, &err);
    if (!p.texture) {
        std::cerr << "areal_quad_bench: " << exr << " packed: " << err.message << "\n";
        return false;
    }
    *out = std::move(p);
    return true;
}

// ------------------------------------------------------------------------------------------
// Timing and results.

/// One method's row of a table.
struct MethodResult {
    std::string family;  ///< areal, exact, supersample, oiio
    std::string label;
    double param = 0;  ///< delta, N, or anisotropy (0: trilinear)
    std::size_t count = 0, failures = 0;
    double median_ns = 0, p99_ns = 0, mean_ns = 0, max_ns = 0;  ///< over quads, each timed alone
    /// Whole untimed passes timed as one (a frame's view: mean ns per lookup over all quads,
    /// caches as a batch leaves them): the fastest and the slowest round.
    double pass_mean_ns = 0, pass_mean_slowest_ns = 0;
    double rmse = 0, max_abs = 0;
    bool has_stats = false;  ///< areal rows: the QuadStats aggregates below are set
    double mean_fragments = 0, mean_child_fragments = 0, mean_nodes = 0;
    double mean_area_error = 0, max_area_error = 0;
    std::uint64_t refinements = 0, refined_quads = 0, fallbacks = 0, capped = 0, exact_cheaper = 0;
    std::uint64_t degenerate = 0, self_intersecting = 0;
    std::vector<float> quad_ns;             ///< per quad, the timed call
    std::vector<float> quad_fragments;      ///< per quad, QuadStats::fragments (areal rows)
    std::vector<std::uint32_t> quad_flags;  ///< per quad, QuadStats::flags (areal rows)
};

/// One way of computing a quad's colour: writes it to `out`, returns false on failure.
using Eval = std::function<bool(std::size_t, Rgb&)>;

/// Times eval(i) on its own: steady_clock readings around one call through Eval (the
/// std::function call is part of every method's timing and of the calibration below).
inline double time_one(const Eval& eval, std::size_t i, Rgb& out) {
    const auto t0 = Clock::now();
    std::atomic_signal_fence(std::memory_order_seq_cst);
    eval(i, out);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    const auto t1 = Clock::now();
    return double(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
}

/// The measuring harness's own cost: the median time of an empty Eval.
double timer_overhead_ns() {
    const Eval empty = [](std::size_t, Rgb&) { return true; };
    std::vector<double> d(200000);
    Rgb sink;
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = time_one(empty, i, sink);
    return quantile(d, 0.5);
}

/// A method being measured: its row, how it computes a colour, and its per-quad state.
struct Method {
    MethodResult row;
    Eval eval;
    std::vector<Rgb> out;
    std::vector<double> best_ns;          ///< per quad, the fastest round
    std::vector<areal::QuadStats> stats;  ///< areal rows: per quad, from the last call
};

/// The timing protocol. A round runs every method in turn; for each method, one pass over
/// all quads timed as a whole (also the warm-up: its own data in the CPU caches, OIIO's tiles
/// loaded) and then one pass timing each quad on its own. Each quad keeps its fastest of
/// `rounds` rounds, so a burst of other work on this shared machine during one method's pass
/// does not stick to it.
void run_methods(std::vector<Method>& methods, std::size_t n, double overhead_ns, int rounds) {
    for (Method& m : methods) {
        m.out.assign(n, Rgb{});
        m.best_ns.assign(n, INFINITY);
        m.row.pass_mean_ns = INFINITY;
        m.row.pass_mean_slowest_ns = 0;
    }
    for (int round = 0; round < rounds; ++round)
        for (Method& m : methods) {
            std::size_t failures = 0;
            const auto t0 = Clock::now();
            for (std::size_t i = 0; i < n; ++i) failures += !m.eval(i, m.out[i]);
            const double pass_ns =
                std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
            if (round == 0) m.row.failures = failures;
            if (n) {
                m.row.pass_mean_ns = std::min(m.row.pass_mean_ns, pass_ns / double(n));
                m.row.pass_mean_slowest_ns =
                    std::max(m.row.pass_mean_slowest_ns, pass_ns / double(n));
            }
            for (std::size_t i = 0; i < n; ++i)
                m.best_ns[i] = std::min(m.best_ns[i], time_one(m.eval, i, m.out[i]));
        }
    for (Method& m : methods) {
        MethodResult& r = m.row;
        std::vector<double> ns(n);
        r.quad_ns.resize(n);
        double total = 0;
        for (std::size_t i = 0; i < n; ++i) {
            ns[i] = std::max(0.0, m.best_ns[i] - overhead_ns);
            r.quad_ns[i] = float(ns[i]);
            total += ns[i];
        }
        r.count = n;
        r.median_ns = quantile(ns, 0.5);
        r.p99_ns = quantile(ns, 0.99);
        r.max_ns = quantile(ns, 1);
        r.mean_ns = n ? total / double(n) : 0;
        if (!n) r.pass_mean_ns = 0;
    }
}

void fill_errors(const std::vector<Rgb>& out, const std::vector<Rgb>& ref, MethodResult& r) {
    double sq = 0, mx = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double e[3] = {out[i].r - ref[i].r, out[i].g - ref[i].g, out[i].b - ref[i].b};
        for (double x : e) {
            sq += x * x;
            mx = std::max(mx, std::fabs(x));
        }
    }
    r.rmse = out.empty() ? 0 : std::sqrt(sq / (3.0 * double(out.size())));
    r.max_abs = mx;
}

/// The image as the supersampler reads it: float RGB, 12 bytes a texel (what an efficient
/// point sampler would store; float rounding, <= 6e-8, is far below every error measured).
struct PointImage {
    int width = 0, height = 0;
    std::vector<float> rgb;
};

PointImage make_point_image(const areal::test::Image& img) {
    PointImage p;
    p.width = img.width;
    p.height = img.height;
    p.rgb.resize(std::size_t(img.width) * std::size_t(img.height) * 3);
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c = 0; c < 3; ++c)
                p.rgb[(std::size_t(j) * std::size_t(img.width) + std::size_t(i)) * 3 +
                      std::size_t(c)] = float(img.at(i, j, c));
    return p;
}

/// Texel index of texture-plane coordinate x along an axis of n texels, periodic: the texel
/// that contains the point (SPEC.md 1.1: texel i is [i/n, (i+1)/n)).
inline std::size_t wrap_texel(double x, int n) {
    const double t = x * n;
    auto i = std::int64_t(t);
    if (double(i) > t) --i;  // floor for negative t
    // Power-of-two sides (all of this bench's) wrap with a mask, which two's complement makes
    // right for negative i too; a division would cost more than the rest of the sample.
    if ((n & (n - 1)) == 0) return std::size_t(i & std::int64_t(n - 1));
    i %= n;
    if (i < 0) i += n;
    return std::size_t(i);
}

/// N x N supersampling: point samples at the centres of an N x N grid of the bilinear map
/// P(s, t) = a + s (b - a) + t (d - a) + s t (a - b + c - d), each weighted by the map's
/// Jacobian |det dP/d(s,t)|, so that the estimate converges to what the reference computes,
/// the area mean over the quad. (Equal weights would converge to another average, biased
/// wherever the quad is far from a parallelogram, as next to the sphere's pole.)
inline void supersample(const PointImage& img, const Quad& q, int n, Rgb& out) {
    const double e1x = q[1].x - q[0].x, e1y = q[1].y - q[0].y;
    const double e2x = q[3].x - q[0].x, e2y = q[3].y - q[0].y;
    const double e3x = q[0].x - q[1].x + q[2].x - q[3].x, e3y = q[0].y - q[1].y + q[2].y - q[3].y;
    double acc[3] = {0, 0, 0}, wsum = 0;
    const double inv = 1.0 / n;
    const float* px = img.rgb.data();
    for (int jt = 0; jt < n; ++jt) {
        const double t = (jt + 0.5) * inv;
        const double dsx = e1x + t * e3x, dsy = e1y + t * e3y;  // dP/ds at this t
        for (int is = 0; is < n; ++is) {
            const double s = (is + 0.5) * inv;
            const double w = std::fabs(dsx * (e2y + s * e3y) - dsy * (e2x + s * e3x));
            const std::size_t i = wrap_texel(q[0].x + s * e1x + t * e2x + s * t * e3x, img.width);
            const std::size_t j = wrap_texel(q[0].y + s * e1y + t * e2y + s * t * e3y, img.height);
            const float* p = px + (j * std::size_t(img.width) + i) * 3;
            acc[0] += w * p[0];
            acc[1] += w * p[1];
            acc[2] += w * p[2];
            wsum += w;
        }
    }
    // A zero-area quad has no weight anywhere: the texel at its centre stands for it, as the
    // runtime's point sample does for a degenerate quad.
    if (!(wsum > 0)) {
        const std::size_t i = wrap_texel((q[0].x + q[1].x + q[2].x + q[3].x) / 4, img.width);
        const std::size_t j = wrap_texel((q[0].y + q[1].y + q[2].y + q[3].y) / 4, img.height);
        const float* p = px + (j * std::size_t(img.width) + i) * 3;
        out = {p[0], p[1], p[2]};
        return;
    }
    out = {acc[0] / wsum, acc[1] / wsum, acc[2] / wsum};
}

/// OpenImageIO's lookup inputs for one quad, computed outside the timed call.
struct OiioQuery {
    float s, t, dsdx, dtdx, dsdy, dtdy;
};

OiioQuery oiio_query(const Quad& q) {
    // Centre: the corners' mean, reduced to [0,1) in double (float cannot hold 1e4 + a
    // fraction of a texel). Derivatives: averaged opposite edges, a = (i, j), b = (i+1, j),
    // c = (i+1, j+1), d = (i, j+1), so d/dx is b - a and d/dy is d - a.
    const double cx = (q[0].x + q[1].x + q[2].x + q[3].x) / 4;
    const double cy = (q[0].y + q[1].y + q[2].y + q[3].y) / 4;
    OiioQuery o;
    o.s = float(cx - std::floor(cx));
    o.t = float(cy - std::floor(cy));
    o.dsdx = float(((q[1].x - q[0].x) + (q[2].x - q[3].x)) / 2);
    o.dtdx = float(((q[1].y - q[0].y) + (q[2].y - q[3].y)) / 2);
    o.dsdy = float(((q[3].x - q[0].x) + (q[2].x - q[1].x)) / 2);
    o.dtdy = float(((q[3].y - q[0].y) + (q[2].y - q[1].y)) / 2);
    return o;
}

struct Combo {
    std::string scene, texture;
    double range = 0;
    std::size_t ref_capped = 0;  ///< reference quads over the exact mode's work bound
    std::vector<MethodResult> rows;
};

struct RunInfo {
    std::string date, cpu, load_start, load_end;
    std::string hot_section;  ///< Markdown: the one-quad, hot-cache measurement
    double overhead_ns = 0;
    double total_seconds = 0;
    int width = 0, height = 0;
    int rounds = 3;
    std::string preset;  ///< which footprint sets and methods
    std::string note;    ///< --note: e.g. the commit measured
};

std::string read_first_line(const char* path) {
    std::ifstream f(path);
    std::string line;
    std::getline(f, line);
    return line;
}

std::string cpu_model() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return line.substr(colon + 2);
        }
    return "unknown CPU";
}

std::string strf_hex(std::uint64_t v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

std::string strf_err(double v) { return v == 0 ? "0" : strf("%.2e", v); }

std::string table_header() {
    return "| method | median ns | p99 ns | mean ns | max ns | pass mean ns | RMSE | max abs | "
           "max abs / range | frags/quad | child frags/quad | nodes/quad | refined quads "
           "(refinements) | fallbacks | capped | exact (cheaper) |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
}

std::string table_row(const MethodResult& r, double range) {
    std::ostringstream o;
    o << "| " << r.label << " | " << strf("%.0f", r.median_ns) << " | " << strf("%.0f", r.p99_ns)
      << " | " << strf("%.0f", r.mean_ns) << " | " << strf("%.0f", r.max_ns) << " | "
      << strf("%.0f", r.pass_mean_ns) << " - " << strf("%.0f", r.pass_mean_slowest_ns) << " | "
      << strf_err(r.rmse) << " | " << strf_err(r.max_abs) << " | "
      << strf("%.3f", r.max_abs / range) << " | ";
    if (r.has_stats)
        o << strf("%.1f", r.mean_fragments) << " | " << strf("%.1f", r.mean_child_fragments)
          << " | " << strf("%.1f", r.mean_nodes) << " | " << r.refined_quads << " ("
          << r.refinements << ") | " << r.fallbacks << " | " << r.capped << " | " << r.exact_cheaper
          << " |";
    else o << "- | - | - | - | - | - | - |";
    if (r.failures) o << " (" << r.failures << " failed)";
    return o.str();
}

const MethodResult* find(const Combo& c, const std::string& family, double param) {
    for (const MethodResult& r : c.rows)
        if (r.family == family && r.param == param) return &r;
    return nullptr;
}

/// One axis of the cost breakdown: bins [edges[b], edges[b+1]) of a per-quad measure, the
/// last bin closed (it takes inf: a degenerate quad's anisotropy).
struct BinAxis {
    const char* name;  ///< "width" or "anisotropy"
    const char* title;
    std::vector<double> edges;
    bool anisotropy;
};

const std::vector<BinAxis>& bin_axes() {
    static const std::vector<BinAxis> axes = {
        {"width", "footprint width sqrt(area), texels", {0, 1, 4, 16, 64, 256, INFINITY}, false},
        {"anisotropy", "anisotropy", {1, 2, 8, 32, 128, INFINITY}, true}};
    return axes;
}

/// Quads of `scene` in each bin of `axis` (index lists, one per bin).
std::vector<std::vector<std::size_t>> bin_quads(const Scene& scene, const BinAxis& axis) {
    std::vector<std::vector<std::size_t>> bins(axis.edges.size() - 1);
    for (std::size_t i = 0; i < scene.quads.size(); ++i) {
        const double v = axis.anisotropy ? scene.anisotropy[i] : scene.width[i];
        std::size_t b = 0;
        while (b + 1 < bins.size() && !(v < axis.edges[b + 1])) ++b;
        bins[b].push_back(i);
    }
    return bins;
}

std::string bin_label(const BinAxis& axis, std::size_t b) {
    const double lo = axis.edges[b], hi = axis.edges[b + 1];
    if (b == 0) return "< " + strf("%g", hi);
    if (std::isinf(hi)) return "> " + strf("%g", lo);
    return strf("%g", lo) + " - " + strf("%g", hi);
}

/// Per-bin timing of one method over the quads `idx`.
struct BinCost {
    std::size_t quads = 0;
    double median_ns = 0, mean_ns = 0, p99_ns = 0, max_ns = 0;
    double share = 0;  ///< the bin's part of the method's summed time over all quads
};

BinCost bin_cost(const MethodResult& r, const std::vector<std::size_t>& idx) {
    BinCost c;
    c.quads = idx.size();
    if (idx.empty()) return c;
    std::vector<double> v;
    v.reserve(idx.size());
    double sum = 0, total = 0;
    for (std::size_t i : idx) v.push_back(r.quad_ns[i]), sum += r.quad_ns[i];
    for (float t : r.quad_ns) total += t;
    c.median_ns = quantile(v, 0.5);
    c.p99_ns = quantile(v, 0.99);
    c.max_ns = quantile(v, 1);
    c.mean_ns = sum / double(idx.size());
    c.share = total > 0 ? sum / total : 0;
    return c;
}

/// The methods the breakdown follows (issue 10's evidence), those of the run that exist.
std::vector<const MethodResult*> breakdown_methods(const Combo& c) {
    std::vector<const MethodResult*> out;
    for (const MethodResult* r :
         {find(c, "areal", 0.05), find(c, "areal-cover", 0.05), find(c, "areal-balanced", 0.05),
          find(c, "areal", 0.01), find(c, "exact", 0), find(c, "supersample", 16)})
        if (r) out.push_back(r);
    return out;
}

/// Path counts of an areal row over the quads `idx`: exact where cheaper, the exact fallback,
/// capped at the work bound, and the cover (everything else but degenerate quads).
struct PathCounts {
    std::size_t exact_cheaper = 0, fallback = 0, capped = 0, cover = 0, degenerate = 0;
};

PathCounts path_counts(const MethodResult& r, const std::vector<std::size_t>& idx) {
    PathCounts p;
    for (std::size_t i : idx) {
        const std::uint32_t f = r.quad_flags[i];
        if (f & areal::QUAD_DEGENERATE) ++p.degenerate;
        else if (f & areal::QUAD_EXACT_CHEAPER) ++p.exact_cheaper;
        else if (f & areal::QUAD_FALLBACK_EXACT) ++p.fallback;
        else ++p.cover;
        if (f & areal::QUAD_LEVEL_CAPPED) ++p.capped;
    }
    return p;
}

std::string percent(std::size_t part, std::size_t whole) {
    return whole ? strf("%.1f%%", 100.0 * double(part) / double(whole)) : "-";
}

/// Where the time goes (issue 10): for each scene, per footprint-width bin and per
/// anisotropy bin, each method's per-quad times (median / mean / p99 / max) and the bin's
/// share of that method's total time, then the paths areal's default took in the bin. One
/// texture per scene in the Markdown (the walk's cost barely depends on the texel values;
/// every texture is in the CSV).
std::string breakdown_section(const std::vector<Scene>& scenes, const std::vector<Combo>& combos,
                              const std::string& texture) {
    std::ostringstream o;
    o << "## Cost breakdown by footprint width and anisotropy (" << texture << " texture)\n\n"
      << "Per bin: the quads in it, each method's ns per quad over them (each quad timed alone, "
         "as in the tables above) and the bin's share of the method's total time over all "
         "quads (a frame's cost is that total). Width is sqrt(area) in texels; anisotropy the "
         "ratio of the pixel Jacobian's singular values (`areal::view::measure`). The path "
         "table counts how `integrate_quad` at delta 0.05 (default) got each quad: exact "
         "where cheaper (`QUAD_EXACT_CHEAPER`), the exact fallback (`QUAD_FALLBACK_EXACT`), "
         "the cover, and of those capped at the work bound (`QUAD_LEVEL_CAPPED`). Every "
         "texture's numbers are in `quad_bins.csv`.\n";
    for (const Scene& scene : scenes) {
        const Combo* c = nullptr;
        for (const Combo& x : combos)
            if (x.scene == scene.name && x.texture == texture) c = &x;
        if (!c) continue;
        const std::vector<const MethodResult*> methods = breakdown_methods(*c);
        const MethodResult* a05 = find(*c, "areal", 0.05);
        for (const BinAxis& axis : bin_axes()) {
            const auto bins = bin_quads(scene, axis);
            o << "\n**" << scene.name << ", by " << axis.title << "**\n\n| " << axis.name
              << " | quads | method | median ns | mean ns | p99 ns | max ns | share of time |\n"
              << "|---|---:|---|---:|---:|---:|---:|---:|\n";
            for (std::size_t b = 0; b < bins.size(); ++b) {
                if (bins[b].empty()) continue;
                for (std::size_t k = 0; k < methods.size(); ++k) {
                    const BinCost bc = bin_cost(*methods[k], bins[b]);
                    o << "| " << (k == 0 ? bin_label(axis, b) : "") << " | "
                      << (k == 0 ? std::to_string(bc.quads) : "") << " | " << methods[k]->label
                      << " | " << strf("%.0f", bc.median_ns) << " | " << strf("%.0f", bc.mean_ns)
                      << " | " << strf("%.0f", bc.p99_ns) << " | " << strf("%.0f", bc.max_ns)
                      << " | " << strf("%.1f%%", 100 * bc.share) << " |\n";
                }
            }
            if (!a05 || a05->quad_flags.empty()) continue;
            o << "\n*" << scene.name << ", paths of " << a05->label << " by " << axis.name
              << "*\n\n| " << axis.name
              << " | quads | exact (cheaper) | exact fallback | cover | of which capped | "
                 "degenerate |\n|---|---:|---:|---:|---:|---:|---:|\n";
            for (std::size_t b = 0; b < bins.size(); ++b) {
                if (bins[b].empty()) continue;
                const PathCounts p = path_counts(*a05, bins[b]);
                const std::size_t n = bins[b].size();
                o << "| " << bin_label(axis, b) << " | " << n << " | " << p.exact_cheaper << " ("
                  << percent(p.exact_cheaper, n) << ") | " << p.fallback << " ("
                  << percent(p.fallback, n) << ") | " << p.cover << " (" << percent(p.cover, n)
                  << ") | " << p.capped << " (" << percent(p.capped, n) << ") | " << p.degenerate
                  << " |\n";
            }
        }
    }
    return o.str();
}

/// The breakdown of every scene x texture as CSV rows (quad_bins.csv).
void write_breakdown_csv(std::ostream& csv, const std::vector<Scene>& scenes,
                         const std::vector<Combo>& combos) {
    csv << "scene,texture,axis,bin_lo,bin_hi,label,quads,median_ns,mean_ns,p99_ns,max_ns,"
           "time_share,exact_cheaper,fallback_exact,cover,capped,degenerate\n";
    for (const Combo& c : combos) {
        const Scene* scene = nullptr;
        for (const Scene& s : scenes)
            if (s.name == c.scene) scene = &s;
        if (!scene) continue;
        for (const BinAxis& axis : bin_axes()) {
            const auto bins = bin_quads(*scene, axis);
            for (std::size_t b = 0; b < bins.size(); ++b)
                for (const MethodResult* r : breakdown_methods(c)) {
                    const BinCost bc = bin_cost(*r, bins[b]);
                    csv << c.scene << ',' << c.texture << ',' << axis.name << ',' << axis.edges[b]
                        << ',' << axis.edges[b + 1] << ",\"" << r->label << "\"," << bc.quads << ','
                        << bc.median_ns << ',' << bc.mean_ns << ',' << bc.p99_ns << ',' << bc.max_ns
                        << ',' << bc.share;
                    if (!r->quad_flags.empty()) {
                        const PathCounts p = path_counts(*r, bins[b]);
                        csv << ',' << p.exact_cheaper << ',' << p.fallback << ',' << p.cover << ','
                            << p.capped << ',' << p.degenerate << '\n';
                    } else csv << ",,,,,\n";
                }
        }
    }
}

/// The cost of one quad with everything hot in cache, separated into a fixed part and a part
/// per fragment: a square 3 texels wide, turned 30 degrees, integrated 100 000 times in a row
/// (the loop timed as a whole: mean ns per call). The cover is forced (cover_only): the
/// default takes the exact integral for so small a quad (0 fragments), which would say
/// nothing about the cost per fragment.
std::string hot_quad_section(const areal::Texture& texture) {
    const double side = 3.0 / TEXTURE_SIDE, c = std::cos(PI / 6), s = std::sin(PI / 6);
    const areal::Vec2 o{0.3, 0.3};
    const areal::Vec2 q[4] = {o,
                              {o.x + side * c, o.y + side * s},
                              {o.x + side * (c - s), o.y + side * (s + c)},
                              {o.x - side * s, o.y + side * c}};
    std::ostringstream out;
    out << "## One quad, hot cache\n\nA square 3 texels wide turned 30 degrees, integrated "
           "100 000 times in a row on the noise texture (the loop timed as a whole), with the "
           "article's cover forced (QuadOptions::cover_only; the default would take the exact "
           "integral here), to separate the fixed cost of a quad from the cost per "
           "fragment.\n\n"
           "| mode | ns per call | fragments | level k (eq. 9) | refinements |\n"
           "|---|---:|---:|---:|---:|\n";
    std::vector<double> deltas = DELTAS;
    deltas.push_back(0);
    for (double delta : deltas) {
        areal::QuadOptions qopt;
        qopt.delta = delta;
        qopt.cover_only = true;
        areal::QuadResult res;
        double sink = 0;
        constexpr int REPEATS = 100000;
        const auto t0 = Clock::now();
        for (int i = 0; i < REPEATS; ++i) {
            if (delta > 0) texture.integrate_quad(q, qopt, &res);
            else texture.integrate_quad_exact(q, qopt, &res);
            sink += res.color.r;
        }
        const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
        if (!(sink >= 0)) out << "(bad colour)";
        out << "| " << (delta > 0 ? "delta " + strf("%g", delta) : std::string("exact")) << " | "
            << strf("%.0f", ns / REPEATS) << " | " << res.stats.fragments << " | "
            << res.stats.level << " (" << res.stats.level_eq9 << ") | " << res.stats.refinements
            << " |\n";
    }
    return out.str();
}

/// The targets of issue 3, checked per scene x texture. Returns the Markdown section.
std::string targets_section(const std::vector<Combo>& combos, bool* all_met) {
    std::ostringstream o;
    *all_met = true;
    o << "## Targets (issue 3)\n\n";
    o << "| scene x texture | Pareto vs SS N=4 | N=8 | N=16 | median at delta=0.05 <= 1 us | "
         "max abs <= delta x range, all delta | exact median <= 5 us | SS max abs / range "
         "(N=4, 8, 16) |\n|---|---|---|---|---|---|---|---|\n";
    for (const Combo& c : combos) {
        o << "| " << c.scene << " x " << c.texture << " | ";
        for (int n : {4, 8, 16}) {
            const MethodResult* ss = find(c, "supersample", n);
            std::string which;
            for (double d : DELTAS) {
                const MethodResult* a = find(c, "areal", d);
                if (a && ss && a->rmse < ss->rmse && a->median_ns < ss->median_ns)
                    which += (which.empty() ? "" : ", ") + strf("%g", d);
            }
            // delta = 0 is the exact mode (issue 3: "an exact mode (delta = 0, or its own call)").
            const MethodResult* ex0 = find(c, "exact", 0);
            if (ex0 && ss && ex0->rmse < ss->rmse && ex0->median_ns < ss->median_ns)
                which += (which.empty() ? "" : ", ") + std::string("0 = exact");
            if (which.empty()) *all_met = false;
            o << (which.empty() ? std::string("**not met**") : "met (delta " + which + ")")
              << " | ";
        }
        const MethodResult* a05 = find(c, "areal", 0.05);
        const bool fast = a05 && a05->median_ns <= 1000;
        *all_met = *all_met && fast;
        o << (fast ? "met" : "**not met**") << " (" << strf("%.0f", a05 ? a05->median_ns : 0)
          << " ns) | ";
        std::string bad;
        for (double d : DELTAS) {
            const MethodResult* a = find(c, "areal", d);
            if (!a) continue;  // not in this preset
            if (a->max_abs > d * c.range)
                bad += (bad.empty() ? "" : ", ") + strf("%g", d) + ": " +
                       strf("%.3g", a ? a->max_abs / c.range : -1);
        }
        *all_met = *all_met && bad.empty();
        o << (bad.empty() ? std::string("met") : "**not met** (" + bad + ")") << " | ";
        const MethodResult* ex = find(c, "exact", 0);
        const bool ex_fast = ex && ex->median_ns <= 5000;
        *all_met = *all_met && ex_fast;
        o << (ex_fast ? "met" : "**not met**") << " (" << strf("%.0f", ex ? ex->median_ns : 0)
          << " ns) | ";
        std::string ssmax;
        for (int n : {4, 8, 16}) {
            const MethodResult* ss = find(c, "supersample", n);
            ssmax += (ssmax.empty() ? "" : ", ") + strf("%.3f", ss ? ss->max_abs / c.range : -1);
        }
        o << ssmax << " |\n";
    }
    return o.str();
}

/// min - max of f over the combos of `scene` (the textures), formatted with `fmt`.
template <class F>
std::string span_over_textures(const std::vector<Combo>& combos, const std::string& scene,
                               const char* fmt, F f) {
    double lo = INFINITY, hi = -INFINITY;
    for (const Combo& c : combos)
        if (c.scene == scene) {
            const double v = f(c);
            if (std::isnan(v)) continue;
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
    if (lo > hi) return "-";
    return lo == hi || strf(fmt, lo) == strf(fmt, hi) ? strf(fmt, lo)
                                                      : strf(fmt, lo) + " - " + strf(fmt, hi);
}

/// Issue 10's table, per scene: one row per method, its frame cost (mean ns per lookup over
/// all quads, the pass timed as a whole) and the per-quad percentiles, each the range over
/// the three textures, and the RMSE per texture.
std::string issue10_section(const std::vector<Scene>& scenes, const std::vector<Combo>& combos) {
    std::ostringstream o;
    o << "## Frame cost (issue 10's table)\n\n"
         "\"pass mean\" is the mean ns per lookup over all quads with the pass over them timed "
         "as a whole (what a frame costs per pixel; the fastest round); median / mean / p99 / "
         "max are over quads, each timed alone. Each cell is the range over the three "
         "textures; RMSE is per texture (checker / zoneplate / noise), max abs the largest "
         "over them.\n";
    const std::pair<const char*, double> rows[] = {
        {"areal", 0.05},       {"areal-cover", 0.05}, {"areal-balanced", 0.05}, {"areal", 0.01},
        {"areal-cover", 0.01}, {"exact", 0},          {"supersample", 4},       {"supersample", 8},
        {"supersample", 16},   {"oiio", 16}};
    for (const Scene& scene : scenes) {
        o << "\n**" << scene.name << "** (" << scene.quads.size() << " quads)\n\n"
          << "| method | pass mean ns | median ns | mean ns | p99 ns | max ns | RMSE (checker / "
             "zoneplate / noise) | max abs |\n|---|---:|---:|---:|---:|---:|---|---:|\n";
        for (const auto& [family, param] : rows) {
            const MethodResult* any = nullptr;
            std::string rmse;
            double max_abs = 0;
            for (const Combo& c : combos) {
                if (c.scene != scene.name) continue;
                const MethodResult* r = find(c, family, param);
                if (!r) continue;
                any = r;
                rmse += (rmse.empty() ? "" : " / ") + strf_err(r->rmse);
                max_abs = std::max(max_abs, r->max_abs);
            }
            if (!any) continue;
            auto col = [&](double MethodResult::*field) {
                return span_over_textures(combos, scene.name, "%.0f", [&](const Combo& c) {
                    const MethodResult* r = find(c, family, param);
                    return r ? r->*field : NAN;
                });
            };
            o << "| " << any->label << " | " << col(&MethodResult::pass_mean_ns) << " | "
              << col(&MethodResult::median_ns) << " | " << col(&MethodResult::mean_ns) << " | "
              << col(&MethodResult::p99_ns) << " | " << col(&MethodResult::max_ns) << " | " << rmse
              << " | " << strf_err(max_abs) << " |\n";
        }
    }
    return o.str();
}

/// Issue 10's targets, per scene x texture where the rows exist.
std::string issue10_targets_section(const std::vector<Combo>& combos) {
    std::ostringstream o;
    o << "## Targets (issue 10)\n\n"
         "| scene x texture | plane: mean at 0.05 <= SS 16x16's, RMSE >= 5x lower | plane: p99 at "
         "0.05 <= 20 us | no quad over 1 ms (areal rows, every delta; exact) | sphere: mean "
         "at 0.05 <= SS 8x8's, lower RMSE |\n|---|---|---|---|---|\n";
    auto verdict = [](bool met, const std::string& why) {
        return (met ? std::string("met") : std::string("**not met**")) + " (" + why + ")";
    };
    for (const Combo& c : combos) {
        const MethodResult* a05 = find(c, "areal", 0.05);
        const MethodResult* ss16 = find(c, "supersample", 16);
        const MethodResult* ss8 = find(c, "supersample", 8);
        o << "| " << c.scene << " x " << c.texture << " | ";
        if (c.scene == "plane" && a05 && ss16)
            o << verdict(a05->pass_mean_ns <= ss16->pass_mean_ns && a05->rmse * 5 <= ss16->rmse,
                         strf("%.0f", a05->pass_mean_ns) + " vs " +
                             strf("%.0f", ss16->pass_mean_ns) + " ns pass mean; RMSE " +
                             strf("%.1fx", a05->rmse > 0 ? ss16->rmse / a05->rmse : INFINITY) +
                             " lower");
        else o << "-";
        o << " | ";
        if (c.scene == "plane" && a05)
            o << verdict(a05->p99_ns <= 20000, strf("%.0f ns", a05->p99_ns));
        else o << "-";
        o << " | ";
        double worst = 0;
        std::string worst_label;
        for (const MethodResult& r : c.rows)
            if ((r.family == "areal" || r.family == "areal-cover" || r.family == "areal-balanced" ||
                 r.family == "exact") &&
                r.max_ns > worst)
                worst = r.max_ns, worst_label = r.label;
        o << verdict(worst <= 1e6, strf("%.2f ms", worst / 1e6) + ", " + worst_label) << " | ";
        if (c.scene == "sphere" && a05 && ss8)
            o << verdict(a05->pass_mean_ns <= ss8->pass_mean_ns && a05->rmse < ss8->rmse,
                         strf("%.0f", a05->pass_mean_ns) + " vs " +
                             strf("%.0f", ss8->pass_mean_ns) + " ns pass mean; RMSE " +
                             strf_err(a05->rmse) + " vs " + strf_err(ss8->rmse));
        else o << "-";
        o << " |\n";
    }
    return o.str();
}

std::string method_notes(const RunInfo& info) {
    std::ostringstream o;
    o << "Method. One thread, quads in scanline order, " << info.rounds
      << " rounds; a round runs every method in turn, each as one pass over all quads timed as "
         "a whole (\"pass mean\": its time / quads, the fastest and slowest round, the "
         "harness's call through std::function included; it is also the warm-up: the method's data "
         "in the CPU caches, OpenImageIO's tiles loaded) then "
         "one pass timing each quad on its own with `std::chrono::steady_clock` around one call. A "
         "quad's time is its fastest round (so a burst of other work on this shared machine "
         "does not stick to one method), less the harness's own cost (an empty call timed "
         "the same way, median "
      << strf("%.0f", info.overhead_ns)
      << " ns). Medians, means, p99 and max are over quads (each quad's fastest round). Errors are "
         "over all quads and the R, G, B channels, against `Texture::integrate_quad_exact` "
         "(the reference). \"areal delta\" is `Texture::integrate_quad` with that delta (the "
         "stats columns are means over quads of its `QuadStats`; \"refined quads\" counts "
         "quads with `refinements > 0`, \"fallbacks\" those with `QUAD_FALLBACK_EXACT`, "
         "\"capped\" those with `QUAD_LEVEL_CAPPED`; \"cover-only\" is `cover_only` with the "
         "automatic fragment shape, the article's bounding fragments; \"cover-only balanced\" "
         "adds `fragment_shape = balanced`, the shape the default uses where it builds a "
         "cover). \"SS NxN\" is N^2 point samples of the "
         "in-memory image (a float RGB copy of the doubles the packed texture holds) at the "
         "centres of an N x N grid in the quad's bilinear parameterisation, each weighted by "
         "the parameterisation's Jacobian so the estimate converges to the reference's area "
         "mean. \"OIIO\" is "
         "`TextureSystem::texture` (OpenImageIO "
      << OIIO_VERSION_STRING
      << ") on the same image written as a linear float EXR and converted by "
         "`ImageBufAlgo::make_texture` (box-filtered MIP levels, 64x64 tiles), wrap periodic, "
         "bilinear interpolation within a level, default `conservative_filter`; it gets the "
         "quad's centre (reduced to [0,1) in double) and derivatives from averaged opposite "
         "edges, computed outside the timed call; \"trilinear\" is `MipModeTrilinear`, "
         "\"aniso K\" is `MipModeAniso` with `anisotropic = K`. Value range is the largest "
         "max - min over R, G, B of the texture.\n";
    return o.str();
}

bool write_outputs(const fs::path& out_dir, const RunInfo& info, const std::vector<Scene>& scenes,
                   const std::vector<Combo>& combos) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    const fs::path csv_path = out_dir / "quad_results.csv";
    std::ofstream csv(csv_path);
    if (!csv) {
        std::cerr << "areal_quad_bench: cannot write " << csv_path << "\n";
        return false;
    }
    csv << "scene,texture,value_range,family,label,param,quads,failures,median_ns,p99_ns,"
           "mean_ns,max_ns,pass_mean_ns,pass_mean_slowest_ns,rmse,max_abs,mean_fragments,mean_"
           "child_fragments,mean_nodes,"
           "refined_quads,refinements,fallbacks,capped,degenerate,self_intersecting,"
           "mean_area_error,max_area_error\n";
    for (const Combo& c : combos)
        for (const MethodResult& r : c.rows) {
            csv << c.scene << ',' << c.texture << ',' << c.range << ',' << r.family << ",\""
                << r.label << "\"," << r.param << ',' << r.count << ',' << r.failures << ','
                << r.median_ns << ',' << r.p99_ns << ',' << r.mean_ns << ',' << r.max_ns << ','
                << r.pass_mean_ns << ',' << r.pass_mean_slowest_ns << ',' << r.rmse << ','
                << r.max_abs << ',';
            if (r.has_stats)
                csv << r.mean_fragments << ',' << r.mean_child_fragments << ',' << r.mean_nodes
                    << ',' << r.refined_quads << ',' << r.refinements << ',' << r.fallbacks << ','
                    << r.capped << ',' << r.degenerate << ',' << r.self_intersecting << ','
                    << r.mean_area_error << ',' << r.max_area_error << '\n';
            else csv << ",,,,,,,,,,\n";
        }

    const fs::path bins_path = out_dir / "quad_bins.csv";
    std::ofstream bins(bins_path);
    if (!bins) {
        std::cerr << "areal_quad_bench: cannot write " << bins_path << "\n";
        return false;
    }
    write_breakdown_csv(bins, scenes, combos);

    const fs::path md_path = out_dir / "quad_table.md";
    std::ofstream md(md_path);
    if (!md) {
        std::cerr << "areal_quad_bench: cannot write " << md_path << "\n";
        return false;
    }
    md << "# Quad integral: speed against error\n\n"
       << "Generated by `areal_quad_bench` (`bench/quad_bench.cpp`, Release build) on " << info.date
       << ". Machine: " << info.cpu << ", 2 cores (shared with other work; load average at start `"
       << info.load_start << "`, at end `" << info.load_end
       << "`). Whole run: " << strf("%.0f", info.total_seconds) << " s. Preset: " << info.preset
       << "." << (info.note.empty() ? "" : " " + info.note) << "\n\n"
       << method_notes(info) << "\n## Footprints\n\n"
       << "| scene | set-up | pixels | quads | skipped: a corner missed | skipped: pole inside | "
          "footprint width, texels (min / median / max) | magnified (< 1 texel) | anisotropy "
          "(median / p99 / max) | largest extent, tiles |\n"
          "|---|---|---:|---:|---:|---:|---|---:|---|---:|\n";
    for (const Scene& s : scenes) {
        const FootprintSummary& f = s.summary;
        md << "| " << s.name << " | " << s.description << " | " << s.pixels << " | "
           << s.quads.size() << " | " << s.skipped_miss << " | " << s.skipped_pole << " | "
           << strf("%.3g", f.width_min) << " / " << strf("%.3g", f.width_median) << " / "
           << strf("%.3g", f.width_max) << " | " << strf("%.0f%%", 100 * f.magnified_fraction)
           << " | " << strf("%.3g", f.aniso_median) << " / " << strf("%.3g", f.aniso_p99) << " / "
           << strf("%.3g", f.aniso_max) << " | " << strf("%.3g", f.extent_max_tiles) << " |\n";
    }
    md << "\nTextures (1024 x 1024, linear, alpha 1): `checker` 16 x 16 squares of 0 and 1; "
          "`zoneplate` 0.5 + 0.5 cos(pi r^2 / 1024), r in texels from the centre (Nyquist at "
          "r = 512); `noise` fractal value noise, 8 octaves, lattice 256 to 2 texels, seeds "
          "1001-1003, each channel normalised to [0, 1].\n\n## Results\n\n";
    for (const Combo& c : combos) {
        md << "### " << c.scene << " x " << c.texture << " (" << c.rows.front().count
           << " quads, value range " << strf("%.3g", c.range) << ")\n\n";
        if (c.ref_capped)
            md << c.ref_capped << " quads' reference (`integrate_quad_exact`) was over the exact "
               << "mode's work bound and is the finest cover within it (`QUAD_LEVEL_CAPPED`), "
               << "not exact: errors on them are against that.\n\n";
        md << table_header();
        for (const MethodResult& r : c.rows) md << table_row(r, c.range) << "\n";
        md << "\n";
    }
    bool all_met = false;
    md << targets_section(combos, &all_met);
    md << "\nThe max-abs target is delta x range; the cover's mean can differ from the quad's by "
          "at most delta / (1 + delta) x range, since the fragments' extra area is at most "
          "delta x the quad's area (eq. 5).\n";
    md << "\n" << issue10_section(scenes, combos);
    md << "\n" << issue10_targets_section(combos);
    md << "\n" << breakdown_section(scenes, combos, "noise");
    if (!info.hot_section.empty()) md << "\n" << info.hot_section;
    return true;
}

struct Options {
    fs::path out_dir = ".";
    fs::path data_dir = "areal_quad_bench_data";
    int width = 256, height = 192;
    bool footprints_only = false;  ///< print the footprint sets' counts and checksums, stop
    bool issue10 = false;          ///< issue 10's harness (see Preset)
    int rounds = 3;
    std::string note;
    /// The packed textures' raster payload: exact64 (the RSAT fixture, straight from the
    /// format writer) or blocked (RBLK, areal-pack's default, packed from the EXR by the
    /// packer library).
    std::string payload = "exact64";
};

/// What a run measures: its footprint sets and methods.
struct Preset {
    std::string name;
    PlaneView plane;
    double sphere_vfov_deg = 45;
    std::vector<double> deltas = DELTAS, cover_deltas = DELTAS;
    std::vector<double> balanced_deltas = {0.5, 0.05, 0.01};
    std::vector<int> supersample_n = SUPERSAMPLE_N;
    std::vector<int> oiio_aniso = OIIO_ANISO;
    bool hot_quad = true;
};

/// Issue 10's harness: 512 x 512 cameras; the plane pitched down 15.8 degrees so its horizon
/// crosses the image (195 072 quads; the issue does not give its camera, whose plane had
/// 195 408) and the sphere at a 52.2 degree field of view (106 495 quads, the issue's count);
/// the methods of the issue's table, interleaved in one run.
Preset issue10_preset() {
    Preset p;
    p.name = "--issue10 (issue 10's harness, 512x512)";
    p.plane.pitch_deg = 15.8;
    p.sphere_vfov_deg = 52.2;
    p.deltas = {0.05, 0.01};
    p.cover_deltas = {0.05};
    p.balanced_deltas = {0.05};
    p.supersample_n = {4, 8, 16};
    p.oiio_aniso = {16};
    p.hot_quad = false;
    return p;
}

bool parse_args(int argc, char** argv, Options* opt) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char* what) -> const char* {
            if (i + 1 >= argc) {
                std::cerr << "areal_quad_bench: " << a << " needs " << what << "\n";
                return nullptr;
            }
            return argv[++i];
        };
        if (a == "--out-dir") {
            const char* v = value("a directory");
            if (!v) return false;
            opt->out_dir = v;
        } else if (a == "--data-dir") {
            const char* v = value("a directory");
            if (!v) return false;
            opt->data_dir = v;
        } else if (a == "--width" || a == "--height") {
            const char* v = value("a pixel count");
            if (!v) return false;
            const int n = std::atoi(v);
            if (n < 4 || n > 4096) {
                std::cerr << "areal_quad_bench: " << a << " " << v << ": want 4..4096\n";
                return false;
            }
            (a == "--width" ? opt->width : opt->height) = n;
        } else if (a == "--footprints") {
            opt->footprints_only = true;
        } else if (a == "--issue10") {
            opt->issue10 = true;
            opt->width = opt->height = 512;
        } else if (a == "--rounds") {
            const char* v = value("a count");
            if (!v) return false;
            opt->rounds = std::atoi(v);
            if (opt->rounds < 1 || opt->rounds > 100) {
                std::cerr << "areal_quad_bench: --rounds " << v << ": want 1..100\n";
                return false;
            }
        } else if (a == "--note") {
            const char* v = value("a text");
            if (!v) return false;
            opt->note = v;
        } else if (a == "--payload") {
            const char* v = value("exact64 or blocked");
            if (!v) return false;
            opt->payload = v;
            if (opt->payload != "exact64" && opt->payload != "blocked") {
                std::cerr << "areal_quad_bench: --payload " << v << ": want exact64 or blocked\n";
                return false;
            }
        } else if (a == "--quick") {
            opt->width = 64;
            opt->height = 48;
        } else if (a == "--help" || a == "-h") {
            std::cout << "usage: areal_quad_bench [--out-dir DIR] [--data-dir DIR] [--width W] "
                         "[--height H] [--quick] [--issue10] [--rounds N] [--note TEXT] "
                         "[--footprints] [--payload exact64|blocked]\n"
                         "  --out-dir   where quad_table.md and quad_results.csv go (default .)\n"
                         "  --data-dir  where the EXR and .tx textures go (default "
                         "areal_quad_bench_data)\n"
                         "  --width/--height  camera image size in pixels (default 256x192)\n"
                         "  --quick     64x48 cameras (a smoke run; numbers not for reports)\n"
                         "  --issue10   issue 10's harness: 512x512, the plane's horizon in view, "
                         "the methods of its table (a --width/--height after it overrides)\n"
                         "  --rounds N  timing rounds per quad (default 3)\n"
                         "  --note TEXT written into quad_table.md (e.g. the commit measured)\n"
                         "  --footprints  print each footprint set's quad count and corner "
                         "checksum, then stop\n"
                         "  --payload   the textures' raster payload: exact64 (default; the 64-bit "
                         "table) or blocked (RBLK, areal-pack's default, packed from the EXR)\n";
            std::exit(0);
        } else {
            std::cerr << "areal_quad_bench: unknown argument '" << a << "' (try --help)\n";
            return false;
        }
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    namespace OIIO = OIIO_NAMESPACE;
    Options opt;
    if (!parse_args(argc, argv, &opt)) return 2;
    const auto run_start = Clock::now();

    RunInfo info;
    {
        const std::time_t now = std::time(nullptr);
        char buf[64];
        std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
        info.date = buf;
    }
    info.cpu = cpu_model();
    info.load_start = read_first_line("/proc/loadavg");
    info.width = opt.width;
    info.height = opt.height;
    info.overhead_ns = timer_overhead_ns();
    info.rounds = opt.rounds;
    info.note = opt.note;
    Preset preset;
    preset.name = "default";
    if (opt.issue10) preset = issue10_preset();
    info.preset = preset.name + (opt.payload == "blocked"
                                     ? ", raster payload blocked (RBLK, packed from the EXR)"
                                     : ", raster payload exact64 (RSAT)");

    std::vector<Scene> scenes;
    scenes.push_back(make_plane_scene(opt.width, opt.height, preset.plane));
    scenes.push_back(make_sphere_scene(opt.width, opt.height, preset.sphere_vfov_deg));
    for (Scene& s : scenes) {
        measure_footprints(s);
        std::cout << s.name << ": " << s.quads.size() << " quads of " << s.pixels << " pixels ("
                  << s.skipped_miss << " skipped: corner missed, " << s.skipped_pole
                  << " skipped: pole); footprint width " << strf("%.3g", s.summary.width_min)
                  << " .. " << strf("%.3g", s.summary.width_max) << " texels, anisotropy up to "
                  << strf("%.3g", s.summary.aniso_max) << "; corner checksum "
                  << strf_hex(footprint_checksum(s.quads)) << "\n";
    }
    if (opt.footprints_only) return 0;

    std::error_code ec;
    fs::create_directories(opt.data_dir, ec);
    if (ec) {
        std::cerr << "areal_quad_bench: cannot create " << opt.data_dir << ": " << ec.message()
                  << "\n";
        return 1;
    }

    // Textures: in memory, packed exactly, and as OIIO textures.
    std::vector<BenchTexture> textures(3);
    textures[0].name = "checker";
    textures[0].image = make_checker();
    textures[1].name = "zoneplate";
    textures[1].image = make_zone_plate();
    textures[2].name = "noise";
    textures[2].image = make_value_noise();
    for (BenchTexture& t : textures) {
        t.value_range = value_range(t.image);
        try {
            t.packed = areal::test::make_texture(t.image, 3);
        } catch (const std::exception& e) {
            std::cerr << "areal_quad_bench: texture " << t.name << ": " << e.what() << "\n";
            return 1;
        }
        if (!make_oiio_texture(t.image, opt.data_dir, t.name, &t.tx_path)) return 1;
        if (opt.payload == "blocked" && !pack_blocked(opt.data_dir, t.name, &t.packed)) return 1;
    }

    std::cout << "timer overhead " << strf("%.0f", info.overhead_ns) << " ns (subtracted)\n\n";

    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
    ts->attribute("max_memory_MB", 1024.0f);
    OIIO::TextureSystem::Perthread* perthread = ts->get_perthread_info();

    std::vector<Combo> combos;
    for (const Scene& scene : scenes)
        for (const BenchTexture& tex : textures) {
            Combo combo;
            combo.scene = scene.name;
            combo.texture = tex.name;
            combo.range = tex.value_range;
            const std::vector<Quad>& quads = scene.quads;
            const std::size_t n = quads.size();
            const areal::Texture& texture = *tex.packed.texture;

            // Reference: the exact integral over each quad.
            std::vector<Rgb> ref(n);
            std::size_t ref_failures = 0;
            const auto ref_start = Clock::now();
            for (std::size_t i = 0; i < n; ++i) {
                areal::QuadResult res;
                areal::Error err;
                if (texture.integrate_quad_exact(quads[i].data(), areal::SampleOptions{}, &res,
                                                 &err) != areal::Status::ok) {
                    if (ref_failures++ == 0)
                        std::cerr << "reference quad " << i << ": " << err.message << "\n";
                }
                ref[i] = {res.color.r, res.color.g, res.color.b};
                combo.ref_capped += (res.stats.flags & areal::QUAD_LEVEL_CAPPED) != 0;
            }
            std::cout << scene.name << " x " << tex.name << ": reference in "
                      << strf("%.1f",
                              std::chrono::duration<double>(Clock::now() - ref_start).count())
                      << " s" << std::endl;

            std::vector<Method> methods;
            // "areal": integrate_quad as shipped; "areal-cover": the article's cover alone
            // (cover_only: bounding fragments), beside it; "areal-balanced": a cover on every
            // quad too, but of balanced fragments (FragmentShape::balanced), which separates
            // what the fragment shape buys from what the exact-where-cheaper choice buys.
            for (const std::string family : {"areal", "areal-cover", "areal-balanced"})
                for (double delta : family == "areal"         ? preset.deltas
                                    : family == "areal-cover" ? preset.cover_deltas
                                                              : preset.balanced_deltas) {
                    Method m;
                    m.row.family = family;
                    m.row.param = delta;
                    m.row.label = (family == "areal"         ? "areal delta="
                                   : family == "areal-cover" ? "areal cover-only delta="
                                                             : "areal cover-only balanced delta=") +
                                  strf("%g", delta);
                    m.row.has_stats = true;
                    m.stats.resize(n);
                    methods.push_back(std::move(m));
                }
            {
                Method m;
                m.row.family = "exact";
                m.row.label = "areal exact";
                methods.push_back(std::move(m));
            }
            for (Method& m : methods) {
                areal::QuadOptions qopt;
                qopt.delta = m.row.param;
                qopt.cover_only = m.row.family != "areal";
                if (m.row.family == "areal-balanced")
                    qopt.fragment_shape = areal::FragmentShape::balanced;
                areal::QuadStats* stats = m.row.has_stats ? m.stats.data() : nullptr;
                m.eval = [&texture, &quads, qopt, stats](std::size_t i, Rgb& o) {
                    areal::QuadResult res;
                    const areal::Status st =
                        stats ? texture.integrate_quad(quads[i].data(), qopt, &res)
                              : texture.integrate_quad_exact(quads[i].data(), qopt, &res);
                    o = {res.color.r, res.color.g, res.color.b};
                    if (stats) stats[i] = res.stats;
                    return st == areal::Status::ok;
                };
            }

            const PointImage points = make_point_image(tex.image);
            for (int N : preset.supersample_n) {
                Method m;
                m.row.family = "supersample";
                m.row.param = N;
                m.row.label = "SS " + std::to_string(N) + "x" + std::to_string(N);
                m.eval = [&points, &quads, N](std::size_t i, Rgb& o) {
                    supersample(points, quads[i], N, o);
                    return true;
                };
                methods.push_back(std::move(m));
            }

            std::vector<OiioQuery> queries(n);
            for (std::size_t i = 0; i < n; ++i) queries[i] = oiio_query(quads[i]);
            OIIO::TextureSystem::TextureHandle* handle =
                ts->get_texture_handle(OIIO::ustring(tex.tx_path), perthread);
            if (!handle) {
                std::cerr << "areal_quad_bench: OpenImageIO cannot open " << tex.tx_path << "\n";
                return 1;
            }
            for (int aniso : preset.oiio_aniso) {
                Method m;
                m.row.family = "oiio";
                m.row.param = aniso;
                m.row.label = aniso == 0 ? "OIIO trilinear" : "OIIO aniso " + std::to_string(aniso);
                OIIO::TextureOpt topt;
                topt.swrap = topt.twrap = OIIO::TextureOpt::WrapPeriodic;
                topt.interpmode = OIIO::TextureOpt::InterpBilinear;
                topt.mipmode = aniso == 0 ? OIIO::TextureOpt::MipModeTrilinear
                                          : OIIO::TextureOpt::MipModeAniso;
                topt.anisotropic = aniso == 0 ? 1 : aniso;
                m.eval = [ts, handle, perthread, &queries, topt](std::size_t i, Rgb& o) mutable {
                    const OiioQuery& q = queries[i];
                    float rgb[3] = {0, 0, 0};
                    const bool ok = ts->texture(handle, perthread, topt, q.s, q.t, q.dsdx, q.dtdx,
                                                q.dsdy, q.dtdy, 3, rgb);
                    o = {rgb[0], rgb[1], rgb[2]};
                    return ok;
                };
                methods.push_back(std::move(m));
            }

            run_methods(methods, n, info.overhead_ns, opt.rounds);

            for (Method& m : methods) {
                MethodResult& r = m.row;
                fill_errors(m.out, ref, r);
                if (r.family == "oiio" && r.failures)
                    std::cerr << "OIIO: " << ts->geterror() << "\n";
                if (r.has_stats && n) {
                    double frags = 0, child = 0, nodes = 0, aerr = 0;
                    r.quad_fragments.resize(n);
                    r.quad_flags.resize(n);
                    for (std::size_t i = 0; i < n; ++i) {
                        const areal::QuadStats& st = m.stats[i];
                        frags += double(st.fragments);
                        child += double(st.child_fragments);
                        nodes += double(st.nodes_visited);
                        aerr += st.area_error;
                        r.quad_fragments[i] = float(st.fragments);
                        r.quad_flags[i] = st.flags;
                        r.max_area_error = std::max(r.max_area_error, st.area_error);
                        r.refinements += st.refinements;
                        r.refined_quads += st.refinements > 0;
                        r.fallbacks += (st.flags & areal::QUAD_FALLBACK_EXACT) != 0;
                        r.capped += (st.flags & areal::QUAD_LEVEL_CAPPED) != 0;
                        r.exact_cheaper += (st.flags & areal::QUAD_EXACT_CHEAPER) != 0;
                        r.degenerate += (st.flags & areal::QUAD_DEGENERATE) != 0;
                        r.self_intersecting += (st.flags & areal::QUAD_SELF_INTERSECTING) != 0;
                    }
                    r.mean_fragments = frags / double(n);
                    r.mean_child_fragments = child / double(n);
                    r.mean_nodes = nodes / double(n);
                    r.mean_area_error = aerr / double(n);
                }
                combo.rows.push_back(std::move(r));
            }

            std::cout << "## " << combo.scene << " x " << combo.texture << " (" << n
                      << " quads, value range " << strf("%.3g", combo.range) << ")";
            if (ref_failures) std::cout << " -- " << ref_failures << " reference quads FAILED";
            std::cout << "\n" << table_header();
            for (const MethodResult& r : combo.rows) std::cout << table_row(r, combo.range) << "\n";
            std::cout << std::endl;
            combos.push_back(std::move(combo));
        }
    OIIO::TextureSystem::destroy(ts);
    if (preset.hot_quad) {
        info.hot_section = hot_quad_section(*textures[2].packed.texture);
        std::cout << info.hot_section << "\n";
    }

    info.load_end = read_first_line("/proc/loadavg");
    info.total_seconds = std::chrono::duration<double>(Clock::now() - run_start).count();
    bool all_met = false;
    std::cout << targets_section(combos, &all_met) << "\n"
              << issue10_section(scenes, combos) << "\n"
              << issue10_targets_section(combos) << "\n";
    std::cout << "whole run " << strf("%.0f", info.total_seconds) << " s\n";
    if (!write_outputs(opt.out_dir, info, scenes, combos)) return 1;
    std::cout << "wrote " << (opt.out_dir / "quad_table.md").string() << " and "
              << (opt.out_dir / "quad_results.csv").string() << "\n";
    return 0;
}
