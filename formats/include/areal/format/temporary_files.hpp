// Temporary files that must not outlive an interrupted run.
//
// The writer's atomic write (temporary file + rename) keeps the output whole, but a run
// killed by SIGINT/SIGTERM/SIGHUP mid-write would leave its temporary file behind. A tool
// calls remove_temporary_files_on_signal() once; every TemporaryFile alive when such a signal
// arrives is unlinked (unlink is async-signal-safe) before the signal's default action runs.
// SIGKILL cannot be caught: its leftovers are named so that the next write of the same
// output recognises and removes them (remove_stale_temporary_files).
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

/// The temporary file a write of `path` uses: "<path>.tmp-<host>-<pid>-<n>", beside the
/// output (the final rename must stay within one file system). <host> is this machine's
/// name, letters, digits and '_' only (at most 32), so that runs on two machines sharing a
/// directory never take each other's files for stale; <pid> the writing process.
std::string temporary_path(const std::string& path, unsigned counter);

/// Removes the temporary files of `path` (named as temporary_path() names them) that were
/// left by a process on this host that no longer exists: a run killed with SIGKILL, or one
/// that crashed, cannot clean up after itself, so the next write of the same output does.
/// A process that still exists (kill(pid, 0) succeeds or is refused with EPERM) keeps its
/// file, even if its pid was reused by an unrelated process: a file is never taken from a
/// live writer. Returns how many files were removed; errors are ignored.
int remove_stale_temporary_files(const std::string& path);

}  // namespace areal::format
