// integrate_rect speed of the blocked raster payload (RBLK) beside the exact 64-bit table
// (RSAT), on the same image packed both ways (issue 11).
//
// Usage: areal_raster_bench BLOCKED.areal EXACT64.areal [QUERIES]
//        areal_raster_bench --depth FULL.areal KEPT.areal X [N]   (depth_error below)
// Rectangles: log-uniform sides from 1/1000 texel to 1000 tiles, anywhere in [-3, 3]^2,
// periodic wrap; the same rectangles for both files, timed in batches of 64 calls (the clock
// costs more than a call), batches interleaved between the files so machine load hits both
// alike. Prints median / mean / p99 ns per call and the largest mean difference.
#include <areal/areal.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

struct Rect {
    double u0, v0, u1, v1;
};

struct Stats {
    double median, mean, p99;
};

Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v) sum += x;
    return {v[v.size() / 2], sum / double(v.size()),
            v[std::min(v.size() - 1, v.size() * 99 / 100)]};
}

}  // namespace

/// --depth FULL KEPT X [N]: the error a depth limit adds (packer/src/raster_depth.hpp):
/// N rectangles of sides X..4X (unit-texture units) at random angles inside [0, 1]^2, each
/// integrated exactly (integrate_quad_exact, clamp) on the full-resolution file and on the
/// file packed with --finest-footprint X (or --max-level); prints the largest, mean and p99
/// difference of the means over all channels, and the largest for widths below 1.25 X.
int depth_error(const char* full_path, const char* kept_path, double X, int n) {
    areal::Error error;
    const auto full = areal::Texture::open(full_path, &error);
    if (!full) return std::fprintf(stderr, "%s: %s\n", full_path, error.message.c_str()), 1;
    const auto kept = areal::Texture::open(kept_path, &error);
    if (!kept) return std::fprintf(stderr, "%s: %s\n", kept_path, error.message.c_str()), 1;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0, 1);
    areal::SampleOptions o;
    o.wrap_u = o.wrap_v = areal::Wrap::clamp;
    std::vector<double> errors;
    double near_x = 0;
    for (int k = 0; k < n; ++k) {
        const double a = X * (1 + 3 * u01(rng)), b = X * (1 + 3 * u01(rng));
        const double th = 3.14159265358979 * u01(rng), c = std::cos(th), s = std::sin(th);
        const double hx = (std::fabs(a * c) + std::fabs(b * s)) / 2;
        const double hy = (std::fabs(a * s) + std::fabs(b * c)) / 2;
        const double u = hx + (1 - 2 * hx) * u01(rng), v = hy + (1 - 2 * hy) * u01(rng);
        areal::Vec2 q[4];
        const int su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
        for (int i = 0; i < 4; ++i) {
            const double du = su[i] * a / 2, dv = sv[i] * b / 2;
            q[i] = {u + du * c - dv * s, v + du * s + dv * c};
        }
        areal::QuadResult x, y;
        if (full->integrate_quad_exact(q, o, &x) != areal::Status::ok ||
            kept->integrate_quad_exact(q, o, &y) != areal::Status::ok)
            return std::fprintf(stderr, "integrate_quad_exact failed\n"), 1;
        const double e =
            std::max({std::fabs(x.color.r - y.color.r), std::fabs(x.color.g - y.color.g),
                      std::fabs(x.color.b - y.color.b), std::fabs(x.color.a - y.color.a)});
        errors.push_back(e);
        if (std::min(a, b) < 1.25 * X) near_x = std::max(near_x, e);
    }
    const Stats e = stats(errors);
    std::printf(
        "depth error, %d footprints %.6g..%.6g wide (kept %ux%u of %ux%u): max %.4g, mean "
        "%.4g, median %.4g, p99 %.4g; widths < 1.25X: max %.4g\n",
        n, X, 4 * X, kept->info().source_width, kept->info().source_height,
        full->info().source_width, full->info().source_height,
        *std::max_element(errors.begin(), errors.end()), e.mean, e.median, e.p99, near_x);
    return 0;
}

