// Format writer: header, section table, 64-byte alignment, CRCs; atomic file output.
#include <areal/format/writer.hpp>

#include <areal/format/crc32.hpp>
#include <areal/format/temporary_files.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace areal::format {
namespace {

constexpr std::uint64_t align_up(std::uint64_t x) {
    return (x + SECTION_ALIGNMENT - 1) / SECTION_ALIGNMENT * SECTION_ALIGNMENT;
}

void check_sections(const std::vector<SectionSpan>& sections) {
    if (sections.empty() || sections.size() > MAX_SECTIONS)
        throw std::invalid_argument("format writer: " + std::to_string(sections.size()) +
                                    " sections (must be 1.." + std::to_string(MAX_SECTIONS) + ")");
    for (const SectionSpan& s : sections)
        if (s.data == nullptr && s.size != 0)
            throw std::invalid_argument("format writer: section with null data and size " +
                                        std::to_string(s.size));
}

/// Header and table for the given sections (CRCs included), plus each section's offset.
struct Layout {
    FileHeader header{};
    std::vector<SectionEntry> table;
    std::uint64_t file_size = 0;
};

Layout make_layout(const std::vector<SectionSpan>& sections, bool with_crcs) {
    check_sections(sections);
    Layout l;
    const auto n = std::uint32_t(sections.size());
    std::uint64_t at = align_up(sizeof(FileHeader) + std::uint64_t(n) * sizeof(SectionEntry));
    l.table.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        SectionEntry& e = l.table[i];
        std::memset(&e, 0, sizeof e);
        e.tag = sections[i].tag;
        e.offset = at;
        e.size = sections[i].size;
        e.crc32 = with_crcs ? crc32_parallel(sections[i].data, sections[i].size) : 0;
        l.file_size = at + e.size;
        at = align_up(l.file_size);
    }
    FileHeader& h = l.header;
    std::memset(&h, 0, sizeof h);
    std::memcpy(h.magic, MAGIC, sizeof MAGIC);
    h.version_major = VERSION_MAJOR;
    h.version_minor = VERSION_MINOR;
    h.header_size = sizeof(FileHeader);
    h.file_size = l.file_size;
    h.flags = 0;
    h.section_count = n;
    h.section_table_offset = sizeof(FileHeader);
    h.section_entry_size = sizeof(SectionEntry);
    h.header_crc32 = header_crc32(&h, l.table.data(), l.table.size() * sizeof(SectionEntry));
    return l;
}

std::string errno_text(int err) { return std::strerror(err); }

/// Writes all of [data, data + size) to fd, retrying short writes.
bool write_all(int fd, const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    while (size > 0) {
        // Bounded chunks: some kernels cap one write() near 2 GiB.
        const std::size_t chunk = size < (std::size_t(1) << 30) ? size : (std::size_t(1) << 30);
        const ssize_t w = ::write(fd, p, chunk);
        if (w < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += w;
        size -= std::size_t(w);
    }
    return true;
}

void set_error(std::string* error, std::string message) {
    if (error) *error = std::move(message);
}

}  // namespace

std::uint32_t crc32_parallel(const void* data, std::size_t size, unsigned threads) {
    // Lives with the writer, not in crc32.cpp: the reader (compiled into the runtime) starts
    // no threads.
    constexpr std::size_t SERIAL_BELOW = std::size_t(8) << 20;
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    if (size < SERIAL_BELOW || threads == 1) return crc32(data, size);
    const auto* p = static_cast<const std::uint8_t*>(data);
    const std::size_t pieces = std::min<std::size_t>(threads, size / (SERIAL_BELOW / 2));
    const std::size_t piece = (size + pieces - 1) / pieces;
    std::vector<std::uint32_t> crcs(pieces, 0);
    std::vector<std::thread> workers;
    workers.reserve(pieces - 1);
    // Pieces 1.. on their own threads, piece 0 here; a failed thread start falls back to
    // doing that piece here (the result is the same either way).
    auto range = [&](std::size_t k, std::size_t* len) {
        const std::size_t begin = k * piece;
        *len = std::min(size, begin + piece) - begin;
        return p + begin;
    };
    for (std::size_t k = 1; k < pieces; ++k) {
        try {
            workers.emplace_back([&, k] {
                std::size_t len = 0;
                const std::uint8_t* at = range(k, &len);
                crcs[k] = crc32(at, len);
            });
        } catch (const std::system_error&) {
            std::size_t len = 0;
            const std::uint8_t* at = range(k, &len);
            crcs[k] = crc32(at, len);
        }
    }
    std::size_t len0 = 0;
    const std::uint8_t* at0 = range(0, &len0);  // before the call: argument order is unspecified
    crcs[0] = crc32(at0, len0);
    for (std::thread& t : workers) t.join();
    std::uint32_t crc = crcs[0];
    for (std::size_t k = 1; k < pieces; ++k) {
        std::size_t len = 0;
        range(k, &len);
        crc = crc32_combine(crc, crcs[k], len);
    }
    return crc;
}

