// `areal-pack info`: a report of a packed texture, through the validating format reader.
#include <areal/packer/inspect.hpp>
#include <areal/packer/metadata.hpp>
#include <areal/packer/pack.hpp>

#include <areal/format/reader.hpp>
#include <areal/format/vgeo.hpp>
#include "raster_blocked_build.hpp"
#include "vector_size.hpp"

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace areal::packer {

namespace fmt = areal::format;

namespace {

std::string tag_text(std::uint32_t tag) {
    std::string s;
    for (int i = 0; i < 4; ++i) {
        const char ch = char((tag >> (8 * i)) & 0xFF);
        s += (ch >= 0x20 && ch <= 0x7E) ? ch : '?';
    }
    return s;
}

/// The whole file in an 8-byte aligned buffer (the reader views it in place).
std::vector<std::uint64_t> read_whole(const std::string& path, std::size_t* size) {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer; fstat then
    // refuses it. (No effect on a regular file's reads.)
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw PackError("cannot open '" + path + "': " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw PackError("cannot read '" + path + "': not a regular file");
    }
    *size = std::size_t(st.st_size);
    std::vector<std::uint64_t> words((*size + 7) / 8);
    auto* p = reinterpret_cast<char*>(words.data());
    std::size_t done = 0;
    while (done < *size) {
        const ssize_t r = ::read(fd, p + done, *size - done);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) {
            const int err = errno;
            ::close(fd);
            throw PackError("cannot read '" + path +
                            "': " + (r < 0 ? std::strerror(err) : "file shrank"));
        }
        done += std::size_t(r);
    }
    ::close(fd);
    return words;
}

const char* channel_names(std::uint32_t c) {
    switch (c) {
        case 1: return "Y";
        case 2: return "YA";
        case 3: return "RGB";
        case 4: return "RGBA";
        default: return "?";
    }
}

std::string version_text(std::uint32_t code) {
    return std::to_string(code >> 16) + "." + std::to_string((code >> 8) & 0xFF) + "." +
           std::to_string(code & 0xFF);
}

}  // namespace

std::string describe_file(const std::string& path) {
    std::size_t size = 0;
    const std::vector<std::uint64_t> words = read_whole(path, &size);
    fmt::TextureView v;
    std::string error;
    if (!fmt::read_texture(words.data(), size, {}, &v, &error)) {
        if (fmt::is_unsupported_version(words.data(), size))
            throw PackError("'" + path + "': " + error);
        throw PackError("'" + path + "' is not a valid packed texture: " + error);
    }
    const fmt::FileHeader& h = *v.header;
    const fmt::InfoRecord& info = *v.info;
    const auto* table = reinterpret_cast<const fmt::SectionEntry*>(
        reinterpret_cast<const std::uint8_t*>(words.data()) + h.section_table_offset);
    std::ostringstream o;
    char buf[256];
    o << "file:         " << path << " (" << size << " bytes)\n";
    std::snprintf(buf, sizeof buf,
                  "format:       areal packed texture %u.%u, flags 0x%08" PRIX32
                  ", header CRC-32 0x%08" PRIX32 "\n",
                  unsigned(h.version_major), unsigned(h.version_minor), h.flags, h.header_crc32);
    o << buf;
    o << "sections:     " << h.section_count << "\n";
    for (std::uint32_t i = 0; i < h.section_count; ++i) {
        const fmt::SectionEntry& e = table[i];
        std::snprintf(buf, sizeof buf, "  %s  offset %12llu  size %12llu  crc32 0x%08" PRIX32 "\n",
                      tag_text(e.tag).c_str(), (unsigned long long)e.offset,
                      (unsigned long long)e.size, e.crc32);
        o << buf;
    }
    o << "kind:         " << (info.kind == 1 ? "raster" : "vector") << "\n";
    o << "tree:         depth " << info.tree_depth << ", " << v.node_count << " node"
      << (v.node_count == 1 ? "" : "s") << " (" << v.leaf_count << " lea"
      << (v.leaf_count == 1 ? "f" : "ves") << "), deepest node at level " << v.max_node_level
      << "\n";
    const fmt::Node& root = v.nodes[0];
    o << "root:         "
      << (root.first_child ? "internal node"
          : fmt::payload_kind(root.payload) == fmt::PayloadKind::raster_blocked
              ? "payload leaf (blocked raster table, RBLK)"
          : fmt::payload_kind(root.payload) == fmt::PayloadKind::vector
              ? "payload leaf (vector geometry, VGEO)"
          : root.payload ? "payload leaf (raster summed-area table, RSAT)"
                         : "uniform leaf (one colour throughout)")
      << "\n";
    std::snprintf(
        buf, sizeof buf, "root mean:    %.9g %.9g %.9g %.9g (linear premultiplied RGBA)\n",
        double(root.mean[0]), double(root.mean[1]), double(root.mean[2]), double(root.mean[3]));
    o << buf;
    if (v.raster) {
        o << "raster table: " << v.raster->width << "x" << v.raster->height << ", "
          << v.raster->channels << " channel" << (v.raster->channels == 1 ? "" : "s") << " ("
          << channel_names(v.raster->channels) << "), fraction bits " << v.raster->fraction_bits
          << " (texel values within 2^-" << v.raster->fraction_bits + 1 << ")\n";
    }
    if (v.raster_blocked) describe_rblk(v, &o);  // raster_blocked_build.hpp
    if (v.vector_geometry.record) {
        std::uint64_t segments = 0;
        for (std::uint32_t i = 0; i < v.vector_geometry.leaf_count; ++i)
            segments += v.vector_geometry.leaves[i].segment_count;
        o << "vector leaves: " << v.vector_geometry.leaf_count << " leaves, " << segments
          << " boundary segments (" << sizeof(fmt::VgeoSegment) << " bytes each)\n";
    }
    o << "source:       "
      << (v.source_name.empty() ? std::string("(unnamed)") : std::string(v.source_name)) << ": "
      << info.source_width << "x" << info.source_height << ", " << info.source_channels
      << " channel" << (info.source_channels == 1 ? "" : "s") << ", "
      << source_format_name(info.source_format) << ", "
      << source_transfer_name(info.source_transfer) << ", " << source_alpha_name(info.source_alpha)
      << "\n";
    if (info.kind == 1) {
        o << "source size:  " << info.source_bytes << " bytes uncompressed\n";
        std::snprintf(buf, sizeof buf, "%.2f",
                      info.source_bytes ? double(size) / double(info.source_bytes) : 0.0);
        o << "packed size:  " << size << " bytes = " << buf << "x the source's uncompressed size\n";
    } else {
        // Vector art has no uncompressed size. Two rasters to compare with (vector_size.cpp):
        // the one resolving the tree's finest node squares, and the one at the finest level
        // the file was built for, to which its geometry is exact (a vector leaf keeps its
        // boundaries below its own level).
        o << describe_vector_size(size, info.tree_depth, vector_build_level(path));
    }
    o << "generator:    " << std::string(v.generator) << " (packer version "
      << version_text(info.packer_version) << ")\n";
    o << describe_metadata(words.data(), size);  // META (SPEC.md 3.4), metadata.cpp
    return o.str();
}

}  // namespace areal::packer
