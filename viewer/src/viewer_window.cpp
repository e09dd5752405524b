// The window: GLFW + legacy OpenGL (one textured quad, the frame's sRGB pixels 1:1), a worker
// thread that renders each view coarse (1/4 size) then full size and abandons a frame as
// soon as the view changes, and the key list drawn over the image with the built-in font.
#include "viewer_window.hpp"

#include "bitmap_font.hpp"
#include "heatmap.hpp"
#include "image_io.hpp"
#include "orbit.hpp"

#include <GLFW/glfw3.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

namespace areal::view {

namespace {

const char* KEYS =
    "window keys:\n"
    "  left drag  orbit around the look-at point   right drag  pan   wheel  zoom\n"
    "  1 point sampling   2 supersampling (N: [ and ])   3 areal   4 exact\n"
    "  + / -  delta x2 / /2   C  cover only on/off   H  heat-map (|mode - exact|)\n"
    "  S  save a screenshot (areal-view-N.png)   R  reset the camera   K  key list on/off\n"
    "  Q / Esc  quit\n";

const char* OVERLAY[] = {"1 POINT 2 SS ([ ] N) 3 AREAL 4 EXACT  +/- DELTA  C COVER  H HEAT",
                         "DRAG ORBIT  RIGHT PAN  WHEEL ZOOM  S SAVE  R RESET  K KEYS  Q QUIT"};

/// What the worker shows: sRGB bytes of one finished frame.
struct Shown {
    std::vector<std::uint8_t> rgb;
    int width = 0, height = 0;
    bool full = false;
    std::uint64_t generation = 0;
    FrameStats stats;
    double heat_scale = -1;
};

struct ViewState {
    Camera camera;
    RenderOptions render;
    bool heat = false;
};

class Worker {
  public:
    explicit Worker(Session& s) : m_session(s), m_thread([this] { loop(); }) {}
    ~Worker() {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_quit = true;
        }
        m_wake.notify_all();
        m_thread.join();
    }
    void submit(const ViewState& v) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_pending = v;
            m_has_pending = true;
            ++m_generation;
        }
        m_wake.notify_all();
    }
    /// The newest finished frame, if any since the last call.
    bool take(Shown* out) {
        std::lock_guard<std::mutex> lock(m_out_mutex);
        if (!m_fresh) return false;
        *out = m_shown;
        m_fresh = false;
        return true;
    }
    std::string error() {
        std::lock_guard<std::mutex> lock(m_out_mutex);
        return m_error;
    }

  private:
    void loop() {
        for (;;) {
            ViewState v;
            std::uint64_t gen = 0;
            {
                std::unique_lock<std::mutex> lock(m_mutex);
                m_wake.wait(lock, [&] { return m_quit || m_has_pending; });
                if (m_quit) return;
                v = m_pending;
                m_has_pending = false;
                gen = m_generation;
            }
            try {
                for (const bool full : {false, true}) {
                    const int w = full ? v.camera.width() : std::max(1, v.camera.width() / 4);
                    const int h = full ? v.camera.height() : std::max(1, v.camera.height() / 4);
                    if (!render_one(v, v.camera.resized(w, h), full, gen)) break;
                }
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(m_out_mutex);
                m_error = e.what();
            }
        }
    }

    bool render_one(const ViewState& v, const Camera& cam, bool full, std::uint64_t gen) {
        const Progress stale = [&](int, int) {
            std::lock_guard<std::mutex> lock(m_mutex);
            return m_generation == gen && !m_quit;
        };
        Frame frame;
        // The coarse frame's pixels are the full view's times the size ratio: scale its
        // footprints back so that a texture packed on the fly for it suits the full view.
        RenderOptions options = v.render;
        options.pack_footprint_scale = double(cam.height()) / double(v.camera.height());
        if (!m_session.renderer->render(cam, options, &frame, stale)) return false;
        Shown s;
        s.stats = frame.stats;
        if (v.heat) {
            RenderOptions exact = v.render;
            exact.mode = Mode::exact;
            Frame reference;
            if (!m_session.renderer->render(cam, exact, &reference, stale)) return false;
            HeatMap hm = heat_map(frame, reference);
            s.heat_scale = hm.scale;
            frame = std::move(hm.image);
        }
        s.rgb = to_srgb8(frame);
        s.width = frame.width;
        s.height = frame.height;
        s.full = full;
        s.generation = gen;
        std::lock_guard<std::mutex> lock(m_out_mutex);
        m_shown = std::move(s);
        m_fresh = true;
        glfwPostEmptyEvent();
        return true;
    }

    Session& m_session;
    std::mutex m_mutex, m_out_mutex;
    std::condition_variable m_wake;
    ViewState m_pending;
    bool m_has_pending = false, m_quit = false, m_fresh = false;
    std::uint64_t m_generation = 0;
    Shown m_shown;
    std::string m_error;
    std::thread m_thread;
};

