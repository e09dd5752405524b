// `areal-pack pack`: entries from the command line or a manifest, the batch, the report.
#include "pack_command.hpp"

#include <areal/packer/progress.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace areal::packer {

namespace {

/// A duplicate of the real stderr for the reporter, taken before any pack starts. The
/// packer's StderrFilter points descriptor 2 at a capture while an image library runs (to
/// drop libpng's copies of errors) and, with several files in flight, that capture is active
/// most of the run; progress and error lines must not wait for it.
class RealStderr {
  public:
    RealStderr() : m_fd(::fcntl(2, F_DUPFD_CLOEXEC, 3)) {}
    ~RealStderr() {
        if (m_fd >= 0) ::close(m_fd);
    }
    RealStderr(const RealStderr&) = delete;
    RealStderr& operator=(const RealStderr&) = delete;
    int fd() const { return m_fd >= 0 ? m_fd : 2; }

  private:
    int m_fd;
};

int usage_error(const std::string& message) {
    std::fprintf(stderr, "areal-pack: error: %s (run 'areal-pack pack --help')\n", message.c_str());
    return 2;
}

int error(const std::string& message) {
    std::string line = message;
    for (char& ch : line)
        if (ch == '\n' || ch == '\r') ch = ' ';
    std::fprintf(stderr, "areal-pack: error: %s\n", line.c_str());
    return 1;
}

}  // namespace

int run_pack_command(const PackCommand& c) {
    ProgressMode mode;
    try {
        mode = parse_progress_mode(c.progress);
    } catch (const PackError& e) {
        return usage_error(e.what());
    }
    if (c.inputs.empty() && c.manifest.empty())
        return usage_error("pack needs INPUT files or --manifest");
    if (!c.inputs.empty() && c.output.empty())
        return usage_error("-o,--output is required with INPUT files");

    std::vector<BatchEntry> entries;
    BatchOptions batch = c.batch;
    bool several = !c.manifest.empty();
    try {
        if (!c.manifest.empty()) entries = entries_from_manifest(c.manifest, c.output, c.options);
        if (!c.inputs.empty()) {
            const bool directory = output_is_directory(c.inputs, c.output);
            several = several || directory;
            for (BatchEntry& e : entries_for_inputs(c.inputs, c.output, c.options))
                entries.push_back(std::move(e));
        }
    } catch (const std::exception& e) {
        return error(e.what());
    }
    // Directory and manifest mode create the directories they write into; a single named
    // output keeps the plain rule (its directory must exist).
    batch.create_directories = several;

    BatchResult result;
    {
        const RealStderr real_stderr;
        BatchReporter reporter(mode, real_stderr.fd(), c.quiet ? nullptr : stdout);
        result = run_batch(entries, batch, &reporter);
        reporter.close();
    }
    if (!c.depfile.empty()) {
        try {
            write_text_file_atomic(c.depfile, depfile_text(entries, result));
        } catch (const std::exception& e) {
            error(e.what());
            return 1;
        }
    }
    if (several) {
        const std::string summary = "areal-pack: " + batch_summary(result);
        if (result.failed > 0) std::fprintf(stderr, "%s\n", summary.c_str());
        else if (!c.quiet) std::printf("%s\n", summary.c_str());
    }
    return result.failed > 0 ? 1 : 0;
}

}  // namespace areal::packer
