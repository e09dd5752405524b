// The C API (areal.h): a thin boundary over the C++ API. Handles are reference counted
// (atomic, so retain/release may race from several threads); every entry point catches
// everything, so no exception crosses into C; failures leave their message in a per-thread
// buffer for areal_last_error().
#include <areal/areal.h>
#include <areal/areal.hpp>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

struct areal_texture {
    std::atomic<long> refs{1};
    std::shared_ptr<const areal::Texture> texture;
};

namespace {

thread_local std::string t_last_error;

areal_status to_c(areal::Status s) { return static_cast<areal_status>(static_cast<int>(s)); }

/// Records a failure for areal_last_error() and returns its status. Never throws: if the
/// message cannot be stored, the status alone is returned and the old message cleared.
areal_status fail(areal_status status, const char* message) noexcept {
    try {
        t_last_error = message;
    } catch (...) {
        t_last_error.clear();
    }
    return status;
}

areal_status fail(const areal::Error& e) noexcept {
    // A failed C++ call always carries a message; keep one anyway if it ever does not.
    return fail(to_c(e.status),
                e.message.empty() ? areal::status_name(e.status) : e.message.c_str());
}

areal_status finish(areal::Status s, const areal::Error& e) noexcept {
    return s == areal::Status::ok ? AREAL_OK : fail(e);
}

bool valid_wrap(int w) { return w >= AREAL_WRAP_PERIODIC && w <= AREAL_WRAP_BORDER; }

/// The int a C caller stored in an enum field. C enums are ints and may hold any value; in
/// C++ loading an out-of-range value as the enum type is undefined, so read the bytes.
int raw_wrap(const areal_wrap& field) {
    static_assert(sizeof(areal_wrap) == sizeof(int), "C enums are int-sized on this ABI");
    int v;
    std::memcpy(&v, &field, sizeof v);
    return v;
}

/// A versioned struct's struct_size against this version's (areal.h): smaller is a caller
/// that did not initialise it (or an older layout this version does not read).
template <class T>
bool sized(const T* p, const char* fn, const char* what, const char* init,
           std::size_t first_size = sizeof(T)) {
    if (p->struct_size >= first_size) return true;
    fail(AREAL_INVALID_ARGUMENT,
         (std::string(fn) + ": " + what + "->struct_size is " + std::to_string(p->struct_size) +
          ", expected at least " + std::to_string(first_size) + ": initialise it with " + init)
             .c_str());
    return false;
}

/// areal_quad_options as first published (1.0), without fragment_shape.
constexpr std::size_t QUAD_OPTIONS_FIRST_SIZE = offsetof(areal_quad_options, fragment_shape);

/// Whether a caller's struct of `struct_size` bytes holds the field at [offset, offset + size).
constexpr bool holds(std::uint32_t struct_size, std::size_t offset, std::size_t size) {
    return offset + size <= struct_size;
}

/// Converts C sample options (NULL: defaults). The enums of a C caller may hold any int:
/// reject out-of-range values here rather than cast them into a C++ enum.
bool to_cpp(const areal_sample_options* in, areal::SampleOptions* out, const char* fn) {
    *out = areal::SampleOptions{};
    if (in == nullptr) return true;
    if (!sized(in, fn, "options", "areal_sample_options_default")) return false;
    const int wu = raw_wrap(in->wrap_u), wv = raw_wrap(in->wrap_v);
    if (!valid_wrap(wu) || !valid_wrap(wv)) {
        fail(AREAL_INVALID_ARGUMENT,
             (std::string(fn) + ": " +
              (valid_wrap(wu) ? "wrap_v " + std::to_string(wv) : "wrap_u " + std::to_string(wu)) +
              " is not an areal_wrap value (0..3)")
                 .c_str());
        return false;
    }
    out->wrap_u = static_cast<areal::Wrap>(wu);
    out->wrap_v = static_cast<areal::Wrap>(wv);
    out->border = {in->border.r, in->border.g, in->border.b, in->border.a};
    return true;
}

bool to_cpp(const areal_quad_options* in, areal::QuadOptions* out, const char* fn) {
    *out = areal::QuadOptions{};
    if (in == nullptr) return true;
    if (!sized(in, fn, "options", "areal_quad_options_default", QUAD_OPTIONS_FIRST_SIZE))
        return false;
    areal_sample_options sample = in->sample;  // its size is the outer struct's version's
    sample.struct_size = sizeof(areal_sample_options);
    areal::SampleOptions s;
    if (!to_cpp(&sample, &s, fn)) return false;
    static_cast<areal::SampleOptions&>(*out) = s;
    out->delta = in->delta;
    out->max_level = in->max_level;
    out->max_fragments = in->max_fragments;
    out->cover_only = in->cover_only != 0;
    if (holds(in->struct_size, offsetof(areal_quad_options, fragment_shape),
              sizeof in->fragment_shape)) {
        const int shape = in->fragment_shape;
        if (shape < 0 || shape > 2) {
            fail(AREAL_INVALID_ARGUMENT, (std::string(fn) + ": fragment_shape " +
                                          std::to_string(shape) + " is not 0, 1 or 2")
                                             .c_str());
            return false;
        }
        out->fragment_shape = static_cast<areal::FragmentShape>(shape);
    }
    if (holds(in->struct_size, offsetof(areal_quad_options, exact_fallback),
              sizeof in->exact_fallback))
        out->exact_fallback = in->exact_fallback != 0;
    return true;
}

areal_rgba to_c(const areal::Rgba& c) { return {c.r, c.g, c.b, c.a}; }

areal_quad_result to_c(const areal::QuadResult& r) {
    areal_quad_result o{};
    o.struct_size = sizeof o;
    o.status = to_c(r.status);
    o.color = to_c(r.color);
    o.integral = to_c(r.integral);
    o.area = r.area;
    o.cover_area = r.cover_area;
    o.stats.level = r.stats.level;
    o.stats.level_eq9 = r.stats.level_eq9;
    o.stats.set = static_cast<areal_fragment_set>(static_cast<int>(r.stats.set));
    o.stats.fragments = r.stats.fragments;
    o.stats.child_fragments = r.stats.child_fragments;
    o.stats.nodes_visited = r.stats.nodes_visited;
    o.stats.refinements = r.stats.refinements;
    o.stats.area_error = r.stats.area_error;
    o.stats.flags = r.stats.flags;
    return o;
}

/// areal_vec2 and areal::Vec2 are both two doubles; copy rather than alias across types.
void to_cpp(const areal_vec2* in, areal::Vec2* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = {in[i].x, in[i].y};
}

areal_status open_common(std::shared_ptr<const areal::Texture> t, const areal::Error& e,
                         areal_texture** out) {
    if (!t) return fail(e);
    auto* h = new areal_texture;
    h->texture = std::move(t);
    *out = h;
    return AREAL_OK;
}

}  // namespace

