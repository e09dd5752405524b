#include "cli.hpp"

#include "heatmap.hpp"
#include "image_io.hpp"
#include "progress_bar.hpp"
#include "session.hpp"
#include "view_bench.hpp"
#include "viewer_window.hpp"

#include <GLFW/glfw3.h>
#include <draco/core/draco_version.h>
#include <embree3/rtcore.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace areal::view {

namespace {

constexpr int EXIT_USAGE = 2;

const char* USAGE =
    "usage: areal-view SCENE.json [-o FRAME.exr|png] [options]   render headless\n"
    "       areal-view SCENE.json --window [options]             interactive window\n"
    "       areal-view --bench OUT_DIR SCENE.json...             frame times and errors\n"
    "       areal-view --compare A.png B.png [--max-diff X] [--max-rmse Y] [--diff-out D.png]\n"
    "       areal-view --version | --help\n"
    "\n"
    "Ray traces the scene with Embree through every pixel corner and filters its textures by\n"
    "exact area integration of each pixel's footprint (libareal).\n"
    "\n"
    "options:\n"
    "  -o, --output PATH     write the frame (.exr linear half float, .png 8-bit sRGB)\n"
    "  --mode M              point | ss | areal | exact (default areal)\n"
    "  --ss N                N x N samples per pixel for --mode ss (default 4)\n"
    "  --delta D             relative area error bound of the cover, > 0 (default 0.05)\n"
    "  --cover-only          areal mode: always the article's cover (no exact shortcut)\n"
    "  --size WxH            override the scene camera's resolution\n"
    "  --depth N             silhouette subdivision depth, 0..6 (default 3)\n"
    "  --budget N            areal mode: cover fragments per footprint before its delta is\n"
    "                        relaxed (horizon rows), 8..65536 (default 1024)\n"
    "  --heatmap             write |frame - exact| as a heat-map with its scale\n"
    "  --heat-scale X        fixed heat-map scale (default: the frame's maximum)\n"
    "  --quiet               no timings, footprints or progress bar\n"
    "  --pack-full-depth     pack images/SVGs on the fly at full depth (not to the view's\n"
    "                        finest footprint)\n"
    "  --window              open the interactive viewer\n"
    "  --screenshot-after N  window: after N complete full-resolution frames, save the\n"
    "                        window's pixels to -o and exit (for tests)\n"
    "\n";

struct Args {
    std::string scene, output, bench_dir;
    std::vector<std::string> bench_scenes;
    RenderOptions render;
    int width = 0, height = 0;
    bool heatmap = false, quiet = false, window = false, full_depth = false;
    double heat_scale = 0;
    int screenshot_after = 0;
};

[[noreturn]] void usage_error(const std::string& what) {
    std::fprintf(stderr, "areal-view: error: %s (try --help)\n", what.c_str());
    std::exit(EXIT_USAGE);
}

double parse_double(const char* s, const char* opt) {
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(v))
        usage_error(std::string(opt) + ": expected a number, got '" + s + "'");
    return v;
}

int parse_int(const char* s, const char* opt, int lo, int hi) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < lo || v > hi)
        usage_error(std::string(opt) + ": expected an integer in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "], got '" + s + "'");
    return int(v);
}

Args parse_args(int argc, char** argv) {
    Args a;
    auto value = [&](int& i, const char* opt) -> const char* {
        if (i + 1 >= argc) usage_error(std::string(opt) + " needs a value");
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "-o" || arg == "--output") a.output = value(i, "-o");
        else if (arg == "--mode") {
            const char* m = value(i, "--mode");
            if (!parse_mode(m, &a.render.mode))
                usage_error(std::string("--mode: expected point, ss, areal or exact, got '") + m +
                            "'");
        } else if (arg == "--ss") a.render.supersample = parse_int(value(i, "--ss"), "--ss", 1, 64);
        else if (arg == "--delta") {
            a.render.delta = parse_double(value(i, "--delta"), "--delta");
            if (!(a.render.delta > 0))
                usage_error("--delta: expected a number > 0 (use --mode exact for 0)");
        } else if (arg == "--cover-only") a.render.cover_only = true;
        else if (arg == "--size") {
            const char* s = value(i, "--size");
            int w = 0, h = 0;
            char x = 0, extra = 0;
            if (std::sscanf(s, "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
                w <= 0 || h <= 0 || w > 16384 || h > 16384)
                usage_error(std::string("--size: expected WxH (1..16384), got '") + s + "'");
            a.width = w, a.height = h;
        } else if (arg == "--budget")
            a.render.fragment_budget = parse_int(value(i, "--budget"), "--budget", 8, 65536);
        else if (arg == "--depth")
            a.render.silhouette_depth = parse_int(value(i, "--depth"), "--depth", 0, 6);
        else if (arg == "--heatmap") a.heatmap = true;
        else if (arg == "--heat-scale") {
            a.heat_scale = parse_double(value(i, "--heat-scale"), "--heat-scale");
            if (!(a.heat_scale > 0)) usage_error("--heat-scale: expected a number > 0");
        } else if (arg == "--quiet") a.quiet = true;
        else if (arg == "--pack-full-depth") a.full_depth = true;
        else if (arg == "--window") a.window = true;
        else if (arg == "--screenshot-after")
            a.screenshot_after =
                parse_int(value(i, "--screenshot-after"), "--screenshot-after", 1, 1000);
        else if (arg == "--bench") {
            a.bench_dir = value(i, "--bench");
            for (++i; i < argc; ++i) a.bench_scenes.push_back(argv[i]);
        } else if (!arg.empty() && arg[0] == '-') usage_error("unknown option '" + arg + "'");
        else if (a.scene.empty()) a.scene = arg;
        else usage_error("more than one scene given ('" + a.scene + "', '" + arg + "')");
    }
    return a;
}

