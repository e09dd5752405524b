#include "render.hpp"

#include "cells.hpp"
#include "exact_pieces.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <numeric>
#include <type_traits>

#include <sys/mman.h>
#include <time.h>

namespace areal::view {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The frame's corner hits in one anonymous mapping, in 2 MiB pages where the kernel offers
/// them (MADV_HUGEPAGE): at 1024 x 768 the grid is ~60 MB, and paging it in 4 KiB at a time
/// cost more CPU than tracing it. Elements are constructed by the tracing threads.
class HitGrid {
  public:
    explicit HitGrid(std::size_t count)
        : m_bytes(std::max<std::size_t>(1, count) * sizeof(SurfaceHit)) {
        static_assert(std::is_trivially_destructible<SurfaceHit>::value, "no destructors run");
        m_data = mmap(nullptr, m_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (m_data == MAP_FAILED) throw std::bad_alloc();
        (void)madvise(m_data, m_bytes, MADV_HUGEPAGE);  // a hint: 4 KiB pages otherwise
    }
    ~HitGrid() { munmap(m_data, m_bytes); }
    HitGrid(const HitGrid&) = delete;
    HitGrid& operator=(const HitGrid&) = delete;
    void set(std::size_t i, const SurfaceHit& h) {
        new (static_cast<SurfaceHit*>(m_data) + i) SurfaceHit(h);
    }
    const SurfaceHit& operator[](std::size_t i) const {
        return static_cast<const SurfaceHit*>(m_data)[i];
    }

  private:
    std::size_t m_bytes;
    void* m_data;
};

/// CPU time of the whole process (all threads), seconds.
double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// Estimated cost of a footprint, in cover fragments at `delta` > 0 (eq. 9 gives the strip
/// width l(k) ~ 2 delta S / P; the cheaper strip set has about min(extent) / l(k) strips).
double estimated_work(const QuadJob& j, double delta) {
    double x0 = j.corners[0].x, x1 = x0, y0 = j.corners[0].y, y1 = y0, perimeter = 0, a2 = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const Vec2 p = j.corners[k], q = j.corners[(k + 1) % 4];
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
        y1 = std::max(y1, p.y);
        perimeter += std::hypot(q.x - p.x, q.y - p.y);
        a2 += p.x * q.y - q.x * p.y;
    }
    const double area = std::fabs(a2) / 2;
    if (!(area > 0)) return 0;  // a point sample
    return std::min(x1 - x0, y1 - y0) * perimeter / (2 * delta * area);
}

struct GroupResult {
    std::uint64_t relaxed = 0, capped = 0, pieces = 0;
    double relaxed_delta_max = 0;
};

/// How one footprint is integrated (docs/VIEWER.md "Integration").
enum class Path : char {
    batch,    ///< within the work bound: one integrate_quads batch, as asked
    relaxed,  ///< over it: the runtime's cover at the delta the budget reaches (<= 1)
    capped,   ///< so far over that even delta 1 is out of reach: the runtime's finest
              ///< cover within CAPPED_FRAGMENTS (QuadOptions::max_fragments)
    pieces,   ///< exact mode, over the runtime's exact bound: exact_in_pieces
};

/// The exact mode's capped footprints (over EXACT_TOTAL_WORK): the cover at this delta within
/// this many fragments, 128 times the areal mode's, as befits the reference.
constexpr double EXACT_CAPPED_DELTA = 1e-3;
constexpr std::uint64_t EXACT_CAPPED_FRAGMENTS = 4096;
/// A relaxed footprint's fragments at most, per fragment of the budget: its delta is chosen
/// for about `budget` (bounding) fragments, so this only bounds a call whose estimate was low.
constexpr double RELAXED_FRAGMENTS_FACTOR = 4;
/// Quads per integrate_quads call: rows are split so that a row of expensive footprints
/// (the horizon's) spreads over every core instead of holding one.
constexpr std::size_t BATCH_CHUNK = 128;

/// Integrates one object's jobs of a row: the ordinary footprints in batches, those over the
/// work bound one call each (Path). A batch the runtime refuses is redone quad by quad so
/// that only the refused quads lose their colour (counted, drawn in REFUSED_RGB), never the
/// frame. The work is spread over the cores (nested in the rows' parallel loop); each result
/// has its own slot, so the output does not depend on the thread count.
GroupResult integrate_group(const Texture& texture, const QuadOptions& options, double budget,
                            const std::vector<const QuadJob*>& jobs, std::vector<Rgba>& colours,
                            std::vector<char>& ok) {
    GroupResult out;
    const int depth = texture.info().tree_depth;
    const bool exact = options.delta == 0;
    std::vector<std::size_t> normal, heavy;
    std::vector<Path> path(jobs.size(), Path::batch);
    std::vector<double> used_delta(jobs.size(), options.delta);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        if (exact) {
            // A boundary longer than one runtime call should walk is cut into pieces; one too
            // long even for that (a corner ray a hair below the horizon) gets a capped cover.
            const double work = exact_work(jobs[i]->corners, depth);
            if (work > EXACT_PIECE_WORK)
                path[i] = work <= EXACT_TOTAL_WORK && convex_quad(jobs[i]->corners) ? Path::pieces
                                                                                    : Path::capped;
            used_delta[i] = path[i] == Path::capped ? EXACT_CAPPED_DELTA : 0.0;
        } else {
            const double work = estimated_work(*jobs[i], options.delta);
            if (work > budget) {
                // Capped only where the runtime's exact fallback is out of its reach too
                // (its bound is EXACT_PIECE_WORK): below that, a capped call would take the
                // exact integral, up to ~1 ms, where the relaxed cover takes ~50 us.
                const double relaxed = options.delta * work / budget;
                path[i] = relaxed <= 1 || exact_work(jobs[i]->corners, depth) <= EXACT_PIECE_WORK
                              ? Path::relaxed
                              : Path::capped;
                used_delta[i] = std::min(1.0, relaxed);
            }
        }
        (path[i] == Path::batch ? normal : heavy).push_back(i);
    }
    colours.assign(jobs.size(), Rgba{});
    ok.assign(jobs.size(), 1);
    // Per chunk, corners and results live on the worker's stack (~25 KB): a frame's worth of
    // QuadResults (~150 bytes each) allocated per row cost more in page faults than the
    // runtime spends on the quads of the frame's ordinary rows.
    const std::size_t chunks = (normal.size() + BATCH_CHUNK - 1) / BATCH_CHUNK;
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        const std::size_t first = c * BATCH_CHUNK;
        const std::size_t count = std::min(BATCH_CHUNK, normal.size() - first);
        std::array<Vec2, 4 * BATCH_CHUNK> corners;
        std::array<QuadResult, BATCH_CHUNK> batch;
        for (std::size_t n = 0; n < count; ++n)
            std::copy(jobs[normal[first + n]]->corners.begin(),
                      jobs[normal[first + n]]->corners.end(), &corners[4 * n]);
        if (texture.integrate_quads(corners.data(), count, options, batch.data()) != Status::ok)
            for (std::size_t n = 0; n < count; ++n)
                ok[normal[first + n]] =
                    texture.integrate_quad(&corners[4 * n], options, &batch[n]) == Status::ok;
        for (std::size_t n = 0; n < count; ++n) colours[normal[first + n]] = batch[n].color;
    });
    tbb::parallel_for(std::size_t(0), heavy.size(), [&](std::size_t h) {
        const std::size_t i = heavy[h];
        QuadOptions o = options;
        QuadResult result;
        Status s = Status::ok;
        switch (path[i]) {
            case Path::relaxed:
                // The runtime's own choice (balanced fragments, or the exact integral where
                // that is cheaper) at the relaxed delta, its exact fallback declined: the
                // budget bounds the call, RELAXED_FRAGMENTS_FACTOR x budget at worst (capped,
                // its achieved error in area_error). --cover-only keeps the article's cover.
                o.delta = std::max(used_delta[i], options.delta);
                o.exact_fallback = false;
                o.max_fragments = std::uint64_t(RELAXED_FRAGMENTS_FACTOR * budget);
                s = texture.integrate_quad(jobs[i]->corners.data(), o, &result);
                break;
            case Path::capped:
                o.cover_only = false;
                o.delta = std::max(options.delta, exact ? EXACT_CAPPED_DELTA : 0.0);
                o.max_fragments = exact ? EXACT_CAPPED_FRAGMENTS : CAPPED_FRAGMENTS;
                s = texture.integrate_quad(jobs[i]->corners.data(), o, &result);
                break;
            case Path::pieces:
                s = exact_in_pieces(texture, jobs[i]->corners, o, depth, &result);
                break;
            case Path::batch: break;
        }
        ok[i] = s == Status::ok;
        colours[i] = result.color;
    });
    for (const std::size_t i : heavy) {
        if (path[i] == Path::pieces) {
            ++out.pieces;
            continue;
        }
        ++(path[i] == Path::relaxed ? out.relaxed : out.capped);
        out.relaxed_delta_max = std::max(out.relaxed_delta_max, used_delta[i]);
    }
    return out;
}

