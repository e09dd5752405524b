// What `areal-pack pack` prints while a batch runs: a line per file on stdout (unless quiet),
// each error as one line on stderr, and a progress display on stderr.
//
// Debian 12 packages no terminal progress library (no indicators, no progressbar; CLI11 and
// TBB have none), so this is a small one: a single line redrawn in place with '\r' (files
// done, bytes, rate, ETA) on a terminal, or, forced onto a pipe or file, plain
// "progress: ..." lines at most once a second. Progress modes:
//   never   nothing
//   auto    a bar only when stderr is a terminal, and only once the run has taken a second
//   always  a bar on a terminal, plain lines elsewhere, from the start
#pragma once

#include <areal/packer/batch.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace areal::packer {

enum class ProgressMode { never, automatic, always };

/// Parses "never", "auto" or "always"; throws PackError otherwise.
ProgressMode parse_progress_mode(const std::string& text);

/// "12/200 files, 3.4 MiB of 9.1 MiB, 1.2 MiB/s, ETA 0:05" (B, KiB, MiB, GiB as they fit;
/// ETA "?" before any byte is done).
std::string progress_text(std::size_t files_done, std::size_t files, std::uint64_t bytes_done,
                          std::uint64_t bytes, double seconds);

/// A fixed-width bar of `width` cells for fraction done (clamped to [0, 1]): "[#####.....]".
std::string progress_bar(double fraction, int width);

class BatchReporter final : public BatchObserver {
  public:
    using Clock = std::function<double()>;  ///< seconds since some fixed start
    /// `err_fd`: where progress and errors go (a duplicate of the real stderr: descriptor 2
    /// may be captured while image libraries run). `out`: per-file lines, or null (--quiet).
    BatchReporter(ProgressMode mode, int err_fd, std::FILE* out, Clock clock = {});

    void started(std::size_t files, std::uint64_t input_bytes) override;
    void finished(const BatchEntry& entry, const EntryResult& result) override;
    /// Clears a bar from the terminal line (call before printing the final summary).
    void close();

  private:
    void draw(bool final_update);
    void write_err(const std::string& text) const;

    ProgressMode m_mode;
    int m_err_fd;
    std::FILE* m_out;
    Clock m_clock;
    bool m_terminal = false;
    bool m_bar_visible = false;
    double m_last_draw = -1e9;
    std::size_t m_files = 0, m_done = 0;
    std::uint64_t m_bytes = 0, m_bytes_done = 0;
};

}  // namespace areal::packer
