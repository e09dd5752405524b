// libFuzzer harness: the runtime's footprint queries (integrate_quad, integrate_quad_exact,
// integrate_rect, integrate_polygon) over a fixed set of valid textures of every content kind
// the harness can build (fuzz_textures.hpp), with the texture, wrap modes, options and
// corners all taken from the input. Coordinates come either as raw doubles (any bit pattern:
// NaN, infinities, subnormals, huge) or as small integers over a power-of-two scale, which is
// where texel-line and tile-border coincidences live.
//
// Invariants: no crash or UB (ASan/UBSan); a failure returns a status with a one-line
// message; a success with finite input has a finite colour and a non-negative area; a cover
// that claims an area error meets delta unless it says it was level-capped, and its claimed
// error matches its reported areas (the 28 / 6.125 with area_error 0).
//
// Two builds of this file (docs/FAULTS.md, "Fuzzing"):
// - `query` (the full harness): fragment budgets up to 2^20, and the exact calls on every
//   quad whose estimated exact work is at most 2^15 or beyond 4x the exact mode's bound
//   (refused from the estimate alone); the runtime's own bounds (2^17 for integrate_quad's
//   exact paths, 2^20 for the exact mode) do the rest. Tens of milliseconds per input
//   under the sanitizers.
// - `query_small` (AREAL_FUZZ_QUERY_SMALL): fragment budgets up to 2^10 (also in place of
//   the default 2^15), and a quad or polygon whose estimated exact work lies between 2^10
//   and 4x the exact mode's bound is scaled down about the origin by a power of two (exact)
//   until it is at most 2^10. Every call then runs on every input, every code path stays
//   reachable (a cover's fragment count depends on delta and the quad's shape, not on its
//   size; the work bounds' refusals still come from the quads beyond 4x the bound), and an
//   input costs at most about 2^10 fragments or crossings per call (a few ms under the
//   sanitizers; with 2^12 the run went at ~150 inputs/s on the loaded machine, too slow).
#include "fuzz_check.hpp"
#include "fuzz_textures.hpp"

#include <areal/areal.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

struct Textures {
    std::vector<areal::fuzz::AlignedFile> files;
    std::vector<std::shared_ptr<const areal::Texture>> textures;
    Textures() {
        for (const auto& bytes : areal::fuzz::seed_textures()) {
            files.push_back(areal::fuzz::aligned(bytes));
            areal::Error e;
            auto t = areal::Texture::open_memory(files.back().data(), files.back().size, &e);
            if (!t) std::abort();  // the seeds must be valid
            textures.push_back(t);
        }
    }
};

/// Reads the input front to back; past its end everything is zero.
struct Input {
    const std::uint8_t* p;
    std::size_t n;
    std::uint8_t byte() {
        if (!n) return 0;
        --n;
        return *p++;
    }
    double small(double scale) {
        const std::uint8_t lo = byte(), hi = byte();
        return double(std::int16_t(std::uint16_t(lo | hi << 8))) * scale;
    }
    double raw_double() {
        std::uint64_t bits = 0;
        for (int k = 0; k < 8; ++k) bits |= std::uint64_t(byte()) << (8 * k);
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return d;
    }
};

