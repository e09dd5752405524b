// What a packed file records about how it was made (the META section, formats/SPEC.md 3.4),
// and the build key `areal-pack pack --update` compares.
//
// The build key is a SHA-256 over the packer version, the options that change output bytes
// and the content of every input (for an image, the image file; an SVG's external
// references once it has any). It has no timestamps and no paths, so the same inputs give
// the same key on any machine, in any directory: the property a content-addressed build
// cache relies on too.
#pragma once

#include <areal/packer/pack.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace areal::packer {

using Metadata = std::vector<std::pair<std::string, std::string>>;

/// Keys areal-pack writes.
inline constexpr const char* META_BUILD_KEY = "areal.build-key";
inline constexpr const char* META_INPUT_SHA256 = "areal.input-sha256";
inline constexpr const char* META_OPTIONS = "areal.options";
inline constexpr const char* META_PACKER = "areal.packer";

/// The options that change output bytes, as "name=value" pairs joined by ';' in a fixed
/// order. Threads, sync and size limits are left out: they never change the bytes written
/// (only whether a pack succeeds). A new output-changing PackOptions field must be added here.
std::string canonical_options(const PackOptions& options);

/// Lowercase hex SHA-256 of a file's bytes. Throws PackError naming the file.
std::string sha256_file(const std::string& path);
/// Lowercase hex SHA-256 of a string.
std::string sha256_text(const std::string& text);

/// The build key for packing `input_hashes` (SHA-256 of each dependency, primary input first)
/// with `options`, by this packer version.
std::string build_key(const std::vector<std::string>& input_hashes, const PackOptions& options);

/// The metadata areal-pack stores for a pack whose dependencies (primary input first) have
/// these SHA-256 hashes.
Metadata pack_metadata(const std::vector<std::string>& input_hashes, const PackOptions& options);

/// The META section bytes for options.metadata (empty: write no section). Throws PackError
/// when an entry breaks SPEC.md 3.4. The one call the packers make.
std::vector<std::uint8_t> encode_metadata(const PackOptions& options);

/// The metadata of the packed texture at `path`; empty when it has no META section. Reads
/// and checks only the header, the section table and META (size, magic, header CRC, META's
/// CRC and SPEC.md 3.4 rules), not the whole file. Throws PackError when those fail.
Metadata read_metadata(const std::string& path);

/// `areal-pack info`'s lines for the META section of a validated file ("" when it has none).
std::string describe_metadata(const void* file, std::size_t size);

}  // namespace areal::packer
