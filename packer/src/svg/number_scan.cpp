#include "number_scan.hpp"

#include <charconv>
#include <cmath>

namespace areal::packer::svg {

namespace {
bool is_digit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

bool NumberScanner::number(double& out) {
    const std::size_t n = m_text.size();
    std::size_t i = m_pos;
    if (i < n && (m_text[i] == '+' || m_text[i] == '-')) ++i;
    const std::size_t mantissa = i;
    while (i < n && is_digit(m_text[i])) ++i;
    bool digits = i > mantissa;
    if (i < n && m_text[i] == '.') {
        const std::size_t frac = ++i;
        while (i < n && is_digit(m_text[i])) ++i;
        digits = digits || i > frac;
    }
    if (!digits) return false;
    if (i < n && (m_text[i] == 'e' || m_text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < n && (m_text[j] == '+' || m_text[j] == '-')) ++j;
        const std::size_t exp_digits = j;
        while (j < n && is_digit(m_text[j])) ++j;
        if (j > exp_digits) i = j;
    }
    // from_chars takes no leading '+' and is locale independent.
    std::size_t start = m_pos;
    if (m_text[start] == '+') ++start;
    double value = 0;
    const auto result = std::from_chars(m_text.data() + start, m_text.data() + i, value);
    if (result.ec == std::errc::result_out_of_range && result.ptr == m_text.data() + i &&
        std::string_view(m_text.data() + start, i - start).find("e-") != std::string_view::npos)
        value = 0;  // underflow (1e-400) is zero; overflow (1e400) stays an error
    else if (result.ec != std::errc() || result.ptr != m_text.data() + i || !std::isfinite(value))
        return false;
    out = value;
    m_pos = i;
    return true;
}

bool NumberScanner::flag(bool& out) {
    if (at_end() || (peek() != '0' && peek() != '1')) return false;
    out = peek() == '1';
    ++m_pos;
    return true;
}

void NumberScanner::skip_space() {
    while (!at_end() && is_svg_space(peek())) ++m_pos;
}

void NumberScanner::skip_comma_space() {
    skip_space();
    if (peek() == ',') {
        ++m_pos;
        skip_space();
    }
}

std::string_view trim(std::string_view text) {
    std::size_t b = 0, e = text.size();
    while (b < e && is_svg_space(text[b])) ++b;
    while (e > b && is_svg_space(text[e - 1])) --e;
    return text.substr(b, e - b);
}

bool parse_number(std::string_view text, double& out) {
    NumberScanner s(trim(text));
    double v = 0;
    if (!s.number(v) || !s.at_end()) return false;
    out = v;
    return true;
}

}  // namespace areal::packer::svg
