// The SVG/CSS number grammar, shared by path data, transforms, point lists and lengths:
//   number ::= sign? (digits ("." digits?)? | "." digits) (("e"|"E") sign? digits)?
// so "-1-2" is two numbers, ".5.5" is two, and "1e" leaves the "e" unread (as in "1em").
#pragma once

#include <cstddef>
#include <string_view>

namespace areal::packer::svg {

/// A cursor over text with the separators SVG allows between numbers.
class NumberScanner {
  public:
    explicit NumberScanner(std::string_view text) : m_text(text) {}

    /// Reads one number at the cursor; false (cursor unchanged) if there is none or it does
    /// not fit a finite double (1e309 is an error, not infinity).
    bool number(double& out);
    /// Reads a single arc flag '0' or '1' (the grammar lets flags touch: "a1 1 0 00 1 1").
    bool flag(bool& out);
    void skip_space();
    /// Skips whitespace, at most one comma, and whitespace.
    void skip_comma_space();
    bool at_end() const { return m_pos >= m_text.size(); }
    char peek() const { return at_end() ? '\0' : m_text[m_pos]; }
    void advance() { ++m_pos; }
    std::size_t position() const { return m_pos; }
    std::string_view rest() const { return m_text.substr(m_pos); }

  private:
    std::string_view m_text;
    std::size_t m_pos = 0;
};

inline bool is_svg_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

/// The whole of `text` (surrounding whitespace allowed) as one number.
bool parse_number(std::string_view text, double& out);

std::string_view trim(std::string_view text);

}  // namespace areal::packer::svg