void draw_overlay(std::vector<std::uint8_t>& rgb, int w, int h,
                  const std::vector<std::string>& lines) {
    auto put = [&](int x, int y, std::uint8_t v) {
        if (x < 0 || y < 0 || x >= w || y >= h) return;
        std::uint8_t* p = &rgb[3 * (std::size_t(y) * std::size_t(w) + std::size_t(x))];
        p[0] = p[1] = p[2] = v;
    };
    int y = 4;
    for (const std::string& line : lines) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                draw_text(line, 4 + dx, y + dy, 1, [&](int px, int py) { put(px, py, 0); });
        draw_text(line, 4, y, 1, [&](int px, int py) { put(px, py, 255); });
        y += GLYPH_H + 4;
    }
}

/// Reads the back buffer (what was just drawn) and writes it as an 8-bit PNG as it is
/// (the pixels are already sRGB-encoded).
bool save_window(int w, int h, const std::string& path) {
    std::vector<std::uint8_t> px(3 * std::size_t(w) * std::size_t(h));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, px.data());
    std::vector<std::uint8_t> flipped(px.size());
    const std::size_t row = 3 * std::size_t(w);
    for (int y = 0; y < h; ++y)
        std::copy_n(&px[std::size_t(h - 1 - y) * row], row, &flipped[std::size_t(y) * row]);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return false;
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    return out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, flipped.data()) &&
           out->close();
}

struct Input {
    Orbit orbit;
    Orbit home;
    ViewState view;
    bool changed = true, show_keys = true, save = false;
    bool left = false, right = false;
    double mx = 0, my = 0;
    int fb_w = 1, fb_h = 1;
};

void on_key(GLFWwindow* win, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    RenderOptions& r = in->view.render;
    switch (key) {
        case GLFW_KEY_1: r.mode = Mode::point; break;
        case GLFW_KEY_2: r.mode = Mode::supersample; break;
        case GLFW_KEY_3: r.mode = Mode::areal; break;
        case GLFW_KEY_4: r.mode = Mode::exact; break;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD: r.delta = std::min(0.5, r.delta * 2); break;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT: r.delta = std::max(1e-4, r.delta / 2); break;
        case GLFW_KEY_LEFT_BRACKET: r.supersample = std::max(1, r.supersample - 1); break;
        case GLFW_KEY_RIGHT_BRACKET: r.supersample = std::min(32, r.supersample + 1); break;
        case GLFW_KEY_C: r.cover_only = !r.cover_only; break;
        case GLFW_KEY_H: in->view.heat = !in->view.heat; break;
        case GLFW_KEY_R: in->orbit = in->home; break;
        case GLFW_KEY_K: in->show_keys = !in->show_keys; return;  // redraw only
        case GLFW_KEY_S: in->save = true; return;
        case GLFW_KEY_Q:
        case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(win, GLFW_TRUE); return;
        default: return;
    }
    in->changed = true;
}

void on_button(GLFWwindow* win, int button, int action, int) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    const bool down = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) in->left = down;
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) in->right = down;
    glfwGetCursorPos(win, &in->mx, &in->my);
}

void on_move(GLFWwindow* win, double x, double y) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    const double dx = x - in->mx, dy = y - in->my;
    in->mx = x, in->my = y;
    if (in->left) in->orbit.rotate(dx, dy), in->changed = true;
    else if (in->right) in->orbit.pan(dx, dy, in->fb_h), in->changed = true;
}

void on_scroll(GLFWwindow* win, double, double dy) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    in->orbit.zoom(dy);
    in->changed = true;
}

void draw_texture(GLuint tex, const Shown& s, bool show_keys, int fb_w, int fb_h) {
    std::vector<std::uint8_t> rgb = s.rgb;
    if (show_keys && s.full) {
        std::vector<std::string> lines(std::begin(OVERLAY), std::end(OVERLAY));
        if (s.heat_scale >= 0) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "HEAT-MAP SCALE 0 - %.3g", s.heat_scale);
            lines.push_back(buf);
        }
        draw_overlay(rgb, s.width, s.height, lines);
    }
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, s.width, s.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 rgb.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);  // image row 0 at the top of the window
    glTexCoord2f(0, 1), glVertex2f(-1, -1);
    glTexCoord2f(1, 1), glVertex2f(1, -1);
    glTexCoord2f(1, 0), glVertex2f(1, 1);
    glTexCoord2f(0, 0), glVertex2f(-1, 1);
    glEnd();
}

