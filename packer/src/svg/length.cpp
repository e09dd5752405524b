#include "length.hpp"

#include "number_scan.hpp"

namespace areal::packer::svg {

namespace {
struct Unit {
    std::string_view name;
    double px;
};
constexpr Unit UNITS[] = {{"px", 1.0},         {"pt", 96.0 / 72.0}, {"pc", 16.0},
                          {"mm", 96.0 / 25.4}, {"cm", 96.0 / 2.54}, {"in", 96.0},
                          {"em", 16.0},        {"ex", 8.0},         {"Q", 96.0 / 101.6}};
}  // namespace

bool parse_length(std::string_view text, Length& out) {
    NumberScanner s(trim(text));
    double v = 0;
    if (!s.number(v)) return false;
    const std::string_view unit = s.rest();
    if (unit.empty()) {
        out = {v, false};
        return true;
    }
    if (unit == "%") {
        out = {v, true};
        return true;
    }
    for (const Unit& u : UNITS) {
        if (unit.size() == u.name.size()) {
            bool same = true;
            for (std::size_t i = 0; i < unit.size(); ++i) {
                const char c =
                    unit[i] >= 'A' && unit[i] <= 'Z' ? char(unit[i] - 'A' + 'a') : unit[i];
                const char d =
                    u.name[i] >= 'A' && u.name[i] <= 'Z' ? char(u.name[i] - 'A' + 'a') : u.name[i];
                same = same && c == d;
            }
            if (same) {
                out = {v * u.px, false};
                return true;
            }
        }
    }
    return false;
}

}  // namespace areal::packer::svg
