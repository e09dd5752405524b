#include <areal/format/temporary_files.hpp>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include <dirent.h>
#include <sys/stat.h>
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

namespace {

std::string host_tag() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) name[0] = 0;
    std::string tag;
    for (const char* p = name; *p && tag.size() < 32; ++p) {
        const char ch = *p;
        if ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
            ch == '_')
            tag += ch;
    }
    return tag.empty() ? std::string("host") : tag;
}

bool all_digits(const std::string& s) {
    if (s.empty() || s.size() > 10) return false;
    for (char ch : s)
        if (ch < '0' || ch > '9') return false;
    return true;
}

/// The pid in `rest` = "<host>-<pid>-<n>" when <host> is ours, else -1.
long pid_of(const std::string& rest, const std::string& host) {
    if (rest.compare(0, host.size() + 1, host + "-") != 0) return -1;
    const std::string tail = rest.substr(host.size() + 1);
    const std::size_t dash = tail.find('-');
    if (dash == std::string::npos) return -1;
    const std::string pid = tail.substr(0, dash), n = tail.substr(dash + 1);
    if (!all_digits(pid) || !all_digits(n)) return -1;
    const long v = std::strtol(pid.c_str(), nullptr, 10);
    return v > 0 ? v : -1;
}

}  // namespace

std::string temporary_path(const std::string& path, unsigned counter) {
    return path + ".tmp-" + host_tag() + "-" + std::to_string(::getpid()) + "-" +
           std::to_string(counter);
}

int remove_stale_temporary_files(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string dir =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    const std::string prefix =
        (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp-";
    const std::string host = host_tag();
    DIR* d = ::opendir(dir.c_str());
    if (!d) return 0;
    int removed = 0;
    while (const dirent* e = ::readdir(d)) {
        const std::string name = e->d_name;
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const long pid = pid_of(name.substr(prefix.size()), host);
        if (pid < 0 || pid == long(::getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to ask
        const std::string full = dir + "/" + name;
        struct stat st {};
        if (::lstat(full.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
        if (::unlink(full.c_str()) == 0) ++removed;
    }
    ::closedir(d);
    return removed;
}

}  // namespace areal::format