QuadOptions options_for(const SceneObject& o, const RenderOptions& r) {
    QuadOptions q;
    q.wrap_u = o.wrap_u;
    q.wrap_v = o.wrap_v;
    q.border = o.border;
    q.delta = r.mode == Mode::areal ? r.delta : 0.0;
    q.cover_only = r.mode == Mode::areal && r.cover_only;
    return q;
}

}  // namespace

const char* mode_name(Mode m) {
    switch (m) {
        case Mode::point: return "point";
        case Mode::supersample: return "supersample";
        case Mode::areal: return "areal";
        case Mode::exact: return "exact";
    }
    return "?";
}

bool parse_mode(const std::string& s, Mode* m) {
    if (s == "point") *m = Mode::point;
    else if (s == "ss" || s == "supersample") *m = Mode::supersample;
    else if (s == "areal") *m = Mode::areal;
    else if (s == "exact") *m = Mode::exact;
    else return false;
    return true;
}

namespace {

/// Stage 3 for one row: the runtime integrates each object's jobs, then the row is
/// composited over the background (colours are premultiplied).
struct RowResult {
    std::uint64_t refused = 0, relaxed = 0, capped = 0, pieces = 0;
    double relaxed_delta_max = 0;
};

/// Adds weight x (premultiplied colour over the background) to an accumulating pixel.
void composite(const Rgba& c, const double* bg, double weight, double* px) {
    const double under = 1 - c.a;
    px[0] += weight * (c.r + under * bg[0]);
    px[1] += weight * (c.g + under * bg[1]);
    px[2] += weight * (c.b + under * bg[2]);
}

RowResult integrate_row(const SceneDescription& scene, TextureSet& textures,
                        const RenderOptions& options, const RowWork& row, float* out, int width) {
    std::vector<double> rgb(3 * std::size_t(width), 0.0);
    const double* bg = scene.background;
    for (int x = 0; x < width; ++x)
        for (int k = 0; k < 3; ++k)
            rgb[3 * std::size_t(x) + std::size_t(k)] = row.background[std::size_t(x)] * bg[k];
    RowResult rr;
    std::vector<const QuadJob*> group;
    std::vector<Rgba> colours;
    std::vector<char> ok;
    for (std::size_t obj = 0; obj < scene.objects.size(); ++obj) {
        group.clear();
        for (const QuadJob& j : row.jobs)
            if (std::size_t(j.object) == obj) group.push_back(&j);
        if (group.empty()) continue;
        const SceneObject& o = scene.objects[obj];
        const Texture& tex = *textures.get(o.texture).texture;
        const GroupResult g = integrate_group(tex, options_for(o, options), options.fragment_budget,
                                              group, colours, ok);
        rr.relaxed += g.relaxed;
        rr.capped += g.capped;
        rr.pieces += g.pieces;
        rr.relaxed_delta_max = std::max(rr.relaxed_delta_max, g.relaxed_delta_max);
        for (std::size_t i = 0; i < group.size(); ++i) {
            double* px = &rgb[3 * std::size_t(group[i]->pixel)];
            const double w = group[i]->weight;
            if (!ok[i]) {
                ++rr.refused;
                for (int k = 0; k < 3; ++k) px[k] += w * REFUSED_RGB[k];
                continue;
            }
            composite(colours[i], bg, w, px);
        }
    }
    for (const PolygonJob& p : row.polygons) {
        const SceneObject& o = scene.objects[std::size_t(p.object)];
        const Texture& tex = *textures.get(o.texture).texture;
        double* px = &rgb[3 * std::size_t(p.pixel)];
        AreaIntegral a;
        if (tex.integrate_polygon(p.points.data(), p.points.size(), options_for(o, options), &a) !=
                Status::ok ||
            !(a.area > 0)) {
            ++rr.refused;
            for (int k = 0; k < 3; ++k) px[k] += p.weight * REFUSED_RGB[k];
            continue;
        }
        const Rgba mean{a.integral.r / a.area, a.integral.g / a.area, a.integral.b / a.area,
                        a.integral.a / a.area};
        composite(mean, bg, p.weight, px);
    }
    for (std::size_t i = 0; i < rgb.size(); ++i) out[i] = float(rgb[i]);
    return rr;
}

}  // namespace