bool finite(const areal::Rgba& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

void check_status(areal::Status s, const areal::Error& e) {
    if (s != areal::Status::ok)
        AREAL_FUZZ_CHECK(!e.message.empty() && e.message.find('\n') == std::string::npos);
}

#ifdef AREAL_FUZZ_QUERY_SMALL
constexpr int MAX_FRAGMENTS_LOG2 = 10;
#else
constexpr int MAX_FRAGMENTS_LOG2 = 20;
#endif
/// Estimated exact work at most this: the exact calls run (query: skipped above it, up to
/// WORK_REFUSED; query_small: scaled down to it).
#ifdef AREAL_FUZZ_QUERY_SMALL
constexpr double WORK_CAP = 1024.0;
#else
constexpr double WORK_CAP = 32768.0;
#endif
/// 4x the exact mode's bound (runtime/src/plane_polygon.hpp, EXACT_WORK_LIMIT = 2^20): the
/// runtime refuses such quads and polygons from its estimate, at no cost.
constexpr double WORK_REFUSED = 4.0 * 1048576.0;

/// The part of the runtime's exact work estimate (runtime/src/plane_polygon.cpp,
/// exact_work_estimate) that grows with the polygon's size: its sides' texel-line and
/// tile-border crossings and its rows of tiles. `w`, `h`: texel (or finest node) lines per
/// tile width; for the harness's textures the source size (raster: the table's; trees:
/// 2^depth; the uniform leaf: 1). It mirrors the runtime's formula so that the bounds above
/// hold; if the runtime's estimate changes, only the harness's speed does.
double scaled_work(const areal::Vec2* p, std::size_t n, double w, double h) {
    double work = 0, ymin = p[0].y, ymax = p[0].y;
    for (std::size_t i = 0; i < n; ++i) {
        const areal::Vec2& a = p[i];
        const areal::Vec2& b = p[(i + 1) % n];
        const double dx = std::fabs(b.x - a.x), dy = std::fabs(b.y - a.y);
        work += dx * w + dy * h + (dx + dy) * (w + h + 1.0);
        ymin = std::fmin(ymin, a.y);
        ymax = std::fmax(ymax, a.y);
    }
    return work + (ymax - ymin);
}

/// integrate_polygon's: the polygon itself up to 12 vertices, else its fan of triangles
/// from the first vertex (runtime/src/polygon_integral.cpp, DIRECT_VERTICES).
double polygon_work(const std::vector<areal::Vec2>& p, double w, double h) {
    if (p.size() <= 12) return scaled_work(p.data(), p.size(), w, h);
    double work = 0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const areal::Vec2 t[3] = {p[0], p[i], p[i + 1]};
        work += scaled_work(t, 3, w, h);
    }
    return work;
}

/// Within (WORK_CAP, WORK_REFUSED): the exact calls would cost up to the runtime's bounds.
bool heavy(double work) { return work > WORK_CAP && work < WORK_REFUSED; }

