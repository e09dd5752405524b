// A run killed by a signal leaves no temporary file behind (SPEC.md 4; temporary_files.hpp).
#include <areal/format/temporary_files.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace areal::format::test {
namespace {

namespace fs = std::filesystem;

/// Forks a child that creates `path`, registers it, installs the handlers and is killed by
/// `sig` (sent by itself, so the test does not depend on timing). Returns the child's
/// wait status.
int run_child_killed_by(const fs::path& path, int sig, bool register_it) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::ofstream(path) << "partial";
        remove_temporary_files_on_signal();
        if (register_it) {
            const TemporaryFile guard(path.string());
            ::kill(::getpid(), sig);
        } else {
            ::kill(::getpid(), sig);
        }
        ::_exit(0);  // not reached: the signal's default action ends the child
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

// Expected: for each interrupting signal, the registered file is gone and the child still
// died of that signal (the handler re-raises with the default action). Control: an
// unregistered file survives the same signal, so the removal is the registry's doing.
TEST(TemporaryFiles, RemovedWhenASignalInterrupts) {
    const fs::path dir =
        fs::temp_directory_path() / ("areal-tmpfiles-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // SIGQUIT is handled too, but its default action dumps core: not raised here.
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        const fs::path p = dir / ("x.areal.tmp-" + std::to_string(sig));
        const int status = run_child_killed_by(p, sig, true);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
        EXPECT_FALSE(fs::exists(p)) << "signal " << sig;
    }
    const fs::path kept = dir / "unregistered.tmp";
    const int status = run_child_killed_by(kept, SIGTERM, false);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    EXPECT_TRUE(fs::exists(kept));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace areal::format::test
