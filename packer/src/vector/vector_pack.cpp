// pack_vector_scene: compose -> tree -> VGEO -> builder.
#include <areal/packer/vector_pack.hpp>

#include "compose.hpp"
#include "vector_pack_internal.hpp"
#include "vector_tree.hpp"
#include "vgeo_write.hpp"

#include <areal/format/builder.hpp>
#include <areal/format/meta.hpp>
#include <areal/packer/pack.hpp>

#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace areal::packer {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int vector_max_level(const VectorPackOptions& o) {
    if (o.max_level >= 0) {
        if (o.max_level < 1 || o.max_level > 24)
            throw PackError("--max-level " + std::to_string(o.max_level) + " is not 1..24");
        return o.max_level;
    }
    if (o.finest_footprint != 0) {
        if (!(o.finest_footprint > 0) || !(o.finest_footprint <= 1))
            throw PackError("--finest-footprint must be in (0, 1] (unit-texture units)");
        const int level = int(std::ceil(std::log2(1.0 / o.finest_footprint) - 1e-12));
        return std::min(std::max(level, 1), 24);
    }
    return VECTOR_DEFAULT_MAX_LEVEL;
}

double vector_flatten_tolerance(int max_level) { return std::ldexp(1.0, -max_level) / 64.0; }

namespace vector {

std::unique_ptr<PackedVector> build_vector_texture(const VectorScene& scene,
                                                   const std::string& source_name,
                                                   const VectorPackOptions& options,
                                                   VectorPackSummary& sum) {
    sum.source_name = source_name;
    sum.max_level = vector_max_level(options);
    sum.flatten_tolerance = vector_flatten_tolerance(sum.max_level);
    sum.pixel_width = scene.pixel_width;
    sum.pixel_height = scene.pixel_height;
    sum.extent[0] = scene.extent_width;
    sum.extent[1] = scene.extent_height;
    sum.shapes = scene.shapes.size();
    if (options.leaf_budget < 1) throw PackError("leaf budget must be at least 1 segment");

    vector::Composition comp;
    vector::VectorNode root;
    auto work = [&] {
        auto t0 = std::chrono::steady_clock::now();
        comp = vector::compose(scene);
        sum.compose_seconds = seconds_since(t0);
        t0 = std::chrono::steady_clock::now();
        root = vector::build_vector_tree(comp.edges, {sum.max_level, options.leaf_budget});
        sum.tree_seconds = seconds_since(t0);
    };
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute(work);
    } else {
        work();
    }
    sum.warnings.insert(sum.warnings.end(), comp.warnings.begin(), comp.warnings.end());
    sum.input_segments = comp.input_segments;
    sum.arrangement_faces = comp.arrangement_faces;
    sum.region_edges = comp.edges.size();
    const vector::TreeStats st = vector::tree_stats(root);
    sum.vector_leaves = std::uint32_t(st.vector_leaves);
    sum.uniform_leaves = std::uint32_t(st.uniform_leaves);
    sum.segments = st.segments;
    sum.max_leaf_segments = st.max_leaf_segments;
    for (int c = 0; c < 4; ++c) sum.mean[c] = root.mean[c];

    auto packed = std::make_unique<PackedVector>();
    packed->tree = vector::serialise_tree(root);
    const vector::SerialisedTree& ser = packed->tree;
    sum.weights = ser.weights;
    format::BuildInfo info;
    format::InfoRecord& ir = info.record;
    ir.kind = std::uint32_t(format::TextureKind::vector);
    ir.tree_depth = st.depth;
    ir.source_width = scene.pixel_width;
    ir.source_height = scene.pixel_height;
    ir.source_channels = 4;
    ir.source_format = std::uint32_t(format::SourceFormat::vector);
    ir.source_transfer = std::uint32_t(format::SourceTransfer::srgb);
    ir.source_alpha = std::uint32_t(format::SourceAlpha::straight);
    ir.source_bytes = 0;
    ir.source_extent[0] = scene.extent_width;
    ir.source_extent[1] = scene.extent_height;
    ir.packer_version = version_code();
    info.source_name = source_name;
    info.generator = std::string("areal-pack ") + version_string();
    packed->builder = std::make_unique<format::TextureBuilder>(info, ser.root);
    format::TextureBuilder& builder = *packed->builder;
    if (!ser.vgeo.empty()) builder.add_section(format::TAG_VGEO, ser.vgeo.data(), ser.vgeo.size());
    if (!options.metadata.empty()) {
        try {
            packed->meta = format::encode_meta(options.metadata);
        } catch (const std::exception& e) {
            throw PackError(std::string("metadata: ") + e.what());
        }
        builder.add_section(format::TAG_META, packed->meta.data(), packed->meta.size());
    }
    sum.tree_depth = builder.tree_depth();
    sum.node_count = builder.node_count();
    sum.leaf_count = builder.leaf_count();
    sum.packed_bytes = builder.file_size();
    if (sum.packed_bytes > options.max_output_bytes)
        throw PackError("'" + source_name + "': the packed file would be " +
                        std::to_string(sum.packed_bytes) + " bytes, more than the limit of " +
                        std::to_string(options.max_output_bytes));
    return packed;
}

}  // namespace vector

std::vector<std::uint8_t> pack_vector_scene(const VectorScene& scene,
                                            const std::string& source_name,
                                            const VectorPackOptions& options,
                                            VectorPackSummary* summary) {
    VectorPackSummary local;
    return vector::build_vector_texture(scene, source_name, options, summary ? *summary : local)
        ->builder->bytes();
}

std::string format_vector_summary(const VectorPackSummary& s, const std::string& output) {
    std::ostringstream o;
    o << "packed " << s.source_name << " (vector, " << s.pixel_width << "x" << s.pixel_height
      << ", " << s.shapes << " shape" << (s.shapes == 1 ? "" : "s") << ") -> " << output
      << ": depth " << s.tree_depth << " (max level " << s.max_level << "), " << s.node_count
      << " nodes, " << s.vector_leaves << " vector leaves, " << s.segments << " segments, "
      << s.packed_bytes << " bytes";
    return o.str();
}

}  // namespace areal::packer
