// areal_quad_micro: a micro-benchmark of integrate_quad's cost per footprint class, for the
// performance work of issue 3 (targets: median <= 1 us at delta = 0.05, exact mode <= 5 us).
//
// Unlike bench/quad_bench.cpp (realistic camera footprints, supersampling and OpenImageIO
// side by side), this program times the quad integral alone on three synthetic, fixed-seed
// footprint classes that stress its parts separately, on a 1024^2 RGB uniform-noise texture
// (each texel's channels independent in [0,1]: the worst case for colour error):
//   mag      magnified: convex quads of side 0.5..2 texels (anisotropy <= 1:2), the cover's
//            fragments mostly inside one texel or one texel row;
//   min      minified: convex quads of area 10..100 texels (anisotropy <= 1:4);
//   horizon  long thin trapezoids, 0.01..20 tiles long, anisotropy 1:10..1:300, any angle:
//            many tiles, fragments crossing tile borders.
// Quads come in scanline order over a 64-quad-wide grid of footprint-sized steps (a rendered
// tile), so the table entries consecutive quads read are near each other, as in a frame.
// For each class and each delta (and exact mode): median, mean, p99 and max ns per quad,
// mean fragments, RMSE and maximum absolute error (over R, G, B) against the exact mode. Each
// quad is timed on its own with steady_clock (timer overhead subtracted), REPS times in
// rounds; the per-quad minimum over the rounds is kept (it discards preemptions on a shared
// machine) and the median, mean, p99 and max are over quads.
//
// Baselines: built with -DQUAD_MICRO_BASELINES="X(name) ...", the program also times the
// engines micro_engine_<name>() (defined elsewhere, e.g. an older copy of the runtime compiled
// in a renamed namespace) in the same rounds, interleaved quad by quad, on the same texture
// bytes and quads, so that before/after numbers share the machine's state.
//
//   plane, sphere  the footprints of bench/quad_bench.cpp's two scenes (256 x 192 pixels),
//            every k-th quad so that about --quads are timed.
//
// Usage: areal_quad_micro [--quads N] [--reps R] [--class mag|min|horizon|plane|sphere]
//                         [--delta D] [--file F.areal] [--cover-only]
// --cover-only times the article's cover alone (QuadOptions::cover_only) instead of the default.
// --file times a packed texture (any payload, e.g. areal-pack's default RBLK) instead of the
// in-memory RSAT noise; the classes keep their sizes in units of a 1024^2 texture's texels.
#include <areal/areal.hpp>

#include "packed_texture_fixture.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

/// One implementation of the quad integral, behind plain function pointers (the baselines
/// live in other translation units, in other namespaces).
struct MicroEngine {
    const char* name;
    /// Opens a packed texture held by the caller; null on failure.
    void* (*open)(const void* data, std::size_t size);
    /// delta > 0: integrate_quad; delta == 0: integrate_quad_exact. corners: 4 (x, y) pairs.
    /// rgba: the colour; fragments: stats.fragments. Returns false on failure.
    bool (*quad)(const void* texture, const double* corners, double delta, double* rgba,
                 std::uint64_t* fragments);
};

#ifdef QUAD_MICRO_BASELINES
#define X(name) extern "C" const MicroEngine* micro_engine_##name();
QUAD_MICRO_BASELINES
#undef X
#endif

