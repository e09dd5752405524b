#include "path_data.hpp"

#include "number_scan.hpp"

namespace areal::packer::svg {

namespace {

bool is_command(char c) {
    switch (c) {
        case 'M':
        case 'm':
        case 'L':
        case 'l':
        case 'H':
        case 'h':
        case 'V':
        case 'v':
        case 'C':
        case 'c':
        case 'S':
        case 's':
        case 'Q':
        case 'q':
        case 'T':
        case 't':
        case 'A':
        case 'a':
        case 'Z':
        case 'z': return true;
        default: return false;
    }
}

int argument_count(char upper) {
    switch (upper) {
        case 'M':
        case 'L':
        case 'T': return 2;
        case 'H':
        case 'V': return 1;
        case 'C': return 6;
        case 'S':
        case 'Q': return 4;
        case 'A': return 7;
        default: return 0;
    }
}

class PathDataParser {
  public:
    PathDataParser(std::string_view d, std::size_t max_segments)
        : m_scan(d), m_max_segments(max_segments) {}
    PathDataResult run();

  private:
    bool read_arguments(char upper, double* v);
    void apply(char cmd, const double* v);
    void fail(const std::string& what, std::size_t at) {
        m_result.error = what;
        m_result.error_offset = at;
    }

    NumberScanner m_scan;
    std::size_t m_max_segments;
    PathBuilder m_builder;
    PathDataResult m_result;
    Vec2 m_last_control;  // reflected by S/s and T/t
    char m_previous = 0;  // the previous command, upper case
};

bool PathDataParser::read_arguments(char upper, double* v) {
    const int n = argument_count(upper);
    for (int i = 0; i < n; ++i) {
        if (i > 0) m_scan.skip_comma_space();
        if (upper == 'A' && (i == 3 || i == 4)) {
            bool f = false;
            if (!m_scan.flag(f)) return false;
            v[i] = f ? 1 : 0;
        } else if (!m_scan.number(v[i])) {
            return false;
        }
    }
    return true;
}

void PathDataParser::apply(char cmd, const double* v) {
    const bool rel = cmd >= 'a';
    const char up = rel ? char(cmd - 'a' + 'A') : cmd;
    const Vec2 cur = m_builder.current();
    const Vec2 o = rel ? cur : Vec2{0, 0};
    auto pt = [&](int i) { return Vec2{o.x + v[i], o.y + v[i + 1]}; };
    const bool smooth_cubic = m_previous == 'C' || m_previous == 'S';
    const bool smooth_quad = m_previous == 'Q' || m_previous == 'T';
    const Vec2 reflected = 2.0 * cur - m_last_control;
    switch (up) {
        case 'M': m_builder.move_to(pt(0)); break;
        case 'L': m_builder.line_to(pt(0)); break;
        case 'H': m_builder.line_to({o.x + v[0], cur.y}); break;
        case 'V': m_builder.line_to({cur.x, o.y + v[0]}); break;
        case 'C':
            m_builder.cubic_to(pt(0), pt(2), pt(4));
            m_last_control = pt(2);
            break;
        case 'S': {
            const Vec2 c1 = smooth_cubic ? reflected : cur;
            m_last_control = pt(0);
            m_builder.cubic_to(c1, pt(0), pt(2));
            break;
        }
        case 'Q':
            m_last_control = pt(0);
            m_builder.quad_to(pt(0), pt(2));
            break;
        case 'T': {
            const Vec2 c = smooth_quad ? reflected : cur;
            m_last_control = c;
            m_builder.quad_to(c, pt(0));
            break;
        }
        case 'A': m_builder.arc_to(v[0], v[1], v[2], v[3] != 0, v[4] != 0, pt(5)); break;
        case 'Z': m_builder.close(); break;
        default: break;
    }
    m_previous = up;
}

PathDataResult PathDataParser::run() {
    char cmd = 0;
    m_scan.skip_space();
    while (!m_scan.at_end()) {
        const std::size_t at = m_scan.position();
        const char c = m_scan.peek();
        if (is_command(c)) {
            cmd = c;
            m_scan.advance();
            m_scan.skip_space();
        } else if (cmd == 0 || cmd == 'z' || cmd == 'Z') {
            fail(cmd == 0 ? "path data must begin with a moveto"
                          : "expected a command after closepath",
                 at);
            break;
        }
        // (no command letter: an implicit repeat of the previous command)
        if (m_previous == 0 && cmd != 'M' && cmd != 'm') {
            fail("path data must begin with a moveto", at);
            break;
        }
        const char up = cmd >= 'a' ? char(cmd - 'a' + 'A') : cmd;
        double v[7] = {0, 0, 0, 0, 0, 0, 0};
        if (!read_arguments(up, v)) {
            fail(std::string("bad or missing number for '") + cmd + "'", m_scan.position());
            break;
        }
        if (m_builder.segments() >= m_max_segments) {
            fail("more path segments than the point limit allows", at);
            break;
        }
        apply(cmd, v);
        // After a moveto, repeated coordinate pairs are implicit linetos (8.3.2).
        if (cmd == 'M') cmd = 'L';
        if (cmd == 'm') cmd = 'l';
        m_scan.skip_comma_space();
    }
    m_result.path = m_builder.take();
    return std::move(m_result);
}

}  // namespace

PathDataResult parse_path_data(std::string_view d, std::size_t max_segments) {
    return PathDataParser(d, max_segments).run();
}

}  // namespace areal::packer::svg
