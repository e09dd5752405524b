// Image libraries that print their own copies of errors. libpng's default error handler
// (which OpenImageIO 2.4 leaves in place) writes "libpng error: ..." to stderr before
// OpenImageIO turns the failure into an error message that our one-line PackError already
// carries; nothing in OpenImageIO's API turns that print off.
//
// StderrFilter narrows the silencing to exactly that: while one is alive, descriptor 2 goes
// to an in-memory file; when the last one ends, descriptor 2 is restored and every captured
// line except libpng's error lines is written to it, in order. Sanitizer reports bypass the
// capture (they are pointed at the real stderr while it is active), so a crash inside an
// image library is never hidden. Thread-safe and nestable (one capture per process at a time;
// output of other threads meanwhile is delayed, not lost).
#pragma once

namespace areal::packer {

class StderrFilter {
  public:
    StderrFilter();
    ~StderrFilter();
    StderrFilter(const StderrFilter&) = delete;
    StderrFilter& operator=(const StderrFilter&) = delete;
};

/// Whether `line` is one StderrFilter drops (a libpng error line).
bool is_duplicate_library_error(const char* line, unsigned long length) noexcept;

}  // namespace areal::packer
