// The path data grammar of SVG (the `d` attribute; SVG 1.1 8.3 and its BNF, 8.3.9).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "path.hpp"

namespace areal::packer::svg {

struct PathDataResult {
    Path path;
    /// Empty when the whole attribute parsed. Otherwise what went wrong; `path` then holds
    /// everything before the erroneous segment (SVG 1.1 F.2: render up to the error).
    std::string error;
    std::size_t error_offset = 0;  ///< byte offset into the attribute
};

/// Parses path data; stops with an error once more than `max_segments` segments were read
/// (the point budget: every segment flattens to at least one point).
PathDataResult parse_path_data(std::string_view d, std::size_t max_segments);

}  // namespace areal::packer::svg