namespace {

using Clock = std::chrono::steady_clock;

/// --cover-only: the article's cover alone (QuadOptions::cover_only) for the current engine.
bool g_cover_only = false;

struct CurrentTexture {
    std::shared_ptr<const areal::Texture> texture;
};

void* current_open(const void* data, std::size_t size) {
    auto* t = new CurrentTexture;
    t->texture = areal::Texture::open_memory(data, size);
    if (!t->texture) {
        delete t;
        return nullptr;
    }
    return t;
}

bool current_quad(const void* texture, const double* corners, double delta, double* rgba,
                  std::uint64_t* fragments) {
    const auto* t = static_cast<const CurrentTexture*>(texture);
    areal::Vec2 c[4];
    for (int i = 0; i < 4; ++i) c[i] = {corners[2 * i], corners[2 * i + 1]};
    areal::QuadResult r;
    areal::Status s;
    if (delta > 0) {
        areal::QuadOptions o;
        o.delta = delta;
        o.cover_only = g_cover_only;
        s = t->texture->integrate_quad(c, o, &r);
    } else {
        s = t->texture->integrate_quad_exact(c, areal::SampleOptions{}, &r);
    }
    rgba[0] = r.color.r, rgba[1] = r.color.g, rgba[2] = r.color.b, rgba[3] = r.color.a;
    *fragments = r.stats.fragments;
    return s == areal::Status::ok;
}

const MicroEngine CURRENT{"current", current_open, current_quad};

struct Quad {
    double c[8];
};

constexpr int SIDE = 1024;
constexpr double TEXEL = 1.0 / SIDE;

/// A jittered rectangle (or trapezoid: taper scales the far end's width) of length `len`
/// and width `wid`, rotated by `ang`, centred at (cx, cy).
Quad make_quad(std::mt19937_64& rng, double cx, double cy, double len, double wid, double ang,
               double taper, double jitter) {
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    const double hl = 0.5 * len, hw = 0.5 * wid;
    const double base[4][2] = {{-hl, -hw}, {hl, -hw * taper}, {hl, hw * taper}, {-hl, hw}};
    Quad q;
    const double ca = std::cos(ang), sa = std::sin(ang);
    for (int k = 0; k < 4; ++k) {
        const double x = base[k][0] + u(rng) * jitter * len;
        const double y = base[k][1] + u(rng) * jitter * wid;
        q.c[2 * k] = cx + x * ca - y * sa;
        q.c[2 * k + 1] = cy + x * sa + y * ca;
    }
    return q;
}

std::vector<Quad> make_class(const std::string& name, int n) {
    std::mt19937_64 rng(name == "mag" ? 11 : name == "min" ? 12 : 13);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    auto log_uniform = [&](double lo, double hi) {
        return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * u01(rng));
    };
    // Quads are laid out like the pixels of a rendered 64-pixel-wide tile, in scanline order
    // (as a renderer asks for them): neighbours are a footprint apart, so consecutive quads
    // touch nearby table entries, as in a real frame.
    const int row = 64;
    std::vector<Quad> out;
    const double ox = u01(rng), oy = u01(rng);
    for (int i = 0; i < n; ++i) {
        const double ang = 6.283185307179586 * u01(rng);
        const double gx = double(i % row), gy = double(i / row);
        if (name == "mag") {
            const double side = log_uniform(0.5, 2.0) * TEXEL, aniso = log_uniform(1.0, 2.0);
            out.push_back(make_quad(rng, ox + gx * TEXEL, oy + gy * TEXEL, side * std::sqrt(aniso),
                                    side / std::sqrt(aniso), ang, 1.0, 0.2));
        } else if (name == "min") {
            const double side = std::sqrt(log_uniform(10.0, 100.0)) * TEXEL;
            const double aniso = log_uniform(1.0, 4.0);
            out.push_back(make_quad(rng, ox + gx * 5 * TEXEL, oy + gy * 5 * TEXEL,
                                    side * std::sqrt(aniso), side / std::sqrt(aniso), ang, 1.0,
                                    0.2));
        } else {
            // Near the horizon of a textured plane: long along the view direction, thin
            // across, tapering, over many tiles.
            const double len = log_uniform(0.01, 20.0), aniso = log_uniform(10.0, 300.0);
            const double wid = len / aniso;
            out.push_back(make_quad(rng, 100 * ox + gx * wid, 100 * oy + gy * wid, len, wid, ang,
                                    1.0 + u01(rng), 0.05));
        }
    }
    return out;
}

