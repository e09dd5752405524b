// Concurrent queries on one texture give exactly the serial answers (the texture is
// immutable; no query keeps state). Run under ThreadSanitizer or ASan to catch races; here
// the answers themselves are compared bitwise.
#include "test_util.hpp"

#include <areal/areal.h>

#include <atomic>
#include <thread>
#include <vector>

namespace areal::test {
namespace {

constexpr int THREADS = 6;
constexpr int QUERIES = 3000;

struct Query {
    Rect r;
    SampleOptions o;
};

std::vector<Query> make_queries() {
    std::mt19937_64 rng(31);
    std::vector<Query> q(QUERIES);
    for (int k = 0; k < QUERIES; ++k) {
        q[std::size_t(k)].r = random_rect(rng, 50, 30, 1e5, 5);
        q[std::size_t(k)].o.wrap_u = static_cast<Wrap>(k % 4);
        q[std::size_t(k)].o.wrap_v = static_cast<Wrap>((k / 4) % 4);
        q[std::size_t(k)].o.border = {0.1, 0.2, 0.3, 0.4};
    }
    return q;
}

bool same(const AreaIntegral& a, const AreaIntegral& b) {
    return a.integral.r == b.integral.r && a.integral.g == b.integral.g &&
           a.integral.b == b.integral.b && a.integral.a == b.integral.a && a.area == b.area;
}

TEST(Concurrency, ParallelQueriesMatchSerial) {
    const PackedTexture p = make_texture(random_image(50, 30, 99));
    const std::vector<Query> q = make_queries();
    std::vector<AreaIntegral> serial(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) serial[k] = lib_rect(*p.texture, q[k].r, q[k].o);

    std::atomic<int> mismatches{0}, failures{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < THREADS; ++t)
        threads.emplace_back([&, t] {
            // Each thread walks the queries from a different start, so different threads
            // hit different parts of the table at the same moment.
            for (std::size_t n = 0; n < q.size(); ++n) {
                const std::size_t k = (n + std::size_t(t) * 509) % q.size();
                AreaIntegral out;
                if (p.texture->integrate_rect(q[k].r.u0, q[k].r.v0, q[k].r.u1, q[k].r.v1, q[k].o,
                                              &out) != Status::ok)
                    ++failures;
                else if (!same(out, serial[k])) ++mismatches;
            }
        });
    for (auto& th : threads) th.join();
    EXPECT_EQ(failures.load(), 0);
    EXPECT_EQ(mismatches.load(), 0);
}

// The C API from several threads: shared handle, retain/release racing, per-thread errors.
TEST(Concurrency, CApiHandleSharedAcrossThreads) {
    const PackedTexture p = make_texture(random_image(50, 30, 99));
    areal_texture* h = nullptr;
    ASSERT_EQ(areal_open_memory(p.data(), p.size, 1, &h), AREAL_OK) << areal_last_error();
    const std::vector<Query> q = make_queries();
    std::atomic<int> bad{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < THREADS; ++t) {
        areal_retain(h);  // each thread owns a reference
        threads.emplace_back([&, t] {
            for (std::size_t n = 0; n < q.size(); ++n) {
                const std::size_t k = (n * 7 + std::size_t(t)) % q.size();
                areal_sample_options o;
                areal_sample_options_default(&o);
                o.wrap_u = static_cast<areal_wrap>(int(q[k].o.wrap_u));
                o.wrap_v = static_cast<areal_wrap>(int(q[k].o.wrap_v));
                o.border = {0.1, 0.2, 0.3, 0.4};
                areal_area_integral c;
                areal_area_integral_init(&c);
                AreaIntegral cpp;
                p.texture->integrate_rect(q[k].r.u0, q[k].r.v0, q[k].r.u1, q[k].r.v1, q[k].o, &cpp);
                if (areal_integrate_rect(h, q[k].r.u0, q[k].r.v0, q[k].r.u1, q[k].r.v1, &o, &c) !=
                        AREAL_OK ||
                    c.integral.r != cpp.integral.r || c.integral.a != cpp.integral.a ||
                    c.area != cpp.area)
                    ++bad;
                // A failing call on this thread sets this thread's message only.
                if (n % 500 == 0) {
                    const double nan = std::nan("");
                    if (areal_integrate_rect(h, nan, 0, 1, 1, nullptr, &c) !=
                            AREAL_INVALID_ARGUMENT ||
                        std::string(areal_last_error()).find("u0 is NaN") == std::string::npos)
                        ++bad;
                }
            }
            areal_release(h);
        });
    }
    for (auto& th : threads) th.join();
    EXPECT_EQ(bad.load(), 0);
    areal_release(h);  // the last reference
}

}  // namespace
}  // namespace areal::test
