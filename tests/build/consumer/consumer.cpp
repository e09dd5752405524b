// A C++17 embedder of libareal: the C++ API through the installed package.
// Usage: areal_consumer_cpp WORK_DIR (a writable directory with no "missing.areal" in it).
#include <areal/areal.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tiny_texture.h"

namespace {

int g_failures = 0;

void check(bool ok, const char* what, int line, const areal::Error& error) {
    if (ok) return;
    std::fprintf(stderr, "consumer.cpp:%d: CHECK failed: %s (error: %s '%s')\n", line, what,
                 areal::status_name(error.status), error.message.c_str());
    ++g_failures;
}

// Uniform dyadic texture, rectangles whose extents are exact in double even at 1e7: every
// value the runtime forms is exact or within a few ulps of 4 (area 3.75 times a colour <= 1),
// so 1e-9 leaves ample room for any correct summation order and catches a wrong tile count
// (off by at least 0.125 * 0.25).
constexpr double TOL = 1e-9;

}  // namespace

#define CHECK(cond) check((cond), #cond, __LINE__, error)

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s WORK_DIR\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    areal::Error error;

    CHECK(std::strcmp(areal::status_name(areal::Status::io_error), "io_error") == 0);

    // A missing file: null, io_error, a message.
    auto missing = areal::Texture::open(dir + "/missing.areal", &error);
    CHECK(missing == nullptr);
    CHECK(error.status == areal::Status::io_error);
    CHECK(!error.message.empty());

    // The tiny texture written to disk, opened by path (memory-mapped).
    std::vector<std::uint64_t> storage((TINY_FILE_BYTES + 7) / 8);
    auto* bytes = reinterpret_cast<std::uint8_t*>(storage.data());
    tiny_texture_write(bytes);
    const std::string path = dir + "/tiny.areal";
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes), TINY_FILE_BYTES);
        CHECK(out.good());
    }
    error = {};
    auto texture = areal::Texture::open(path, &error);
    CHECK(texture != nullptr);
    CHECK(error.status == areal::Status::ok);
    if (texture) {
        const areal::TextureInfo& info = texture->info();
        CHECK(info.kind == areal::TextureKind::raster);
        CHECK(info.source_width == 2 && info.source_height == 2);
        CHECK(info.file_bytes == TINY_FILE_BYTES);
        CHECK(info.source_name == TINY_NAME);

        // Far from the origin (1e7 + a fraction): the same answer as near it.
        areal::AreaIntegral near_origin, far_away;
        CHECK(texture->integrate_rect(0.25, 0.25, 2.75, 1.75, {}, &near_origin, &error) ==
              areal::Status::ok);
        CHECK(texture->integrate_rect(1e7 + 0.25, 0.25, 1e7 + 2.75, 1.75, {}, &far_away, &error) ==
              areal::Status::ok);
        for (const areal::AreaIntegral* r : {&near_origin, &far_away}) {
            CHECK(std::fabs(r->area - 3.75) <= TOL);
            CHECK(std::fabs(r->integral.r - 0.25 * 3.75) <= TOL);
            CHECK(std::fabs(r->integral.g - 0.5 * 3.75) <= TOL);
            CHECK(std::fabs(r->integral.b - 0.125 * 3.75) <= TOL);
            CHECK(std::fabs(r->integral.a - 3.75) <= TOL);
        }

        // Inverted rectangle: invalid_argument with a message.
        error = {};
        CHECK(texture->integrate_rect(1, 0, 0, 1, {}, &near_origin, &error) ==
              areal::Status::invalid_argument);
        CHECK(!error.message.empty());
    }

    // Not a packed texture at all.
    const std::uint64_t junk[8] = {};
    error = {};
    CHECK(areal::Texture::open_memory(junk, sizeof junk, &error) == nullptr);
    CHECK(error.status == areal::Status::format_error);
    CHECK(!error.message.empty());

    if (g_failures != 0) {
        std::fprintf(stderr, "areal_consumer_cpp: %d check(s) failed\n", g_failures);
        return 1;
    }
    std::printf("areal_consumer_cpp: all checks passed\n");
    return 0;
}
