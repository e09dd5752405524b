// Opening packed textures (memory-mapped file or caller's buffer) and the exact rectangle
// integral. Nothing here throws across the API: allocation failures become out_of_memory.
#include "rect_integral.hpp"
#include "texture_impl.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <new>
#include <string>
#include <utility>

namespace areal {

namespace {

Status fail(Error* error, Status status, const char* message) noexcept {
    if (error != nullptr) {
        error->status = status;
        try {
            error->message = message;
        } catch (...) {
            error->message.clear();  // no memory for the message: the status still says it
        }
    }
    return status;
}

Status fail(Error* error, Status status, std::string message) noexcept {
    if (error != nullptr) {
        error->status = status;
        error->message = std::move(message);
    }
    return status;
}

/// The reader's classification: another major version, or a newer minor's feature, is
/// unsupported; the rest is corrupt (format::classify_failure, SPEC.md 5).
Status classify_reader_error(const void* data, std::size_t size) {
    return format::classify_failure(data, size) == format::ReadFailure::unsupported
               ? Status::unsupported
               : Status::format_error;
}

TextureInfo make_info(const format::TextureView& view, std::size_t file_bytes) {
    const format::InfoRecord& r = *view.info;
    TextureInfo info;
    info.kind = r.kind == std::uint32_t(format::TextureKind::vector) ? TextureKind::vector
                                                                     : TextureKind::raster;
    info.tree_depth = int(r.tree_depth);
    info.node_count = r.node_count;
    info.leaf_count = r.leaf_count;
    info.source_width = r.source_width;
    info.source_height = r.source_height;
    info.source_channels = r.source_channels;
    info.source_format = r.source_format;
    info.source_transfer = r.source_transfer;
    info.source_alpha = r.source_alpha;
    info.source_bytes = r.source_bytes;
    info.file_bytes = file_bytes;
    info.packer_version = r.packer_version;
    info.source_name = std::string(view.source_name);
    info.generator = std::string(view.generator);
    return info;
}

/// Validates the bytes at impl->view's source and fills the rest of *impl. `where` prefixes
/// messages ("'x.areal': " or "memory buffer: ").
Status finish_open(Texture::Impl* impl, const void* data, std::size_t size,
                   const OpenOptions& options, const std::string& where, Error* error) {
    format::ReadOptions ro;
    ro.verify_checksums = options.verify_checksums;
    std::string message;
    if (size == 0)
        return fail(error, Status::format_error, where + "empty (0 bytes), not a packed texture");
    if (!format::read_texture(data, size, ro, &impl->view, &message)) {
        if (message.empty()) message = "not a valid packed texture";
        return fail(error, classify_reader_error(data, size), where + message);
    }
    impl->info = make_info(impl->view, size);
    impl->content = detail::Content(impl->view);
    return Status::ok;
}

bool valid_wrap(Wrap w) {
    const int v = int(w);
    return v >= int(Wrap::periodic) && v <= int(Wrap::border);
}

bool finite_rgba(const Rgba& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

const char* check_sample_options(const SampleOptions& options) {
    if (!valid_wrap(options.wrap_u)) return "wrap_u is not a Wrap value (0..3)";
    if (!valid_wrap(options.wrap_v)) return "wrap_v is not a Wrap value (0..3)";
    if (!finite_rgba(options.border)) return "border colour is not finite";
    return nullptr;
}

/// Runs an open function, turning exceptions into statuses: nothing throws across the API.
template <class OpenFn>
std::shared_ptr<const Texture> guarded_open(Error* error, OpenFn&& open_fn) noexcept {
    try {
        return open_fn();
    } catch (const std::bad_alloc&) {
        fail(error, Status::out_of_memory, "out of memory opening a texture");
    } catch (...) {
        fail(error, Status::internal_error, "internal error opening a texture");
    }
    return nullptr;
}

}  // namespace

Texture::Texture(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
Texture::~Texture() = default;

const TextureInfo& Texture::info() const noexcept { return m_impl->info; }

std::shared_ptr<const Texture> Texture::open(const std::string& path, Error* error,
                                             const OpenOptions& options) {
    return guarded_open(error, [&]() -> std::shared_ptr<const Texture> {
        auto impl = std::make_unique<Impl>();
        std::string message;
        if (!impl->file.open(path, &message)) {
            fail(error, Status::io_error, std::move(message));
            return nullptr;
        }
        const Status s = finish_open(impl.get(), impl->file.data(), impl->file.size(), options,
                                     "'" + path + "': ", error);
        if (s != Status::ok) return nullptr;
        std::shared_ptr<const Texture> t(new Texture(std::move(impl)));
        if (error != nullptr) *error = Error{};
        return t;
    });
}

std::shared_ptr<const Texture> Texture::open_memory(const void* data, std::size_t size,
                                                    Error* error, const OpenOptions& options) {
    return guarded_open(error, [&]() -> std::shared_ptr<const Texture> {
        if (data == nullptr) {
            fail(error, Status::invalid_argument, "open_memory: data is null");
            return nullptr;
        }
        if (reinterpret_cast<std::uintptr_t>(data) % 8 != 0) {
            fail(error, Status::invalid_argument,
                 "open_memory: data is not 8-byte aligned (address " +
                     std::to_string(reinterpret_cast<std::uintptr_t>(data)) + ")");
            return nullptr;
        }
        auto impl = std::make_unique<Impl>();
        if (finish_open(impl.get(), data, size, options, "memory buffer: ", error) != Status::ok)
            return nullptr;
        std::shared_ptr<const Texture> t(new Texture(std::move(impl)));
        if (error != nullptr) *error = Error{};
        return t;
    });
}

Status Texture::integrate_rect(double u0, double v0, double u1, double v1,
                               const SampleOptions& options, AreaIntegral* out,
                               Error* error) const noexcept {
    try {
        if (out == nullptr)
            return fail(error, Status::invalid_argument, "integrate_rect: out is null");
        const double c[4] = {u0, v0, u1, v1};
        static const char* const NAMES[4] = {"u0", "v0", "u1", "v1"};
        for (int i = 0; i < 4; ++i)
            if (!std::isfinite(c[i]))
                return fail(error, Status::invalid_argument,
                            std::string("integrate_rect: ") + NAMES[i] + " is " +
                                (std::isnan(c[i]) ? "NaN" : "infinite"));
        if (u0 > u1)
            return fail(error, Status::invalid_argument,
                        "integrate_rect: inverted rectangle, u0 " + std::to_string(u0) + " > u1 " +
                            std::to_string(u1));
        if (v0 > v1)
            return fail(error, Status::invalid_argument,
                        "integrate_rect: inverted rectangle, v0 " + std::to_string(v0) + " > v1 " +
                            std::to_string(v1));
        const double area = (u1 - u0) * (v1 - v0);
        if (!std::isfinite(area))
            return fail(error, Status::invalid_argument,
                        "integrate_rect: the rectangle's extent overflows a double");
        if (const char* bad = check_sample_options(options))
            return fail(error, Status::invalid_argument, std::string("integrate_rect: ") + bad);
        detail::WalkCounters counters;
        out->integral =
            detail::integrate_plane_rect(m_impl->content, u0, v0, u1, v1, options, &counters);
        out->area = area;
        // A finite area can still need a non-finite intermediate: clamp extends the content's
        // finest band, so a piece 1e308 wide weighs its band by 1e308 / band width. Such a
        // rectangle is outside what a double can integrate; say so instead of returning inf.
        if (!finite_rgba(out->integral)) {
            char extent[96];
            std::snprintf(extent, sizeof extent, "%.6g x %.6g", u1 - u0, v1 - v0);
            return fail(error, Status::invalid_argument,
                        std::string("integrate_rect: the integral overflows a double (extent ") +
                            extent + " against the content's finest band)");
        }
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return fail(error, Status::out_of_memory, "integrate_rect: out of memory");
    } catch (...) {
        return fail(error, Status::internal_error, "integrate_rect: internal error");
    }
}

}  // namespace areal
