#include "stderr_filter.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

// The sanitizer runtimes' public hook (sanitizer/common_interface_defs.h), present only in a
// sanitized build: weak, so an ordinary build links without it.
extern "C" void __sanitizer_set_report_fd(void* fd) __attribute__((weak));

namespace areal::packer {

namespace {

std::mutex g_mutex;
int g_depth = 0;
int g_saved = -1;    // the real stderr while capturing
int g_capture = -1;  // the in-memory file descriptor 2 points at

void write_all(int fd, const char* p, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w <= 0) return;
        p += w;
        n -= std::size_t(w);
    }
}

void begin() {
    std::fflush(stderr);
    g_saved = ::dup(2);
    g_capture = ::memfd_create("areal-stderr", MFD_CLOEXEC);
    if (g_saved < 0 || g_capture < 0 || ::dup2(g_capture, 2) < 0) {
        if (g_saved >= 0) ::close(g_saved);
        if (g_capture >= 0) ::close(g_capture);
        g_saved = g_capture = -1;
        return;
    }
    if (__sanitizer_set_report_fd)
        __sanitizer_set_report_fd(reinterpret_cast<void*>(std::intptr_t(g_saved)));
}

void end() {
    if (g_saved < 0) return;
    std::fflush(stderr);
    ::dup2(g_saved, 2);
    if (__sanitizer_set_report_fd) __sanitizer_set_report_fd(reinterpret_cast<void*>(2));
    ::close(g_saved);
    g_saved = -1;
    // Replay what was captured, line by line, without what duplicates our own message.
    std::string text;
    char buf[4096];
    ::lseek(g_capture, 0, SEEK_SET);
    for (ssize_t r; (r = ::read(g_capture, buf, sizeof buf)) > 0 && text.size() < (1u << 20);)
        text.append(buf, std::size_t(r));
    ::close(g_capture);
    g_capture = -1;
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t eol = text.find('\n', at);
        eol = eol == std::string::npos ? text.size() : eol + 1;
        if (!is_duplicate_library_error(text.data() + at, eol - at))
            write_all(2, text.data() + at, eol - at);
        at = eol;
    }
}

}  // namespace

bool is_duplicate_library_error(const char* line, unsigned long length) noexcept {
    static const char PREFIX[] = "libpng error: ";
    return length >= sizeof PREFIX - 1 && std::memcmp(line, PREFIX, sizeof PREFIX - 1) == 0;
}

StderrFilter::StderrFilter() {
    const std::lock_guard<std::mutex> lock(g_mutex);
    if (g_depth++ == 0) begin();
}

StderrFilter::~StderrFilter() {
    const std::lock_guard<std::mutex> lock(g_mutex);
    if (--g_depth == 0) end();
}

}  // namespace areal::packer
