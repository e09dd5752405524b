/* libareal C API: exact area integrals of packed textures over pixel footprints.
 *
 * C99. Mirrors areal.hpp: opaque reference-counted texture handles, status codes, no
 * exceptions, no global state except a per-thread last-error message. All colours are
 * linear-light premultiplied RGBA; texture-plane coordinates have u to the right and v
 * downwards, the unit texture on [0,1)^2. A texture handle may be queried from any number
 * of threads at once.
 *
 * Versioned structs: every struct passed by pointer starts with struct_size, which the
 * caller sets to sizeof the struct it was compiled with, through its init function
 * (areal_*_init, or areal_*_options_default for options), as Embree's rtcInit* functions
 * do. The library reads and writes only the fields that size holds, so structs can grow in
 * later versions without breaking a caller's binary: an input struct of an older, smaller
 * size has the fields it lacks read as their defaults. A struct_size below the struct's
 * first published size is AREAL_INVALID_ARGUMENT (an uninitialised struct).
 */
#ifndef AREAL_AREAL_H
#define AREAL_AREAL_H

#include <areal/export.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum areal_status {
    AREAL_OK = 0,
    AREAL_INVALID_ARGUMENT = 1,
    AREAL_IO_ERROR = 2,
    AREAL_FORMAT_ERROR = 3,
    AREAL_UNSUPPORTED = 4,
    AREAL_OUT_OF_MEMORY = 5,
    AREAL_INTERNAL_ERROR = 6
} areal_status;

typedef enum areal_wrap {
    AREAL_WRAP_PERIODIC = 0,
    AREAL_WRAP_CLAMP = 1,
    AREAL_WRAP_MIRROR = 2,
    AREAL_WRAP_BORDER = 3
} areal_wrap;

typedef enum areal_fragment_set {
    AREAL_FRAGMENTS_NONE = 0,
    AREAL_FRAGMENTS_COLUMNS = 1, /* Gx */
    AREAL_FRAGMENTS_ROWS = 2     /* Gz */
} areal_fragment_set;

enum {
    AREAL_QUAD_DEGENERATE = 1u << 0,
    AREAL_QUAD_SELF_INTERSECTING = 1u << 1,
    AREAL_QUAD_LEVEL_CAPPED = 1u << 2,
    AREAL_QUAD_FALLBACK_EXACT = 1u << 3,
    AREAL_QUAD_EXACT_CHEAPER = 1u << 4
};

typedef struct areal_texture areal_texture;

typedef struct areal_rgba {
    double r, g, b, a;
} areal_rgba;

typedef struct areal_vec2 {
    double x, y;
} areal_vec2;

typedef struct areal_texture_info {
    uint32_t struct_size; /* sizeof(this struct): set by its init function */
    int kind;             /* 1 raster, 2 vector */
    int tree_depth;
    uint32_t node_count;
    uint32_t leaf_count;
    uint32_t source_width;
    uint32_t source_height;
    uint32_t source_channels;
    uint32_t source_format;
    uint32_t source_transfer;
    uint32_t source_alpha;
    uint64_t source_bytes;
    uint64_t file_bytes;
    uint32_t packer_version;
    const char* source_name; /* NUL-terminated, owned by the texture */
    const char* generator;   /* NUL-terminated, owned by the texture */
} areal_texture_info;

typedef struct areal_sample_options {
    uint32_t struct_size; /* sizeof(this struct): set by its init function */
    areal_wrap wrap_u;
    areal_wrap wrap_v;
    areal_rgba border;
} areal_sample_options;

typedef struct areal_quad_options {
    uint32_t struct_size; /* sizeof(this struct): set by its init function */
    areal_sample_options sample;
    double delta;           /* eq. (5) bound; 0 = exact */
    int max_level;          /* -1 = automatic */
    uint64_t max_fragments; /* work bound, see areal.hpp */
    int cover_only;         /* != 0: always a cover, see areal.hpp */
    /* Added in 1.1 (a struct_size without it reads as 0, automatic): */
    int fragment_shape; /* 0 automatic, 1 bounding (the article's), 2 balanced */
    /* Added in 1.1, later (a struct_size without it reads as 1): != 0 (the default): a cover
     * over max_fragments falls back to the exact integral within its bound; 0: the finest
     * cover within max_fragments instead (QUAD_LEVEL_CAPPED), see areal.hpp. */
    int exact_fallback;
} areal_quad_options;

