// libFuzzer harness: the raster import path (pack_to_memory: the regular-file check,
// OpenImageIO's readers, channel mapping, decoding, the table passes, the builder) on
// arbitrary image bytes, then the runtime on the packed result. The first input byte picks
// the file extension (OpenImageIO chooses its reader by name first, then by content); the
// rest is the file, written to a temporary file (pack_to_memory takes a path).
//
// Limits keep one input cheap and make header bombs findings only if they escape them: at
// most 2^20 texels, a 256 MiB memory budget; libFuzzer's -rss_limit_mb catches the rest.
// Invariants: no crash, UB, leak or uncaught exception; a failure is a PackError with one
// line; a success opens in the runtime and integrates to a finite colour.
#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>
#include "fuzz_check.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

std::string temporary_name(const char* ext) {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/areal-fuzz-import-" +
           std::to_string(::getpid()) + ext;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const char* EXTENSIONS[] = {".png", ".jpg", ".tif", ".exr",
                                       ".tga", ".bmp", ".hdr", ".pnm"};
    const std::string path = temporary_name(EXTENSIONS[data[0] % 8]);
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        if (!f) return 0;
        if (size > 1) std::fwrite(data + 1, 1, size - 1, f);
        std::fclose(f);
    }
    areal::packer::PackOptions options;
    options.threads = 1;
    options.max_texels = std::uint64_t(1) << 20;
    options.max_memory_bytes = std::uint64_t(256) << 20;
    std::vector<std::uint8_t> packed;
    bool ok = false;
    try {
        packed = areal::packer::pack_to_memory(path, options);
        ok = true;
    } catch (const areal::packer::PackError& e) {
        const std::string m = e.what();
        AREAL_FUZZ_CHECK(!m.empty() && m.find('\n') == std::string::npos);
    }
    std::remove(path.c_str());
    if (ok) {
        std::vector<std::uint64_t> words((packed.size() + 7) / 8);
        std::memcpy(words.data(), packed.data(), packed.size());
        areal::Error e;
        const auto tex = areal::Texture::open_memory(words.data(), packed.size(), &e);
        AREAL_FUZZ_CHECK(tex != nullptr);
        areal::AreaIntegral a;
        AREAL_FUZZ_CHECK(tex->integrate_rect(0, 0, 1, 1, {}, &a, &e) == areal::Status::ok);
        AREAL_FUZZ_CHECK(std::isfinite(a.integral.r) && std::isfinite(a.integral.a));
    }
    return 0;
}
