// Tool errors are one line (DEVELOPERS.md); library messages (OpenImageIO's, libpng's) can
// span several.
#pragma once

#include <string>

namespace areal::packer {

/// `s` with line breaks turned into spaces and trailing spaces dropped; never empty.
inline std::string one_line(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r') ch = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? std::string("unknown error") : s;
}

}  // namespace areal::packer