// The footprints of bench/quad_bench.cpp's two scenes (the same cameras, 256 x 192 pixels,
// restated here so this program stands alone): a plane running to the horizon, and a
// sphere with the spherical mapping. Quads in scanline order.
struct V3 {
    double x, y, z;
};
V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 mul(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 unit(V3 a) { return mul(a, 1.0 / std::sqrt(dot(a, a))); }

std::vector<Quad> make_scene(const std::string& name, int width, int height) {
    const double pi = 3.14159265358979323846;
    const bool plane = name == "plane";
    V3 pos, forward;
    double vfov;
    if (plane) {
        const double yaw = 30.0 * pi / 180.0, pitch = -20.0 * pi / 180.0;
        pos = {0.3, 1.0, 0.7};
        forward = {std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                   std::cos(pitch) * std::cos(yaw)};
        vfov = 60.0;
    } else {
        const double el = 35.0 * pi / 180.0, az = 20.0 * pi / 180.0;
        pos = mul(V3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)}, 3.0);
        forward = mul(pos, -1.0);
        vfov = 45.0;
    }
    forward = unit(forward);
    const V3 right = unit(cross(V3{0, 1, 0}, forward)), up = cross(forward, right);
    const double tan_half = std::tan(vfov * pi / 360.0), aspect = double(width) / height;
    const std::size_t stride = std::size_t(width) + 1;
    std::vector<char> hit(stride * std::size_t(height + 1), 0);
    std::vector<double> u(hit.size()), v(hit.size()), phi(hit.size());
    for (int j = 0; j <= height; ++j)
        for (int i = 0; i <= width; ++i) {
            const double x = (2.0 * i / width - 1.0) * tan_half * aspect;
            const double y = (1.0 - 2.0 * j / height) * tan_half;
            const V3 d = unit(add(forward, add(mul(right, x), mul(up, y))));
            const std::size_t k = std::size_t(j) * stride + std::size_t(i);
            if (plane) {
                if (!(d.y < 0)) continue;
                const V3 p = add(pos, mul(d, -pos.y / d.y));
                hit[k] = 1;
                u[k] = p.x / 16.0;
                v[k] = p.z / 16.0;
            } else {
                const double b = dot(pos, d), disc = b * b - (dot(pos, pos) - 1.0);
                if (!(disc > 0)) continue;
                const double t = -b - std::sqrt(disc);
                if (!(t > 0)) continue;
                const V3 p = add(pos, mul(d, t));
                hit[k] = 1;
                phi[k] = std::atan2(p.z, p.x);
                u[k] = phi[k] / (2 * pi) * 2.0;
                v[k] = std::acos(std::max(-1.0, std::min(1.0, p.y))) / pi;
            }
        }
    auto wrapped = [](double x, double period) { return x - period * std::round(x / period); };
    std::vector<Quad> out;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const std::size_t c[4] = {std::size_t(j) * stride + std::size_t(i),
                                      std::size_t(j) * stride + std::size_t(i + 1),
                                      std::size_t(j + 1) * stride + std::size_t(i + 1),
                                      std::size_t(j + 1) * stride + std::size_t(i)};
            if (!(hit[c[0]] && hit[c[1]] && hit[c[2]] && hit[c[3]])) continue;
            Quad q;
            if (!plane) {
                double winding = 0;
                for (int k = 0; k < 4; ++k)
                    winding += wrapped(phi[c[(k + 1) % 4]] - phi[c[k]], 2 * pi);
                if (std::fabs(winding) > pi) continue;  // a pole inside: no quad
            }
            for (int k = 0; k < 4; ++k) {
                q.c[2 * k] = plane ? u[c[k]] : u[c[0]] + wrapped(u[c[k]] - u[c[0]], 2.0);
                q.c[2 * k + 1] = v[c[k]];
            }
            out.push_back(q);
        }
    return out;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

