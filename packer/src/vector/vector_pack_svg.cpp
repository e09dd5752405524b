// The SVG entry points of the vector packer: parse (flattening tolerance from the finest
// level), pack, write atomically.
#include "vector_pack_internal.hpp"

#include <areal/packer/pack.hpp>
#include <areal/packer/svg.hpp>
#include <areal/packer/vector_pack.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

namespace areal::packer {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<vector::PackedVector> pack_svg(const std::string& svg_path,
                                               const VectorPackOptions& options,
                                               VectorPackSummary* summary) {
    const int level = vector_max_level(options);
    svg::ParseOptions parse;
    parse.flatten_tolerance = vector_flatten_tolerance(level);
    parse.strict = options.strict;
    if (options.max_points > 0) parse.max_points = options.max_points;
    const auto t0 = std::chrono::steady_clock::now();
    const VectorScene scene = svg::parse_file(svg_path, parse);
    const double parse_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.strict && !scene.warnings.empty())
        throw PackError(svg_path + ":" + std::to_string(scene.warnings.front().line) + ": " +
                        scene.warnings.front().message + " (--strict)");
    auto packed = vector::build_vector_texture(scene, fs::path(svg_path).filename().string(),
                                               options, *summary);
    summary->parse_seconds = parse_seconds;
    summary->warnings.insert(summary->warnings.begin(), scene.warnings.begin(),
                             scene.warnings.end());
    return packed;
}

}  // namespace

std::vector<std::uint8_t> pack_vector_to_memory(const std::string& svg_path,
                                                const VectorPackOptions& options,
                                                VectorPackSummary* summary) {
    VectorPackSummary local;
    return pack_svg(svg_path, options, summary ? summary : &local)->builder->bytes();
}

VectorPackSummary pack_vector_file(const std::string& svg_path, const std::string& output,
                                   const VectorPackOptions& options) {
    if (output.empty()) throw PackError("no output path given");
    std::error_code ec;
    const fs::path out(output);
    const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        throw PackError("cannot write '" + output + "': directory '" + parent.string() +
                        "' does not exist");
    if (fs::is_directory(out, ec))
        throw PackError("cannot write '" + output + "': it is a directory");
    if (fs::exists(out, ec) && fs::equivalent(out, fs::path(svg_path), ec))
        throw PackError("output '" + output + "' is the input file");
    VectorPackSummary summary;
    const auto packed = pack_svg(svg_path, options, &summary);
    std::string error;
    if (!packed->builder->write_atomic(output, &error, options.sync))
        throw PackError("cannot write '" + output + "': " + error);
    return summary;
}

}  // namespace areal::packer
