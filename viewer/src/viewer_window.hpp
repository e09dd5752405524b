// The interactive viewer: a GLFW window showing the frame, rendered progressively (a coarse
// frame first, then full resolution) on a worker thread so the window stays responsive.
#pragma once

#include "session.hpp"

#include <string>

namespace areal::view {

struct WindowOptions {
    RenderOptions render;
    Camera camera;
    /// > 0: after this many complete full-resolution frames, write the window's pixels to
    /// screenshot_path and close (for tests under Xvfb).
    int screenshot_after = 0;
    std::string screenshot_path;
};

/// The key list (for --help and the on-screen overlay).
const char* window_keys_help();

/// Runs the window until closed; returns the process exit code.
int run_window(Session& session, const WindowOptions& options);

}  // namespace areal::view
