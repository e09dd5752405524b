#include "ring_clip.hpp"

namespace areal::packer::svg {

namespace {

/// One Sutherland-Hodgman pass against the half-plane where coordinate `axis` is on the
/// `keep_below` side of `bound`.
SceneRing clip_half(const SceneRing& in, int axis, double bound, bool keep_below) {
    SceneRing out;
    const std::size_t n = in.size();
    auto coord = [axis](const ScenePoint& p) { return axis == 0 ? p.x : p.y; };
    auto inside = [&](const ScenePoint& p) {
        return keep_below ? coord(p) <= bound : coord(p) >= bound;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const ScenePoint& a = in[i];
        const ScenePoint& b = in[(i + 1) % n];
        const bool ia = inside(a), ib = inside(b);
        if (ia) out.push_back(a);
        if (ia != ib) {
            const double t = (bound - coord(a)) / (coord(b) - coord(a));
            ScenePoint p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            if (axis == 0) p.x = bound;
            else p.y = bound;
            out.push_back(p);
        }
    }
    return out;
}

}  // namespace

void bound_ring(SceneRing& ring) {
    bool far = false;
    for (const ScenePoint& p : ring)
        far = far || p.x < -FAR_LIMIT || p.x > 1 + FAR_LIMIT || p.y < -FAR_LIMIT ||
              p.y > 1 + FAR_LIMIT;
    if (!far) return;
    ring = clip_half(ring, 0, CLIP_LOW, false);
    ring = clip_half(ring, 0, CLIP_HIGH, true);
    ring = clip_half(ring, 1, CLIP_LOW, false);
    ring = clip_half(ring, 1, CLIP_HIGH, true);
}

}  // namespace areal::packer::svg
