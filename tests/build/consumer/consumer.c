/* A C99 embedder of libareal: the C API through the installed package.
 * Usage: areal_consumer_c WORK_DIR (a writable directory with no "missing.areal" in it). */
#include <areal/areal.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tiny_texture.h"

static int failures = 0;

#define CHECK(cond)                                                                             \
    do {                                                                                        \
        if (!(cond)) {                                                                          \
            fprintf(stderr, "%s:%d: CHECK failed: %s (last error: '%s')\n", __FILE__, __LINE__, \
                    #cond, areal_last_error());                                                 \
            ++failures;                                                                         \
        }                                                                                       \
    } while (0)

/* The tiny texture is uniform with dyadic colours and the rectangles below have dyadic
 * corners, so every product and sum the runtime forms is exact in double; 1e-12 only leaves
 * room for a different but still correct order of summation. A wrong tile count or a wrong
 * wrap is off by at least 0.125 * 0.25. */
#define TOL 1e-12

int main(int argc, char** argv) {
    char path[4096];
    areal_texture* texture = NULL;
    areal_texture_info info;
    areal_texture_info_init(&info);
    areal_area_integral rect;
    areal_area_integral_init(&rect);
    areal_quad_result quad;
    areal_quad_result_init(&quad);
    areal_vec2 corners[4] = {{0.25, 0.25}, {1.75, 0.5}, {2.25, 1.75}, {0.5, 1.25}};
    uint64_t storage[(TINY_FILE_BYTES + 7) / 8]; /* 8-byte aligned, as open_memory requires */
    uint8_t* bytes = (uint8_t*)storage;
    areal_status s;

    if (argc != 2) {
        fprintf(stderr, "usage: %s WORK_DIR\n", argv[0]);
        return 2;
    }

    /* Status names are stable strings. */
    CHECK(strcmp(areal_status_name(AREAL_OK), "ok") == 0);
    CHECK(strcmp(areal_status_name(AREAL_IO_ERROR), "io_error") == 0);

    /* A missing file: io_error, a message naming it, no handle. */
    snprintf(path, sizeof path, "%s/missing.areal", argv[1]);
    texture = NULL;
    s = areal_open_file(path, 1, &texture);
    CHECK(s == AREAL_IO_ERROR);
    CHECK(texture == NULL);
    CHECK(strlen(areal_last_error()) > 0);
    CHECK(strstr(areal_last_error(), "missing.areal") != NULL);

    /* A valid texture in memory. */
    tiny_texture_write(bytes);
    s = areal_open_memory(bytes, TINY_FILE_BYTES, 1, &texture);
    CHECK(s == AREAL_OK);
    CHECK(texture != NULL);
    if (s == AREAL_OK && texture != NULL) {
        CHECK(areal_get_info(texture, &info) == AREAL_OK);
        CHECK(info.kind == 1);
        CHECK(info.source_width == 2 && info.source_height == 2);
        CHECK(info.node_count == 1 && info.leaf_count == 1);
        CHECK(info.file_bytes == TINY_FILE_BYTES);
        CHECK(strcmp(info.source_name, TINY_NAME) == 0);
        CHECK(strcmp(info.generator, TINY_GENERATOR) == 0);

        /* A rectangle over 2.5 x 1.5 tiles (periodic wrap): integral = mean * area. */
        CHECK(areal_integrate_rect(texture, 0.25, 0.25, 2.75, 1.75, NULL, &rect) == AREAL_OK);
        CHECK(fabs(rect.area - 3.75) <= TOL);
        CHECK(fabs(rect.integral.r - 0.25 * 3.75) <= TOL);
        CHECK(fabs(rect.integral.g - 0.5 * 3.75) <= TOL);
        CHECK(fabs(rect.integral.b - 0.125 * 3.75) <= TOL);
        CHECK(fabs(rect.integral.a - 1.0 * 3.75) <= TOL);

        /* A quad over a uniform texture: the mean colour is the texture's colour, whatever the
         * cover, and its area is the shoelace area of the corners (1.6875, dyadic). */
        CHECK(areal_integrate_quad(texture, corners, NULL, &quad) == AREAL_OK);
        CHECK(fabs(quad.area - 1.6875) <= TOL);
        CHECK(fabs(quad.color.r - 0.25) <= TOL && fabs(quad.color.g - 0.5) <= TOL);
        CHECK(fabs(quad.color.b - 0.125) <= TOL && fabs(quad.color.a - 1.0) <= TOL);

        /* Bad input: an error status and a message, never a crash. */
        CHECK(areal_integrate_rect(texture, NAN, 0, 1, 1, NULL, &rect) == AREAL_INVALID_ARGUMENT);
        CHECK(strlen(areal_last_error()) > 0);
        CHECK(areal_integrate_rect(texture, 1, 0, 0, 1, NULL, &rect) == AREAL_INVALID_ARGUMENT);

        areal_retain(texture);
        areal_release(texture); /* still held once */
        CHECK(areal_get_info(texture, &info) == AREAL_OK);
        areal_release(texture);
    }
    areal_release(NULL); /* a no-op */
    CHECK(areal_get_info(NULL, &info) == AREAL_INVALID_ARGUMENT);

    /* One flipped bit in the TREE section: the CRC catches it (format_error, with a message). */
    bytes[TINY_TREE_OFFSET + 16] ^= 0x01;
    texture = NULL;
    s = areal_open_memory(bytes, TINY_FILE_BYTES, 1, &texture);
    CHECK(s == AREAL_FORMAT_ERROR);
    CHECK(texture == NULL);
    CHECK(strlen(areal_last_error()) > 0);

    if (failures != 0) {
        fprintf(stderr, "areal_consumer_c: %d check(s) failed\n", failures);
        return 1;
    }
    printf("areal_consumer_c: all checks passed\n");
    return 0;
}
