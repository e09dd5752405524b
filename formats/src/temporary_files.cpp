#include <areal/format/temporary_files.hpp>

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace areal::format {

namespace {

constexpr int SLOTS = 16;
constexpr std::size_t PATH_BYTES = 4096;

// A slot is claimed (0 -> 1) by its owner, filled, then published (1 -> 2); the handler only
// reads published slots. Plain static storage: nothing here allocates or locks, so the
// handler may run at any point of the owner's work.
std::atomic<int> g_state[SLOTS];
char g_path[SLOTS][PATH_BYTES];

extern "C" void unlink_and_reraise(int sig) {
    for (int i = 0; i < SLOTS; ++i)
        if (g_state[i].load(std::memory_order_acquire) == 2) ::unlink(g_path[i]);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

TemporaryFile::TemporaryFile(const std::string& path) {
    if (path.size() >= PATH_BYTES) return;
    for (int i = 0; i < SLOTS; ++i) {
        int expected = 0;
        if (g_state[i].compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
            std::memcpy(g_path[i], path.c_str(), path.size() + 1);
            g_state[i].store(2, std::memory_order_release);
            m_slot = i;
            return;
        }
    }
}

TemporaryFile::~TemporaryFile() {
    if (m_slot >= 0) g_state[m_slot].store(0, std::memory_order_release);
}

void remove_temporary_files_on_signal() {
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = unlink_and_reraise;
    sigemptyset(&action.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) ::sigaction(sig, &action, nullptr);
}

}  // namespace areal::format
