// Validation of the VGEO section (SPEC.md 3.5): every count, index and value is hostile until
// checked; sizes are computed in 64 bits from 32-bit counts, so nothing overflows.
#include <areal/format/vgeo.hpp>
#include <areal/format/vgeo_reader.hpp>
#include "reader_fail.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace areal::format {
namespace {

using detail::fail;  // reader_fail.hpp

}  // namespace

bool check_vgeo_section(const std::uint8_t* data, std::uint64_t offset, std::uint64_t size,
                        VgeoView* out, std::string* error) {
    const unsigned long long at = offset;
    if (size < sizeof(VgeoRecord))
        return fail(error,
                    "VGEO section (offset %llu): size %llu is smaller than the %zu-byte record", at,
                    (unsigned long long)size, sizeof(VgeoRecord));
    VgeoRecord rec;
    std::memcpy(&rec, data, sizeof rec);
    for (std::size_t k = 0; k < sizeof rec.reserved; ++k)
        if (rec.reserved[k] != 0)
            return fail(error,
                        "VGEO section (offset %llu): reserved byte at offset %llu is not zero", at,
                        at + offsetof(VgeoRecord, reserved) + k);
    if (rec.coordinate_format != VGEO_COORDINATES_F64)
        return fail(error,
                    "VGEO section (offset %llu): coordinate_format %" PRIu32 " (must be %" PRIu32
                    ")",
                    at, rec.coordinate_format, VGEO_COORDINATES_F64);
    const std::uint64_t expected = vgeo_section_size(rec.leaf_count, rec.weight_count,
                                                     rec.segment_count, rec.affine_weight_count);
    if (size != expected)
        return fail(error,
                    "VGEO section (offset %llu): size %llu, but %" PRIu32 " leaves, %" PRIu32
                    " weights, %" PRIu32 " affine weights and %" PRIu32 " segments need %llu",
                    at, (unsigned long long)size, rec.leaf_count, rec.weight_count,
                    rec.affine_weight_count, rec.segment_count, (unsigned long long)expected);
    const std::uint64_t weights_at = sizeof(VgeoRecord);
    const std::uint64_t affine_at = weights_at + 32ull * rec.weight_count;
    const std::uint64_t leaves_at = affine_at + 96ull * rec.affine_weight_count;
    const std::uint64_t segments_at = leaves_at + sizeof(VgeoLeaf) * std::uint64_t(rec.leaf_count);
    const auto* weights = reinterpret_cast<const double*>(data + weights_at);
    for (std::uint64_t k = 0; k < 4ull * rec.weight_count; ++k)
        if (!std::isfinite(weights[k]) || std::fabs(weights[k]) > VGEO_MAX_WEIGHT)
            return fail(error,
                        "VGEO section (offset %llu): weight %llu component %d at byte %llu is %g "
                        "(must be finite, at most %g in magnitude)",
                        at, (unsigned long long)(k / 4), int(k % 4), at + weights_at + 8 * k,
                        weights[k], VGEO_MAX_WEIGHT);
    const auto* affine = reinterpret_cast<const double*>(data + affine_at);
    for (std::uint64_t k = 0; k < 12ull * rec.affine_weight_count; ++k)
        if (!std::isfinite(affine[k]) || std::fabs(affine[k]) > VGEO_MAX_WEIGHT)
            return fail(error,
                        "VGEO section (offset %llu): affine weight %llu coefficient %d at byte "
                        "%llu is %g (must be finite, at most %g in magnitude)",
                        at, (unsigned long long)(k / 12), int(k % 12), at + affine_at + 8 * k,
                        affine[k], VGEO_MAX_WEIGHT);
    // Both counts are u32: their sum fits 64 bits, and every index below it names a weight.
    const std::uint64_t all_weights = std::uint64_t(rec.weight_count) + rec.affine_weight_count;
    const auto* leaves = reinterpret_cast<const VgeoLeaf*>(data + leaves_at);
    for (std::uint32_t i = 0; i < rec.leaf_count; ++i) {
        const VgeoLeaf& l = leaves[i];
        if (l.first_segment > rec.segment_count ||
            l.segment_count > rec.segment_count - l.first_segment)
            return fail(error,
                        "VGEO section (offset %llu): leaf %" PRIu32
                        " (byte %llu): segments %" PRIu32 " + %" PRIu32 " exceed the %" PRIu32
                        " stored",
                        at, i, at + leaves_at + 8ull * i, l.first_segment, l.segment_count,
                        rec.segment_count);
    }
    const auto* segments = reinterpret_cast<const VgeoSegment*>(data + segments_at);
    for (std::uint32_t i = 0; i < rec.segment_count; ++i) {
        const VgeoSegment& s = segments[i];
        const unsigned long long seg_at = at + segments_at + 40ull * i;
        const double c[4] = {s.x0, s.y0, s.x1, s.y1};
        for (int k = 0; k < 4; ++k)
            if (!(c[k] >= 0.0 && c[k] <= 1.0))  // also rejects NaN
                return fail(error,
                            "VGEO section (offset %llu): segment %" PRIu32
                            " (byte %llu): coordinate %d is %g, not in [0, 1] (the leaf)",
                            at, i, seg_at, k, c[k]);
        if (!(s.x0 < s.x1))
            return fail(error,
                        "VGEO section (offset %llu): segment %" PRIu32
                        " (byte %llu): x0 %g is not left of x1 %g",
                        at, i, seg_at, s.x0, s.x1);
        if (s.reserved != 0)
            return fail(error,
                        "VGEO section (offset %llu): segment %" PRIu32
                        " (byte %llu): reserved word is not zero",
                        at, i, seg_at);
        if (s.weight >= all_weights)
            return fail(error,
                        "VGEO section (offset %llu): segment %" PRIu32
                        " (byte %llu): weight %" PRIu32
                        " is not below weight_count + affine_weight_count %llu",
                        at, i, seg_at, s.weight, (unsigned long long)all_weights);
    }
    if (out) {
        out->record = reinterpret_cast<const VgeoRecord*>(data);
        out->weights = weights;
        out->affine_weights = affine;
        out->weight_count = rec.weight_count;
        out->leaves = leaves;
        out->segments = segments;
        out->leaf_count = rec.leaf_count;
    }
    return true;
}

