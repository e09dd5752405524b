// `areal-pack info`: what a packed texture holds, read through the validating format reader.
#pragma once

#include <string>

namespace areal::packer {

/// Reads and validates the packed texture at `path` (all of SPEC.md 5, CRCs included) and
/// returns a multi-line, human-readable report: header, version, sections with offsets,
/// sizes and CRCs, depth, node and leaf counts, source information and the packed size
/// relative to the source's uncompressed size. Throws PackError (one line) if the file
/// cannot be read or is not a valid packed texture.
std::string describe_file(const std::string& path);

}  // namespace areal::packer