#define AREAL_C_BOUNDARY(fn)                                                             \
    catch (const std::bad_alloc&) {                                                      \
        return fail(AREAL_OUT_OF_MEMORY, fn ": out of memory");                          \
    }                                                                                    \
    catch (...) {                                                                        \
        return fail(AREAL_INTERNAL_ERROR, fn ": internal error (unexpected exception)"); \
    }

extern "C" {

const char* areal_last_error(void) { return t_last_error.c_str(); }

const char* areal_status_name(areal_status status) {
    return areal::status_name(static_cast<areal::Status>(static_cast<int>(status)));
}

void areal_sample_options_default(areal_sample_options* options) {
    if (options == nullptr) return;
    const areal::SampleOptions d;
    options->struct_size = sizeof *options;
    options->wrap_u = static_cast<areal_wrap>(static_cast<int>(d.wrap_u));
    options->wrap_v = static_cast<areal_wrap>(static_cast<int>(d.wrap_v));
    options->border = to_c(d.border);
}

void areal_quad_options_default(areal_quad_options* options) {
    if (options == nullptr) return;
    const areal::QuadOptions d;
    options->struct_size = sizeof *options;
    areal_sample_options_default(&options->sample);
    options->delta = d.delta;
    options->max_level = d.max_level;
    options->max_fragments = d.max_fragments;
    options->cover_only = d.cover_only ? 1 : 0;
    options->fragment_shape = static_cast<int>(d.fragment_shape);
    options->exact_fallback = d.exact_fallback ? 1 : 0;
}

void areal_texture_info_init(areal_texture_info* info) {
    if (info == nullptr) return;
    *info = areal_texture_info{};
    info->struct_size = sizeof *info;
}

void areal_area_integral_init(areal_area_integral* integral) {
    if (integral == nullptr) return;
    *integral = areal_area_integral{};
    integral->struct_size = sizeof *integral;
}

void areal_quad_result_init(areal_quad_result* result) {
    if (result == nullptr) return;
    *result = areal_quad_result{};
    result->struct_size = sizeof *result;
}

areal_status areal_open_file(const char* path, int verify_checksums, areal_texture** out) {
    try {
        if (out == nullptr) return fail(AREAL_INVALID_ARGUMENT, "areal_open_file: out is NULL");
        *out = nullptr;
        if (path == nullptr) return fail(AREAL_INVALID_ARGUMENT, "areal_open_file: path is NULL");
        areal::OpenOptions o;
        o.verify_checksums = verify_checksums != 0;
        areal::Error e;
        return open_common(areal::Texture::open(path, &e, o), e, out);
    }
    AREAL_C_BOUNDARY("areal_open_file")
}

areal_status areal_open_memory(const void* data, size_t size, int verify_checksums,
                               areal_texture** out) {
    try {
        if (out == nullptr) return fail(AREAL_INVALID_ARGUMENT, "areal_open_memory: out is NULL");
        *out = nullptr;
        areal::OpenOptions o;
        o.verify_checksums = verify_checksums != 0;
        areal::Error e;
        return open_common(areal::Texture::open_memory(data, size, &e, o), e, out);
    }
    AREAL_C_BOUNDARY("areal_open_memory")
}

void areal_retain(areal_texture* texture) {
    if (texture != nullptr) texture->refs.fetch_add(1, std::memory_order_relaxed);
}

void areal_release(areal_texture* texture) {
    // acq_rel: the thread that frees must see every other thread's last use.
    if (texture != nullptr && texture->refs.fetch_sub(1, std::memory_order_acq_rel) == 1)
        delete texture;
}

areal_status areal_get_info(const areal_texture* texture, areal_texture_info* out) {
    try {
        if (texture == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_get_info: texture is NULL");
        if (out == nullptr) return fail(AREAL_INVALID_ARGUMENT, "areal_get_info: out is NULL");
        if (!sized(out, "areal_get_info", "out", "areal_texture_info_init"))
            return AREAL_INVALID_ARGUMENT;
        const areal::TextureInfo& i = texture->texture->info();
        out->kind = static_cast<int>(i.kind);
        out->tree_depth = i.tree_depth;
        out->node_count = i.node_count;
        out->leaf_count = i.leaf_count;
        out->source_width = i.source_width;
        out->source_height = i.source_height;
        out->source_channels = i.source_channels;
        out->source_format = i.source_format;
        out->source_transfer = i.source_transfer;
        out->source_alpha = i.source_alpha;
        out->source_bytes = i.source_bytes;
        out->file_bytes = i.file_bytes;
        out->packer_version = i.packer_version;
        out->source_name = i.source_name.c_str();
        out->generator = i.generator.c_str();
        return AREAL_OK;
    }
    AREAL_C_BOUNDARY("areal_get_info")
}

areal_status areal_integrate_rect(const areal_texture* texture, double u0, double v0, double u1,
                                  double v1, const areal_sample_options* options,
                                  areal_area_integral* out) {
    try {
        if (texture == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_rect: texture is NULL");
        if (out == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_rect: out is NULL");
        if (!sized(out, "areal_integrate_rect", "out", "areal_area_integral_init"))
            return AREAL_INVALID_ARGUMENT;
        areal::SampleOptions o;
        if (!to_cpp(options, &o, "areal_integrate_rect")) return AREAL_INVALID_ARGUMENT;
        areal::AreaIntegral r;
        areal::Error e;
        const areal::Status s = texture->texture->integrate_rect(u0, v0, u1, v1, o, &r, &e);
        if (s == areal::Status::ok) {
            out->integral = to_c(r.integral);
            out->area = r.area;
        }
        return finish(s, e);
    }
    AREAL_C_BOUNDARY("areal_integrate_rect")
}

areal_status areal_integrate_quad(const areal_texture* texture, const areal_vec2 corners[4],
                                  const areal_quad_options* options, areal_quad_result* out) {
    try {
        if (texture == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quad: texture is NULL");
        if (corners == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quad: corners is NULL");
        if (out == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quad: out is NULL");
        if (!sized(out, "areal_integrate_quad", "out", "areal_quad_result_init"))
            return AREAL_INVALID_ARGUMENT;
        areal::QuadOptions o;
        if (!to_cpp(options, &o, "areal_integrate_quad")) return AREAL_INVALID_ARGUMENT;
        areal::Vec2 c[4];
        to_cpp(corners, c, 4);
        areal::QuadResult r;
        areal::Error e;
        const areal::Status s = texture->texture->integrate_quad(c, o, &r, &e);
        if (s == areal::Status::ok) *out = to_c(r);
        return finish(s, e);
    }
    AREAL_C_BOUNDARY("areal_integrate_quad")
}

areal_status areal_integrate_quad_exact(const areal_texture* texture, const areal_vec2 corners[4],
                                        const areal_sample_options* options,
                                        areal_quad_result* out) {
    try {
        if (texture == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quad_exact: texture is NULL");
        if (corners == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quad_exact: corners is NULL");
        if (out == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quad_exact: out is NULL");
        if (!sized(out, "areal_integrate_quad_exact", "out", "areal_quad_result_init"))
            return AREAL_INVALID_ARGUMENT;
        areal::SampleOptions o;
        if (!to_cpp(options, &o, "areal_integrate_quad_exact")) return AREAL_INVALID_ARGUMENT;
        areal::Vec2 c[4];
        to_cpp(corners, c, 4);
        areal::QuadResult r;
        areal::Error e;
        const areal::Status s = texture->texture->integrate_quad_exact(c, o, &r, &e);
        if (s == areal::Status::ok) *out = to_c(r);
        return finish(s, e);
    }
    AREAL_C_BOUNDARY("areal_integrate_quad_exact")
}

areal_status areal_integrate_polygon(const areal_texture* texture, const areal_vec2* points,
                                     size_t count, const areal_sample_options* options,
                                     areal_area_integral* out) {
    try {
        if (texture == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_polygon: texture is NULL");
        if (points == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_polygon: points is NULL");
        if (out == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_polygon: out is NULL");
        if (!sized(out, "areal_integrate_polygon", "out", "areal_area_integral_init"))
            return AREAL_INVALID_ARGUMENT;
        areal::SampleOptions o;
        if (!to_cpp(options, &o, "areal_integrate_polygon")) return AREAL_INVALID_ARGUMENT;
        std::vector<areal::Vec2> p(count);
        to_cpp(points, p.data(), count);
        areal::AreaIntegral r;
        areal::Error e;
        const areal::Status s = texture->texture->integrate_polygon(p.data(), count, o, &r, &e);
        if (s == areal::Status::ok) {
            out->integral = to_c(r.integral);
            out->area = r.area;
        }
        return finish(s, e);
    }
    AREAL_C_BOUNDARY("areal_integrate_polygon")
}

areal_status areal_integrate_quads(const areal_texture* texture, const areal_vec2* corners,
                                   size_t count, const areal_quad_options* options,
                                   areal_quad_result* results) {
    try {
        if (texture == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quads: texture is NULL");
        if (count == 0) return AREAL_OK;
        if (corners == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quads: corners is NULL");
        if (results == nullptr)
            return fail(AREAL_INVALID_ARGUMENT, "areal_integrate_quads: results is NULL");
        if (!sized(results, "areal_integrate_quads", "results[0]", "areal_quad_result_init"))
            return AREAL_INVALID_ARGUMENT;
        areal::QuadOptions o;
        if (!to_cpp(options, &o, "areal_integrate_quads")) return AREAL_INVALID_ARGUMENT;
        // The caller's stride: results[0].struct_size bytes per result (areal.h).
        const std::size_t stride = results->struct_size;
        auto* bytes = reinterpret_cast<unsigned char*>(results);
        // Bounded batches: no allocation proportional to count; every quad is integrated.
        constexpr std::size_t BATCH = 64;
        areal::Vec2 c[4 * BATCH];
        areal::QuadResult r[BATCH];
        areal::Status first = areal::Status::ok;
        std::string first_message;
        std::size_t failures = 0;
        for (std::size_t start = 0; start < count; start += BATCH) {
            const std::size_t n = count - start < BATCH ? count - start : BATCH;
            to_cpp(corners + 4 * start, c, 4 * n);
            areal::Error e;
            const areal::Status s = texture->texture->integrate_quads(c, n, o, r, &e);
            for (std::size_t i = 0; s != areal::Status::ok && i < n; ++i) {
                if (r[i].status == areal::Status::ok) continue;
                if (failures++ == 0) {
                    // Its own message, under the caller's index (the batch's names its own).
                    areal::QuadResult again;
                    areal::Error ei;
                    first = texture->texture->integrate_quad(c + 4 * i, o, &again, &ei);
                    first_message = "quad " + std::to_string(start + i) + ": " + ei.message;
                }
            }
            for (std::size_t i = 0; i < n; ++i) {
                areal_quad_result one = to_c(r[i]);
                one.struct_size = std::uint32_t(stride);
                std::memcpy(bytes + (start + i) * stride, &one, sizeof one);
            }
        }
        if (failures > 0)
            return fail(to_c(first),
                        ("areal_integrate_quads: " + std::to_string(failures) + " of " +
                         std::to_string(count) + " quads failed; first, " + first_message)
                            .c_str());
        return AREAL_OK;
    }
    AREAL_C_BOUNDARY("areal_integrate_quads")
}

}  // extern "C"
