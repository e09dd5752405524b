// Packing many textures in one run: `areal-pack pack a.png b.svg c.exr -o OUTDIR/` or a JSON
// manifest. The library does the work (tests call it directly); the CLI parses and reports.
//
// Files are packed concurrently (BatchOptions::jobs at once) on one shared TBB arena of
// BatchOptions::threads workers, so small files keep every core busy across files and a large
// file's own parallel loops use them within it. The working sets of the files in flight are
// bounded by a memory budget (each file's summed-area table is estimated from its header
// before it starts). A failing file gets its one-line error; the others still pack. Output
// names come from the inputs alone and each output's bytes from its input and options alone,
// so neither depends on the order of the entries or the thread count.
#pragma once

#include <areal/packer/pack.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace areal::packer {

struct BatchEntry {
    std::string input;
    std::string output;
    PackOptions options;  ///< its threads field is ignored: BatchOptions::threads rules
};

struct BatchOptions {
    /// Skip an entry whose output is newer than all its dependencies and records (META,
    /// SPEC.md 3.4) the build key of the same inputs, options and packer version.
    bool update = false;
    int threads = 0;  ///< worker threads in all (0: every core)
    int jobs = 0;     ///< files in flight at once (0: as many as threads)
    /// Estimated working-set bytes in flight at once (0: half of physical memory). A file
    /// larger than the whole budget runs alone.
    std::uint64_t memory_budget = 0;
    /// Create missing output directories (directory and manifest mode).
    bool create_directories = false;
};

enum class EntryStatus { packed, up_to_date, failed };

struct EntryResult {
    EntryStatus status = EntryStatus::failed;
    std::string message;                    ///< failed: the one-line error
    PackSummary summary;                    ///< packed: what pack_file reported
    std::vector<std::string> dependencies;  ///< files the output depends on, input first
    std::uint64_t input_bytes = 0;          ///< size of the input file
};

struct BatchResult {
    std::vector<EntryResult> entries;  ///< one per BatchEntry, in the same order
    std::size_t packed = 0, up_to_date = 0, failed = 0;
};

/// Told of progress. Calls are serialised by run_batch (an observer needs no lock of its
/// own) and come from worker threads.
class BatchObserver {
  public:
    virtual ~BatchObserver() = default;
    virtual void started(std::size_t files, std::uint64_t input_bytes) = 0;
    virtual void finished(const BatchEntry& entry, const EntryResult& result) = 0;
};

/// Packs every entry. Never throws for a bad entry (its result says why); entries whose
/// outputs coincide (or whose output is another entry's input) all fail, whatever their order.
BatchResult run_batch(const std::vector<BatchEntry>& entries, const BatchOptions& options,
                      BatchObserver* observer = nullptr);

/// True when `output` names a directory for inputs.size() inputs: more than one input, a
/// trailing '/', or an existing directory.
bool output_is_directory(const std::vector<std::string>& inputs, const std::string& output);

/// The output path for `input` in `directory`: DIRECTORY/<input's stem>.areal.
std::string output_in_directory(const std::string& input, const std::string& directory);

/// Entries for inputs given on the command line: one per input, into `output` (a file for a
/// single input, else a directory, see output_is_directory). Throws PackError for no inputs.
std::vector<BatchEntry> entries_for_inputs(const std::vector<std::string>& inputs,
                                           const std::string& output, const PackOptions& options);

/// Entries of a JSON manifest:
///   {"defaults": {OPTIONS}, "textures": [{"input": "a.png", "output": "a.areal", OPTIONS}, ...]}
/// or just the array; OPTIONS are "colorspace" ("auto", "srgb", "linear"), "payload"
/// ("blocked", "exact64") and "max_output_gib".
/// Relative paths are relative to the manifest's directory; an entry without "output" goes
/// to output_in_directory(input, output_directory or the manifest's directory). Throws
/// PackError naming the manifest and the entry for any syntax error, unknown key or bad value.
std::vector<BatchEntry> entries_from_manifest(const std::string& path,
                                              const std::string& output_directory,
                                              const PackOptions& defaults);

/// The files an output depends on: the input itself (an image references nothing else; an
/// SVG's external references join here once the SVG front end reports them).
std::vector<std::string> input_dependencies(const std::string& input);

/// A Make/Ninja depfile: "OUTPUT: DEPENDENCY ...", one rule per entry that did not fail,
/// paths as given, with Make's escapes for space, '#' and '$'.
std::string depfile_text(const std::vector<BatchEntry>& entries, const BatchResult& result);

/// Writes text to path atomically (a temporary beside it, renamed), creating its directory.
/// Throws PackError.
void write_text_file_atomic(const std::string& path, const std::string& text);

/// "200 files: 199 packed, 0 up to date, 1 failed".
std::string batch_summary(const BatchResult& result);

}  // namespace areal::packer
