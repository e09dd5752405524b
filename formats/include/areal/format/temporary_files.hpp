// Temporary files that must not outlive an interrupted run.
//
// The writer's atomic write (temporary file + rename) keeps the output whole, but a run
// killed by SIGINT/SIGTERM/SIGHUP mid-write would leave its temporary file behind. A tool
// calls remove_temporary_files_on_signal() once; every TemporaryFile alive when such a signal
// arrives is unlinked (unlink is async-signal-safe) before the signal's default action runs.
#pragma once

#include <string>

namespace areal::format {

/// Registers a path for removal on an interrupting signal while this object lives.
/// Up to 16 paths at once (more are simply not registered); paths over 4095 bytes are not
/// registered either. Construction and destruction are thread-safe.
class TemporaryFile {
  public:
    explicit TemporaryFile(const std::string& path);
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

  private:
    int m_slot = -1;
};

/// Installs handlers for SIGINT, SIGTERM, SIGHUP and SIGQUIT that unlink every registered
/// temporary file, then re-raise the signal with its default action (so the exit status
/// still says which signal ended the run). For tools; a library embedding the writer need
/// not call it.
void remove_temporary_files_on_signal();

}  // namespace areal::format
