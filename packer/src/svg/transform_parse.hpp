// The transform attribute: a list of matrix(), translate(), scale(), rotate() (with an
// optional centre), skewX() and skewY(), separated by whitespace and/or commas, applied
// left to right as nested coordinate systems (the leftmost is outermost).
#pragma once

#include <string_view>

#include "geometry.hpp"

namespace areal::packer::svg {

/// False on a syntax error (the caller warns and ignores the attribute).
bool parse_transform(std::string_view text, Affine& out);

}  // namespace areal::packer::svg
