/* A hand-built packed texture for the consumer test, written from formats/SPEC.md alone
 * (the format writer is not installed, and a consumer would not have it): a 2x2 raster
 * source whose every texel has the same colour, so the file is one uniform root leaf and no
 * RSAT section (SPEC.md 3.2). Bytes are stored one by one, little-endian, whatever the host.
 *
 * Layout: header (64) | section table, 2 entries (64) | INFO at 128 (149 bytes, zero padding
 * to 320) | TREE at 320 (16 + 24 = 40 bytes) | end at 360. */
#ifndef AREAL_CONSUMER_TINY_TEXTURE_H
#define AREAL_CONSUMER_TINY_TEXTURE_H

#include <stdint.h>
#include <string.h>

#define TINY_FILE_BYTES 360u
#define TINY_INFO_OFFSET 128u
#define TINY_TREE_OFFSET 320u
#define TINY_NAME "consumer"
#define TINY_GENERATOR "consumer-test"

/* The root's colour: dyadic values, exact in float and double, so integrals of rectangles with
 * dyadic corners are exact. */
static const float TINY_MEAN[4] = {0.25f, 0.5f, 0.125f, 1.0f};

static void tiny_put(uint8_t* p, uint64_t v, int bytes) {
    int i;
    for (i = 0; i < bytes; ++i) p[i] = (uint8_t)(v >> (8 * i));
}

static void tiny_put_f32(uint8_t* p, float f) {
    uint32_t bits;
    memcpy(&bits, &f, 4);
    tiny_put(p, bits, 4);
}

static void tiny_put_f64(uint8_t* p, double d) {
    uint64_t bits;
    memcpy(&bits, &d, 8);
    tiny_put(p, bits, 8);
}

/* CRC-32, ISO-HDLC (zlib/PNG): reflected polynomial 0xEDB88320, init and xorout ~0. */
static uint32_t tiny_crc32(const uint8_t* p, size_t n, uint32_t crc) {
    size_t i;
    int k;
    crc = ~crc;
    for (i = 0; i < n; ++i) {
        crc ^= p[i];
        for (k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

/* Writes the texture into buf (at least TINY_FILE_BYTES bytes). */
static void tiny_texture_write(uint8_t* buf) {
    const uint32_t name_len = (uint32_t)strlen(TINY_NAME);
    const uint32_t gen_len = (uint32_t)strlen(TINY_GENERATOR);
    const uint32_t info_size = 128u + name_len + gen_len;
    const uint32_t tree_size = 16u + 24u;
    static const uint8_t MAGIC[8] = {0x89, 'A', 'R', 'L', '\r', '\n', 0x1A, '\n'};
    uint8_t* info = buf + TINY_INFO_OFFSET;
    uint8_t* tree = buf + TINY_TREE_OFFSET;
    uint8_t* entry;
    int c;

    memset(buf, 0, TINY_FILE_BYTES);

    /* INFO (SPEC.md 3.1) */
    tiny_put(info + 0, 1, 4);          /* kind: raster */
    tiny_put(info + 4, 1, 4);          /* tree_depth: ceil(log2(2)) */
    tiny_put(info + 8, 1, 4);          /* node_count */
    tiny_put(info + 12, 1, 4);         /* leaf_count */
    tiny_put(info + 16, 2, 4);         /* source_width */
    tiny_put(info + 20, 2, 4);         /* source_height */
    tiny_put(info + 24, 3, 4);         /* source_channels: RGB */
    tiny_put(info + 28, 1, 4);         /* source_format: u8 */
    tiny_put(info + 32, 1, 4);         /* source_transfer: sRGB */
    tiny_put(info + 36, 0, 4);         /* source_alpha: none */
    tiny_put(info + 40, 2 * 2 * 3, 8); /* source_bytes */
    tiny_put_f64(info + 48, 2.0);
    tiny_put_f64(info + 56, 2.0);
    tiny_put(info + 64, 0x000100, 4); /* packer_version 0.1.0 */
    tiny_put(info + 68, name_len, 4);
    tiny_put(info + 72, gen_len, 4);
    memcpy(info + 128, TINY_NAME, name_len);
    memcpy(info + 128 + name_len, TINY_GENERATOR, gen_len);

    /* TREE (SPEC.md 3.2): one uniform leaf */
    tiny_put(tree + 0, 1, 4);
    for (c = 0; c < 4; ++c) tiny_put_f32(tree + 16 + 4 * c, TINY_MEAN[c]);
    tiny_put(tree + 16 + 16, 0, 4); /* first_child: leaf */
    tiny_put(tree + 16 + 20, 0, 4); /* payload: none */

    /* Section table (SPEC.md 2.2) */
    entry = buf + 64;
    memcpy(entry + 0, "INFO", 4);
    tiny_put(entry + 8, TINY_INFO_OFFSET, 8);
    tiny_put(entry + 16, info_size, 8);
    tiny_put(entry + 24, tiny_crc32(info, info_size, 0), 4);
    entry = buf + 96;
    memcpy(entry + 0, "TREE", 4);
    tiny_put(entry + 8, TINY_TREE_OFFSET, 8);
    tiny_put(entry + 16, tree_size, 8);
    tiny_put(entry + 24, tiny_crc32(tree, tree_size, 0), 4);

    /* Header (SPEC.md 2.1); its CRC covers the header with the CRC field zero, then the table */
    memcpy(buf, MAGIC, 8);
    tiny_put(buf + 8, 1, 2);  /* version_major */
    tiny_put(buf + 10, 0, 2); /* version_minor */
    tiny_put(buf + 12, 64, 4);
    tiny_put(buf + 16, TINY_FILE_BYTES, 8);
    tiny_put(buf + 24, 0, 4); /* flags */
    tiny_put(buf + 28, 2, 4); /* section_count */
    tiny_put(buf + 32, 64, 8);
    tiny_put(buf + 40, 32, 4);
    tiny_put(buf + 44, tiny_crc32(buf, 64 + 2 * 32, 0), 4);
}

#endif
