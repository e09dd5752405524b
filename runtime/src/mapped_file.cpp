// Read-only POSIX memory mapping of a whole file.
#include "mapped_file.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace areal::detail {

namespace {

void set_error(std::string* error, const std::string& what, const std::string& path, int err) {
    if (error != nullptr) *error = what + " '" + path + "': " + std::strerror(err);
}

}  // namespace

MappedFile::~MappedFile() {
    if (m_data != nullptr) ::munmap(m_data, m_size);
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : m_data(std::exchange(other.m_data, nullptr)), m_size(std::exchange(other.m_size, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        if (m_data != nullptr) ::munmap(m_data, m_size);
        m_data = std::exchange(other.m_data, nullptr);
        m_size = std::exchange(other.m_size, 0);
    }
    return *this;
}

bool MappedFile::open(const std::string& path, std::string* error) {
    *this = MappedFile();
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer forever,
    // before the regular-file check below could refuse it. It has no effect on a regular
    // file's reads or mapping.
    int fd;
    do {
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    } while (fd < 0 && errno == EINTR);
    if (fd < 0) {
        set_error(error, "cannot open", path, errno);
        return false;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int err = errno;
        ::close(fd);
        set_error(error, "cannot stat", path, err);
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        if (error != nullptr)
            *error = "cannot map '" + path + "': not a regular file (" +
                     (S_ISFIFO(st.st_mode)   ? "a FIFO"
                      : S_ISDIR(st.st_mode)  ? "a directory"
                      : S_ISCHR(st.st_mode)  ? "a character device"
                      : S_ISBLK(st.st_mode)  ? "a block device"
                      : S_ISSOCK(st.st_mode) ? "a socket"
                                             : "not a file") +
                     ")";
        return false;
    }
    const std::size_t size = std::size_t(st.st_size);
    if (size == 0) {
        // mmap rejects length 0; an empty mapping is a valid (empty) file for the caller.
        ::close(fd);
        return true;
    }
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    const int err = errno;
    ::close(fd);  // the mapping keeps the file alive
    if (p == MAP_FAILED) {
        set_error(error, "cannot map", path, err);
        return false;
    }
    m_data = p;
    m_size = size;
    return true;
}

}  // namespace areal::detail