typedef struct areal_area_integral {
    uint32_t struct_size; /* sizeof(this struct): set by its init function */
    areal_rgba integral;
    double area;
} areal_area_integral;

typedef struct areal_quad_stats {
    int level;
    int level_eq9;
    areal_fragment_set set;
    uint64_t fragments;
    uint64_t child_fragments;
    uint64_t nodes_visited;
    uint32_t refinements;
    double area_error;
    uint32_t flags;
} areal_quad_stats;

typedef struct areal_quad_result {
    uint32_t struct_size; /* sizeof(this struct): set by its init function */
    areal_rgba color;
    areal_rgba integral;
    double area;
    double cover_area;
    areal_quad_stats stats;
    areal_status status; /* this quad's status (areal_integrate_quads: one per quad) */
} areal_quad_result;

/* The message of the last failed call on this thread ("" if none). Valid until the next
 * failing call on this thread. */
AREAL_API const char* areal_last_error(void);
AREAL_API const char* areal_status_name(areal_status status);

/* Defaults, struct_size included (the nested sample options too). */
AREAL_API void areal_sample_options_default(areal_sample_options* options);
AREAL_API void areal_quad_options_default(areal_quad_options* options);
/* Zero the struct and set its struct_size: call before passing it to be filled. */
AREAL_API void areal_texture_info_init(areal_texture_info* info);
AREAL_API void areal_area_integral_init(areal_area_integral* integral);
AREAL_API void areal_quad_result_init(areal_quad_result* result);

/* Open a packed file (memory-mapped) or a caller's buffer (used in place: it must outlive
 * the handle and be 8-byte aligned). verify_checksums != 0 checks every section's CRC. */
AREAL_API areal_status areal_open_file(const char* path, int verify_checksums, areal_texture** out);
AREAL_API areal_status areal_open_memory(const void* data, size_t size, int verify_checksums,
                                         areal_texture** out);
AREAL_API void areal_retain(areal_texture* texture);
AREAL_API void areal_release(areal_texture* texture); /* NULL is a no-op */

AREAL_API areal_status areal_get_info(const areal_texture* texture, areal_texture_info* out);

AREAL_API areal_status
areal_integrate_rect(const areal_texture* texture, double u0, double v0, double u1, double v1,
                     const areal_sample_options* options, /* NULL: defaults */
                     areal_area_integral* out);

/* corners: 4 points a, b, c, d in order around the quad. */
AREAL_API areal_status areal_integrate_quad(const areal_texture* texture,
                                            const areal_vec2 corners[4],
                                            const areal_quad_options* options, /* NULL: defaults */
                                            areal_quad_result* out);
AREAL_API areal_status areal_integrate_quad_exact(const areal_texture* texture,
                                                  const areal_vec2 corners[4],
                                                  const areal_sample_options* options,
                                                  areal_quad_result* out);
/* Exact integral over a simple polygon of count >= 3 points (either orientation), as
 * Texture::integrate_polygon. */
AREAL_API areal_status areal_integrate_polygon(const areal_texture* texture,
                                               const areal_vec2* points, size_t count,
                                               const areal_sample_options* options, /* NULL ok */
                                               areal_area_integral* out);
/* corners: 4 * count points; results: count structs of results[0].struct_size bytes each
 * (initialise at least the first with areal_quad_result_init). Every quad is integrated,
 * whatever happens to the others: each result's status says how it went (a failed one is
 * zero apart from its status). Returns AREAL_OK when all succeeded, else the first failed
 * quad's status, with its index in areal_last_error(). */
AREAL_API areal_status areal_integrate_quads(const areal_texture* texture,
                                             const areal_vec2* corners, size_t count,
                                             const areal_quad_options* options,
                                             areal_quad_result* results);

#ifdef __cplusplus
}
#endif

#endif /* AREAL_AREAL_H */