std::uint64_t assembled_size(const std::vector<SectionSpan>& sections) {
    return make_layout(sections, false).file_size;
}

std::vector<std::uint8_t> assemble_file(const std::vector<SectionSpan>& sections) {
    const Layout l = make_layout(sections, true);
    std::vector<std::uint8_t> out(l.file_size, 0);
    std::memcpy(out.data(), &l.header, sizeof l.header);
    std::memcpy(out.data() + sizeof l.header, l.table.data(),
                l.table.size() * sizeof(SectionEntry));
    for (std::size_t i = 0; i < sections.size(); ++i)
        if (sections[i].size)
            std::memcpy(out.data() + l.table[i].offset, sections[i].data, sections[i].size);
    return out;
}

void refresh_checksums(std::vector<std::uint8_t>& bytes) {
    if (bytes.size() < sizeof(FileHeader)) return;
    FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof h);
    const std::uint64_t table_at = h.section_table_offset;
    const std::uint64_t n = h.section_count;
    if (n > MAX_SECTIONS || table_at > bytes.size() ||
        n * sizeof(SectionEntry) > bytes.size() - table_at)
        return;
    for (std::uint64_t i = 0; i < n; ++i) {
        std::uint8_t* ep = bytes.data() + table_at + i * sizeof(SectionEntry);
        SectionEntry e;
        std::memcpy(&e, ep, sizeof e);
        if (e.offset <= bytes.size() && e.size <= bytes.size() - e.offset) {
            e.crc32 = crc32(bytes.data() + e.offset, std::size_t(e.size));
            std::memcpy(ep, &e, sizeof e);
        }
    }
    h.header_crc32 =
        header_crc32(bytes.data(), bytes.data() + table_at, std::size_t(n * sizeof(SectionEntry)));
    std::memcpy(bytes.data() + offsetof(FileHeader, header_crc32), &h.header_crc32, 4);
}

const char* file_type_name(unsigned mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

namespace {

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

/// The body of an atomic write: writes everything to `fd`, returns false with errno set.
using BodyWriter = bool (*)(int fd, const void* context);

/// Resolves `path` (resolve_output_path), removes stale temporaries of earlier killed runs,
/// writes the body to a fresh temporary file beside the target, checks that the file holds
/// `expected_size` bytes, flushes and renames it over the target.
bool write_atomic(const std::string& path, BodyWriter body, const void* context,
                  std::uint64_t expected_size, std::string* error, bool sync) {
    std::string target;
    if (!resolve_output_path(path, &target, error)) return false;
    remove_stale_temporary_files(target);
    // The replaced file's permission bits carry over (a file made read-only for others
    // stays so); a new file gets 0666 less the umask, as any tool's output.
    struct stat old {};
    const bool replacing = ::stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode);

    // O_EXCL: never reuse someone else's file.
    static std::atomic<unsigned> counter{0};
    std::string tmp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = temporary_path(target, counter++);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        set_error(error, "cannot create temporary file '" + tmp + "': " + errno_text(errno));
        return false;
    }
    const TemporaryFile guard(tmp);  // unlinked if a signal interrupts the write
    auto fail = [&](const std::string& what, int err) {
        ::close(fd);
        ::unlink(tmp.c_str());
        set_error(error, what + " '" + tmp + "': " + errno_text(err));
        return false;
    };
    if (replacing) ::fchmod(fd, old.st_mode & 07777);  // best effort
    if (!body(fd, context)) return fail("cannot write", errno);
    // A write that reported success but left the file short (a file system that lies, or a
    // writer bug) must not be renamed into place.
    struct stat st {};
    if (::fstat(fd, &st) != 0) return fail("cannot stat", errno);
    if (std::uint64_t(st.st_size) != expected_size)
        return fail("short write (" + std::to_string(st.st_size) + " of " +
                        std::to_string(expected_size) + " bytes) to",
                    EIO);
    if (sync && ::fsync(fd) != 0) return fail("cannot flush", errno);
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        set_error(error, "cannot close '" + tmp + "': " + errno_text(err));
        return false;
    }
    // Checked again just before the rename: a FIFO or device put there meanwhile is not
    // replaced either (a narrower window, not none: rename has no "only over a file" flag).
    std::string again;
    if (!resolve_output_path(path, &again, error)) {
        ::unlink(tmp.c_str());
        return false;
    }
    if (again != target) {
        ::unlink(tmp.c_str());
        set_error(error, "cannot write '" + path + "': its link target changed while writing");
        return false;
    }
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        set_error(error, "cannot rename '" + tmp + "' to '" + target + "': " + errno_text(err));
        return false;
    }
    // Make the rename itself durable (best effort: some file systems refuse to fsync a
    // directory, and the file is complete either way).
    const int dfd =
        sync ? ::open(directory_of(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC) : -1;
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return true;
}

