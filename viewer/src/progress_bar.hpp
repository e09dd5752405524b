// A progress bar on stderr for frames that take more than a second, only when stderr is a
// terminal (never in logs or pipes). Safe to call from many threads at once.
#pragma once

#include "render.hpp"

#include <chrono>
#include <mutex>

namespace areal::view {

class ProgressBar {
  public:
    explicit ProgressBar(bool enabled);
    /// The callback for Renderer::render (never cancels).
    Progress callback();
    /// Clears the bar's line if it was drawn.
    void finish();

  private:
    bool m_enabled;
    bool m_drawn = false;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_last;
    std::mutex m_mutex;
};

}  // namespace areal::view
