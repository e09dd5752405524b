// VGEO serialisation: breadth-first leaf numbering, a deduplicated weight palette.
#include "vgeo_write.hpp"

#include <areal/format/vgeo.hpp>
#include <areal/packer/pack.hpp>

#include <cstring>
#include <map>
#include <utility>

namespace areal::packer::vector {
namespace {

/// Mirrors the VectorNode tree into BuildNodes (recursively; depth <= 48).
void mirror(const VectorNode& v, format::BuildNode& b) {
    for (int c = 0; c < 4; ++c) b.mean[c] = v.mean[c];
    if (v.children.empty()) return;
    b.children.resize(4);
    for (std::size_t c = 0; c < 4; ++c) mirror(v.children[c], b.children[c]);
}

}  // namespace

SerialisedTree serialise_tree(const VectorNode& root) {
    SerialisedTree out;
    mirror(root, out.root);

    // Breadth-first over both trees at once.
    std::vector<std::pair<const VectorNode*, format::BuildNode*>> order{{&root, &out.root}};
    std::vector<const VectorNode*> leaves;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const VectorNode& v = *order[i].first;
        format::BuildNode& b = *order[i].second;
        if (!v.children.empty()) {
            for (std::size_t c = 0; c < 4; ++c) order.emplace_back(&v.children[c], &b.children[c]);
        } else if (!v.uniform) {
            if (leaves.size() >= format::PAYLOAD_INDEX_MASK)
                throw PackError("vector art needs more than 2^28 vector leaves");
            b.payload =
                format::make_payload(format::PayloadKind::vector, std::uint32_t(leaves.size()));
            leaves.push_back(&v);
        }
    }
    if (leaves.empty()) return out;

    // Two palettes, each in order of first use: constant weights, then affine ones (whose
    // indices follow the constant ones'); without gradients the second is empty and the
    // bytes are the first 1.1 layout's.
    std::map<Weight, std::uint32_t> palette, affine_palette;
    std::vector<Weight> weights, affine;
    std::uint64_t segments = 0;
    for (const VectorNode* v : leaves) {
        segments += v->segments.size();
        for (const LeafSegment& s : v->segments) {
            if (is_affine(s.w)) {
                if (affine_palette.emplace(s.w, std::uint32_t(affine.size())).second)
                    affine.push_back(s.w);
            } else if (palette.emplace(s.w, std::uint32_t(weights.size())).second) {
                weights.push_back(s.w);
            }
        }
    }
    if (segments > 0xFFFFFFFFull || weights.size() + affine.size() > 0xFFFFFFFFull)
        throw PackError("vector art needs more than 2^32 segments");
    format::VgeoRecord rec{};
    rec.leaf_count = std::uint32_t(leaves.size());
    rec.weight_count = std::uint32_t(weights.size());
    rec.affine_weight_count = std::uint32_t(affine.size());
    rec.segment_count = std::uint32_t(segments);
    rec.coordinate_format = format::VGEO_COORDINATES_F64;
    out.vgeo.assign(format::vgeo_section_size(rec.leaf_count, rec.weight_count, rec.segment_count,
                                              rec.affine_weight_count),
                    0);
    std::uint8_t* p = out.vgeo.data();
    std::memcpy(p, &rec, sizeof rec);
    p += sizeof rec;
    auto put = [&](const Weight& w, std::size_t components) {
        for (std::size_t c = 0; c < components; ++c) {
            // Exact for |w| < 2^53 (every constant weight); affine coefficients beyond it
            // (slopes above 32) round to double's 53 bits.
            const double d = double(w[c]) / WEIGHT_ONE;
            std::memcpy(p, &d, 8);
            p += 8;
        }
    };
    for (const Weight& w : weights) put(w, 4);
    for (const Weight& w : affine) put(w, 12);
    std::uint32_t first = 0;
    for (const VectorNode* v : leaves) {
        const format::VgeoLeaf l{first, std::uint32_t(v->segments.size())};
        std::memcpy(p, &l, sizeof l);
        p += sizeof l;
        first += l.segment_count;
    }
    for (const VectorNode* v : leaves) {
        for (const LeafSegment& s : v->segments) {
            const std::uint32_t index =
                is_affine(s.w) ? rec.weight_count + affine_palette.at(s.w) : palette.at(s.w);
            const format::VgeoSegment fs{s.x0, s.y0, s.x1, s.y1, index, 0};
            std::memcpy(p, &fs, sizeof fs);
            p += sizeof fs;
        }
    }
    out.weights = rec.weight_count + rec.affine_weight_count;
    return out;
}

}  // namespace areal::packer::vector
