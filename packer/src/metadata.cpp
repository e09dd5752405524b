// META contents and the --update build key (packer/include/areal/packer/metadata.hpp).
#include <areal/packer/metadata.hpp>

#include <areal/format/crc32.hpp>
#include <areal/format/layout.hpp>
#include <areal/format/meta.hpp>

#include <openssl/evp.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace areal::packer {

namespace fmt = areal::format;

namespace {

const char* color_space_name(ColorSpace c) {
    switch (c) {
        case ColorSpace::automatic: return "auto";
        case ColorSpace::srgb: return "srgb";
        case ColorSpace::linear: return "linear";
    }
    return "?";
}

struct DigestDeleter {
    void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};

class Sha256 {
  public:
    Sha256() : m_ctx(EVP_MD_CTX_new()) {
        if (!m_ctx || EVP_DigestInit_ex(m_ctx.get(), EVP_sha256(), nullptr) != 1)
            throw PackError("SHA-256 is not available (OpenSSL EVP_sha256)");
    }
    void update(const void* data, std::size_t n) {
        if (EVP_DigestUpdate(m_ctx.get(), data, n) != 1) throw PackError("SHA-256 update failed");
    }
    std::string hex() {
        unsigned char digest[EVP_MAX_MD_SIZE];
        unsigned int n = 0;
        if (EVP_DigestFinal_ex(m_ctx.get(), digest, &n) != 1)
            throw PackError("SHA-256 final failed");
        static const char* const DIGITS = "0123456789abcdef";
        std::string s;
        for (unsigned i = 0; i < n; ++i) {
            s += DIGITS[digest[i] >> 4];
            s += DIGITS[digest[i] & 15];
        }
        return s;
    }

  private:
    std::unique_ptr<EVP_MD_CTX, DigestDeleter> m_ctx;
};

}  // namespace

std::string canonical_options(const PackOptions& options) {
    // %.17g: a double's text that reads back to the same double, so two different footprints
    // never share a key.
    char footprint[40];
    std::snprintf(footprint, sizeof footprint, "%.17g", options.finest_footprint);
    return std::string("colorspace=") + color_space_name(options.color_space) +
           ";payload=" + (options.payload == RasterPayloadChoice::blocked ? "blocked" : "exact64") +
           ";max-level=" + std::to_string(options.max_level) + ";finest-footprint=" + footprint;
}

std::string sha256_file(const std::string& path) {
    // O_NONBLOCK + fstat: a FIFO would block the open (issue 9); refuse it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw PackError("cannot open '" + path + "': " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw PackError("input '" + path + "' is not a regular file");
    }
    Sha256 sha;
    std::vector<char> buf(1 << 20);
    for (;;) {
        const ssize_t r = ::read(fd, buf.data(), buf.size());
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) {
            const int err = errno;
            ::close(fd);
            throw PackError("cannot read '" + path + "': " + std::strerror(err));
        }
        if (r == 0) break;
        sha.update(buf.data(), std::size_t(r));
    }
    ::close(fd);
    return sha.hex();
}

std::string sha256_text(const std::string& text) {
    Sha256 sha;
    sha.update(text.data(), text.size());
    return sha.hex();
}

std::string build_key(const std::vector<std::string>& input_hashes, const PackOptions& options) {
    // A line-oriented preimage: no field can contain a newline, so it is unambiguous.
    std::string text = "areal-pack build key 1\npacker=";
    text += version_string();
    text += "\noptions=" + canonical_options(options) + "\n";
    for (const std::string& h : input_hashes) text += "input-sha256=" + h + "\n";
    return sha256_text(text);
}

Metadata pack_metadata(const std::vector<std::string>& hashes, const PackOptions& options) {
    Metadata m;
    m.emplace_back(META_BUILD_KEY, build_key(hashes, options));
    if (!hashes.empty()) m.emplace_back(META_INPUT_SHA256, hashes.front());
    m.emplace_back(META_OPTIONS, canonical_options(options));
    m.emplace_back(META_PACKER, std::string("areal-pack ") + version_string());
    return m;
}