double timer_overhead_ns() {
    std::vector<double> d(100000);
    for (double& x : d) {
        const auto t0 = Clock::now();
        std::atomic_signal_fence(std::memory_order_seq_cst);
        const auto t1 = Clock::now();
        x = double(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
    }
    return quantile(d, 0.5);
}

struct Row {
    double median = 0, mean = 0, p99 = 0, max = 0, fragments = 0, rmse = 0, max_abs = 0;
    std::size_t failures = 0;
};

}  // namespace

int main(int argc, char** argv) {
    int n = 4000, reps = 3;
    double only_delta = -1;  // --delta: that delta alone (0: exact mode)
    std::string file;        // --file: a packed texture instead of the in-memory noise
    std::vector<std::string> classes = {"mag", "min", "horizon", "plane", "sphere"};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quads" && i + 1 < argc) n = std::atoi(argv[++i]);
        else if (a == "--reps" && i + 1 < argc) reps = std::atoi(argv[++i]);
        else if (a == "--class" && i + 1 < argc) classes = {argv[++i]};
        else if (a == "--delta" && i + 1 < argc) only_delta = std::atof(argv[++i]);
        else if (a == "--file" && i + 1 < argc) file = argv[++i];
        else if (a == "--cover-only") g_cover_only = true;
        else {
            std::fprintf(stderr,
                         "usage: areal_quad_micro [--quads N] [--reps R] "
                         "[--class mag|min|horizon|plane|sphere] [--delta D] [--file F.areal] "
                         "[--cover-only]\n");
            return 2;
        }
    }
    if (n < 1 || reps < 1) {
        std::fprintf(stderr, "areal_quad_micro: --quads and --reps must be >= 1\n");
        return 2;
    }
    std::vector<const MicroEngine*> engines;
#ifdef QUAD_MICRO_BASELINES
#define X(name) engines.push_back(micro_engine_##name());
    QUAD_MICRO_BASELINES