bool check_vector_payloads(const std::uint8_t* vgeo_data, std::uint64_t vgeo_offset,
                           std::uint64_t vgeo_size, bool present, TextureView* view,
                           std::string* error) {
    VgeoView geo;
    if (present && !check_vgeo_section(vgeo_data, vgeo_offset, vgeo_size, &geo, error))
        return false;
    bool any = false;
    for (std::uint32_t i = 0; i < view->node_count; ++i) {
        const Node& node = view->nodes[i];
        if (payload_kind(node.payload) != PayloadKind::vector) continue;
        any = true;
        if (!present)
            return fail(error,
                        "TREE section: node %" PRIu32
                        " carries a vector payload but the file has no VGEO section",
                        i);
        if (view->info->kind != std::uint32_t(TextureKind::vector))
            return fail(error,
                        "TREE section: node %" PRIu32
                        " carries a vector payload in a file of "
                        "kind %" PRIu32 " (vector payloads need kind 2)",
                        i, view->info->kind);
        if (payload_index(node.payload) >= geo.leaf_count)
            return fail(error,
                        "TREE section: node %" PRIu32 ": vector payload index %" PRIu32
                        " is not below the VGEO section's leaf_count %" PRIu32,
                        i, payload_index(node.payload), geo.leaf_count);
    }
    if (present && !any)
        return fail(error,
                    "VGEO section (offset %llu): present, but no tree node carries a vector "
                    "payload (VGEO exactly when one does)",
                    (unsigned long long)vgeo_offset);
    view->vector_geometry = geo;
    return true;
}

}  // namespace areal::format