int main(int argc, char** argv) {
    if (argc >= 5 && std::string(argv[1]) == "--depth")
        return depth_error(argv[2], argv[3], std::atof(argv[4]),
                           argc > 5 ? std::atoi(argv[5]) : 2000);
    if (argc < 3) {
        std::fprintf(stderr,
                     "usage: %s BLOCKED.areal EXACT64.areal [QUERIES]\n"
                     "       %s --depth FULL.areal KEPT.areal X [N]\n",
                     argv[0], argv[0]);
        return 2;
    }
    const int queries = argc > 3 ? std::atoi(argv[3]) : 200000;
    areal::Error error;
    const auto blocked = areal::Texture::open(argv[1], &error);
    if (!blocked) return std::fprintf(stderr, "%s: %s\n", argv[1], error.message.c_str()), 1;
    const auto exact = areal::Texture::open(argv[2], &error);
    if (!exact) return std::fprintf(stderr, "%s: %s\n", argv[2], error.message.c_str()), 1;
    const double W = double(exact->info().source_width);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u01(0, 1);
    std::vector<Rect> rects(static_cast<std::size_t>(queries));
    const double lmin = std::log(1e-3 / W), lmax = std::log(1000.0);
    for (Rect& r : rects) {
        const double lu = std::exp(lmin + (lmax - lmin) * u01(rng));
        const double lv = std::exp(lmin + (lmax - lmin) * u01(rng));
        r.u0 = 6 * u01(rng) - 3;
        r.v0 = 6 * u01(rng) - 3;
        r.u1 = r.u0 + lu;
        r.v1 = r.v0 + lv;
    }
    const areal::SampleOptions options;
    // Warm-up pass: touch every page the queries reach (minor page faults of the mapping
    // would otherwise dominate the first timed pass, and more so for the larger file).
    for (const Rect& r : rects) {
        areal::AreaIntegral x;
        blocked->integrate_rect(r.u0, r.v0, r.u1, r.v1, options, &x);
        exact->integrate_rect(r.u0, r.v0, r.u1, r.v1, options, &x);
    }
    constexpr int BATCH = 64;
    std::vector<double> tb, te;
    double worst = 0, sink = 0;
    for (std::size_t b = 0; b + BATCH <= rects.size(); b += BATCH) {
        areal::AreaIntegral x[BATCH], y[BATCH];
        auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < BATCH; ++k) {
            const Rect& r = rects[b + std::size_t(k)];
            blocked->integrate_rect(r.u0, r.v0, r.u1, r.v1, options, &x[k]);
        }
        auto t1 = std::chrono::steady_clock::now();
        for (int k = 0; k < BATCH; ++k) {
            const Rect& r = rects[b + std::size_t(k)];
            exact->integrate_rect(r.u0, r.v0, r.u1, r.v1, options, &y[k]);
        }
        auto t2 = std::chrono::steady_clock::now();
        tb.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / BATCH);
        te.push_back(std::chrono::duration<double, std::nano>(t2 - t1).count() / BATCH);
        for (int k = 0; k < BATCH; ++k) {
            const double d = std::max({std::fabs(x[k].integral.r - y[k].integral.r),
                                       std::fabs(x[k].integral.g - y[k].integral.g),
                                       std::fabs(x[k].integral.b - y[k].integral.b),
                                       std::fabs(x[k].integral.a - y[k].integral.a)}) /
                             x[k].area;
            worst = std::max(worst, d);
            sink += x[k].integral.r;
        }
    }
    const Stats a = stats(tb), e = stats(te);
    std::printf("integrate_rect ns per call (%d rectangles, 1/1000 texel .. 1000 tiles)\n",
                queries);
    std::printf("  RBLK  median %7.1f  mean %7.1f  p99 %7.1f\n", a.median, a.mean, a.p99);
    std::printf("  RSAT  median %7.1f  mean %7.1f  p99 %7.1f\n", e.median, e.mean, e.p99);
    std::printf("  ratio of medians %.2f; largest mean difference %.3g (sink %g)\n",
                a.median / e.median, worst, sink);
    return 0;
}
