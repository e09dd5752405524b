// A tiny built-in 5x7 bitmap font (digits, capitals, a little punctuation; lower case is
// drawn as capitals) for the heat-map's scale and the window's on-screen key list, so
// neither needs a font library.
#pragma once

#include <string>

namespace areal::view {

constexpr int GLYPH_W = 5, GLYPH_H = 7, GLYPH_ADVANCE = 6;

/// Calls plot(x, y) for every lit pixel of `text` drawn at (x0, y0) (top-left, y down),
/// each font pixel `scale` x `scale` screen pixels.
template <typename Plot>
void draw_text(const std::string& text, int x0, int y0, int scale, Plot plot);

/// The 7 rows of a glyph, 5 low bits each (bit 4 = leftmost); unknown characters are blank.
const unsigned char* glyph_rows(char c);

/// Width in pixels of `text` at `scale`.
inline int text_width(const std::string& text, int scale) {
    return int(text.size()) * GLYPH_ADVANCE * scale;
}

template <typename Plot>
void draw_text(const std::string& text, int x0, int y0, int scale, Plot plot) {
    for (std::size_t n = 0; n < text.size(); ++n) {
        const unsigned char* rows = glyph_rows(text[n]);
        for (int r = 0; r < GLYPH_H; ++r)
            for (int c = 0; c < GLYPH_W; ++c) {
                if (!(rows[r] & (1u << (GLYPH_W - 1 - c)))) continue;
                for (int sy = 0; sy < scale; ++sy)
                    for (int sx = 0; sx < scale; ++sx)
                        plot(x0 + (int(n) * GLYPH_ADVANCE + c) * scale + sx, y0 + r * scale + sy);
            }
    }
}

}  // namespace areal::view
