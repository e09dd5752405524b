// Test support: a temporary file path no other test process uses at the same time.
// ctest runs each gtest case as its own process, several at once (-j), so a fixed name under
// the temporary directory is shared by every case of a binary: one case's remove() can take
// another's file between its write and its read (stop 16's CI failed that way).
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace test {

/// `<temp dir>/<stem>_<pid>_<n><extension>`, n counting the calls in this process.
inline std::string unique_temp_path(const std::string& stem, const std::string& extension) {
    static std::atomic<unsigned> counter{0};
    const std::string name = stem + "_" + std::to_string(::getpid()) + "_" +
                             std::to_string(counter.fetch_add(1)) + extension;
    return (std::filesystem::temp_directory_path() / name).string();
}

}  // namespace test
