// The reader's one way to report a failure: a printf-style line into *error (the only
// allocation validation makes), and false for the caller to return. Shared by the section
// validators (reader.cpp, meta_reader.cpp, rblk_reader.cpp, vgeo_reader.cpp).
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace areal::format::detail {

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
inline bool
fail(std::string* error, const char* fmt, ...) {
    if (error) {
        char buf[512];
        va_list args;
        va_start(args, fmt);
        std::vsnprintf(buf, sizeof buf, fmt, args);
        va_end(args);
        error->assign(buf);
    }
    return false;
}

}  // namespace areal::format::detail
