#include "path.hpp"

namespace areal::packer::svg {

void PathBuilder::move_to(Vec2 p) {
    m_current = m_start = p;
    m_has_current = true;
    m_open_subpath = false;
}

void PathBuilder::ensure_subpath() {
    if (m_open_subpath) return;
    SubPath s;
    s.start = m_current;
    m_path.subpaths.push_back(std::move(s));
    m_open_subpath = true;
}

void PathBuilder::line_to(Vec2 p) {
    ensure_subpath();
    PathSegment seg;
    seg.kind = PathSegment::Kind::line;
    seg.p[0] = p;
    m_path.subpaths.back().segments.push_back(seg);
    m_current = p;
    ++m_segments;
}

void PathBuilder::quad_to(Vec2 c, Vec2 p) {
    ensure_subpath();
    PathSegment seg;
    seg.kind = PathSegment::Kind::quad;
    seg.p[0] = c;
    seg.p[1] = p;
    m_path.subpaths.back().segments.push_back(seg);
    m_current = p;
    ++m_segments;
}

void PathBuilder::cubic_to(Vec2 c1, Vec2 c2, Vec2 p) {
    ensure_subpath();
    PathSegment seg;
    seg.kind = PathSegment::Kind::cubic;
    seg.p[0] = c1;
    seg.p[1] = c2;
    seg.p[2] = p;
    m_path.subpaths.back().segments.push_back(seg);
    m_current = p;
    ++m_segments;
}

void PathBuilder::arc_centre(Vec2 centre, Vec2 u, Vec2 v, double theta0, double dtheta, Vec2 end) {
    ensure_subpath();
    PathSegment seg;
    seg.kind = PathSegment::Kind::arc;
    seg.p[0] = centre;
    seg.p[1] = u;
    seg.p[2] = v;
    seg.theta0 = theta0;
    seg.dtheta = dtheta;
    seg.arc_end = end;
    m_path.subpaths.back().segments.push_back(seg);
    m_current = end;
    ++m_segments;
}

void PathBuilder::close() {
    // A "z" right after "m" still makes a (zero-length) closed subpath: it matters for
    // round and square caps (SVG 1.1 11.4 zero-length subpaths).
    ensure_subpath();
    m_path.subpaths.back().closed = true;
    m_open_subpath = false;
    m_current = m_start;
}

}  // namespace areal::packer::svg