struct SectionsBody {
    const Layout* layout;
    const std::vector<SectionSpan>* sections;
};

bool write_sections(int fd, const void* context) {
    const auto& c = *static_cast<const SectionsBody*>(context);
    const Layout& l = *c.layout;
    static const std::uint8_t ZEROS[SECTION_ALIGNMENT] = {};
    if (!write_all(fd, &l.header, sizeof l.header) ||
        !write_all(fd, l.table.data(), l.table.size() * sizeof(SectionEntry)))
        return false;
    std::uint64_t at = sizeof l.header + l.table.size() * sizeof(SectionEntry);
    for (std::size_t i = 0; i < c.sections->size(); ++i) {
        if (!write_all(fd, ZEROS, std::size_t(l.table[i].offset - at))) return false;
        if (!write_all(fd, (*c.sections)[i].data, (*c.sections)[i].size)) return false;
        at = l.table[i].offset + (*c.sections)[i].size;
    }
    return true;
}

struct BytesBody {
    const void* data;
    std::size_t size;
};

bool write_bytes(int fd, const void* context) {
    const auto& c = *static_cast<const BytesBody*>(context);
    return write_all(fd, c.data, c.size);
}

}  // namespace

bool resolve_output_path(const std::string& path, std::string* target, std::string* error) {
    if (path.empty()) {
        set_error(error, "no output path given");
        return false;
    }
    std::string p = path;
    // Follow a chain of links by hand: std::filesystem's canonical() refuses dangling ones
    // and weakly_canonical() treats them as absent names, which would rename over the link.
    for (int hops = 0;; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0) {
            if (errno != ENOENT) {
                set_error(error, "cannot write '" + path + "': " + errno_text(errno));
                return false;
            }
            struct stat dir {};
            const std::string d = directory_of(p);
            if (::stat(d.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)) {
                set_error(error,
                          "cannot write '" + path + "': directory '" + d + "' does not exist");
                return false;
            }
            break;
        }
        if (S_ISREG(st.st_mode)) break;
        if (!S_ISLNK(st.st_mode)) {
            set_error(error, "cannot write '" + path + "': " +
                                 (p == path ? std::string("it") : "its link target '" + p + "'") +
                                 " is " + file_type_name(st.st_mode) +
                                 ", not a regular file (refused: only regular files are replaced)");
            return false;
        }
        if (hops >= 40) {
            set_error(error, "cannot write '" + path + "': too many levels of symbolic links");
            return false;
        }
        std::string link(std::size_t(st.st_size > 0 ? st.st_size : 255) + 1, '\0');
        const ssize_t n = ::readlink(p.c_str(), link.data(), link.size());
        if (n < 0 || std::size_t(n) >= link.size()) {
            set_error(error, "cannot read the symbolic link '" + p + "': " + errno_text(errno));
            return false;
        }
        link.resize(std::size_t(n));
        p = (link.empty() || link[0] == '/') ? link : directory_of(p) + "/" + link;
    }
    *target = p;
    return true;
}

bool write_file_atomic(const std::string& path, const std::vector<SectionSpan>& sections,
                       std::string* error, bool sync) {
    Layout l;
    try {
        l = make_layout(sections, true);
    } catch (const std::exception& e) {
        set_error(error, e.what());
        return false;
    }
    const SectionsBody body{&l, &sections};
    return write_atomic(path, write_sections, &body, l.file_size, error, sync);
}

bool write_bytes_atomic(const std::string& path, const void* data, std::size_t size,
                        std::string* error, bool sync) {
    const BytesBody body{data, size};
    return write_atomic(path, write_bytes, &body, size, error, sync);
}

}  // namespace areal::format
