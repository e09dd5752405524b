#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace areal::view {

ProgressBar::ProgressBar(bool enabled)
    : m_enabled(enabled && ::isatty(2)),
      m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {}

Progress ProgressBar::callback() {
    if (!m_enabled) return {};
    return [this](int done, int total) {
        std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
        if (!lock.owns_lock()) return true;
        const auto now = std::chrono::steady_clock::now();
        if (now - m_start < std::chrono::seconds(1)) return true;
        if (now - m_last < std::chrono::milliseconds(100) && done != total) return true;
        m_last = now;
        constexpr int WIDTH = 40;
        const int filled = total > 0 ? done * WIDTH / total : WIDTH;
        std::fprintf(stderr, "\r[%s%s] %3d%% integrating",
                     std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(WIDTH - filled), '.').c_str(),
                     total > 0 ? done * 100 / total : 100);
        std::fflush(stderr);
        m_drawn = true;
        return true;
    };
}

void ProgressBar::finish() {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_drawn) std::fprintf(stderr, "\r%s\r", std::string(64, ' ').c_str());
    m_drawn = false;
}

}  // namespace areal::view
