// integrate_rect speed of the blocked raster payload (RBLK) beside the exact 64-bit table
// (RSAT), on the same image packed both ways (issue 11).
//
// Usage: areal_raster_bench BLOCKED.areal EXACT64.areal [QUERIES]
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
    return {v[v.size() / 2], sum / double(v.size()), v[std::min(v.size() - 1, v.size() * 99 / 100)]};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s BLOCKED.areal EXACT64.areal [QUERIES]\n", argv[0]);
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
    std::printf("integrate_rect ns per call (%d rectangles, 1/1000 texel .. 1000 tiles)\n", queries);
    std::printf("  RBLK  median %7.1f  mean %7.1f  p99 %7.1f\n", a.median, a.mean, a.p99);
    std::printf("  RSAT  median %7.1f  mean %7.1f  p99 %7.1f\n", e.median, e.mean, e.p99);
    std::printf("  ratio of medians %.2f; largest mean difference %.3g (sink %g)\n",
                a.median / e.median, worst, sink);
    return 0;
}