#ifdef AREAL_FUZZ_QUERY_SMALL
/// query_small: scales a heavy polygon about the origin by 2^-k (exact, bar underflow) so
/// that its work is at most WORK_CAP; the work is linear in the scale.
void scale_into_cap(areal::Vec2* p, std::size_t n, double work) {
    if (!heavy(work)) return;
    int k = 0;
    while (std::ldexp(work, -k) > WORK_CAP) ++k;
    for (std::size_t i = 0; i < n; ++i) p[i] = {std::ldexp(p[i].x, -k), std::ldexp(p[i].y, -k)};
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Textures all;
    Input in{data, size};
    const auto& tex = *all.textures[in.byte() % all.textures.size()];
    areal::QuadOptions o;
    const std::uint8_t modes = in.byte();
    o.wrap_u = areal::Wrap(modes & 3);
    o.wrap_v = areal::Wrap((modes >> 2) & 3);
    o.cover_only = (modes >> 4) & 1;
    static const double DELTAS[] = {0.05, 0.0, 1e-6, 0.5, 1.0, 0.01, 1e-3, 0.25};
    o.delta = DELTAS[(modes >> 5) & 7];
    const std::uint8_t limits = in.byte();
    // Budgets up to 2^MAX_FRAGMENTS_LOG2 fragments (the default is 2^15): a caller's budget
    // is honoured, and 2^31 of them would take minutes per input under the sanitizers (a run
    // stalled on one such input), without reaching code smaller budgets do not.
    if (limits & 1)
        o.max_fragments = std::uint64_t(1) << ((limits >> 3) % (MAX_FRAGMENTS_LOG2 + 1));
#ifdef AREAL_FUZZ_QUERY_SMALL
    else o.max_fragments = std::uint64_t(1) << MAX_FRAGMENTS_LOG2;
#endif
    if (limits & 2) o.max_level = int(limits >> 3);
    if (limits & 4) o.fragment_shape = areal::FragmentShape::balanced;
    const bool balanced = o.fragment_shape == areal::FragmentShape::balanced || !o.cover_only;
    o.border = {0.25, 0.5, 0.75, 1.0};

    // Corners: raw doubles, or integers / 2^s (s from the input) around the unit square.
    areal::Vec2 q[4];
    const std::uint8_t coords = in.byte();
    bool all_finite = true;
    for (auto& v : q) {
        if (coords & 1) {
            v.x = in.raw_double();
            v.y = in.raw_double();
        } else {
            const double scale = std::ldexp(1.0, -int(coords >> 1 & 31));
            v.x = in.small(scale);
            v.y = in.small(scale);
        }
        all_finite = all_finite && std::isfinite(v.x) && std::isfinite(v.y);
    }
    const double tw = double(tex.info().source_width), th = double(tex.info().source_height);
#ifdef AREAL_FUZZ_QUERY_SMALL
    scale_into_cap(q, 4, scaled_work(q, 4, tw, th));
#endif

    areal::Error e;
    areal::QuadResult r;
    areal::Status s = tex.integrate_quad(q, o, &r, &e);
    check_status(s, e);
    if (s == areal::Status::ok) {
        AREAL_FUZZ_CHECK(all_finite);  // non-finite corners must be refused
        AREAL_FUZZ_CHECK(finite(r.color) && finite(r.integral) && r.area >= 0 &&
                         std::isfinite(r.area));
        const bool cover = r.stats.set != areal::FragmentSet::none;
        if (cover && r.area > 0 && !(r.stats.flags & areal::QUAD_LEVEL_CAPPED))
            AREAL_FUZZ_CHECK(r.stats.area_error <= o.delta * (1 + 1e-9) + 1e-12);
        if (cover && r.area > 0) {
            // Bounding fragments: the claimed error is the reported areas' (eq. 5), to
            // rounding. Balanced ones: the cover's area exceeds the quad's by E - D, with
            // 0 <= E - D <= E, and the claim is E / S_PP (fragment_cover.hpp, CoverShape).
            // Rounding: the claim (closed form) and the areas (fragment by fragment) are
            // computed in double at coordinates up to M = max(1, |corner|) (periodic and
            // mirror quads are shifted by a whole period, so one straddling 0 is integrated
            // near 1), so each is exact to about eps M per unit of perimeter P, relative to
            // the area S: tolerance 1e-6 + 64 eps M P / S (a 6e-5 x 2e-11 sliver at 0: 3e-3,
            // where the two differed by 2.7e-6; a unit square: 1e-6).
            double mag = 1, perimeter = 0;
            for (int k = 0; k < 4; ++k) {
                mag = std::fmax(mag, std::fmax(std::fabs(q[k].x), std::fabs(q[k].y)));
                perimeter += std::hypot(q[(k + 1) % 4].x - q[k].x, q[(k + 1) % 4].y - q[k].y);
            }
            const double tol = 1e-6 + 64 * DBL_EPSILON * mag * perimeter / r.area;
            const double err = std::fabs(r.cover_area - r.area) / r.area;
            if (balanced) AREAL_FUZZ_CHECK(err <= r.stats.area_error + tol * (1 + err) + 1e-12);
            else AREAL_FUZZ_CHECK(std::fabs(err - r.stats.area_error) <= tol * (1 + err));
        }
    }
    // query: the exact calls skip quads between WORK_CAP and WORK_REFUSED, which the fuzzer
    // breeds and which cost up to a second each under the sanitizers without teaching it
    // more than smaller ones (query_small scaled them above, so they run).
    if (!heavy(scaled_work(q, 4, tw, th))) {
        s = tex.integrate_quad_exact(q, o, &r, &e);
        check_status(s, e);
        if (s == areal::Status::ok) AREAL_FUZZ_CHECK(finite(r.integral) && r.area >= 0);
    }

    const double u0 = std::fmin(q[0].x, q[2].x), u1 = std::fmax(q[0].x, q[2].x);
    const double v0 = std::fmin(q[0].y, q[2].y), v1 = std::fmax(q[0].y, q[2].y);
    areal::AreaIntegral a;
    s = tex.integrate_rect(u0, v0, u1, v1, o, &a, &e);
    check_status(s, e);
    if (s == areal::Status::ok) AREAL_FUZZ_CHECK(finite(a.integral) && a.area >= 0);
#ifdef AREAL_FUZZ_HAVE_POLYGON
    // Up to 12 more vertices after the quad's four.
    std::vector<areal::Vec2> poly(q, q + 4);
    const int extra = in.byte() % 13;
    for (int k = 0; k < extra; ++k) {
        const double scale = std::ldexp(1.0, -int(coords >> 1 & 31));
        const double x = in.small(scale);
        poly.push_back({x, in.small(scale)});
    }
#ifdef AREAL_FUZZ_QUERY_SMALL
    scale_into_cap(poly.data(), poly.size(), polygon_work(poly, tw, th));
#endif
    if (!heavy(polygon_work(poly, tw, th))) {
        s = tex.integrate_polygon(poly.data(), poly.size(), o, &a, &e);
        check_status(s, e);
        if (s == areal::Status::ok) AREAL_FUZZ_CHECK(finite(a.integral) && a.area >= 0);
    }
#endif
    return 0;
}