#undef X
#endif
    engines.push_back(&CURRENT);

    std::vector<std::uint8_t> bytes;
    if (!file.empty()) {
        std::ifstream in(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (!in.good() && !in.eof()) {
            std::fprintf(stderr, "areal_quad_micro: cannot read %s\n", file.c_str());
            return 1;
        }
    } else {
        areal::test::Image img(SIDE, SIDE);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int j = 0; j < SIDE; ++j)
            for (int i = 0; i < SIDE; ++i) {
                for (int c = 0; c < 3; ++c) img.at(i, j, c) = u(rng);
                img.at(i, j, 3) = 1.0;
            }
        bytes = areal::test::pack_bytes(img, 3);
    }
    std::vector<std::uint64_t> storage((bytes.size() + 7) / 8);
    std::memcpy(storage.data(), bytes.data(), bytes.size());
    // Each engine reads its own copy of the bytes: an engine timed right after another on the
    // same quad would otherwise find the table entries in cache.
    std::vector<std::vector<std::uint64_t>> copies(engines.size(), storage);
    std::vector<void*> textures;
    for (std::size_t e = 0; e < engines.size(); ++e) {
        textures.push_back(engines[e]->open(copies[e].data(), bytes.size()));
        if (textures.back() == nullptr) {
            std::fprintf(stderr, "areal_quad_micro: engine %s cannot open the texture\n",
                         engines[e]->name);
            return 1;
        }
    }
    const double overhead = timer_overhead_ns();
    std::printf(
        "quads per class %d, rounds %d (per-quad minimum kept), timer overhead %.0f ns "
        "subtracted\n",
        n, reps, overhead);
    const double deltas[] = {0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.0};
    const std::size_t ne = engines.size();
    int status = 0;
    for (const std::string& cls : classes) {
        std::vector<Quad> quads;
        if (cls == "plane" || cls == "sphere") {
            // Every k-th quad of the scene (scanline order kept), about n in all.
            const std::vector<Quad> all = make_scene(cls, 256, 192);
            const std::size_t step = std::max<std::size_t>(1, all.size() / std::size_t(n));
            for (std::size_t i = 0; i < all.size(); i += step) quads.push_back(all[i]);
        } else {
            quads = make_class(cls, n);
        }
        const std::size_t nq = quads.size();
        // The reference: the current engine's exact mode.
        std::vector<double> ref(nq * 4);
        for (std::size_t q = 0; q < nq; ++q) {
            std::uint64_t f;
            CURRENT.quad(textures.back(), quads[q].c, 0.0, &ref[4 * q], &f);
        }
        std::printf("\n%s (%zu quads)\n%-6s", cls.c_str(), quads.size(), "delta");
        for (const MicroEngine* e : engines)
            std::printf(" | %-10s %7s %8s %8s %8s %6s %9s %9s", e->name, "med ns", "mean ns",
                        "p99 ns", "max ns", "frags", "rmse", "max err");
        std::printf("\n");
        for (double delta : deltas) {
            if (only_delta >= 0 && delta != only_delta) continue;
            std::vector<std::vector<double>> best(ne, std::vector<double>(nq, HUGE_VAL));
            std::vector<Row> rows(ne);
            std::vector<std::vector<double>> colour(ne, std::vector<double>(nq * 4));
            std::vector<std::vector<std::uint64_t>> frags(ne, std::vector<std::uint64_t>(nq));
            for (std::size_t e = 0; e < ne; ++e)  // warm-up
                for (std::size_t q = 0; q < nq; ++q)
                    engines[e]->quad(textures[e], quads[q].c, delta, &colour[e][4 * q],
                                     &frags[e][q]);
            for (int r = 0; r < reps; ++r)
                for (std::size_t q = 0; q < nq; ++q)
                    for (std::size_t k = 0; k < ne; ++k) {
                        // The engines take turns going first (round by round).
                        const std::size_t e = (k + std::size_t(r)) % ne;
                        const auto t0 = Clock::now();
                        std::atomic_signal_fence(std::memory_order_seq_cst);
                        const bool ok = engines[e]->quad(textures[e], quads[q].c, delta,
                                                         &colour[e][4 * q], &frags[e][q]);
                        std::atomic_signal_fence(std::memory_order_seq_cst);
                        const auto t1 = Clock::now();
                        if (!ok && r == 0) ++rows[e].failures;
                        const double t = double(
                            std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
                        best[e][q] = std::min(best[e][q], std::max(0.0, t - overhead));
                    }
            std::printf("%-6s", delta > 0 ? std::to_string(delta).substr(0, 4).c_str() : "exact");
            for (std::size_t e = 0; e < ne; ++e) {
                Row& row = rows[e];
                row.median = quantile(best[e], 0.5);
                row.p99 = quantile(best[e], 0.99);
                row.max = quantile(best[e], 1);
                double sq = 0, mx = 0, fs = 0, total_ns = 0;
                for (double t : best[e]) total_ns += t;
                row.mean = total_ns / double(nq);
                for (std::size_t q = 0; q < nq; ++q) {
                    for (int c = 0; c < 3; ++c) {
                        const double d = colour[e][4 * q + c] - ref[4 * q + c];
                        sq += d * d;
                        mx = std::max(mx, std::fabs(d));
                    }
                    fs += double(frags[e][q]);
                }
                row.rmse = std::sqrt(sq / (3.0 * double(nq)));
                row.max_abs = mx;
                row.fragments = fs / double(nq);
                std::printf(" | %-10s %7.0f %8.0f %8.0f %8.0f %6.1f %9.2e %9.2e", "", row.median,
                            row.mean, row.p99, row.max, row.fragments, row.rmse, row.max_abs);
                if (row.failures > 0) {
                    std::printf(" (%zu failed)", row.failures);
                    status = 1;
                }
            }
            std::printf("\n");
            std::fflush(stdout);
        }
    }
    return status;
}
