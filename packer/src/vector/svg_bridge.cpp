// The bridge from pack_file / pack_to_memory (pack.hpp) to the vector packer: .svg inputs.
#include <areal/packer/vector_pack.hpp>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace areal::packer {

namespace fs = std::filesystem;

bool is_svg_input(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    return ext.size() == 4 && ext[0] == '.' && (ext[1] | 0x20) == 's' && (ext[2] | 0x20) == 'v' &&
           (ext[3] | 0x20) == 'g';
}

VectorPackOptions vector_options(const PackOptions& o) {
    VectorPackOptions v;
    v.max_level = o.max_level;
    v.finest_footprint = o.finest_footprint;
    v.strict = o.strict;
    v.max_points = o.svg_max_points;
    v.threads = o.threads;
    v.sync = o.sync;
    v.max_output_bytes = o.max_output_bytes;
    v.metadata = o.metadata;
    return v;
}

namespace {

PackSummary to_pack_summary(const VectorPackSummary& v, const std::string& input) {
    for (const SceneWarning& w : v.warnings)
        std::fprintf(stderr, "%s:%u: warning: %s\n", input.c_str(), unsigned(w.line),
                     w.message.c_str());
    PackSummary s;
    s.source_name = v.source_name;
    s.width = v.pixel_width;
    s.height = v.pixel_height;
    s.source_channels = 4;
    s.stored_channels = 4;
    s.source_format = 6;
    s.source_transfer = 1;
    s.source_alpha = 1;
    s.tree_depth = v.tree_depth;
    s.node_count = v.node_count;
    s.leaf_count = v.leaf_count;
    s.uniform = v.node_count == 1 && v.vector_leaves == 0;
    for (int c = 0; c < 4; ++c) s.mean[c] = v.mean[c];
    std::error_code ec;
    const auto size = fs::file_size(input, ec);
    s.source_bytes = ec ? 0 : std::uint64_t(size);
    s.packed_bytes = v.packed_bytes;
    return s;
}

}  // namespace

PackSummary pack_svg_file(const std::string& input, const std::string& output,
                          const PackOptions& options) {
    return to_pack_summary(pack_vector_file(input, output, vector_options(options)), input);
}

std::vector<std::uint8_t> pack_svg_to_memory(const std::string& input, const PackOptions& options,
                                             PackSummary* summary) {
    VectorPackSummary v;
    std::vector<std::uint8_t> bytes = pack_vector_to_memory(input, vector_options(options), &v);
    const PackSummary s = to_pack_summary(v, input);
    if (summary) *summary = s;
    return bytes;
}

}  // namespace areal::packer
