// Writer for packed textures: lays out the header, section table, alignment padding and
// CRCs of formats/SPEC.md, and writes atomically. Used by the packer (and by tests that
// need hand-made files); the runtime never links it.
#pragma once

#include <areal/format/layout.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace areal::format {

/// What a path that is not a regular file is, for messages ("a directory", "a FIFO", "a
/// character device", "a block device", "a socket", else "not a regular file"), from its
/// st_mode. The packer's inputs and the writer's outputs name it the same way.
const char* file_type_name(unsigned mode);

/// One section to write: its tag and bytes (not owned: they must outlive the write).
struct SectionSpan {
    std::uint32_t tag = 0;
    const void* data = nullptr;
    std::size_t size = 0;
};

/// crc32() of a large buffer computed by up to `threads` standard threads over contiguous
/// pieces, combined in order (identical result for any thread count; 0 = hardware
/// concurrency). Buffers under 8 MiB are done in the calling thread.
std::uint32_t crc32_parallel(const void* data, std::size_t size, unsigned threads = 0);

/// Serialises the whole file into memory, sections in the order given, each 64-aligned
/// (zero padding; the file ends at the last section's last byte). Throws
/// std::invalid_argument for 0 or more than MAX_SECTIONS sections or a null span with a
/// non-zero size (a programming error, not bad input).
std::vector<std::uint8_t> assemble_file(const std::vector<SectionSpan>& sections);

/// The file size assemble_file would produce for sections of these sizes.
std::uint64_t assembled_size(const std::vector<SectionSpan>& sections);

/// Recomputes, in place, the CRC of every section whose table entry lies inside `bytes` and
/// whose extent does too, then the header CRC. For tests that build deliberately malformed
/// files (a bad tree, overlapping sections) whose structural errors the CRC check must not
/// hide. Does nothing if `bytes` is shorter than the header or the table.
void refresh_checksums(std::vector<std::uint8_t>& bytes);

/// Writes the same bytes assemble_file would, streaming, to a temporary file beside `path`
/// (temporary_path(); stale ones of earlier killed runs are removed first), flushes it (fsync,
/// unless `sync` is false) and renames it over `path` (after resolve_output_path()). On any failure
/// removes the temporary file, leaves `path` untouched, sets *error to one line and returns
/// false. The rename makes the replacement atomic either way (a killed run leaves the old
/// output or none, never a partial one; its temporary file is removed on SIGINT/SIGTERM/
/// SIGHUP when the tool called remove_temporary_files_on_signal(), and is left behind only by
/// SIGKILL or a crash); `sync` additionally makes it durable across an OS crash or power
/// loss, at the price of waiting for the disk.
bool write_file_atomic(const std::string& path, const std::vector<SectionSpan>& sections,
                       std::string* error, bool sync = true);

/// The output rules every areal tool follows (docs/FAULTS.md), applied to `path`:
/// - it does not exist: it is the target (its directory must exist);
/// - a regular file: it is the target, replaced atomically (its permission bits are kept);
/// - a symbolic link (or a chain of them): its final target is, and is replaced atomically
///   while the link stays a link; a dangling link creates its target;
/// - a directory, FIFO, character or block device or socket: refused, never opened (a FIFO
///   would block; renaming over `-o /dev/null` as root would replace the system's one).
/// Sets *target to the path that will be replaced and returns true, or sets *error to one
/// line and returns false.
bool resolve_output_path(const std::string& path, std::string* target, std::string* error);

/// write_file_atomic for bytes already in memory (an encoded image): the same output rules,
/// temporary file, short-write and ENOSPC checks, and rename.
bool write_bytes_atomic(const std::string& path, const void* data, std::size_t size,
                        std::string* error, bool sync = true);

}  // namespace areal::format
