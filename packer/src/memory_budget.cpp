#include "memory_budget.hpp"

#include <areal/packer/pack.hpp>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

namespace areal::packer {

namespace {

/// The first unsigned number in `path`, or 0 if there is none ("max" in memory.max).
std::uint64_t read_number(const char* path) {
    std::ifstream f(path);
    std::uint64_t v = 0;
    if (!(f >> v)) return 0;
    return v;
}

std::uint64_t meminfo_available() {
    std::ifstream f("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (f >> key >> kib) {
        std::getline(f, unit);
        if (key == "MemAvailable:") return kib * 1024;
    }
    return 0;
}

}  // namespace

std::uint64_t available_memory_bytes() noexcept {
    try {
        std::uint64_t avail = meminfo_available();
        // cgroup v2 (containers, systemd units): the limit binds before the machine's memory.
        const std::uint64_t limit = read_number("/sys/fs/cgroup/memory.max");
        if (limit > 0) {
            const std::uint64_t used = read_number("/sys/fs/cgroup/memory.current");
            const std::uint64_t room = limit > used ? limit - used : 0;
            if (avail == 0 || room < avail) avail = room;
        }
        return avail;
    } catch (...) {
        return 0;
    }
}

std::uint64_t memory_budget(std::uint64_t requested) noexcept {
    if (requested) return requested;
    const std::uint64_t avail = available_memory_bytes();
    return avail ? avail : std::numeric_limits<std::uint64_t>::max();
}

std::string format_bytes(std::uint64_t bytes) {
    static const char* UNITS[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
    double v = double(bytes) / 1024;
    int u = 0;
    while (v >= 1024 && u < 5) v /= 1024, ++u;
    char text[32];
    std::snprintf(text, sizeof text,
                  v < 10    ? "%.2f %s"
                  : v < 100 ? "%.1f %s"
                            : "%.0f %s",
                  v, UNITS[u]);
    return std::string(text) + " (" + std::to_string(bytes) + " bytes)";
}

std::string format_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

void check_memory(const std::string& what, std::uint64_t needed, std::uint64_t requested_budget,
                  const char* option) {
    const std::uint64_t budget = memory_budget(requested_budget);
    if (needed <= budget) return;
    throw PackError(what + " needs " + format_bytes(needed) +
                    " of memory, more than the budget of " + format_bytes(budget) +
                    (requested_budget ? std::string(" set by ") + option
                                      : std::string(" (the memory available now; ") + option +
                                            " sets another)"));
}

void throw_out_of_memory(const std::string& what, std::uint64_t bytes, const char* option) {
    throw PackError("out of memory allocating " + format_bytes(bytes) + " for " + what + " (the " +
                    option +
                    " budget allowed it, but the system refused; free memory or lower the size)");
}

}  // namespace areal::packer