int print_version() {
    RTCDevice device = rtcNewDevice("threads=1");
    if (device == nullptr) {
        std::fprintf(stderr, "areal-view: error: Embree could not create a device (code %d)\n",
                     int(rtcGetDeviceError(nullptr)));
        return 1;
    }
    const long long embree = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION);
    rtcReleaseDevice(device);
    std::printf("areal-view 0.1.0\n");
    std::printf("  Embree %lld.%lld.%lld\n", embree / 10000, (embree / 100) % 100, embree % 100);
    std::printf("  GLFW %s\n", glfwGetVersionString());
    std::printf("  Draco %s\n", draco::kDracoVersion);
    return 0;
}

Camera camera_of(const Session& s, const Args& a) {
    Camera cam = s.scene.camera.camera();
    if (a.width > 0) cam = cam.resized(a.width, a.height);
    return cam;
}

/// --compare: linear-light difference of two images; exit 0 within the bounds, 1 outside
/// (writing the heat-map of the difference to --diff-out if given), 2 on bad usage.
int run_compare(int argc, char** argv) {
    std::vector<std::string> files;
    double max_diff = INFINITY, max_rmse = INFINITY;
    std::string diff_out;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto next = [&]() -> const char* {
            if (i + 1 >= argc) usage_error(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--max-diff") max_diff = parse_double(next(), "--max-diff");
        else if (arg == "--max-rmse") max_rmse = parse_double(next(), "--max-rmse");
        else if (arg == "--diff-out") diff_out = next();
        else if (!arg.empty() && arg[0] == '-')
            usage_error("--compare: unknown option '" + arg + "'");
        else files.push_back(arg);
    }
    if (files.size() != 2) usage_error("--compare needs exactly two images");
    const Frame a = read_frame(files[0]), b = read_frame(files[1]);
    if (a.width != b.width || a.height != b.height) {
        std::fprintf(stderr, "compare: sizes differ: %dx%d vs %dx%d\n", a.width, a.height, b.width,
                     b.height);
        return 1;
    }
    const HeatMap h = heat_map(a, b);
    const bool ok = h.max_diff <= max_diff && h.rmse <= max_rmse;
    std::printf(
        "compare %s %s: max |difference| %.6g (bound %.6g), RMSE %.6g (bound %.6g), linear: %s\n",
        files[0].c_str(), files[1].c_str(), h.max_diff, max_diff, h.rmse, max_rmse,
        ok ? "ok" : "OUTSIDE");
    if (!ok && !diff_out.empty()) {
        write_frame(h.image, diff_out);
        std::printf("difference heat-map (scale 0 .. %.4g): %s\n", h.scale, diff_out.c_str());
    }
    return ok ? 0 : 1;
}

int run_headless(const Args& a) {
    if (a.output.empty()) usage_error("no output: give -o FRAME.png|exr (or --window)");
    auto session = load_session(a.scene);
    session->textures->set_full_depth(a.full_depth);
    const Camera cam = camera_of(*session, a);
    ProgressBar bar(!a.quiet);
    Frame frame;
    session->renderer->render(cam, a.render, &frame, bar.callback());
    bar.finish();
    if (!a.quiet) {
        print_timings(frame.stats, a.render, stderr);
        print_footprints(*session, frame.stats, stderr);
    }
    if (a.heatmap) {
        RenderOptions exact = a.render;
        exact.mode = Mode::exact;
        Frame reference;
        ProgressBar reference_bar(!a.quiet);  // the exact frame is often the long one
        session->renderer->render(cam, exact, &reference, reference_bar.callback());
        reference_bar.finish();
        const HeatMap h = heat_map(frame, reference, a.heat_scale);
        if (!a.quiet)
            std::fprintf(
                stderr,
                "heat-map: |%s - exact|, max over RGB, linear; scale 0 .. %.4g; RMSE %.4g\n",
                mode_name(a.render.mode), h.scale, h.rmse);
        write_frame(h.image, a.output);
    } else {
        write_frame(frame, a.output);
    }
    if (!a.quiet) std::fprintf(stderr, "wrote %s\n", a.output.c_str());
    return frame.stats.refused ? 3 : 0;
}

}  // namespace

int run_cli(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) return print_version();
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::fputs(USAGE, stdout);
        std::fputs(window_keys_help(), stdout);
        return 0;
    }
    if (argc >= 2 && std::strcmp(argv[1], "--compare") == 0) {
        try {
            return run_compare(argc, argv);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "areal-view: error: %s\n", e.what());
            return 2;
        }
    }
    const Args a = parse_args(argc, argv);
    try {
        if (!a.bench_dir.empty()) {
            if (a.bench_scenes.empty()) usage_error("--bench needs OUT_DIR and scene files");
            return run_bench(a.bench_dir, a.bench_scenes);
        }
        if (a.scene.empty()) usage_error("no scene file given");
        if (a.window) {
            auto session = load_session(a.scene);
            WindowOptions w;
            w.render = a.render;
            w.camera = camera_of(*session, a);
            w.screenshot_after = a.screenshot_after;
            w.screenshot_path = a.output;
            return run_window(*session, w);
        }
        return run_headless(a);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "areal-view: error: %s\n", e.what());
        return 1;
    }
}

}  // namespace areal::view
