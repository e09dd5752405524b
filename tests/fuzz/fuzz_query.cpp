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
#include "fuzz_check.hpp"
#include "fuzz_textures.hpp"

#include <areal/areal.hpp>

#include <algorithm>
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
    // Budgets up to 2^20 fragments (the default is 2^15): a caller's budget is honoured,
    // and 2^31 of them would take minutes per input under the sanitizers (a run stalled on
    // one such input), without reaching code smaller budgets do not.
    if (limits & 1) o.max_fragments = std::uint64_t(1) << ((limits >> 3) % 21);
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

    areal::Error e;
    areal::QuadResult r;
    areal::Status s = tex.integrate_quad(q, o, &r, &e);
    check_status(s, e);
    if (s == areal::Status::ok) {
        AREAL_FUZZ_CHECK(all_finite);  // non-finite corners must be refused
        AREAL_FUZZ_CHECK(finite(r.color) && finite(r.integral) && r.area >= 0 &&
                         std::isfinite(r.area));
        const bool cover = r.stats.set != areal::FragmentSet::none;
        if (cover && r.area > 0) {
            if (!(r.stats.flags & areal::QUAD_LEVEL_CAPPED))
                AREAL_FUZZ_CHECK(r.stats.area_error <= o.delta * (1 + 1e-9) + 1e-12);
            // Bounding fragments: the claimed error is the reported areas' (eq. 5), to
            // rounding. Balanced ones: the cover's area exceeds the quad's by E - D, with
            // 0 <= E - D <= E, and the claim is E / S_PP (fragment_cover.hpp, CoverShape).
            const double err = std::fabs(r.cover_area - r.area) / r.area;
            if (balanced) AREAL_FUZZ_CHECK(err <= r.stats.area_error * (1 + 1e-6) + 1e-12);
            else AREAL_FUZZ_CHECK(std::fabs(err - r.stats.area_error) <= 1e-6 * (1 + err));
        }
    }
    // The exact calls cost their boundary's texel-line and tile crossings: up to the exact
    // mode's bound (2^20, ~8 ms natively, ~10x that under the sanitizers) for quads just
    // below it, which the fuzzer breeds and which cost the run its speed without teaching it
    // more than smaller ones. Those are skipped: the exact path still runs on every quad up
    // to ~2^15 crossings, and far beyond the bound (refused from the estimate alone).
    const double ex = std::fmax(std::fmax(q[0].x, q[1].x), std::fmax(q[2].x, q[3].x)) -
                      std::fmin(std::fmin(q[0].x, q[1].x), std::fmin(q[2].x, q[3].x));
    const double ey = std::fmax(std::fmax(q[0].y, q[1].y), std::fmax(q[2].y, q[3].y)) -
                      std::fmin(std::fmin(q[0].y, q[1].y), std::fmin(q[2].y, q[3].y));
    const double side =
        std::fmax(1.0, double(std::max(tex.info().source_width, tex.info().source_height)));
    const double crossings = 2.0 * (ex + ey) * side + ex * ey;
    const bool heavy = !(crossings < 32768.0) && !(crossings > 16.0 * 1048576.0);
    if (!heavy) {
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
    if (!heavy) {  // the extra vertices lie within the quad's scale (see above)
        s = tex.integrate_polygon(poly.data(), poly.size(), o, &a, &e);
        check_status(s, e);
        if (s == areal::Status::ok) AREAL_FUZZ_CHECK(finite(a.integral) && a.area >= 0);
    }
#endif
    return 0;
}