bool Renderer::render(const Camera& camera, const RenderOptions& options, Frame* frame,
                      const Progress& progress) const {
    const auto t_start = Clock::now();
    const double cpu_start = process_cpu_seconds();
    const int W = camera.width(), H = camera.height();
    frame->width = W;
    frame->height = H;
    frame->rgb.assign(3 * std::size_t(W) * std::size_t(H), 0.0f);
    FrameStats& st = frame->stats;
    st = FrameStats{};
    const std::size_t texture_count = m_scene.textures.size();
    st.finest.assign(texture_count, FinestFootprint{});
    const CellBuilder builder(m_scene, m_tracer, camera, std::max(0, options.silhouette_depth));
    std::vector<RowWork> rows;
    rows.resize(std::size_t(H));
    for (RowWork& r : rows) {
        r.background.assign(std::size_t(W), 0.0);
        r.finest.assign(texture_count, FinestFootprint{});
    }
    const bool areal_like = options.mode == Mode::areal || options.mode == Mode::exact;

    // Stage 1: the (W+1)(H+1) corner rays, each shared by the four pixels around it.
    const CornerIndex index{W, H};
    std::unique_ptr<HitGrid> grid;
    if (areal_like) {
        const auto t0 = Clock::now();
        grid = std::make_unique<HitGrid>(index.count());
        tbb::parallel_for(0, H + 1, [&](int j) {
            for (int i = 0; i <= W; ++i)
                grid->set(index(i, j), m_tracer.trace(camera.corner_ray(i, j)));
        });
        st.rays = index.count();
        st.rays_wall = seconds_since(t0);
    }

    // Stage 2: quads per pixel (or point samples per sub-pixel for the sampling modes). The
    // sampling modes integrate each row as soon as it is built (N^2 jobs per pixel would not
    // fit in memory for a whole frame); their stage times are then split in proportion to
    // the threads' time in tracing and in the runtime.
    const bool fused = !areal_like;
    if (fused)
        for (std::size_t t = 0; t < texture_count; ++t) (void)m_textures.get(int(t), 0);
    std::vector<RowResult> row_results(static_cast<std::size_t>(H));
    std::vector<double> trace_s(static_cast<std::size_t>(H)),
        integrate_s(static_cast<std::size_t>(H));
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    const auto t1 = Clock::now();
    const int n = options.mode == Mode::supersample ? std::max(1, options.supersample) : 1;
    tbb::parallel_for(0, H, [&](int j) {
        if (cancelled.load(std::memory_order_relaxed)) return;
        RowWork& row = rows[std::size_t(j)];
        const auto r0 = Clock::now();
        if (areal_like) row.jobs.reserve(std::size_t(W));
        for (int i = 0; i < W; ++i) {
            if (areal_like) {
                const HitGrid& g = *grid;
                builder.pixel(i, j,
                              {g[index(i, j)], g[index(i + 1, j)], g[index(i + 1, j + 1)],
                               g[index(i, j + 1)]},
                              row);
                continue;
            }
            const double w = 1.0 / (double(n) * double(n));
            for (int b = 0; b < n; ++b)
                for (int a = 0; a < n; ++a) {
                    const SurfaceHit h =
                        m_tracer.trace(camera.ray_through(i + (a + 0.5) / n, j + (b + 0.5) / n));
                    ++row.rays;
                    if (!builder.point_job(h, i, w, row)) row.background[std::size_t(i)] += w;
                }
        }
        if (!fused) return;
        const auto r1 = Clock::now();
        row_results[std::size_t(j)] =
            integrate_row(m_scene, m_textures, options, row, frame->at(0, j), W);
        row.integrated = row.jobs.size();
        row.jobs = {};
        row.done = true;
        trace_s[std::size_t(j)] = std::chrono::duration<double>(r1 - r0).count();
        integrate_s[std::size_t(j)] = seconds_since(r1);
        const int d = ++done;
        if (progress && !progress(d, H)) cancelled = true;
    });
    st.quads_wall = seconds_since(t1);
    for (const RowWork& r : rows) {
        st.rays += r.rays;
        st.quads += r.jobs.size() + r.polygons.size() + r.integrated;
        st.mixed_pixels += r.mixed_pixels;
        st.axis_cells += r.axis_cells;
        st.point_cells += r.point_cells;
        st.pole_polygons += r.polygons.size();
        for (std::size_t t = 0; t < texture_count; ++t) st.finest[t].merge(r.finest[t]);
    }
    if (fused) {
        double tr = 0, in = 0;
        for (int j = 0; j < H; ++j)
            tr += trace_s[std::size_t(j)], in += integrate_s[std::size_t(j)];
        const double stage = st.quads_wall;
        st.quads_wall = tr + in > 0 ? stage * tr / (tr + in) : stage;
        st.integrate_wall = stage - st.quads_wall;
    }
    grid.reset();

    // Textures packed on the fly are packed now, as deep as this view's finest footprint.
    for (std::size_t t = 0; t < texture_count; ++t)
        (void)m_textures.get(int(t), st.finest[t].finest_minor() * options.pack_footprint_scale);

    // Stage 3: the runtime.
    const auto t2 = Clock::now();
    tbb::parallel_for(0, H, [&](int j) {
        if (cancelled.load(std::memory_order_relaxed) || rows[std::size_t(j)].done) return;
        row_results[std::size_t(j)] =
            integrate_row(m_scene, m_textures, options, rows[std::size_t(j)], frame->at(0, j), W);
        rows[std::size_t(j)] = RowWork{};
        const int d = ++done;
        if (progress && !progress(d, H)) cancelled = true;
    });
    if (!fused) st.integrate_wall = seconds_since(t2);
    for (const RowResult& r : row_results) {
        st.refused += r.refused;
        st.relaxed += r.relaxed;
        st.capped += r.capped;
        st.exact_pieces += r.pieces;
        st.relaxed_delta_max = std::max(st.relaxed_delta_max, r.relaxed_delta_max);
    }
    st.total_wall = seconds_since(t_start);
    st.total_cpu = process_cpu_seconds() - cpu_start;
    return !cancelled;
}

}  // namespace areal::view
