#include "view_bench.hpp"

#include "heatmap.hpp"
#include "image_io.hpp"
#include "session.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace areal::view {

namespace {

struct BenchMode {
    std::string label, file;
    RenderOptions options;
};

std::vector<BenchMode> bench_modes() {
    std::vector<BenchMode> m;
    auto add = [&](const std::string& label, const std::string& file, Mode mode, double delta,
                   int n, bool cover) {
        RenderOptions o;
        o.mode = mode;
        o.delta = delta;
        o.supersample = n;
        o.cover_only = cover;
        m.push_back({label, file, o});
    };
    add("point (1 sample)", "point", Mode::point, 0.05, 1, false);
    add("supersample 2x2", "ss2", Mode::supersample, 0.05, 2, false);
    add("supersample 4x4", "ss4", Mode::supersample, 0.05, 4, false);
    add("supersample 8x8", "ss8", Mode::supersample, 0.05, 8, false);
    add("areal delta 0.05", "areal_0.05", Mode::areal, 0.05, 1, false);
    add("areal delta 0.05, cover only", "cover_0.05", Mode::areal, 0.05, 1, true);
    add("areal delta 0.01", "areal_0.01", Mode::areal, 0.01, 1, false);
    add("exact (reference)", "exact", Mode::exact, 0, 1, false);
    return m;
}

}  // namespace

int run_bench(const std::string& out_dir, const std::vector<std::string>& scenes) {
    namespace fs = std::filesystem;
    fs::create_directories(out_dir);
    int width = 1024, height = 768;
    if (const char* s = std::getenv("AREAL_VIEW_BENCH_SIZE"))
        std::sscanf(s, "%dx%d", &width, &height);
    std::ofstream md(fs::path(out_dir) / "bench.md");
    md << "| scene | mode | wall s | CPU s | rays + quads s | integration s | quads | over bound | "
          "capped | RMSE vs exact |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const std::string& path : scenes) {
        auto session = load_session(path);
        const std::string name = fs::path(path).stem().string();
        const Camera cam = session->scene.camera.camera().resized(width, height);
        // Pack the textures first (the first areal frame packs them on the fly, to its
        // finest footprint) so that no timed frame includes packing. The small frame's
        // footprints are scaled back by the size ratio, as the window's coarse preview does
        // (RenderOptions::pack_footprint_scale), so the textures suit the timed view.
        Frame warm;
        RenderOptions quick;
        quick.mode = Mode::areal;
        quick.pack_footprint_scale = 64.0 / double(width);
        session->renderer->render(cam.resized(64, 48), quick, &warm);
        std::vector<Frame> frames;
        const std::vector<BenchMode> modes = bench_modes();
        for (const BenchMode& m : modes) {
            Frame f;
            session->renderer->render(cam, m.options, &f);
            std::fprintf(stderr, "%s %s: %.3f s\n", name.c_str(), m.label.c_str(),
                         f.stats.total_wall);
            write_frame(f, (fs::path(out_dir) / (name + "_" + m.file + ".png")).string());
            frames.push_back(std::move(f));
        }
        const Frame& exact = frames.back();
        for (std::size_t i = 0; i < modes.size(); ++i) {
            const FrameStats& s = frames[i].stats;
            char line[512];
            std::snprintf(line, sizeof line,
                          "| %s | %s | %.3f | %.3f | %.3f | %.3f | %llu | %llu | %llu | %.5f |\n",
                          name.c_str(), modes[i].label.c_str(), s.total_wall, s.total_cpu,
                          s.rays_wall + s.quads_wall, s.integrate_wall, (unsigned long long)s.quads,
                          (unsigned long long)s.relaxed, (unsigned long long)s.capped,
                          rmse(frames[i], exact));
            md << line;
            md.flush();
        }
        const HeatMap h = heat_map(frames[4], exact);
        write_frame(h.image, (fs::path(out_dir) / (name + "_heat_areal_0.05.png")).string());
    }
    std::fprintf(stderr, "wrote %s\n", (fs::path(out_dir) / "bench.md").string().c_str());
    return 0;
}

}  // namespace areal::view
