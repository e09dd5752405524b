// A read-only memory mapping of a whole file (POSIX mmap), RAII.
#pragma once

#include <cstddef>
#include <string>

namespace areal::detail {

class MappedFile {
  public:
    MappedFile() = default;
    ~MappedFile();
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    /// Maps `path`. On failure returns false and sets *error ("cannot open 'x': No such file").
    bool open(const std::string& path, std::string* error);

    const void* data() const { return m_data; }
    std::size_t size() const { return m_size; }

  private:
    void* m_data = nullptr;
    std::size_t m_size = 0;
};

}  // namespace areal::detail
