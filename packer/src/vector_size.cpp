// Vector file size against RGBA8 rasters (vector_size.hpp).
#include "vector_size.hpp"

#include <areal/packer/metadata.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/vector_pack.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace areal::packer {
namespace {

/// The value of `key=` in a ';'-joined list, or false.
bool option_value(const std::string& options, const std::string& key, std::string* value) {
    std::size_t at = 0;
    while (at <= options.size()) {
        const std::size_t end = std::min(options.find(';', at), options.size());
        const std::string item = options.substr(at, end - at);
        if (item.size() > key.size() && item.compare(0, key.size(), key) == 0 &&
            item[key.size()] == '=') {
            *value = item.substr(key.size() + 1);
            return true;
        }
        at = end + 1;
    }
    return false;
}

std::string texels(int level) {
    const auto side = std::uint64_t(1) << level;
    return std::to_string(side) + "x" + std::to_string(side);
}

}  // namespace

int vector_build_level_from_options(const std::string& options) {
    std::string level_text, footprint_text;
    if (!option_value(options, "max-level", &level_text) ||
        !option_value(options, "finest-footprint", &footprint_text))
        return -1;
    char* end = nullptr;
    const long level = std::strtol(level_text.c_str(), &end, 10);
    if (level_text.empty() || *end != '\0' || level < -1 || level > 1000) return -1;
    const double footprint = std::strtod(footprint_text.c_str(), &end);
    if (footprint_text.empty() || *end != '\0') return -1;
    VectorPackOptions o;
    o.max_level = int(level);
    o.finest_footprint = footprint;
    try {
        return vector_max_level(o);
    } catch (const PackError&) {
        return -1;
    }
}

int vector_build_level(const std::string& path) {
    for (const auto& [key, value] : read_metadata(path))
        if (key == META_OPTIONS) return vector_build_level_from_options(value);
    return -1;
}

double rgba8_raster_bytes(int level) { return 4.0 * std::ldexp(1.0, 2 * level); }

std::string describe_vector_size(std::uint64_t file_bytes, std::uint32_t tree_depth,
                                 int build_level) {
    std::ostringstream o;
    char ratio[32];
    const int depth = int(tree_depth);
    std::snprintf(ratio, sizeof ratio, "%.3g", double(file_bytes) / rgba8_raster_bytes(depth));
    o << "packed size:  " << file_bytes << " bytes = " << ratio << "x an RGBA8 raster of "
      << texels(depth) << " texels (one per square of the finest node level, " << depth << ")\n";
    if (build_level < 0) {
        o << "              (the finest level the file was built for is not recorded: no "
             "areal.options in META)\n";
        return o.str();
    }
    std::snprintf(ratio, sizeof ratio, "%.3g",
                  double(file_bytes) / rgba8_raster_bytes(build_level));
    o << "              = " << ratio << "x an RGBA8 raster of " << texels(build_level)
      << " texels (level " << build_level
      << ", the finest the file was built for: its geometry is exact to that resolution)\n";
    return o.str();
}

}  // namespace areal::packer