std::vector<std::uint8_t> encode_metadata(const PackOptions& options) {
    try {
        return fmt::encode_meta(options.metadata);
    } catch (const std::invalid_argument& e) {
        throw PackError(e.what());
    }
}

std::string describe_metadata(const void* file, std::size_t size) {
    const std::uint8_t* meta = nullptr;
    std::uint64_t meta_size = 0;
    if (!fmt::find_section(file, size, fmt::TAG_META, &meta, &meta_size)) return "";
    std::string s = "metadata:     " + std::to_string(fmt::meta_entry_count(meta)) + " entr" +
                    (fmt::meta_entry_count(meta) == 1 ? "y" : "ies") + "\n";
    for (std::uint32_t i = 0; i < fmt::meta_entry_count(meta); ++i) {
        const fmt::MetaEntry e = fmt::meta_entry(meta, i);
        s += "  " + std::string(e.key) + " = " + std::string(e.value) + "\n";
    }
    return s;
}

Metadata read_metadata(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw PackError("cannot open '" + path + "': " + std::strerror(errno));
    in.seekg(0, std::ios::end);
    const std::streamoff end = in.tellg();
    if (end < 0) throw PackError("cannot read '" + path + "'");
    const auto file_size = std::uint64_t(end);
    const auto bad = [&path](const std::string& what) {
        return PackError("'" + path + "' is not a valid packed texture: " + what);
    };
    // Only the header, the section table and META are read: --update asks this of every
    // output, and an output can be gigabytes. Those bytes are checked as read_texture()
    // checks them (magic, size, header CRC, bounds, META's CRC and rules).
    fmt::FileHeader h{};
    in.seekg(0);
    if (file_size < sizeof h || !in.read(reinterpret_cast<char*>(&h), sizeof h))
        throw bad("shorter than the 64-byte header");
    if (std::memcmp(h.magic, fmt::MAGIC, sizeof fmt::MAGIC) != 0) throw bad("bad magic");
    if (h.file_size != file_size) throw bad("header file_size does not match the file");
    if (h.section_count < 1 || h.section_count > fmt::MAX_SECTIONS ||
        h.section_table_offset != sizeof h || h.section_entry_size != sizeof(fmt::SectionEntry))
        throw bad("bad section table");
    std::vector<fmt::SectionEntry> table(h.section_count);
    const std::size_t table_bytes = table.size() * sizeof(fmt::SectionEntry);
    if (file_size < sizeof h + table_bytes ||
        !in.read(reinterpret_cast<char*>(table.data()), std::streamsize(table_bytes)))
        throw bad("truncated section table");
    if (fmt::header_crc32(&h, table.data(), table_bytes) != h.header_crc32)
        throw bad("header CRC mismatch");
    Metadata m;
    for (const fmt::SectionEntry& e : table) {
        if (e.tag != fmt::TAG_META) continue;
        if (e.size > file_size || e.offset > file_size - e.size) throw bad("META out of bounds");
        std::vector<std::uint8_t> meta(std::size_t(e.size));
        in.seekg(std::streamoff(e.offset));
        if (!in.read(reinterpret_cast<char*>(meta.data()), std::streamsize(meta.size())))
            throw bad("cannot read META");
        if (fmt::crc32(meta.data(), meta.size()) != e.crc32) throw bad("META CRC mismatch");
        std::string error;
        if (!fmt::check_meta_section(meta.data(), e.offset, meta.size(), &error)) throw bad(error);
        for (std::uint32_t i = 0; i < fmt::meta_entry_count(meta.data()); ++i) {
            const fmt::MetaEntry entry = fmt::meta_entry(meta.data(), i);
            m.emplace_back(std::string(entry.key), std::string(entry.value));
        }
    }
    return m;
}

}  // namespace areal::packer
