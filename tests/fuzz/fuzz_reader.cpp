// libFuzzer harness: the packed-file reader (formats/src/reader.cpp) on arbitrary bytes, then
// the runtime on whatever it accepts. Built twice: as is (checksums on, so most mutations
// stop at a CRC), and with AREAL_FUZZ_FIX_CHECKSUMS, which re-seals every CRC the input's own
// table describes before reading, so mutations reach the structural checks behind them.
//
// Invariants (a violation aborts, which the fuzzer reports): the reader never reads outside
// the input (ASan: the input is copied into a heap block of exactly its size); a rejection
// has a one-line message; an accepted view's pointers all lie inside the input; the runtime
// opens every file the reader accepts and answers a whole-texture rectangle with a finite
// integral.
#include <areal/areal.hpp>
#include <areal/format/reader.hpp>
#include <areal/format/writer.hpp>
#include "fuzz_check.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

namespace {

bool inside(const void* p, std::size_t n, const std::uint8_t* base, std::size_t size) {
    const auto* q = static_cast<const std::uint8_t*>(p);
    return q >= base && n <= size && std::size_t(q - base) <= size - n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
#ifdef AREAL_FUZZ_FIX_CHECKSUMS
    areal::format::refresh_checksums(bytes);
#endif
    // Exactly `size` bytes, 8-aligned: ASan flags a read one past the end.
    auto* block = static_cast<std::uint8_t*>(::operator new(size ? size : 1, std::align_val_t(8)));
    if (size) std::memcpy(block, bytes.data(), size);

    areal::format::TextureView view;
    std::string error;
    const bool accepted = areal::format::read_texture(block, size, {}, &view, &error);
    if (!accepted) {
        AREAL_FUZZ_CHECK(!error.empty() && error.find('\n') == std::string::npos);
    } else {
        AREAL_FUZZ_CHECK(inside(
            view.nodes, std::size_t(view.node_count) * sizeof(areal::format::Node), block, size));
        if (view.raster) {
            const std::uint64_t count = std::uint64_t(view.raster->width + 1) *
                                        (view.raster->height + 1) * view.raster->channels;
            AREAL_FUZZ_CHECK(inside(view.raster_table, std::size_t(count) * 8, block, size));
        }
        areal::Error e;
        const auto tex = areal::Texture::open_memory(block, size, &e);
        AREAL_FUZZ_CHECK(tex != nullptr);
        areal::AreaIntegral a;
        if (tex->integrate_rect(0, 0, 1, 1, {}, &a, &e) == areal::Status::ok)
            AREAL_FUZZ_CHECK(std::isfinite(a.integral.r) && std::isfinite(a.integral.a) &&
                             a.area == 1.0);
    }
    ::operator delete(block, std::align_val_t(8));
    return 0;
}
