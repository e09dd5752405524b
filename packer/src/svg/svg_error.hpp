// The front end's internal error: a message and the source line it concerns. parse_file and
// parse_string turn it into the PackError "FILE:LINE: what" (pack.hpp).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace areal::packer::svg {

class SvgError : public std::runtime_error {
  public:
    SvgError(std::uint32_t line, const std::string& message)
        : std::runtime_error(message), m_line(line) {}
    std::uint32_t line() const { return m_line; }

  private:
    std::uint32_t m_line;
};

}  // namespace areal::packer::svg

namespace areal::packer::svg {

/// Coordinates that overflow to infinity (1e308 scaled up): the shape is dropped with a
/// warning, the rest of the document still renders.
class SvgOverflow : public SvgError {
  public:
    using SvgError::SvgError;
};

}  // namespace areal::packer::svg