std::string title_of(const ViewState& v, const Shown& s) {
    char buf[256];
    const RenderOptions& r = v.render;
    std::snprintf(
        buf, sizeof buf, "areal-view  %s%s%s  delta %.4g%s  %.3f s%s  (keys: --help, K)",
        mode_name(r.mode),
        r.mode == Mode::supersample
            ? (" " + std::to_string(r.supersample) + "x" + std::to_string(r.supersample)).c_str()
            : "",
        v.heat ? " heat-map" : "", r.delta, r.cover_only ? " cover-only" : "", s.stats.total_wall,
        s.full ? "" : " (coarse)");
    return buf;
}

}  // namespace

const char* window_keys_help() { return KEYS; }

int run_window(Session& session, const WindowOptions& opt) {
    glfwSetErrorCallback([](int code, const char* what) {
        std::fprintf(stderr, "areal-view: GLFW error %d: %s\n", code, what);
    });
    if (!glfwInit()) {
        std::fprintf(stderr, "areal-view: error: cannot open a window (no display?)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    GLFWwindow* win =
        glfwCreateWindow(opt.camera.width(), opt.camera.height(), "areal-view", nullptr, nullptr);
    if (!win) {
        glfwTerminate();
        std::fprintf(stderr, "areal-view: error: cannot create an OpenGL 2.1 window\n");
        return 1;
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);
    Input in{Orbit(opt.camera, session.scene.camera.look_at),
             Orbit(opt.camera, session.scene.camera.look_at),
             ViewState{opt.camera, opt.render, false}};
    in.show_keys = opt.screenshot_after == 0;
    glfwSetWindowUserPointer(win, &in);
    glfwSetKeyCallback(win, on_key);
    glfwSetMouseButtonCallback(win, on_button);
    glfwSetCursorPosCallback(win, on_move);
    glfwSetScrollCallback(win, on_scroll);
    GLuint tex = 0;
    glGenTextures(1, &tex);

    int code = 0, full_frames = 0, shots = 0;
    bool first = true;
    Shown shown;
    {
        Worker worker(session);
        while (!glfwWindowShouldClose(win)) {
            glfwGetFramebufferSize(win, &in.fb_w, &in.fb_h);
            const int w = std::max(1, in.fb_w), h = std::max(1, in.fb_h);
            if (in.changed || in.view.camera.width() != w || in.view.camera.height() != h) {
                // The first view is the scene's own camera exactly; later ones come from the orbit.
                in.view.camera = first ? opt.camera.resized(w, h) : in.orbit.camera(w, h);
                first = false;
                in.changed = false;
                worker.submit(in.view);
            }
            const bool fresh = worker.take(&shown);
            if (!worker.error().empty()) {
                std::fprintf(stderr, "areal-view: error: %s\n", worker.error().c_str());
                code = 1;
                break;
            }
            if (shown.width > 0 && (fresh || in.save)) {
                draw_texture(tex, shown, in.show_keys, in.fb_w, in.fb_h);
                if (fresh) glfwSetWindowTitle(win, title_of(in.view, shown).c_str());
                if (fresh && shown.full) ++full_frames;
                if (opt.screenshot_after > 0 && fresh && shown.full &&
                    full_frames >= opt.screenshot_after) {
                    const bool ok = save_window(in.fb_w, in.fb_h, opt.screenshot_path);
                    std::fprintf(stderr, "%s %s\n", ok ? "wrote" : "could not write",
                                 opt.screenshot_path.c_str());
                    code = ok ? 0 : 1;
                    break;
                }
                if (in.save) {
                    const std::string path = "areal-view-" + std::to_string(++shots) + ".png";
                    std::fprintf(stderr, "%s %s\n",
                                 save_window(in.fb_w, in.fb_h, path) ? "wrote" : "could not write",
                                 path.c_str());
                    in.save = false;
                }
                glfwSwapBuffers(win);
            }
            glfwWaitEventsTimeout(0.05);
        }
    }
    glDeleteTextures(1, &tex);
    glfwDestroyWindow(win);
    glfwTerminate();
    return code;
}

}  // namespace areal::view
